//! The seed report's gradient descent against independent computations: the chain's own FK (built
//! from PoE screws, not from the closed form), the joint values that made the target,
//! and the numeric solver against the closed form.
//!
//! Tolerances: closed form 1e-9 m and 1e-9 rad (the bar; typical errors are
//! ~1e-15); numeric solver its stated 1e-9 m / 1e-9 rad; joint limits with the model's
//! 1e-9 slack.

mod ik_support;

use nutarm_core::algo::fk;
use nutarm_core::algo::ik::rrpr::{seed_descent, RrprGeometry};
use nutarm_core::build::{nut_arm, NutArmParams};

use ik_support::*;

#[test]
fn the_seeds_gradient_descent_stops_on_its_rule() {
    let g = RrprGeometry::from_model(
        &nut_arm(&NutArmParams {
            lengths: [5.0, 11.0, 5.0],
            ..Default::default()
        })
        .unwrap(),
    )
    .unwrap();
    let opts = seed_descent::GradientOptions::default();
    let r = seed_descent::gradient_descent(&g, [16.0, 0.0, 6.0], &opts).unwrap();
    assert!(r.threshold_met && !r.diverged);
    assert_eq!(r.history.len(), r.iterations + 1);
    // The last step was below the threshold: α‖∇E‖ < 1e-4 — so the error is small but
    // far above 1e-9, as the seed found.
    assert!(r.position_error > 1e-3 && r.position_error < 0.1, "{r:?}");
    assert!(r.history.last().unwrap() < &r.history[0]);
    let e = seed_descent::gradient_descent(
        &g,
        [16.0, 0.0, 6.0],
        &seed_descent::GradientOptions {
            stop: seed_descent::GradientStop::Error,
            ..opts
        },
    )
    .unwrap();
    assert!(e.threshold_met && *e.history.last().unwrap() < 1e-4);
    // A rate far too large never settles; the answer stays finite and says so.
    let d = seed_descent::gradient_descent(
        &g,
        [16.0, 0.0, 6.0],
        &seed_descent::GradientOptions {
            rate: 1.0,
            max_iterations: 10_000,
            ..opts
        },
    )
    .unwrap();
    assert!(!d.threshold_met && d.iterations <= 10_000);
    assert!(
        d.q.iter().all(|v| v.is_finite()) && d.position_error.is_finite() && d.position_error > 1.0
    );
}

#[test]
fn the_seeds_gradient_descent_records_every_iterate_on_request() {
    let model = nut_arm(&NutArmParams {
        lengths: [5.0, 11.0, 5.0],
        ..Default::default()
    })
    .unwrap();
    let g = RrprGeometry::from_model(&model).unwrap();
    let target = [16.0, 0.0, 6.0];
    let plain = seed_descent::GradientOptions::default();
    let recorded = seed_descent::GradientOptions {
        record_q: true,
        ..plain
    };
    let a = seed_descent::gradient_descent(&g, target, &plain).unwrap();
    let b = seed_descent::gradient_descent(&g, target, &recorded).unwrap();
    // Recording changes nothing else.
    assert!(a.q_history.is_empty());
    assert_eq!(
        (a.q, &a.history, a.iterations),
        (b.q, &b.history, b.iterations)
    );
    assert_eq!(b.q_history.len(), b.iterations + 1);
    assert_eq!(b.q_history[0], [0.0; 4]);
    assert_eq!(*b.q_history.last().unwrap(), b.q);
    // Threshold 0 runs the whole budget; the first iterates are the same run's.
    let long = seed_descent::gradient_descent(
        &g,
        target,
        &seed_descent::GradientOptions {
            threshold: 0.0,
            max_iterations: 1300,
            ..recorded
        },
    )
    .unwrap();
    assert!(!long.threshold_met && long.iterations == 1300);
    assert_eq!(long.q_history[..b.q_history.len()], b.q_history[..]);
    // Independently of the planar model: the error history is the forward kinematics'
    // distance at each recorded q (the target is in the yaw-0 plane), and each step is
    // −α ∇E with ∇E by central differences of E(q) = ½‖p(q) − X‖² (tolerance 1e-9 on
    // the step, the differences' error times α).
    let e = |q: &[f64; 4]| 0.5 * dist(fk(&model, q).unwrap().trans, target).powi(2);
    for (k, q) in long.q_history.iter().enumerate().step_by(97) {
        assert!((dist(fk(&model, q).unwrap().trans, target) - long.history[k]).abs() < 1e-12);
        let Some(next) = long.q_history.get(k + 1) else {
            continue;
        };
        for i in 1..4 {
            let h = 1e-6;
            let (mut up, mut down) = (*q, *q);
            up[i] += h;
            down[i] -= h;
            let grad = (e(&up) - e(&down)) / (2.0 * h);
            assert!(
                (next[i] - (q[i] - plain.rate * grad)).abs() < 1e-9,
                "k = {k}, i = {i}"
            );
        }
    }
    // Negative thresholds are refused with the name of the option.
    let bad = seed_descent::GradientOptions {
        threshold: -1.0,
        ..plain
    };
    assert!(matches!(
        seed_descent::gradient_descent(&g, target, &bad),
        Err(nutarm_core::Error::InvalidValue { name, value, .. }) if name == "threshold" && value == -1.0
    ));
}
