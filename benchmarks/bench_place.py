"""Base placement (`nutarm.place`) against brute force, in one run: a 1 m × 1 m floor
region at 2 cm (51 × 51 positions), 36 yaws, 8 nuts in the 20-obstacle scene (target
≤ 10 s on 2 cores). Brute force asks the full task check at every (pose, nut): its time
is the median time of `check_tasks` (all 8 nuts) at seeded poses of the grid, times the
number of poses. The run also re-checks seeded poses of the map against `check_tasks`
with the arm mounted there (they must agree), and prints the number of task checks
placement made against brute force's.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np
from bench_engine import fmt_time

import nutarm

ROOT = Path(__file__).resolve().parent.parent
REGION = (-0.5, 0.5, -0.5, 0.5)
TARGET = 10.0


def bench_scene() -> nutarm.Scene:
    """bench20's obstacles and 8 nuts: four on a flange facing −x, two vertical, two on
    a side face; 5° tolerance, 20–60 N·m."""
    scene = nutarm.Scene.load(ROOT / "scenes" / "bench20.toml")
    tol = np.radians(5)
    for k in range(4):
        a = np.radians(45 + 90 * k)
        scene.add_nut(
            f"flange{k}", [2.1, 0.1 * np.cos(a), 0.8 + 0.1 * np.sin(a)], [-1, 0, 0],
            torque=60, tolerance=tol,
        )  # fmt: skip
    scene.add_nut("top0", [0.9, 1.0, 0.3], [0, 0, 1], torque=20, tolerance=tol)
    scene.add_nut("top1", [1.1, 1.2, 0.3], [0, 0, 1], torque=20, tolerance=tol)
    scene.add_nut("side0", [0.2, -1.9, 0.6], [0, 1, 0], torque=30, tolerance=tol)
    scene.add_nut("side1", [-0.2, -1.9, 0.6], [0, 1, 0], torque=30, tolerance=tol)
    return scene


def pose(x: float, y: float, yaw: float) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer brute-force samples")
    args = parser.parse_args()
    samples = 20 if args.quick else 100
    arm, scene = nutarm.nut_arm(), bench_scene()
    times = []
    for _ in range(1 if args.quick else 3):
        t = time.perf_counter()
        p = nutarm.place(arm, scene, region=REGION, yaws=36, resolution=0.02)
        times.append(time.perf_counter() - t)
    place_s = float(np.median(times))
    rng = np.random.default_rng(22)
    fmap = np.asarray(p.feasible_map)
    per_pose, agree = [], 0
    for _ in range(samples):
        k, j, i = (int(rng.integers(n)) for n in fmap.shape[:3])
        mounted = arm.with_base(pose(p.x[i], p.y[j], p.yaws[k]))
        t = time.perf_counter()
        got = [r.feasible for r in mounted.check_tasks(scene)]
        per_pose.append(time.perf_counter() - t)
        agree += got == list(fmap[k, j, i].astype(bool))
    poses = fmap.shape[0] * fmap.shape[1] * fmap.shape[2]
    brute_s = float(np.median(per_pose)) * poses
    print(f"cores: {os.cpu_count()}")
    print(
        f"region {REGION} m at 2 cm: {len(p.x)} × {len(p.y)} positions × {len(p.yaws)} yaws "
        f"= {poses} poses, {len(p.nuts)} nuts, {len(scene.obstacles)} obstacles"
    )
    print(
        f"place:       {fmt_time(place_s)}  (median of {len(times)}; target ≤ {TARGET:.0f} s)"
        f"  {p.task_checks} task checks"
    )
    print(
        f"brute force: {fmt_time(brute_s)}  (est.: {poses} poses × the median check_tasks "
        f"of {samples} sampled poses)  {p.brute_force} task checks"
    )
    print(
        f"ratio: {brute_s / place_s:.0f}× faster, {p.brute_force / max(p.task_checks, 1):.0f}× "
        f"fewer task checks; the inversion left {p.candidates} pairs, the yaw symmetry "
        f"{'decided every yaw from one' if p.yaw_symmetric else 'did not apply'}"
    )
    print(f"best: {p!r}, coverage {p.coverage:.3f}")
    print(f"agreement with check_tasks at {samples} sampled poses: {agree}/{samples}")


if __name__ == "__main__":
    main()
