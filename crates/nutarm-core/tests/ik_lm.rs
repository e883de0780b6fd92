//! Numeric inverse kinematics (Levenberg–Marquardt) against independent computations: the chain's own FK (built
//! from PoE screws, not from the closed form), the joint values that made the target,
//! and the numeric solver against the closed form.
//!
//! Tolerances: closed form 1e-9 m and 1e-9 rad (the bar; typical errors are
//! ~1e-15); numeric solver its stated 1e-9 m / 1e-9 rad; joint limits with the model's
//! 1e-9 slack.

mod ik_support;

use nutarm_core::algo::fk;
use nutarm_core::algo::ik::{self, IkOptions, Stop, Target};
use nutarm_core::lie::Se3;
use proptest::prelude::*;
use std::f64::consts::PI;

use ik_support::*;

proptest! {
    #![proptest_config(seeded(300))]

    /// Numeric IK, each task, on FK of random q: converged means FK within tolerance.
    #[test]
    fn numeric_meets_its_tolerances(q in q_in_limits()) {
        let (model, _) = arm();
        let t = fk(&model, &q).unwrap();
        let axis = [t.rot[0][0], t.rot[1][0], t.rot[2][0]];
        let opts = IkOptions::default();
        for target in [Target::Pose(t), Target::Position(t.trans), Target::Axis { point: t.trans, axis }] {
            let r = ik::solve(&model, &target, None, &opts).unwrap();
            prop_assert!(r.converged, "{target:?}: {r:?}");
            prop_assert!(within(&model, &r.q));
            let ts = fk(&model, &r.q).unwrap();
            prop_assert!(dist(ts.trans, t.trans) <= opts.position_tolerance);
            let orient = match target {
                Target::Pose(_) => rot_angle(&ts, &t),
                Target::Axis { .. } => dist([ts.rot[0][0], ts.rot[1][0], ts.rot[2][0]], axis),
                Target::Position(_) => 0.0,
            };
            prop_assert!(orient <= 1.01 * opts.orientation_tolerance);
            prop_assert_eq!(r.position_error, dist(ts.trans, t.trans));
        }
    }

    /// Every distinct solution numeric IK finds with many restarts is a closed-form branch.
    #[test]
    fn closed_form_finds_every_numeric_branch(q in q_in_limits()) {
        let (model, g) = arm();
        let t = fk(&model, &q).unwrap();
        let axis = [t.rot[0][0], t.rot[1][0], t.rot[2][0]];
        let opts = IkOptions { restarts: 30, all_solutions: true, ..IkOptions::default() };
        let r = ik::solve(&model, &Target::Axis { point: t.trans, axis }, None, &opts).unwrap();
        let closed = g.solve_with_pitch(t.trans, front_pitch(&t), None).unwrap();
        for s in &r.solutions {
            let matched = closed.solutions.iter().any(|c| {
                c.within_limits() && c.q.iter().zip(s).all(|(a, b)| (a - b).abs() < 1e-6)
            });
            prop_assert!(matched, "numeric {s:?} is not among {:?}", closed.solutions);
        }
        prop_assert!(!r.solutions.is_empty());
    }
}

#[test]
fn numeric_ik_reports_unreachable_pose_honestly() {
    let (model, _) = arm();
    // A rolled tool: no 4-DOF configuration gives it.
    let mut t = fk(&model, &[0.2, 0.3, 0.4, 0.5]).unwrap();
    t = t.compose(&Se3::rotation_about([1.0, 0.0, 0.0], 0.5));
    let r = ik::solve(
        &model,
        &Target::Pose(t),
        None,
        &IkOptions {
            restarts: 2,
            ..IkOptions::default()
        },
    )
    .unwrap();
    assert!(!r.converged);
    assert_ne!(r.stop, Stop::Converged);
    assert!(r.orientation_error > 0.1);
    assert!(within(&model, &r.q));
    assert_eq!(r.restarts, 2);
}

#[test]
fn numeric_ik_never_wraps_the_slider() {
    let (model, _) = arm();
    // Beyond reach: the slider must end at its upper limit, not wrapped or past it.
    let r = ik::solve(
        &model,
        &Target::Position([3.5, 0.0, 0.5]),
        None,
        &IkOptions {
            restarts: 0,
            ..IkOptions::default()
        },
    )
    .unwrap();
    assert!(!r.converged);
    assert!((r.q[2] - 1.0).abs() < 1e-9, "{:?}", r.q);
    assert!((r.position_error - 0.9).abs() < 1e-6, "{r:?}");
}

/// A planar 3R arm of unit links along x, joints about z, from its PoE screws.
fn planar_3r(limits: Option<Vec<[f64; 2]>>) -> nutarm_core::Model {
    let screws = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0, 0.0, -2.0, 0.0],
    ];
    let home = Se3::from_translation([3.0, 0.0, 0.0]);
    let opts = nutarm_core::build::JointOptions {
        names: None,
        limits,
    };
    nutarm_core::build::from_poe(&screws, &home, &opts).unwrap()
}

#[test]
fn numeric_ik_starts_at_zero_or_the_middle_of_limits_that_exclude_it() {
    // A planar 3R arm whose second and third joints' limits exclude 0.
    let model = planar_3r(Some(vec![[-1.0, 1.0], [0.5, 2.5], [-3.0, -1.0]]));
    // No trials and no restarts: the answer is the start itself, within the limits.
    let none = IkOptions {
        max_iterations: 0,
        restarts: 0,
        ..IkOptions::default()
    };
    let target = Target::Position([0.0, 2.0, 0.0]);
    let r = ik::solve(&model, &target, None, &none).unwrap();
    assert_eq!(r.q, vec![0.0, 1.5, -2.0]);
    // From there the default options reach a target made by q within the limits.
    let made = [0.4, 1.9, -1.4];
    let target = fk(&model, &made).unwrap().trans;
    let r = ik::solve(
        &model,
        &Target::Position(target),
        None,
        &IkOptions::default(),
    )
    .unwrap();
    assert!(r.converged, "{r:?}");
    assert!(within(&model, &r.q), "{r:?}");
    assert!(dist(fk(&model, &r.q).unwrap().trans, target) <= TOL);
}

#[test]
fn numeric_ik_works_for_other_chains() {
    // A planar 3R arm from PoE screws: position task, redundant in the plane.
    let model = planar_3r(None);
    let target = fk(&model, &[0.3, -1.1, 0.8]).unwrap().trans;
    let r = ik::solve(
        &model,
        &Target::Position(target),
        None,
        &IkOptions::default(),
    )
    .unwrap();
    assert!(r.converged, "{r:?}");
    assert!(dist(fk(&model, &r.q).unwrap().trans, target) <= 1e-9);
    // Its joints have no limits: a start ten turns away still ends in [−π, π).
    let start = [20.0 * PI + 0.3, -1.0, 0.7];
    let r = ik::solve(
        &model,
        &Target::Position(target),
        Some(&start),
        &IkOptions::default(),
    )
    .unwrap();
    assert!(
        r.converged && r.q.iter().all(|v| (-PI..PI).contains(v)),
        "{r:?}"
    );
    assert!(dist(fk(&model, &r.q).unwrap().trans, target) <= 1e-9);
}
