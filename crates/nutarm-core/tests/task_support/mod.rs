//! Shared by the task test binaries: hand-made scenes (a floor, a plinth, boxes) and the
//! independent re-verification of a feasible answer (FK, collision resampled at 1 mm,
//! statics by finite differences of FK and of the potential energy).
#![allow(dead_code)] // each test binary uses a different subset

use nutarm_core::algo::ik::rrpr::RrprGeometry;
use nutarm_core::algo::{fk, fk_frames};
use nutarm_core::build::NutArmParams;
use nutarm_core::build::{nut_arm_geometry, NutArmRadii};
use nutarm_core::collision::{collides, contacts, distance, CollisionOptions};
use nutarm_core::geometry::{RobotGeometry, Shape};
use nutarm_core::lie::{cross, dot, log_so3, norm, Se3, Vec3};
use nutarm_core::scene::{Nut, Obstacle, Scene};
use nutarm_core::task::{check_task, nut_wrench, Candidate, Failure, TaskOptions};
use nutarm_core::Model;

pub fn geometry(model: &Model) -> RobotGeometry {
    nut_arm_geometry(model, &NutArmParams::default(), &NutArmRadii::default()).unwrap()
}

pub fn obstacle(name: &str, shape: Shape, pose: Se3) -> Obstacle {
    Obstacle {
        name: name.into(),
        shape,
        pose,
    }
}

pub fn floor() -> Obstacle {
    obstacle(
        "floor",
        Shape::HalfSpace {
            normal: [0.0, 0.0, 1.0],
        },
        Se3::IDENTITY,
    )
}

pub fn cuboid(name: &str, centre: Vec3, size: Vec3) -> Obstacle {
    obstacle(name, Shape::Box { size }, Se3::from_translation(centre))
}

/// A 0.3 m plinth whose top (z = 0.4) carries the nut at (1.2, 0, 0.4).
pub fn plinth() -> Obstacle {
    cuboid("plinth", [1.2, 0.0, 0.2], [0.3, 0.3, 0.4])
}

pub const NUT_AT: Vec3 = [1.2, 0.0, 0.4];

pub fn nut(position: Vec3, axis: Vec3) -> Nut {
    Nut::new("n", position, axis)
}

pub fn scene(obstacles: Vec<Obstacle>) -> Scene {
    Scene::new(obstacles, vec![]).unwrap()
}

pub fn run(model: &Model, scene: &Scene, nut: &Nut) -> nutarm_core::task::TaskResult {
    check_task(model, &geometry(model), scene, nut, &TaskOptions::default()).unwrap()
}

pub fn codes(failures: &[Failure]) -> Vec<&'static str> {
    failures.iter().map(Failure::code).collect()
}

pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn angle(a: Vec3, b: Vec3) -> f64 {
    norm(cross(a, b)).atan2(dot(a, b))
}

/// τ by virtual work with finite differences of FK (the twist of the tool origin in
/// base axes) and of the potential energy of the point masses.
pub fn statics_by_differences(model: &Model, q: &[f64], nut: &Nut) -> Vec<f64> {
    let h = 1e-6;
    let f = nut_wrench(nut);
    let g = [0.0, 0.0, -9.81];
    let potential = |q: &[f64]| {
        let mut frames = vec![Se3::IDENTITY; model.dof() + 1];
        fk_frames(model, q, &mut frames).unwrap();
        model
            .masses()
            .iter()
            .map(|m| {
                let at = if m.link == 0 {
                    m.com
                } else {
                    frames[m.link - 1].act_point(m.com)
                };
                -m.mass * dot(g, at)
            })
            .sum::<f64>()
    };
    (0..model.dof())
        .map(|i| {
            let mut qp = q.to_vec();
            let mut qm = q.to_vec();
            qp[i] += h;
            qm[i] -= h;
            let (tp, tm) = (fk(model, &qp).unwrap(), fk(model, &qm).unwrap());
            let v = sub(tp.trans, tm.trans).map(|c| c / (2.0 * h));
            let rt = transpose(&tm.rot);
            let w = log_so3(&mul(&tp.rot, &rt)).map(|c| c / (2.0 * h));
            let grav = (potential(&qp) - potential(&qm)) / (2.0 * h);
            dot(w, [f[0], f[1], f[2]]) + dot(v, [f[3], f[4], f[5]]) + grav
        })
        .collect()
}

pub fn transpose(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|r| std::array::from_fn(|c| a[c][r]))
}

pub fn mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|r| std::array::from_fn(|c| (0..3).map(|k| a[r][k] * b[k][c]).sum()))
}

/// Re-verifies a feasible nut-arm answer without the task module: FK on the nut, the
/// angle, no penetration at the seat (contacts only at the socket's flat end), the
/// approach resampled every 1 mm by the closed form at the seated pitch collision-free,
/// and the efforts equal statics by finite differences.
pub fn verify(model: &Model, scene: &Scene, nut: &Nut, c: &Candidate) {
    let g = geometry(model);
    let opts = CollisionOptions::default();
    let tool = fk(model, &c.q).unwrap();
    let axis = nut.axis.map(|v| v / norm(nut.axis));
    assert!(
        norm(sub(tool.trans, nut.position)) <= 1e-9,
        "tool point off the nut"
    );
    let x = [tool.rot[0][0], tool.rot[1][0], tool.rot[2][0]];
    assert!(angle(x, axis.map(|v| -v)) <= nut.tolerance + 1e-9);
    assert!(distance(model, &g, scene, &c.q, opts).unwrap() >= -1e-9);
    for k in contacts(model, &g, scene, &c.q, opts, 0.0).unwrap() {
        let behind_tip = dot(sub(tool.trans, k.on_shape), x);
        assert!(
            behind_tip.abs() <= 1e-6,
            "contact {k:?} away from the socket's end"
        );
    }
    let rrpr = RrprGeometry::from_model(model).unwrap();
    let pitch = x[2].atan2(x[0].hypot(x[1])); // elevation of the tool axis
    let branch = usize::from(c.label == "back");
    let steps = (nut.standoff / 1e-3).round() as usize;
    let mut prev: [f64; 4] = std::array::from_fn(|i| c.q[i]);
    for k in 1..=steps {
        let s = k as f64 * 1e-3;
        let p = std::array::from_fn(|i| nut.position[i] + s * axis[i]);
        let sol = rrpr
            .solve_with_pitch(p, pitch, Some(&prev))
            .unwrap()
            .solutions[branch];
        assert!(sol.within_limits(), "approach out of limits at {s} m");
        assert!(
            !collides(model, &g, scene, &sol.q, opts).unwrap(),
            "approach collides {s} m before the seat"
        );
        prev = sol.q;
    }
    let expected = statics_by_differences(model, &c.q, nut);
    for (a, b) in c.efforts.iter().zip(&expected) {
        assert!(
            (a - b).abs() <= 1e-6 * (1.0 + b.abs()),
            "{:?} vs {expected:?}",
            c.efforts
        );
    }
}
