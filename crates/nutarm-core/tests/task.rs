//! The nut task on hand-made scenes with known answers, every feasible answer
//! re-verified independently (`task_support::verify`: FK, collision queries resampled at
//! 1 mm, statics by finite differences of FK and of the potential energy), and the
//! closed form against the numeric search on random nuts.

mod common;
mod task_support;

use common::{config, nut_arm, DEG};
use nutarm_core::algo::fk;
use nutarm_core::lie::{dot, log_so3};
use nutarm_core::scene::Nut;
use nutarm_core::task::{check_task, check_tasks, nut_wrench, ApproachBlock, Failure, TaskOptions};
use nutarm_core::MotionLimits;
use proptest::prelude::*;
use task_support::*;

#[test]
fn a_nut_on_a_plinth_is_feasible_and_the_yaw_holds_the_torque() {
    let model = nut_arm();
    let s = scene(vec![floor(), plinth()]);
    let mut n = nut(NUT_AT, [0.0, 0.0, 1.0]);
    n.torque = 4.0;
    n.push = 20.0;
    let r = run(&model, &s, &n);
    assert!(r.feasible(), "{:?}", r.failures());
    let best = r.best().unwrap();
    assert_eq!(best.label, "front");
    assert!(best.approach_checks >= 5, "{}", best.approach_checks);
    // The back branch needs the shoulder beyond 90°: listed, flagged, ranked last.
    assert_eq!(codes(&r.candidates[1].failures), ["limits"]);
    verify(&model, &s, &n, best);
    // A vertical bolt: only the yaw feels the moment, and it feels all of it.
    assert!(
        (best.efforts[0] + n.torque).abs() < 1e-9,
        "{:?}",
        best.efforts
    );
    // Clearance: the plinth's top edge to the forearm (the socket seats and is left out).
    assert!(
        best.clearance > 0.0 && best.clearance < 0.15,
        "{}",
        best.clearance
    );
    // The unheld wrench does no work on any joint and is F less its held part.
    let f = nut_wrench(&n);
    let u = best.unheld_wrench;
    let h = 1e-6;
    for i in 0..4 {
        let mut qp = best.q.clone();
        let mut qm = best.q.clone();
        qp[i] += h;
        qm[i] -= h;
        let (tp, tm) = (fk(&model, &qp).unwrap(), fk(&model, &qm).unwrap());
        let v = sub(tp.trans, tm.trans).map(|c| c / (2.0 * h));
        let w = log_so3(&mul(&tp.rot, &transpose(&tm.rot))).map(|c| c / (2.0 * h));
        let work = dot(w, [u[0], u[1], u[2]]) + dot(v, [u[3], u[4], u[5]]);
        assert!(work.abs() < 1e-6, "joint {i}: {work}");
    }
    let fu: f64 = f.iter().zip(&u).map(|(a, b)| a * b).sum();
    let uu: f64 = u.iter().map(|a| a * a).sum();
    assert!((fu - uu).abs() < 1e-9 && uu > 0.0, "{u:?}");
}

#[test]
fn a_bolt_across_the_arms_plane_is_90_degrees_off() {
    let model = nut_arm();
    let s = scene(vec![floor()]);
    let r = run(&model, &s, &nut([1.2, 0.0, 0.9], [0.0, 1.0, 0.0]));
    let failures = r.failures();
    let best = r.best().unwrap();
    assert!(!r.feasible());
    assert!((best.misalignment - 90.0 * DEG).abs() < 1e-9);
    match &failures[0] {
        Failure::Axis { misalignment, .. } => assert!((misalignment - 90.0 * DEG).abs() < 1e-9),
        other => panic!("{other:?}"),
    }
    let text = failures[0].to_string();
    assert!(
        text.contains("90.0°") && text.contains("vertical plane"),
        "{text}"
    );
}

#[test]
fn tolerance_turns_a_tilted_bolt_feasible() {
    let model = nut_arm();
    let s = scene(vec![floor(), plinth()]);
    let tilt = 10.0 * DEG;
    let mut n = nut(NUT_AT, [0.0, tilt.sin(), tilt.cos()]);
    let r = run(&model, &s, &n);
    assert_eq!(codes(&r.failures()), ["axis"]);
    assert!((r.best().unwrap().misalignment - tilt).abs() < 1e-9);
    n.tolerance = 12.0 * DEG;
    let r = run(&model, &s, &n);
    assert!(r.feasible(), "{:?}", r.failures());
    verify(&model, &s, &n, r.best().unwrap());
}

