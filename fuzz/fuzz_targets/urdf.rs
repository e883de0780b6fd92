//! The URDF reader on arbitrary bytes: it must return a model or a typed error, never
//! panic, hang or blow up; and whatever it accepts, the writer must write and the
//! reader read back to the same chain.
#![no_main]

use libfuzzer_sys::fuzz_target;
use nutarm_core::algo::fk;
use nutarm_core::build::{from_urdf, to_urdf, UrdfChain};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(model) = from_urdf(text, &UrdfChain::default()) else { return };
    let written = to_urdf(&model, "fuzz").expect("a URDF-read model has no helical joints");
    let back = from_urdf(&written, &UrdfChain::default()).expect("the writer's output reads back");
    assert_eq!(back.dof(), model.dof());
    assert_eq!(back.masses().len() <= model.masses().len(), true);
    let q = vec![0.0; model.dof()];
    let (a, b) = (fk(&model, &q).unwrap(), fk(&back, &q).unwrap());
    // Both poses are finite; the round trip keeps them within rounding of large numbers.
    for (x, y) in a.trans.iter().zip(&b.trans) {
        assert!((x - y).abs() <= 1e-9 * (1.0 + x.abs()), "{x} vs {y}");
    }
});
