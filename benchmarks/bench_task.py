"""The nut task from Python: one `check_task` for the nut arm in the 20-obstacle scene,
approach included, and `check_tasks` throughput on 100,000 random nuts there (no peer
library answers this question, so the rows are absolute times against the issue's
targets), and one `check_task` for the Panda (example-robot-data's URDF, its STL
collision meshes, chain to panda_hand_tcp, tool axis +z) by numeric IK, approach and
self-collision included, on a nut in front of it (target ≤ 20 ms).

The single nut is the first of a seeded random draw that is feasible, so that the whole
approach is followed and checked. Medians of `timeit` repeats; `--quick` shortens them.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
from bench_engine import fmt_time, median_seconds

import nutarm

ROOT = Path(__file__).resolve().parent.parent
N_BATCH = 100_000
SEED = 20261215
TARGET_SINGLE = 50e-6
TARGET_RATE = 20_000
TARGET_PANDA = 20e-3


def random_nuts(n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Positions within 0.4–2.4 m of the base axis, heights 0–1.6 m; uniform axes."""
    r = rng.uniform(0.4, 2.4, n)
    a = rng.uniform(-np.pi, np.pi, n)
    positions = np.column_stack([r * np.cos(a), r * np.sin(a), rng.uniform(0.0, 1.6, n)])
    axes = rng.normal(size=(n, 3))
    return positions, axes / np.linalg.norm(axes, axis=1, keepdims=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="short timings (a smoke run)")
    args = parser.parse_args()
    repeat, min_time = (3, 0.02) if args.quick else (7, 0.2)
    n_batch = 5_000 if args.quick else N_BATCH
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(ROOT / "scenes" / "bench20.toml")
    rng = np.random.default_rng(SEED)
    positions, axes = random_nuts(2_000, rng)
    tol = np.radians(15)
    results = arm.check_tasks(scene, positions=positions, axes=axes, tolerance=tol)
    k = next(i for i, r in enumerate(results) if r.feasible)
    scene.add_nut("bench", positions[k], axes[k], torque=5.0, push=10.0, tolerance=tol)
    one = arm.check_task(scene, "bench")
    checks = one.candidates[0].approach_checks
    single = median_seconds("arm.check_task(scene, 'bench')", locals(), repeat, min_time)
    print(f"cores: {os.cpu_count()}")
    print(
        f"check_task, nut arm, 20 obstacles, {checks} approach postures: {fmt_time(single)}"
        f"  (target ≤ {fmt_time(TARGET_SINGLE)})"
    )
    positions, axes = random_nuts(n_batch, rng)
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        batch = arm.check_tasks(scene, positions=positions, axes=axes, tolerance=tol)
        best = min(best, time.perf_counter() - t0)
    feasible = sum(r.feasible for r in batch)
    print(
        f"check_tasks, {n_batch:,} random nuts: {fmt_time(best)}, {n_batch / best:,.0f} nuts/s"
        f" ({feasible:,} feasible; target ≥ {TARGET_RATE:,} nuts/s)"
    )
    panda_row(repeat, min_time)


def panda_row(repeat: int, min_time: float) -> None:
    """One nut 0.5 m in front of the Panda's base, 0.3 m up, bolt vertical."""
    # example-robot-data installs its files beside Pinocchio's, under cmeel.prefix.
    site = (Path(p) for p in sys.path)
    share = next(
        (d for p in site if (d := p / "cmeel.prefix" / "share" / "example-robot-data").is_dir()),
        None,
    )
    if share is None:
        print("Panda: example-robot-data is not installed (benchmarks/requirements.txt)")
        return
    urdf = share / "robots" / "panda_description" / "urdf" / "panda.urdf"
    panda = nutarm.Robot.from_urdf(
        urdf, tip="panda_hand_tcp", package_dirs={"example-robot-data": share}
    )
    scene = nutarm.Scene()
    scene.add_nut("front", [0.5, 0.1, 0.3], [0.0, 0.0, 1.0], tolerance=np.radians(5))
    r = panda.check_task(scene, "front")
    per_nut = median_seconds("panda.check_task(scene, 'front')", locals(), repeat, min_time)
    print(
        f"check_task, Panda (numeric IK, {len(r.candidates)} postures, feasible {r.feasible}):"
        f" {fmt_time(per_nut)}  (target ≤ {fmt_time(TARGET_PANDA)})"
    )


if __name__ == "__main__":
    main()