#[test]
fn a_far_nut_is_out_of_reach_by_the_distance() {
    let model = nut_arm();
    let r = run(
        &model,
        &scene(vec![floor()]),
        &nut([3.5, 0.0, 0.5], [0.0, 0.0, 1.0]),
    );
    assert!(r.candidates.is_empty() && !r.feasible());
    match &r.failures()[..] {
        [f @ Failure::Reach {
            distance, reach, ..
        }] => {
            assert!((distance - 3.5).abs() < 1e-12 && (reach - 2.6).abs() < 1e-12);
            assert!(
                f.to_string().starts_with("0.900 m beyond the outer reach"),
                "{f}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_nut_behind_a_wall_collides() {
    let model = nut_arm();
    let wall = cuboid("wall", [0.7, 0.0, 1.0], [0.05, 2.0, 2.0]);
    let s = scene(vec![floor(), plinth(), wall]);
    let r = run(&model, &s, &nut(NUT_AT, [0.0, 0.0, 1.0]));
    assert!(!r.feasible());
    let failures = r.failures();
    let hit = failures.iter().find_map(|f| match f {
        Failure::Collision { other, depth, .. } => Some((other.clone(), *depth)),
        _ => None,
    });
    let (other, depth) = hit.expect("a collision");
    assert_eq!(other, "'wall'");
    assert!(depth > 0.0);
    assert!(
        !codes(&failures).contains(&"limits"),
        "the within-limits branch ranks first"
    );
}

#[test]
fn an_obstacle_up_the_bolt_blocks_only_a_long_approach() {
    let model = nut_arm();
    let lamp = cuboid("lamp", [1.2, 0.0, 1.25], [0.1, 0.1, 0.1]);
    let s = scene(vec![floor(), plinth(), lamp]);
    let mut n = nut(NUT_AT, [0.0, 0.0, 1.0]);
    let short = run(&model, &s, &n);
    assert!(short.feasible(), "{:?}", short.failures());
    verify(&model, &s, &n, short.best().unwrap());
    n.standoff = 0.5;
    let long = run(&model, &s, &n);
    match &long.failures()[..] {
        [Failure::Approach {
            before_seat,
            block: ApproachBlock::Hit { other, .. },
        }] => {
            // The forearm's top (the elbow, 0.5 m above the nut) meets the lamp's
            // underside at z = 1.2 after at most 0.3 m; the slider's rim a little sooner.
            assert_eq!(other, "'lamp'");
            assert!(
                *before_seat > 0.2 && *before_seat <= 0.3 + 1e-3,
                "{before_seat}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_torque_above_the_yaw_limit_is_an_effort_failure() {
    let mut limits = vec![MotionLimits::UNLIMITED; 4];
    limits[0].effort = 10.0;
    let model = nut_arm().with_motion_limits(limits).unwrap();
    let s = scene(vec![floor(), plinth()]);
    let mut n = nut(NUT_AT, [0.0, 0.0, 1.0]);
    n.torque = 12.0;
    let r = run(&model, &s, &n);
    let failures = r.failures();
    match &failures[..] {
        [f @ Failure::Effort { needs, limit, .. }] => {
            assert!((needs - 12.0).abs() < 1e-9 && *limit == 10.0);
            assert_eq!(
                f.to_string(),
                "base_yaw needs 12.0 N·m, its limit is 10.0 N·m"
            );
        }
        other => panic!("{other:?}"),
    }
    let best = r.best().unwrap();
    assert!((best.margins[0] + 2.0).abs() < 1e-9 && (best.margin_ratio + 0.2).abs() < 1e-9);
    n.torque = 8.0;
    assert!(run(&model, &s, &n).feasible());
}

#[test]
fn a_batch_answers_as_one_by_one() {
    let model = nut_arm();
    let g = geometry(&model);
    let s = scene(vec![floor(), plinth()]);
    let nuts: Vec<Nut> = (0..40)
        .map(|k| {
            let a = k as f64 * 0.15;
            Nut::new(
                &format!("n{k}"),
                [1.4 * a.cos(), 1.4 * a.sin(), 0.6],
                [a.cos(), 0.0, 1.0],
            )
        })
        .collect();
    let opts = TaskOptions::default();
    let batch = check_tasks(&model, &g, &s, &nuts, &opts).unwrap();
    for (n, b) in nuts.iter().zip(&batch) {
        assert_eq!(&check_task(&model, &g, &s, n, &opts).unwrap(), b);
    }
}

fn cases() -> u32 {
    std::env::var("NUTARM_TASK_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200)
}

proptest! {
    #![proptest_config(config(cases()))]

    /// The closed form and the numeric search (position + axis, then position first)
    /// agree on feasibility and on the best misalignment, 1e-6 rad.
    #[test]
    fn closed_form_and_numeric_agree(
        r in 0.4..2.4f64, yaw in -3.1..3.1f64, z in -0.5..1.8f64,
        a in -3.1..3.1f64, b in -1.5..1.5f64, tol in 0.0..0.3f64,
    ) {
        let model = nut_arm();
        let g = geometry(&model);
        let s = scene(vec![]);
        let mut n = Nut::new("n", [r * yaw.cos(), r * yaw.sin(), z],
            [a.cos() * b.cos(), a.sin() * b.cos(), b.sin()]);
        n.tolerance = tol;
        let closed = check_task(&model, &g, &s, &n, &TaskOptions::default()).unwrap();
        let numeric_opts = TaskOptions { closed_form: false, ..TaskOptions::default() };
        let numeric = check_task(&model, &g, &s, &n, &numeric_opts).unwrap();
        let best = |t: &nutarm_core::task::TaskResult| t.candidates.iter()
            .filter(|c| !c.failures.iter().any(|f| f.code() == "limits"))
            .map(|c| c.misalignment).fold(f64::INFINITY, f64::min);
        prop_assert_eq!(closed.feasible(), numeric.feasible(),
            "{:?} vs {:?}", closed.failures(), numeric.failures());
        let (bc, bn) = (best(&closed), best(&numeric));
        prop_assert!(bc == bn || (bc - bn).abs() < 1e-6, "{} vs {}", bc, bn);
    }
}
