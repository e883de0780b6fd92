//! The nut arm's self-collision pairs: the verdicts `nut_arm_geometry` gives (some
//! settled from the arm's build, the others sampled until settled) are those of an
//! independent count over every sample: each link pair tested on its own through the
//! public `collides`, at the same seeded configurations, on the default arm and on
//! random designs of the sweep's ranges (L0, L1, travel, L3; radii varied too).

use nutarm_core::algo::rng::SplitMix64;
use nutarm_core::build::{
    nut_arm, nut_arm_geometry, nut_arm_parts, NutArmParams, NutArmRadii, SAMPLES,
};
use nutarm_core::collision::{collides, CollisionOptions};
use nutarm_core::geometry::{PairVerdict, RobotGeometry};
use nutarm_core::scene::Scene;
use nutarm_core::{Joint, Model};

/// The seed `nut_arm_geometry` samples with.
const SEED: u64 = 11;

fn design(lengths: [f64; 3], travel: f64) -> (Model, NutArmParams) {
    let params = NutArmParams {
        lengths,
        ..NutArmParams::default()
    };
    let model = nut_arm(&params).unwrap();
    let mut joints: Vec<Joint> = model.joints().to_vec();
    joints[2].limits = [0.0, travel];
    let model = Model::new(joints, *model.tool(), model.masses().to_vec()).unwrap();
    (model, params)
}

/// Per link pair (a < b) tested by `parts`: never / always touching over the samples,
/// or `None`, counted by `collides` with that pair alone enabled.
fn counted(model: &Model, parts: &RobotGeometry) -> Vec<([usize; 2], Option<PairVerdict>)> {
    let shapes = parts.shapes();
    let mut links: Vec<[usize; 2]> = parts
        .self_pairs()
        .iter()
        .map(|&[i, j]| [shapes[i].link, shapes[j].link])
        .collect();
    links.sort_unstable();
    links.dedup();
    let names = parts.link_names();
    let opts = CollisionOptions {
        self_collision: true,
        check_base: false,
    };
    let empty = Scene::default();
    links
        .iter()
        .map(|&pair| {
            let others: Vec<(String, String)> = links
                .iter()
                .filter(|&&l| l != pair)
                .map(|&[a, b]| (names[a].clone(), names[b].clone()))
                .collect();
            let alone = parts.clone().with_disabled(&others).unwrap();
            let mut rng = SplitMix64::new(SEED);
            let mut hits = 0;
            for _ in 0..SAMPLES {
                let q: Vec<f64> = model
                    .joints()
                    .iter()
                    .map(|j| {
                        let [lo, hi] = j.sampling_range();
                        lo + (hi - lo) * rng.next_f64()
                    })
                    .collect();
                hits += usize::from(collides(model, &alone, &empty, &q, opts).unwrap());
            }
            let verdict = match hits {
                0 => Some(PairVerdict::Never),
                h if h == SAMPLES => Some(PairVerdict::Always),
                _ => None,
            };
            (pair, verdict)
        })
        .collect()
}

fn check(model: &Model, params: &NutArmParams, radii: &NutArmRadii) {
    let parts = nut_arm_parts(model, params, radii).unwrap();
    let fast = nut_arm_geometry(model, params, radii).unwrap();
    for (links, want) in counted(model, &parts) {
        let got = fast
            .disabled_pairs()
            .iter()
            .find(|d| d.links == links)
            .map(|d| d.verdict);
        assert_eq!(got, want, "links {links:?} of {:?}", params.lengths);
    }
    // Sampling every pair through the geometry's own sampler agrees too, in order.
    let sampled = parts.disable_by_sampling(model, SAMPLES, SEED);
    assert_eq!(fast.disabled_pairs(), sampled.disabled_pairs());
}

#[test]
fn default_arm_pairs_are_the_sampled_ones() {
    let model = nut_arm(&NutArmParams::default()).unwrap();
    check(&model, &NutArmParams::default(), &NutArmRadii::default());
    // The default arm: column and sleeve always touch, the forearm never reaches the
    // column (1.1 − hypot(0.5, 0.03) m from the shoulder at least, beyond its 0.506 m).
    let g = nut_arm_geometry(&model, &NutArmParams::default(), &NutArmRadii::default()).unwrap();
    let verdict = |l| {
        g.disabled_pairs()
            .iter()
            .find(|d| d.links == l)
            .map(|d| d.verdict)
    };
    assert_eq!(verdict([0, 2]), Some(PairVerdict::Always));
    assert_eq!(verdict([0, 4]), Some(PairVerdict::Never));
    assert_eq!(verdict([0, 3]), None);
    assert_eq!(verdict([2, 4]), None);
}

#[test]
fn random_designs_pairs_are_the_sampled_ones() {
    let mut rng = SplitMix64::new(20261215);
    for _ in 0..8 {
        let lengths = [
            rng.uniform(0.3, 0.7),
            rng.uniform(0.8, 1.4),
            rng.uniform(0.3, 0.6),
        ];
        let (model, params) = design(lengths, rng.uniform(0.4, 1.2));
        let radii = NutArmRadii {
            column: rng.uniform(0.05, 0.15),
            forearm: rng.uniform(0.02, 0.05),
            ..NutArmRadii::default()
        };
        check(&model, &params, &radii);
    }
}

#[test]
fn a_short_boom_meets_the_column() {
    // L1 below L0: the folded forearm and the slider's tail reach the column, so
    // nothing is settled from the build but the column and sleeve.
    let (model, params) = design([0.7, 0.4, 0.3], 1.2);
    check(&model, &params, &NutArmRadii::default());
}
