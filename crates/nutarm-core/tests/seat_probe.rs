//! `SeatProbe`, the viewer's drag path: after a warm-up it allocates nothing per call
//! (a counting global allocator around a second pass of the same drag), and it answers
//! as `seat_collision`, which builds everything afresh on each call, at every posture.
//! The drags run from each nut's seated posture of the shipped scenes to seeded
//! postures, in collision and out; postures where a pair penetrates are counted apart
//! (parry's EPA, the penetration query, sizes its own buffers on each call).

// A global allocator is unsafe to implement; this one forwards to `System`.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use nutarm_core::algo::rng::{random_configuration, SplitMix64};
use nutarm_core::build::{nut_arm, nut_arm_geometry, NutArmParams, NutArmRadii};
use nutarm_core::collision::distance;
use nutarm_core::scene::parse_scene;
use nutarm_core::task::{check_task, seat_collision, SeatProbe, TaskOptions};

/// Counts every allocation and reallocation (one test in this binary, so nothing else
/// allocates meanwhile).
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

// The shipped scenes with nuts and no mesh files (the core reads no files).
const SCENES: [&str; 2] = [
    include_str!("../../../scenes/under_shelf.toml"),
    include_str!("../../../scenes/flange.toml"),
];

#[test]
fn a_drag_allocates_nothing_and_answers_as_seat_collision() {
    let params = NutArmParams::default();
    let model = nut_arm(&params).unwrap();
    let geometry = nut_arm_geometry(&model, &params, &NutArmRadii::default()).unwrap();
    let options = TaskOptions::for_model(&model);
    let mut rng = SplitMix64::new(5);
    let (mut free, mut penetrating, mut hits, mut epa) = (0, 0, 0, 0);
    for text in SCENES {
        let scene = parse_scene(text, &()).unwrap();
        for nut in scene.nuts() {
            let result = check_task(&model, &geometry, &scene, nut, &options).unwrap();
            let Some(seated) = result.best() else {
                continue;
            };
            // A drag: from the seat toward a seeded posture, in 40 steps.
            let mut far = vec![0.0; model.dof()];
            random_configuration(&model, &mut rng, &mut far);
            let drag: Vec<Vec<f64>> = (0..=40)
                .map(|k| {
                    let s = f64::from(k) / 40.0;
                    let q = seated.q.iter().zip(&far);
                    q.map(|(a, b)| a + s * (b - a)).collect()
                })
                .collect();
            let mut probe = SeatProbe::new(&model, &geometry, &scene, nut, &options).unwrap();
            for q in &drag {
                // The warm-up, and the answer against the one-shot path.
                let hit = probe.hit(&model, &geometry, &scene, q).unwrap();
                let got = hit.map(|h| probe.failure(&model, &geometry, &scene, &h));
                let want = seat_collision(&model, &geometry, &scene, nut, q, &options).unwrap();
                assert_eq!(got, want, "q = {q:?}");
                hits += usize::from(got.is_some());
            }
            for q in &drag {
                let touching =
                    distance(&model, &geometry, &scene, q, options.collision).unwrap() <= 0.0;
                let before = ALLOCATIONS.load(Ordering::SeqCst);
                let hit = probe.hit(&model, &geometry, &scene, q).unwrap();
                let made = ALLOCATIONS.load(Ordering::SeqCst) - before;
                std::hint::black_box(hit);
                if touching {
                    penetrating += 1;
                    epa += made;
                } else {
                    assert_eq!(made, 0, "{made} allocations at q = {q:?}");
                    free += 1;
                }
            }
        }
    }
    println!("{free} postures without a penetration: 0 allocations each; {penetrating} with: {epa} in all");
    // The drags cover both kinds, and the verdict is not always the same.
    assert!(
        free > 50 && penetrating > 10 && hits > 10,
        "{free} {penetrating} {hits}"
    );
}
