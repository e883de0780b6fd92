//! The nut arm's closed-form inverse kinematics against independent computations: the chain's own FK (built
//! from PoE screws, not from the closed form), the joint values that made the target,
//! and the numeric solver against the closed form.
//!
//! Tolerances: closed form 1e-9 m and 1e-9 rad (the bar; typical errors are
//! ~1e-15); numeric solver its stated 1e-9 m / 1e-9 rad; joint limits with the model's
//! 1e-9 slack.

mod ik_support;

use nutarm_core::algo::fk;
use nutarm_core::algo::ik::rrpr::{batch, Branch, RrprGeometry, Unreachable};
use nutarm_core::algo::ik::{self, IkOptions, Target};
use nutarm_core::build::{nut_arm, NutArmParams};
use nutarm_core::lie::Se3;
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

use ik_support::*;

proptest! {
    #![proptest_config(seeded(10_000))]

    /// Position + pitch, position only and full pose on FK of random q within limits.
    #[test]
    fn closed_form_inverts_fk(q in q_in_limits()) {
        let (model, g) = arm();
        let t = fk(&model, &q).unwrap();
        let p = t.trans;

        // Position + pitch: every branch within limits reaches p with the same tool axis,
        // and one of them is q itself.
        let s = g.solve_with_pitch(p, front_pitch(&t), None).unwrap();
        prop_assert!(s.reason.is_none());
        let mut found = false;
        for sol in s.solutions.iter().filter(|s| s.within_limits()) {
            prop_assert!(within(&model, &sol.q));
            let ts = fk(&model, &sol.q).unwrap();
            prop_assert!(dist(ts.trans, p) < TOL, "branch {:?} misses by {}", sol.branch, dist(ts.trans, p));
            let (a, b) = ([ts.rot[0][0], ts.rot[1][0], ts.rot[2][0]], [t.rot[0][0], t.rot[1][0], t.rot[2][0]]);
            prop_assert!(dist(a, b) < TOL);
            found |= sol.q.iter().zip(&q).all(|(x, y)| (x - y).abs() < 1e-7);
        }
        prop_assert!(found, "q = {q:?} not among {:?}", s.solutions);

        // Position only: the pick reaches p within limits, and q's pitch is allowed.
        let f = g.family(p, None).unwrap();
        let pick = f.pick.expect("reachable");
        prop_assert!(within(&model, &pick.q));
        prop_assert!(dist(fk(&model, &pick.q).unwrap().trans, p) < TOL);
        let phi = front_pitch(&t);
        let branch = if (q[0] - f.branches[0].yaw).abs() < 1e-6 { 0 } else { 1 };
        let allowed = f.branches[branch].pitch_intervals.iter().any(|&[from, to]| {
            let x = from + (phi - from).rem_euclid(2.0 * PI);
            x <= to + 1e-9 || (phi - from).abs() < 1e-9
        });
        prop_assert!(allowed, "pitch {phi} of q = {q:?} not in {:?}", f.branches[branch]);

        // Full pose: the unique solution, exactly.
        let r = g.solve_pose(&t, None).unwrap();
        let sol = r.solution.expect("reachable pose");
        prop_assert!(r.orientation_error < TOL);
        let ts = fk(&model, &sol.q).unwrap();
        prop_assert!(dist(ts.trans, p) < TOL && rot_angle(&ts, &t) < TOL);
        prop_assert!(sol.q.iter().zip(&q).all(|(x, y)| (x - y).abs() < 1e-7), "{:?} vs {q:?}", sol.q);
    }
}

#[test]
fn geometry_is_read_from_any_door_and_refused_for_other_arms() {
    let (_, g) = arm();
    assert!((g.l0 - 0.5).abs() < 1e-15 && (g.l1 - 1.1).abs() < 1e-15 && (g.l3 - 0.5).abs() < 1e-15);
    let seed = nut_arm(&NutArmParams {
        lengths: [5.0, 11.0, 5.0],
        ..NutArmParams::default()
    })
    .unwrap();
    let gs = RrprGeometry::from_model(&seed).unwrap();
    assert_eq!([gs.l0, gs.l1, gs.l3], [5.0, 11.0, 5.0]);
    // The seed's printed elbow screw, v3 = (L0, 0, +L1), is not this family's arm.
    let screws = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.5, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.5, 0.0, 1.1],
    ];
    let home = Se3::from_translation([1.6, 0.0, 0.5]);
    let bad = nutarm_core::build::from_poe(&screws, &home, &Default::default()).unwrap();
    let e = RrprGeometry::from_model(&bad).unwrap_err().to_string();
    assert!(e.contains("nut-arm-shaped"), "{e}");
}

