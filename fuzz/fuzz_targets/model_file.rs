//! The TOML model-file reader on arbitrary text: it must return a model or a typed
//! error, never panic or hang; and whatever it accepts, the writer must write and the
//! reader read back to a chain with the same joints, limits and home pose.
#![no_main]

use libfuzzer_sys::fuzz_target;
use nutarm_core::algo::fk;
use nutarm_core::build::model_file::{from_toml, nut_arm_radii, to_toml};
use nutarm_core::text::decode;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = decode(data, "a model file") else {
        return;
    };
    let Ok(file) = from_toml(text) else {
        return;
    };
    let radii = file.geometry.as_ref().and_then(nut_arm_radii);
    let written = to_toml(&file.model, radii.as_ref(), "fuzz").expect("an accepted model writes");
    let back = from_toml(&written).expect("the writer's output reads back");
    let (a, b) = (&file.model, &back.model);
    assert_eq!(a.dof(), b.dof());
    assert_eq!(a.bodies().len(), b.bodies().len());
    assert_eq!(a.motion_limits(), b.motion_limits());
    assert_eq!(radii.is_some(), back.geometry.is_some());
    for (x, y) in a.joints().iter().zip(b.joints()) {
        assert_eq!((&x.name, x.kind.name(), x.limits), (&y.name, y.kind.name(), y.limits));
    }
    let q = vec![0.0; a.dof()];
    let (p, r) = (fk(a, &q).unwrap().trans, fk(b, &q).unwrap().trans);
    let size = p.iter().map(|c| c.abs()).sum::<f64>();
    for (x, y) in p.iter().zip(&r).filter(|(x, y)| x.is_finite() && y.is_finite()) {
        assert!((x - y).abs() <= 1e-12 * (1.0 + size), "{x} vs {y}");
    }
});
