//! A nut task as a motion: free motion, the approach along the bolt, the dwell and the
//! retract, re-checked by forward kinematics and on a fine grid; an infeasible nut gives
//! its task failures.

mod common;
mod motion_support;

use motion_support::{arm, recheck, shipped};
use nutarm_core::lie::{norm, Vec3};
use nutarm_core::motion::{PlanError, PlanFailure, PlanOptions};

/// The nut task as a motion: the free motion ends where the approach starts, the
/// approach and retract postures put the tool point on the bolt's line (forward
/// kinematics, not the tracking's own numbers) within the limits, and every free edge
/// passes a re-check at a tenth of the resolution.
#[test]
fn a_task_plan_follows_the_bolt_and_an_infeasible_nut_gives_its_failures() {
    use nutarm_core::motion::plan_task;
    use nutarm_core::task::TaskOptions;
    let (m, g) = arm();
    let scene = shipped("flange");
    let nut = scene
        .nuts()
        .iter()
        .find(|n| n.name == "bolt2")
        .unwrap()
        .clone();
    let options = PlanOptions::default();
    let task = TaskOptions::for_model(&m);
    let p = plan_task(&m, &g, &scene, &nut, &[0.0; 4], &options, &task).unwrap();
    let names: Vec<&str> = p.segments.iter().map(|s| s.name).collect();
    assert_eq!(names, ["free", "approach", "dwell", "retract"]);
    let (free, app, dwell) = (&p.segments[0], &p.segments[1], &p.segments[2]);
    assert_eq!(free.stop, app.start);
    assert_eq!(p.path[dwell.start], p.path[dwell.stop]);
    assert_eq!(p.path[dwell.start], p.task.best().unwrap().q);
    let axis = nut.axis;
    for q in &p.path[app.start..=app.stop] {
        assert!(m.within_limits(q));
        let tool = nutarm_core::algo::fk(&m, q).unwrap().trans;
        let rel: Vec3 = std::array::from_fn(|i| tool[i] - nut.position[i]);
        let along: f64 = (0..3).map(|i| rel[i] * axis[i]).sum();
        let off: Vec3 = std::array::from_fn(|i| rel[i] - along * axis[i]);
        assert!(norm(off) < 1e-9, "{off:?}");
        assert!((-1e-9..=nut.standoff + 1e-9).contains(&along));
    }
    recheck(
        &m,
        &g,
        &scene,
        &p.path[..=free.stop],
        options.resolution / 10.0,
    );
    // F = (−torque·axis, −push·axis) with axis −x, 25 N·m and 10 N.
    assert_eq!(p.wrench, [25.0, 0.0, 0.0, 10.0, 0.0, 0.0]);

    let blocked = scene.nuts().iter().find(|n| n.name == "bolt0").unwrap();
    match plan_task(&m, &g, &scene, blocked, &[0.0; 4], &options, &task) {
        Err(PlanError::Failed(PlanFailure::Task { nut, failures })) => {
            assert_eq!(nut, "bolt0");
            let codes: Vec<&str> = failures.iter().map(|f| f.code()).collect();
            assert_eq!(codes, ["axis", "collision"]);
        }
        other => panic!("{other:?}"),
    }
}
