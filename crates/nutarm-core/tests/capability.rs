//! Capability maps against a search over the tool pitch (the position+pitch closed form
//! on a fine grid of pitches, kept within the limits, its tool axis from FK), the
//! sphere's sampling, the band identity sin(tolerance), and bad input.

mod common;

use common::{config, nut_arm, DEG};
use nutarm_core::algo::capability::{capability_map, sphere_directions, CapabilityOptions};
use nutarm_core::algo::fk;
use nutarm_core::algo::ik::rrpr::RrprGeometry;
use nutarm_core::build::{self, JointOptions};
use nutarm_core::Error;
use proptest::prelude::*;

fn options(resolution: f64, directions: usize, tolerance: f64) -> CapabilityOptions {
    CapabilityOptions {
        resolution,
        directions,
        tolerance,
    }
}

#[test]
fn directions_are_unit_and_balanced() {
    let d = sphere_directions(1000);
    let mut mean = [0.0; 3];
    for v in &d {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        assert!((n - 1.0).abs() < 1e-12);
        for k in 0..3 {
            mean[k] += v[k] / 1000.0;
        }
    }
    assert!(mean.iter().all(|m| m.abs() < 0.005), "{mean:?}");
}

#[test]
fn no_cell_beats_the_band_about_a_great_circle() {
    let tol = 10.0 * DEG;
    let map = capability_map(&nut_arm(), &options(0.1, 400, tol)).unwrap();
    let max = map.index.iter().cloned().fold(0.0, f64::max);
    // The directions within tol of a great circle: sin(tol) of the sphere.
    assert!((max - tol.sin()).abs() < 0.02, "{max} vs {}", tol.sin());
    assert_eq!(map.index.len(), map.r.len() * map.z.len());
}

proptest! {
    #![proptest_config(config(8))]

    #[test]
    fn cells_match_a_search_over_the_pitch(i in 0usize..26, j in 0usize..52, tol_deg in 2.0f64..30.0) {
        let model = nut_arm();
        let tol = tol_deg * DEG;
        let map = capability_map(&model, &options(0.1, 300, tol)).unwrap();
        let g = RrprGeometry::from_model(&model).unwrap();
        let p = [map.r[i], 0.0, map.z[j]];
        let mut axes = Vec::new();
        for k in 0..3600 {
            let phi = -std::f64::consts::PI + k as f64 * 0.1 * DEG;
            for s in g.solve_with_pitch(p, phi, None).unwrap().solutions {
                if s.within_limits() {
                    let t = fk(&model, &s.q).unwrap();
                    axes.push([t.rot[0][0], t.rot[1][0], t.rot[2][0]]);
                }
            }
        }
        let d = map.directions.len();
        for (k, a) in map.directions.iter().enumerate() {
            let best = axes
                .iter()
                .map(|u| -(a[0] * u[0] + a[1] * u[1] + a[2] * u[2]))
                .fold(f64::NEG_INFINITY, f64::max)
                .clamp(-1.0, 1.0)
                .acos();
            if (best - tol).abs() > 0.2 * DEG {
                prop_assert_eq!(map.capable[(j * map.r.len() + i) * d + k], best <= tol, "direction {}", k);
            }
        }
    }
}

#[test]
fn lookup_turns_the_point_onto_the_half_plane() {
    let map = capability_map(&nut_arm(), &options(0.05, 300, 10.0 * DEG)).unwrap();
    for (p, a) in [
        ([1.5, 0.0, 0.8], [-1.0, 0.0, 0.0]),
        ([1.0, 0.0, 1.6], [0.0, 0.0, 1.0]),
    ] {
        let here = map.lookup(p, a).unwrap();
        for yaw in [0.5f64, -2.0, 3.0] {
            let (s, c) = yaw.sin_cos();
            let turn = |v: [f64; 3]| [c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]];
            assert_eq!(map.lookup(turn(p), turn(a)).unwrap(), here);
        }
    }
    // At a cell's centre and a sampled direction, lookup reads that flag.
    let d = map.directions.len();
    for (n, &flag) in map.capable.iter().enumerate().step_by(97) {
        let (cell, k) = (n / d, n % d);
        let p = [map.r[cell % map.r.len()], 0.0, map.z[cell / map.r.len()]];
        assert_eq!(map.lookup(p, map.directions[k]).unwrap(), flag);
    }
    assert!(!map.lookup([9.0, 0.0, 0.0], [-1.0, 0.0, 0.0]).unwrap());
}

#[test]
fn bad_input_is_named() {
    let arm = nut_arm();
    for (o, word) in [
        (options(0.0, 100, 0.1), "resolution"),
        (options(f64::NAN, 100, 0.1), "resolution"),
        (options(0.1, 0, 0.1), "directions"),
        (options(0.1, 100, 4.0), "tolerance"),
    ] {
        let e = capability_map(&arm, &o).unwrap_err();
        assert!(e.to_string().contains(word), "{e}");
    }
    let map = capability_map(&arm, &options(0.2, 50, 0.1)).unwrap();
    assert!(matches!(
        map.lookup([1.0, 0.0, 1.0], [0.0; 3]),
        Err(Error::ZeroDirection { name, .. }) if name == "axis"
    ));
    // A yaw that turns less than a full circle has no symmetry to reduce by.
    let mut limits = build::nut_arm::limits().to_vec();
    limits[0] = [-1.0, 1.0];
    let screws = [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.5, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0, 0.5, 0.0, -1.1],
    ];
    let home = nutarm_core::lie::Se3::from_translation([1.6, 0.0, 0.5]);
    let opts = JointOptions {
        names: None,
        limits: Some(limits),
    };
    let limited = build::from_poe(&screws, &home, &opts).unwrap();
    let e = capability_map(&limited, &options(0.1, 50, 0.1)).unwrap_err();
    assert!(e.to_string().contains("full circle"), "{e}");
}
