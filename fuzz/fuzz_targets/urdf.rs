//! The URDF reader on arbitrary bytes: it must return a model or a typed error, never
//! panic, hang or blow up; and whatever it accepts, the writer must write and the
//! reader read back to the same chain.
#![no_main]

use libfuzzer_sys::fuzz_target;
use nutarm_core::algo::fk;
use nutarm_core::build::{from_urdf, to_urdf, UrdfChain};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(model) = from_urdf(text, &UrdfChain::default()) else {
        return;
    };
    let written = to_urdf(&model, "fuzz").expect("a URDF-read model has no helical joints");
    let back = from_urdf(&written, &UrdfChain::default()).expect("the writer's output reads back");
    assert_eq!(back.dof(), model.dof());
    assert!(back.masses().len() <= model.masses().len());
    let q = vec![0.0; model.dof()];
    let (a, b) = (fk(&model, &q).unwrap(), fk(&back, &q).unwrap());
    // Rounding in the rpy angles (≈1e-16 rad) is carried by every offset outboard of it,
    // so the poses agree relative to the chain's size, not to the tool's distance.
    let size = model
        .joints()
        .iter()
        .map(|j| j.placement.trans)
        .chain([model.tool().trans])
        .flatten()
        .map(f64::abs)
        .sum::<f64>();
    // Offsets near f64::MAX can overflow the pose itself; there is nothing to compare.
    for (x, y) in a
        .trans
        .iter()
        .zip(&b.trans)
        .filter(|(x, y)| x.is_finite() && y.is_finite())
    {
        assert!(
            (x - y).abs() <= 1e-12 * (1.0 + size),
            "{x} vs {y} (chain size {size})"
        );
    }
});
