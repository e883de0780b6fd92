//! Edge cases of the kinematics and the closed form: an arm without joints, output
//! buffers of the wrong size, and targets from 1e-300 m to 1e300 m.

mod common;

use nutarm_core::algo::ik::rrpr::{RrprGeometry, Unreachable};
use nutarm_core::algo::{self, Frame};
use nutarm_core::lie::Se3;
use nutarm_core::{Error, Model};
use proptest::prelude::*;
use std::f64::consts::PI;

#[test]
fn an_arm_without_joints_has_one_frame_and_wrong_buffers_are_errors() {
    let tool = Se3::from_translation([0.0, 0.0, 1.0]);
    let model = Model::new(Vec::new(), tool, Vec::new()).unwrap();
    let mut none: [Se3; 0] = [];
    assert!(matches!(
        algo::fk_frames(&model, &[], &mut none),
        Err(Error::Shape { got: 0, .. })
    ));
    let mut one = [Se3::IDENTITY];
    algo::fk_frames(&model, &[], &mut one).unwrap();
    assert_eq!(one[0], tool);
    let mut empty: [f64; 0] = [];
    algo::jacobian(&model, &[], Frame::Space, &mut empty).unwrap();
}

#[test]
fn a_jacobian_buffer_must_hold_exactly_6_by_dof() {
    let model = common::nut_arm();
    let q = [0.1, 0.2, 0.3, 0.4];
    for len in [23, 25, 29] {
        let mut out = vec![0.0; len];
        let r = algo::jacobian(&model, &q, Frame::Space, &mut out);
        assert!(
            matches!(r, Err(Error::Shape { got, .. }) if got == len),
            "{len}: {r:?}"
        );
    }
    let mut out = vec![0.0; 24];
    algo::jacobian(&model, &q, Frame::Space, &mut out).unwrap();
}

/// The distance from the shoulder (0, 0, L0) without squaring: a reference that cannot
/// overflow, written out apart from the crate's.
fn shoulder_distance(p: [f64; 3], l0: f64) -> f64 {
    p[0].hypot(p[1]).hypot(p[2] - l0)
}

proptest! {
    #![proptest_config(common::config(400))]

    /// Targets of any magnitude from 1e-300 m to 1e300 m, in any direction, get the
    /// right verdict: beyond the outer reach (2.6 m) with their true distance (relative
    /// 1e-12), inside the inner reach (0.6 m) when near the base, or solved, never NaN.
    #[test]
    fn targets_of_any_magnitude_get_the_right_verdict(
        exp in -300.0f64..300.0,
        yaw in -PI..PI,
        elev in -1.57f64..1.57,
    ) {
        let g = RrprGeometry::from_model(&common::nut_arm()).unwrap();
        let m = 10f64.powf(exp);
        let p = [m * yaw.cos() * elev.cos(), m * yaw.sin() * elev.cos(), m * elev.sin()];
        let d = shoulder_distance(p, g.l0);
        let (inner, outer) = g.reach();
        let f = g.family(p, None).unwrap();
        let pose = g.solve_pose(&Se3::from_translation(p), None).unwrap();
        let pitch = g.solve_with_pitch(p, 0.3, None).unwrap();
        for reason in [f.reason, pose.reason, pitch.reason] {
            if d > outer + 1e-6 {
                match reason {
                    Some(Unreachable::BeyondOuterReach { distance, .. }) => {
                        prop_assert!((distance / d - 1.0).abs() < 1e-12, "{distance} vs {d}");
                    }
                    other => prop_assert!(false, "|p| = {m:e}: {other:?}"),
                }
            } else if d < inner - 1e-6 {
                let inside = matches!(reason, Some(Unreachable::InsideInnerReach { .. }));
                prop_assert!(inside, "|p| = {m:e}: {reason:?}");
            }
        }
        if let Some(s) = f.pick {
            prop_assert!(s.q.iter().all(|v| v.is_finite()));
        }
    }
}

#[test]
fn the_largest_and_smallest_targets_are_called_what_they_are() {
    let g = RrprGeometry::from_model(&common::nut_arm()).unwrap();
    for m in [1e155, 1e200, 1e300, f64::MAX / 4.0] {
        let f = g.family([m, 0.0, 0.0], None).unwrap();
        assert!(
            matches!(f.reason, Some(Unreachable::BeyondOuterReach { distance, .. }) if distance.is_finite() && (distance / m - 1.0).abs() < 1e-12),
            "{m:e}: {:?}",
            f.reason
        );
    }
    // At the base origin, 0.5 m below the shoulder: inside the inner reach of 0.6 m.
    for m in [0.0, 1e-300, 1e-155] {
        let f = g.family([m, m, m], None).unwrap();
        assert!(matches!(
            f.reason,
            Some(Unreachable::InsideInnerReach { distance, .. }) if (distance - 0.5).abs() < 1e-12
        ));
    }
}
