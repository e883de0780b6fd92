//! `Joint::move_link` takes shortcuts for translation-only placements and for joints
//! along or about a coordinate axis; it must equal the general product
//! parent · placement · exp([S] q), built here from Rodrigues' matrix (`Joint::motion`),
//! for every kind, axis ±e_k and random poses.

mod common;

use common::*;
use nutarm_core::lie::Se3;
use nutarm_core::{Joint, JointKind};
use proptest::prelude::*;

/// Products of a few unit-size factors, so rounding differences stay near 1e-15.
const TOL: f64 = 1e-13;

/// A random pose; a third of them pure translations, as every PoE placement is.
fn pose() -> impl Strategy<Value = Se3> {
    (
        prop::array::uniform3(-2.0..2.0f64),
        prop::array::uniform3(-3.2..3.2f64),
        0..3,
    )
        .prop_map(|(xyz, rpy, kind)| match kind {
            0 => Se3::from_translation(xyz),
            _ => Se3::from_rpy(xyz, rpy),
        })
}

proptest! {
    #![proptest_config(config(5_000))]

    #[test]
    fn coordinate_axis_shortcut_is_the_general_product(
        parent in pose(),
        placement in pose(),
        kind in 0..3usize,
        k in 0..3usize,
        negative in any::<bool>(),
        pitch in -0.2..0.2f64,
        q in -7.0..7.0f64,
    ) {
        let mut axis = [0.0; 3];
        axis[k] = if negative { -1.0 } else { 1.0 };
        let kind = [JointKind::Revolute, JointKind::Prismatic, JointKind::Helical { pitch }][kind];
        let joint = Joint {
            name: "j".into(),
            kind,
            placement,
            axis,
            limits: [f64::NEG_INFINITY, f64::INFINITY],
        };
        let general = parent.compose(&placement).compose(&joint.motion(q));
        let d = max_abs_diff(&joint.move_link(&parent, q), &general);
        prop_assert!(d < TOL, "{kind:?} about {axis:?}: differs by {d:e}");
    }
}

/// A unit axis that is nearly but not exactly e_k takes the general product.
#[test]
fn nearly_coordinate_axis_is_not_rounded() {
    let axis = [1.0, 1e-9, 0.0];
    let n = (1.0f64 + 1e-18).sqrt();
    let joint = Joint {
        name: "j".into(),
        kind: JointKind::Revolute,
        placement: Se3::IDENTITY,
        axis: [axis[0] / n, axis[1] / n, 0.0],
        limits: [f64::NEG_INFINITY, f64::INFINITY],
    };
    let q = 1.0;
    let general = joint.motion(q);
    assert_eq!(
        max_abs_diff(&joint.move_link(&Se3::IDENTITY, q), &general),
        0.0
    );
    // The e_x rotation differs from it by about 1e-9 (sin q · 1e-9 in some entries).
    let ex = Se3::rotation_about([1.0, 0.0, 0.0], q);
    assert!(max_abs_diff(&ex, &general) > 1e-10);
}