#[test]
fn unreachable_targets_say_why_with_numbers() {
    let (_, g) = arm();
    // 3 m in front of the shoulder; the arm reaches L1 + 1 + L3 = 2.6 m.
    let f = g.family([3.0, 0.0, 0.5], None).unwrap();
    assert!(f.pick.is_none());
    match f.reason {
        Some(Unreachable::BeyondOuterReach { distance, reach }) => {
            assert!((distance - 3.0).abs() < 1e-15 && (reach - 2.6).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    // 0.3 m from the shoulder; folded with the slider at 0 the tool is L1 − L3 = 0.6 m away.
    match g.family([0.0, 0.3, 0.5], None).unwrap().reason {
        Some(Unreachable::InsideInnerReach { distance, reach }) => {
            assert!((distance - 0.3).abs() < 1e-15 && (reach - 0.6).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    // A tool link longer than the boom: the tool stays at least L3 − (L1 + 0.3) = 1 m away.
    let mut limits = g.limits;
    limits[2] = [0.0, 0.3];
    let long_tool = RrprGeometry::new([0.5, 0.2, 1.5], limits).unwrap();
    match long_tool.family([0.8, 0.0, 0.5], None).unwrap().reason {
        Some(Unreachable::InsideInnerReach { distance, reach }) => {
            assert!((distance - 0.8).abs() < 1e-15 && (reach - 1.0).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    // Shoulder limited to [0, 90°]: the elbow stays at or above the shoulder and the tool
    // at most L3 = 0.5 m below it, so a point 1 m below the shoulder is blocked by it.
    let mut limits = g.limits;
    limits[1] = [0.0, FRAC_PI_2];
    let tight = RrprGeometry::new([g.l0, g.l1, g.l3], limits).unwrap();
    match tight.family([1.5, 0.0, -0.5], None).unwrap().reason {
        Some(Unreachable::Blocked(hit)) => {
            assert_eq!(hit.joint, 1);
            assert!(hit.value < 0.0, "{hit:?}");
        }
        other => panic!("{other:?}"),
    }
    // Yaw limited to ±0.5 rad: a target at yaw 0.2 has no back branch, one at yaw 2.0
    // (back branch at 2.0 − π) has neither, and the yaw is named.
    let mut limits = g.limits;
    limits[0] = [-0.5, 0.5];
    let narrow = RrprGeometry::new([g.l0, g.l1, g.l3], limits).unwrap();
    let f = narrow
        .family([1.2 * 0.2f64.cos(), 1.2 * 0.2f64.sin(), 0.8], None)
        .unwrap();
    assert!(
        f.pick.is_some()
            && f.branches[1].pitch_intervals.is_empty()
            && !f.branches[0].pitch_intervals.is_empty()
    );
    match narrow
        .family([1.2 * 2.0f64.cos(), 1.2 * 2.0f64.sin(), 0.8], None)
        .unwrap()
        .reason
    {
        Some(Unreachable::Blocked(hit)) => assert_eq!((hit.joint, hit.value), (0, 2.0)),
        other => panic!("{other:?}"),
    }
    // With a pitch: 2 m above the shoulder with the tool pointing straight down puts the
    // elbow 2.5 m up, beyond the boom's L1 + 1 = 2.1 m: the slider blocks both branches.
    let s = g
        .solve_with_pitch([0.0, 0.0, 2.5], -FRAC_PI_2, None)
        .unwrap();
    match s.reason {
        Some(Unreachable::Blocked(hit)) => assert_eq!(hit.joint, 2),
        other => panic!("{other:?}"),
    }
    assert!(s
        .solutions
        .iter()
        .all(|s| s.q.iter().all(|v| v.is_finite())));
}

#[test]
fn singular_targets_are_solved_without_nan() {
    let (model, g) = arm();
    let cases = [
        ("boom straight up", [0.4, FRAC_PI_2, 0.5, -0.7]),
        ("slider at 0", [1.0, 0.3, 0.0, 0.4]),
        ("fully stretched", [-0.6, 0.2, 1.0, 0.0]),
        ("fully stretched, straight up", [0.0, FRAC_PI_2, 1.0, 0.0]),
        ("on the base axis", [0.7, FRAC_PI_2, 0.3, 0.0]),
        ("elbow at its limit", [0.2, -0.3, 0.4, 179f64.to_radians()]),
        ("yaw at ±π", [PI, 0.1, 0.2, 0.3]),
    ];
    for (what, q) in cases {
        let t = fk(&model, &q).unwrap();
        let f = g.family(t.trans, None).unwrap();
        let pick = f.pick.unwrap_or_else(|| panic!("{what}: {:?}", f.reason));
        assert!(pick.q.iter().all(|v| v.is_finite()), "{what}");
        assert!(
            dist(fk(&model, &pick.q).unwrap().trans, t.trans) < TOL,
            "{what}"
        );
        for b in &f.branches {
            assert!(
                b.pitch_intervals.iter().flatten().all(|v| v.is_finite()),
                "{what}"
            );
        }
        let r = g.solve_pose(&t, None).unwrap();
        let sol = r
            .solution
            .unwrap_or_else(|| panic!("{what}: {:?}", r.reason));
        let ts = fk(&model, &sol.q).unwrap();
        assert!(
            dist(ts.trans, t.trans) < TOL && rot_angle(&ts, &t) < TOL,
            "{what}: {:?}",
            sol.q
        );
        let n = ik::solve(&model, &Target::Pose(t), None, &IkOptions::default()).unwrap();
        assert!(
            n.q.iter().all(|v| v.is_finite()) && n.position_error.is_finite(),
            "{what}"
        );
    }
    // On the axis the yaw is free: it is taken from the hint, and said so.
    let p = fk(&model, &[0.0, FRAC_PI_2, 0.3, 0.0]).unwrap().trans;
    let f = g.family(p, Some(&[1.2, 1.5, 0.3, 0.0])).unwrap();
    assert!(f.yaw_free);
    assert!((f.pick.unwrap().q[0] - 1.2).abs() < 1e-12);
    // The target exactly at the shoulder: inside the inner reach, no NaN.
    let f = g.family([0.0, 0.0, 0.5], None).unwrap();
    assert!(matches!(
        f.reason,
        Some(Unreachable::InsideInnerReach { .. })
    ));
}

#[test]
fn the_fully_stretched_arm_has_a_single_pitch() {
    let (model, g) = arm();
    let t = fk(&model, &[0.3, 0.4, 1.0, 0.0]).unwrap();
    let f = g.family(t.trans, None).unwrap();
    let arcs: Vec<_> = f
        .branches
        .iter()
        .flat_map(|b| b.pitch_intervals.clone())
        .collect();
    assert_eq!(arcs.len(), 1, "{arcs:?}");
    assert!(
        (arcs[0][1] - arcs[0][0]).abs() < 1e-6 && (arcs[0][0] - 0.4).abs() < 1e-6,
        "{arcs:?}"
    );
}

#[test]
fn both_branches_are_reported_with_their_limit_status() {
    let (model, g) = arm();
    // Low and close: the back branch needs the boom over the back and down, which the
    // shoulder's −89° allows only for some pitches; each branch says what blocks it.
    let q = [0.5, 0.2, 0.3, -0.4];
    let t = fk(&model, &q).unwrap();
    let s = g.solve_with_pitch(t.trans, front_pitch(&t), None).unwrap();
    assert_eq!(s.solutions[0].branch, Branch::Front);
    assert_eq!(s.solutions[1].branch, Branch::Back);
    assert!(s.solutions[0].within_limits());
    let back = s.solutions[1];
    assert!((back.q[0] - (0.5 - PI)).abs() < 1e-12, "{back:?}");
    // Whatever its status, its kinematics is right: FK reaches the same point.
    assert!(dist(fk(&model, &back.q).unwrap().trans, t.trans) < TOL);
    if let Some(hit) = back.blocked {
        let [lo, hi] = g.limits[hit.joint];
        assert!(hit.value < lo || hit.value > hi);
    }
}

#[test]
fn batches_match_single_solves() {
    let (model, g) = arm();
    let qs = [
        [0.1, 0.2, 0.3, 0.4],
        [-2.0, 1.0, 0.9, -1.5],
        [3.0, -0.5, 0.0, 2.0],
    ];
    let mut points = Vec::new();
    let mut poses = Vec::new();
    for q in &qs {
        let t = fk(&model, q).unwrap();
        points.extend_from_slice(&t.trans);
        let mut m = [0.0; 16];
        t.write_matrix(&mut m);
        poses.extend_from_slice(&m);
    }
    points.extend_from_slice(&[9.0, 0.0, 0.0]);
    let q_of = |out: &[batch::RowSolution]| -> Vec<f64> { out.iter().flat_map(|r| r.q).collect() };
    let mut out = vec![batch::RowSolution::default(); 4];
    batch::closed_form_positions(&g, &points, &mut out).unwrap();
    let q = q_of(&out);
    assert_eq!(out[3].status, batch::RowStatus::BeyondOuterReach);
    for k in 0..3 {
        let single = g
            .family([points[3 * k], points[3 * k + 1], points[3 * k + 2]], None)
            .unwrap()
            .pick
            .unwrap();
        assert_eq!(&q[4 * k..4 * k + 4], &single.q);
    }
    let pitches: Vec<f64> = qs
        .iter()
        .map(|q| front_pitch(&fk(&model, q).unwrap()))
        .chain([0.0])
        .collect();
    let mut out = vec![batch::RowSolution::default(); 4];
    batch::closed_form_with_pitch(&g, &points, &pitches, &mut out).unwrap();
    let q = q_of(&out);
    assert_eq!(out[3].status, batch::RowStatus::BeyondOuterReach);
    assert!(q[12..].iter().all(|v| v.is_nan()));
    for (k, qk) in qs.iter().enumerate() {
        assert!(q[4 * k..4 * k + 4]
            .iter()
            .zip(qk)
            .all(|(a, b)| (a - b).abs() < 1e-9));
    }
    let mut out = vec![batch::RowSolution::default(); 3];
    batch::closed_form_poses(&g, &poses, &mut out).unwrap();
    let q = q_of(&out);
    for (k, qk) in qs.iter().enumerate() {
        assert!(q[4 * k..4 * k + 4]
            .iter()
            .zip(qk)
            .all(|(a, b)| (a - b).abs() < 1e-9));
    }
}

/// A rotation from three angles, to build orientations the arm cannot reach.
fn any_rotation(a: f64, b: f64, c: f64) -> Se3 {
    Se3::rotation_about([0.0, 0.0, 1.0], a)
        .compose(&Se3::rotation_about([0.0, 1.0, 0.0], b))
        .compose(&Se3::rotation_about([1.0, 0.0, 0.0], c))
}

proptest! {
    #![proptest_config(seeded(2000))]

    /// The pitch intervals are exact: each end is allowed, a hair beyond it is not,
    /// checked by the direct position + pitch solve (not by the interval machinery).
    /// The default pick sits at the middle of the widest interval.
    #[test]
    fn pitch_intervals_are_exact(q in q_in_limits()) {
        let (model, g) = arm();
        let p = fk(&model, &q).unwrap().trans;
        let f = g.family(p, None).unwrap();
        let solve = |k: usize, phi: f64| g.solve_with_pitch(p, phi, None).unwrap().solutions[k];
        let allowed = |k: usize, phi: f64| solve(k, phi).within_limits();
        // Beyond an end some joint is past its limit, if only by less than the 1e-9
        // slack: where the end is a tangency the excess grows slowly.
        let strictly_allowed = |k: usize, phi: f64| {
            let s = solve(k, phi);
            s.q.iter().zip(&g.limits).all(|(v, [lo, hi])| v >= lo && v <= hi)
        };
        let mut widest = (-1.0, 0.0);
        for (k, b) in f.branches.iter().enumerate() {
            for &[from, to] in &b.pitch_intervals {
                if to - from >= 2.0 * PI - 1e-12 {
                    continue;
                }
                prop_assert!(allowed(k, from) && allowed(k, to) && allowed(k, 0.5 * (from + to)), "{:?}", b);
                prop_assert!(!strictly_allowed(k, from - 1e-6) && !strictly_allowed(k, to + 1e-6), "{:?} not tight", b);
                if to - from > widest.0 {
                    widest = (to - from, 0.5 * (from + to));
                }
            }
        }
        let pick = f.pick.unwrap();
        let t = fk(&model, &pick.q).unwrap();
        prop_assert!((front_pitch(&t) - widest.1).sin().abs() < 1e-9, "pick {:?} vs middle {}", pick, widest.1);
    }
}

proptest! {
    #![proptest_config(seeded(100))]

    /// For an orientation the arm cannot take, the pose solve reaches the position and
    /// its orientation is at least as close as any allowed pitch on a fine grid.
    #[test]
    fn nearest_orientation_beats_a_grid(q in q_in_limits(), a in -PI..PI, b in -1.5f64..1.5, c in -PI..PI) {
        let (model, g) = arm();
        let p = fk(&model, &q).unwrap().trans;
        let mut target = any_rotation(a, b, c);
        target.trans = p;
        let r = g.solve_pose(&target, None).unwrap();
        let sol = r.solution.expect("the position is reachable");
        let reached = fk(&model, &sol.q).unwrap();
        prop_assert!(dist(reached.trans, p) < TOL);
        prop_assert!((rot_angle(&reached, &target) - r.orientation_error).abs() < 1e-12);
        let mut grid_best = f64::INFINITY;
        for i in 0..2000 {
            let phi = -PI + 2.0 * PI * i as f64 / 2000.0;
            for s in g.solve_with_pitch(p, phi, None).unwrap().solutions.iter().filter(|s| s.within_limits()) {
                grid_best = grid_best.min(rot_angle(&fk(&model, &s.q).unwrap(), &target));
            }
        }
        prop_assert!(r.orientation_error <= grid_best + 1e-9, "{} > grid {}", r.orientation_error, grid_best);
    }
}
