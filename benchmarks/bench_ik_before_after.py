"""nutarm's IK rows against an earlier build of nutarm, in one run: did a change make IK slower?

    python benchmarks/bench_ik_before_after.py --before /tmp/ik-before-venv/bin/python \\
        [--after .venv-bench/bin/python] [--rounds 5] \\
        [--core-before BENCH_BINARY --core-after BENCH_BINARY]

Each build is a Python interpreter whose environment has that build of nutarm installed
(e.g. a wheel of the earlier commit, `maturin build --release`, in a venv of its own).
The script starts this file again as a worker under each interpreter, alternating
before, after, before, ... for `--rounds` rounds, so that both builds see the same
machine load; every worker times the same rows on the same seeded targets and reports
one number per row (the median of its repeats). The table gives each row's median over
the rounds and the ratio after / before (below 1: the later build is faster).

Single solves from Python are timed in the thread's CPU time (`time.thread_time`: on a
shared machine, time spent waiting for a core is not the solver's); batches, which run
on all cores, in wall time. With `--core-before/--core-after`, the Rust core bench
binaries of both commits (`cargo bench -p nutarm-core --bench kinematics --no-run`) are
run alternately too and their `ik ...` rows compared the same way.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import statistics
import subprocess
import sys
import time
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

SEED = 1
N_SINGLE = 300
N_BATCH = 100_000
REPEATS = 5
# The URDF arms of bench_ik.py (pose task): file under example-robot-data's robots/,
# base link, tool link.
URDF_ARMS = {
    "UR5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0"),
    "Panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand"),
}


def per_call(f, items, clock) -> float:
    """Seconds per call of f over items, the median of REPEATS passes."""
    times = []
    for _ in range(REPEATS):
        start = clock()
        for x in items:
            f(x)
        times.append((clock() - start) / len(items))
    return statistics.median(times)


def per_batch(f) -> float:
    f()  # warm the thread pool
    times = []
    for _ in range(REPEATS):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def worker(robots: str | None) -> None:
    """Times every row with the nutarm this interpreter imports; prints {row: seconds}."""
    import numpy as np

    import nutarm

    arm = nutarm.nut_arm()
    rng = np.random.default_rng(SEED)
    lim = arm.limits
    poses = arm.fk(rng.uniform(lim[:, 0], lim[:, 1], size=(N_BATCH, arm.dof)))
    points = np.ascontiguousarray(poses[:, :3, 3])
    yaw = np.arctan2(points[:, 1], points[:, 0])
    x = poses[:, :3, 0]
    pitch = np.arctan2(x[:, 2], x[:, 0] * np.cos(yaw) + x[:, 1] * np.sin(yaw))
    few = range(N_SINGLE)
    cpu = time.thread_time
    rows = {
        "LM, pose": per_call(lambda k: arm.ik(poses[k], task="pose"), few, cpu),
        "LM, position": per_call(lambda k: arm.ik(points[k], task="position"), few, cpu),
        "closed form, pose": per_call(lambda k: arm.ik_closed_form(poses[k]), few, cpu),
        "closed form, position + pitch": per_call(
            lambda k: arm.ik_closed_form(points[k], pitch=float(pitch[k])), few, cpu
        ),
        "closed form, position (family)": per_call(
            lambda k: arm.ik_closed_form(points[k]), few, cpu
        ),
        "closed form batch ×100k, pose": per_batch(lambda: arm.ik_closed_form_batch(poses)),
        "closed form batch ×100k, position + pitch": per_batch(
            lambda: arm.ik_closed_form_batch(points, pitch=pitch)
        ),
        "closed form batch ×50k, position (family)": per_batch(
            lambda: arm.ik_closed_form_batch(points[:50_000])
        ),
        "LM batch ×20k, pose": per_batch(lambda: arm.ik_batch(poses[:20_000])),
        "LM batch ×20k, position": per_batch(
            lambda: arm.ik_batch(points[:20_000], task="position")
        ),
    }
    if robots:
        for name, (file, base, tip) in URDF_ARMS.items():
            urdf = nutarm.Robot.from_urdf(str(Path(robots) / file), base=base, tip=tip)
            lo, hi = urdf.limits.T
            targets = urdf.fk(lo + (hi - lo) * rng.random((N_SINGLE // 3, urdf.dof)))
            row = f"LM, pose, {name}"
            rows[row] = per_call(lambda t, arm=urdf: arm.ik(t, task="pose"), targets, cpu)
    print(json.dumps(rows))


def erd_robots() -> str | None:
    """example-robot-data's robots/ folder in this interpreter's environment, if any."""
    try:
        where = distribution("example-robot-data").locate_file(
            "cmeel.prefix/share/example-robot-data/robots"
        )
    except PackageNotFoundError:
        return None
    return str(where) if Path(str(where)).is_dir() else None


def run_worker(python: str, robots: str | None) -> dict[str, float]:
    cmd = [python, __file__, "--worker"] + (["--robots", robots] if robots else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


CORE_ROW = re.compile(r"^(ik [^\d]+?)\s+([\d.]+) ns")


def run_core(binary: str) -> dict[str, float]:
    """The `ik ...` rows of a core kinematics bench binary, in seconds."""
    out = subprocess.run([binary], check=True, capture_output=True, text=True).stdout
    rows = {}
    for line in out.splitlines():
        m = CORE_ROW.match(line)
        if m:
            rows[m.group(1).strip()] = float(m.group(2)) * 1e-9
    return rows


def fmt(seconds: float) -> str:
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if seconds >= scale or unit == "ns":
            return f"{seconds / scale:8.3f} {unit:2s}"
    return "?"


def table(title: str, rounds: list[tuple[dict, dict]]) -> None:
    print(title)
    print(f"  {'row':44s} {'before':>11s} {'after':>11s} {'after/before':>12s}")
    for row in rounds[0][0]:
        before = statistics.median(r[0][row] for r in rounds)
        after = statistics.median(r[1].get(row, math.nan) for r in rounds)
        print(f"  {row:44s} {fmt(before)} {fmt(after)} {after / before:12.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--robots", help=argparse.SUPPRESS)
    parser.add_argument("--before", help="Python interpreter with the earlier nutarm")
    parser.add_argument("--after", default=sys.executable, help="(default: this one)")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--core-before", help="core kinematics bench binary, earlier commit")
    parser.add_argument("--core-after", help="core kinematics bench binary, this commit")
    args = parser.parse_args()
    if args.worker:
        worker(args.robots)
        return
    if not args.before:
        # benchmarks/run calls every bench without options: nothing to compare against.
        print("no --before interpreter (a Python whose nutarm is the earlier build): skipped")
        return
    robots = erd_robots()
    rounds, core = [], []
    for k in range(args.rounds):
        print(f"round {k + 1}/{args.rounds}", file=sys.stderr, flush=True)
        before = run_worker(args.before, robots)
        after = run_worker(args.after, robots)
        rounds.append((before, after))
        if args.core_before and args.core_after:
            core.append((run_core(args.core_before), run_core(args.core_after)))
    print(f"median of {args.rounds} alternating rounds; single solves in thread CPU time, ")
    print(f"batches in wall time (median of {REPEATS} each); before = {args.before}")
    table("IK from Python, nut arm (and UR5, Panda: LM pose)", rounds)
    if core:
        print()
        table("IK in the Rust core bench (cargo bench --bench kinematics)", core)


if __name__ == "__main__":
    main()
