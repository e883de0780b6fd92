//! `rates` against measured motion: points on each cylinder of the nut arm, moved
//! along seeded straight joint-space steps in 200 sub-steps, never travel more than
//! s A / (1 − s R) for their shape.
use super::MotionBound;
use crate::algo::rng::{random_configuration, SplitMix64};
use crate::build::{nut_arm, NutArmParams};
use crate::build::{nut_arm_geometry, NutArmRadii};
use crate::geometry::{RobotGeometry, Shape};
use crate::lie::{norm, vec_sub, Se3, Vec3};

/// Rim points of each shape (a cylinder: 8 around each cap) in the base frame at q.
fn rims(model: &crate::Model, geometry: &RobotGeometry, q: &[f64]) -> Vec<Vec<Vec3>> {
    let mut frames = Vec::new();
    crate::algo::fk::link_frames(model, q, &mut frames);
    let shapes = geometry.shapes();
    shapes
        .iter()
        .map(|s| {
            let Shape::Cylinder { radius, length } = s.shape else {
                panic!("the nut arm is made of cylinders");
            };
            let at: Se3 = frames[s.link].compose(&s.placement);
            (0..16)
                .map(|k| {
                    let phi = k as f64 * std::f64::consts::TAU / 8.0;
                    let z = if k < 8 { -length / 2.0 } else { length / 2.0 };
                    at.act_point([radius * phi.cos(), radius * phi.sin(), z])
                })
                .collect()
        })
        .collect()
}

#[test]
fn each_shape_moves_no_more_than_its_rate_allows() {
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let bound = MotionBound::new(&model, &geometry).unwrap();
    let mut rng = SplitMix64::new(5);
    let sample = |rng: &mut SplitMix64| -> Vec<f64> {
        let mut q = vec![0.0; model.dof()];
        random_configuration(&model, rng, &mut q);
        q
    };
    let (mut frames, mut out) = (Vec::new(), super::Rates::default());
    let mut tightest: f64 = 0.0;
    for _ in 0..100 {
        let (q, b) = (sample(&mut rng), sample(&mut rng));
        let delta = |i: usize| b[i] - q[i];
        crate::algo::fk::link_frames(&model, &q, &mut frames);
        bound.rates(&model, &geometry, &frames, delta, &mut out);
        let rates = &out.rates;
        for s in [0.01, 0.05, 0.2] {
            let n = 200;
            let at = |t: f64| -> Vec<f64> { (0..4).map(|i| q[i] + t * s * delta(i)).collect() };
            let mut prev = rims(&model, &geometry, &q);
            let mut travelled = vec![0.0_f64; prev.len()];
            for k in 1..=n {
                let now = rims(&model, &geometry, &at(k as f64 / n as f64));
                for (t, (p, c)) in travelled.iter_mut().zip(prev.iter().zip(&now)) {
                    let step = p.iter().zip(c).map(|(x, y)| norm(vec_sub(*x, *y)));
                    // The farthest-moving rim point per sub-step: at least each point's travel.
                    *t += step.fold(0.0, f64::max);
                }
                prev = now;
            }
            for (k, (&(a, r), &moved)) in rates.iter().zip(&travelled).enumerate() {
                if s * r >= 1.0 {
                    continue;
                }
                let allowed = s * a / (1.0 - s * r);
                assert!(
                    moved <= allowed * (1.0 + 1e-9) + 1e-12,
                    "shape {k}: {moved} > {allowed} at q = {q:?}, b = {b:?}, s = {s}"
                );
                if allowed > 0.0 {
                    tightest = tightest.max(moved / allowed);
                }
            }
        }
    }
    // Not vacuous: some shape uses more than half of its allowance.
    assert!(
        tightest > 0.5,
        "the rates are loose: at most {tightest} used"
    );
}

/// A self pair's relative motion: shape l's rim points, seen from the frame of the
/// lower shape k's link, travel no more than `relative`'s s A / (1 − s R) (the
/// joints between the two links), and the bound is used (not vacuous).
#[test]
fn relative_motion_is_bounded_by_the_joints_between() {
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let bound = MotionBound::new(&model, &geometry).unwrap();
    let shapes = geometry.shapes();
    let mut rng = SplitMix64::new(9);
    let (mut frames, mut out) = (Vec::new(), super::Rates::default());
    let mut tightest: f64 = 0.0;
    for _ in 0..60 {
        let (mut q, mut b) = (vec![0.0; 4], vec![0.0; 4]);
        random_configuration(&model, &mut rng, &mut q);
        random_configuration(&model, &mut rng, &mut b);
        let delta = |i: usize| b[i] - q[i];
        crate::algo::fk::link_frames(&model, &q, &mut frames);
        bound.rates(&model, &geometry, &frames, delta, &mut out);
        let chain = &out.chain;
        let s = 0.05;
        let at = |t: f64| -> Vec<f64> { (0..4).map(|i| q[i] + t * s * delta(i)).collect() };
        // Rim points of every shape in every link's frame, along the step.
        let seen = |t: f64| {
            let c = at(t);
            let mut f = Vec::new();
            crate::algo::fk::link_frames(&model, &c, &mut f);
            let r = rims(&model, &geometry, &c);
            (f, r)
        };
        let n = 100;
        let mut prev = seen(0.0);
        let mut travelled = vec![vec![0.0_f64; 5]; shapes.len()];
        for k in 1..=n {
            let now = seen(k as f64 / n as f64);
            for (l, tr) in travelled.iter_mut().enumerate() {
                for (m, t) in tr.iter_mut().enumerate() {
                    let (fa, fb) = (prev.0[m].inverse(), now.0[m].inverse());
                    let step = prev.1[l]
                        .iter()
                        .zip(&now.1[l])
                        .map(|(x, y)| norm(vec_sub(fa.act_point(*x), fb.act_point(*y))));
                    *t += step.fold(0.0, f64::max);
                }
            }
            prev = now;
        }
        for (l, tr) in travelled.iter().enumerate() {
            let link = shapes[l].link;
            for (m, &moved) in tr.iter().enumerate().take(link + 1) {
                let (a, r) = MotionBound::relative(chain, 4, l, link, m);
                if s * r >= 1.0 {
                    continue;
                }
                let allowed = s * a / (1.0 - s * r);
                assert!(
                    moved <= allowed * (1.0 + 1e-9) + 1e-12,
                    "shape {l} from link {m}: {moved} > {allowed}"
                );
                if allowed > 1e-6 {
                    tightest = tightest.max(moved / allowed);
                }
            }
        }
    }
    assert!(
        tightest > 0.5,
        "the relative rates are loose: at most {tightest} used"
    );
}
