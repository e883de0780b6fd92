"""The UR5 (example-robot-data, its STL collision meshes as convex hulls, its SRDF) on
seeded random box scenes: success within 1 s and the median planning time (the core's
clock) and CPU time (this thread's) with nutarm's default PlanOptions and with
`vamp_like` ones (bench_mbm.VAMP_LIKE), the same problems for both, paths re-checked by
coal (bench_mbm.Recheck). A check that the MBM changes hold for an arm users bring.

    python benchmarks/bench_ur5_boxes.py [--scenes N] [--seed S]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from importlib.metadata import distribution
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import bench_mbm  # noqa: E402

import nutarm  # noqa: E402


def ur5() -> nutarm.Robot:
    robots = Path(str(distribution("example-robot-data").locate_file("cmeel.prefix")))
    robots = robots / "share/example-robot-data/robots"
    desc = robots / "ur_description"
    return nutarm.Robot.from_urdf(
        desc / "urdf/ur5_robot.urdf",
        tip="tool0",
        package_dirs={"example-robot-data": robots.parent},
        srdf=desc / "srdf/ur5.srdf",
    )


def problem(robot, rng):
    """Six boxes around the arm (none on the base), and a free start and goal."""
    while True:
        scene = nutarm.Scene()
        for k in range(6):
            pose = np.eye(4)
            r, a = rng.uniform(0.35, 0.8), rng.uniform(-np.pi, np.pi)
            pose[:3, 3] = [r * np.cos(a), r * np.sin(a), rng.uniform(-0.1, 0.8)]
            scene.add_box(f"b{k}", rng.uniform(0.05, 0.3, 3), pose=pose)
        qs = rng.uniform(*robot.limits.T, size=(200, robot.dof))
        free = qs[~robot.collides(qs, scene)]
        if len(free) >= 2:
            return scene, free[0], free[1]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenes", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    robot = ur5()
    rng = np.random.default_rng(args.seed)
    cases = [problem(robot, rng) for _ in range(args.scenes)]
    print("| options | solved ≤ 1 s | plan median | CPU median | re-check hits |")
    print("|---|---|---|---|---|")
    for label, kw in [("default", {}), ("vamp_like", bench_mbm.VAMP_LIKE)]:
        plan, cpu, ok, hits = [], [], 0, 0
        for scene, start, goal in cases:
            t = time.thread_time()
            try:
                raw = robot._plan_path(scene, start, goal, max_time=1.0, **kw)
                path, p = raw.path, raw.search_seconds
            except nutarm.PlanningError:
                continue
            cpu.append(time.thread_time() - t)
            plan.append(p)
            ok += p <= 1.0
            hits += int(bench_mbm.Recheck(robot, scene).collides(bench_mbm.grid(path, 0.005)).sum())
        med = statistics.median(plan) if plan else float("nan")
        cmed = statistics.median(cpu) if cpu else float("nan")
        print(
            f"| {label} | {ok}/{len(cases)} | {bench_mbm.fmt_t(med)} | {bench_mbm.fmt_t(cmed)}"
            f" | {hits} |"
        )


if __name__ == "__main__":
    main()
