"""Design sweeps: designs × nuts task checks per second here (the Rust batch, one chunk
after another) and on a `local:2` Dask cluster, the scheduler's overhead per chunk, and
the time of the nut arm's capability map at 2 cm and 500 directions (target ≤ 30 s).

The scene is an open floor with `--nuts` random nuts (seeded) in front of the arm, bolts
pointing back toward the base (so a fair share is feasible); the sweep is Sobol over the
four variables. The issue's rows, the defaults (10⁶ checks: a few minutes, so CI never runs
this file): 10,000 designs × 100 nuts at most 60 s on 2 cores; local:2 at most 1.3× the
local time. `--quick` runs 40 designs × 20 nuts.

    .venv/bin/python benchmarks/bench_design.py [--quick] [--designs N] [--nuts N]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from nutarm.design import execute, spec, sweep

TARGET_CHECKS_PER_S = 1e6 / 60
TARGET_DASK_RATIO = 1.3
TARGET_MAP_SECONDS = 30.0


def scene_text(nuts: int, seed: int = 20261215) -> str:
    rng = np.random.default_rng(seed)
    lines = [
        'units = { length = "m", angle = "deg" }',
        '[[obstacle]]\nname = "floor"\ntype = "plane"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]',
    ]
    for i in range(nuts):
        r, yaw, z = rng.uniform(0.8, 2.2), rng.uniform(-np.pi, np.pi), rng.uniform(0.2, 1.4)
        p = [round(float(v), 6) for v in (r * np.cos(yaw), r * np.sin(yaw), z)]
        c, s = round(float(np.cos(yaw)), 6), round(float(np.sin(yaw)), 6)
        lines.append(
            f'[[nut]]\nname = "n{i}"\nposition = {p}\naxis = [{-c}, {-s}, 0]'
            "\ntorque = 10\npush = 5\ntolerance = 5"
        )
    return "\n".join(lines) + "\n"


def sweep_text(designs: int, scene: Path) -> str:
    ranges = {"L0": (0.3, 0.7), "L1": (0.8, 1.4), "travel": (0.4, 1.2), "L3": (0.3, 0.6)}
    return spec.text(ranges, [scene], method="sobol", count=designs, seed=0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--designs", type=int)
    ap.add_argument("--nuts", type=int)
    args = ap.parse_args()
    designs = args.designs or (40 if args.quick else 10_000)
    nuts = args.nuts or (20 if args.quick else 100)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "scene.toml").write_text(scene_text(nuts))
        (tmp / "sweep.toml").write_text(sweep_text(designs, tmp / "scene.toml"))
        chunks = -(-designs // execute.chunk_size(nuts))
        times = {}
        for name, dask in (("local", None), ("local:2", "local:2")):
            start, cpu = time.perf_counter(), time.process_time()
            result = sweep(tmp / "sweep.toml", out=tmp / name, dask=dask)
            times[name] = time.perf_counter() - start
            if dask is None:
                # This process's CPU time over its threads: the work itself, whatever else
                # the machine runs (wall time on a shared machine says more of the others).
                local_cpu = time.process_time() - cpu
        same = (tmp / "local" / "designs.csv").read_bytes() == (
            tmp / "local:2" / "designs.csv"
        ).read_bytes()
    checks = designs * nuts
    print(f"{designs} designs × {nuts} nuts = {checks} task checks, {chunks} chunks")
    print(f"mean coverage {result.column('coverage').mean():.3f}; tables identical: {same}")
    for name, t in times.items():
        print(f"{name:8s} {t:8.2f} s  {checks / t:9.0f} checks/s")
    print(
        f"local CPU  {local_cpu:8.2f} s  {1e6 * local_cpu / checks:9.1f} µs of CPU per check "
        f"(on {os.cpu_count()} cores)"
    )
    local = checks / times["local"]
    print(
        f"target: ≥ {TARGET_CHECKS_PER_S:.0f} checks/s here: "
        f"{'met' if local >= TARGET_CHECKS_PER_S else 'NOT met'}"
    )
    ratio = times["local:2"] / times["local"]
    per_chunk = (times["local:2"] - times["local"]) / chunks
    print(
        f"local:2 / local = {ratio:.2f} (target ≤ {TARGET_DASK_RATIO}); "
        f"overhead per chunk ≈ {1e3 * per_chunk:.1f} ms ((local:2 − local) / chunks, "
        "the cluster's start included)"
    )


def capability_row() -> None:
    import statistics

    import nutarm

    arm = nutarm.nut_arm()
    runs = []
    for _ in range(3):
        start = time.perf_counter()
        arm.capability_map(resolution=0.02, directions=500, tolerance=np.radians(10))
        runs.append(time.perf_counter() - start)
    t = statistics.median(runs)
    print(
        f"capability map, 2 cm, 500 directions: {t:.2f} s (median of 3; target ≤ "
        f"{TARGET_MAP_SECONDS:g} s: {'met' if t <= TARGET_MAP_SECONDS else 'NOT met'})"
    )


if __name__ == "__main__":
    capability_row()
    main()
