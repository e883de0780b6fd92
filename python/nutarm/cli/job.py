"""``nutarm job SCENE [--name JOB] [--nuts N...] [--pattern star|given|optimize]
[--passes P...] [--check-pass] [--skip-infeasible] [--out DIR] [--format ...]`` plus the
motion options of ``nutarm plan``: every nut of a joint in its pattern and passes (the
scene file's ``[[job]]`` gives the defaults), as one timed motion. Prints the order per
pass, the cycle time, per-pass and per-nut times and the transfer matrix; ``--out``
writes job.html and the hand-over files (``--format``: trajectory.csv, job.json,
trajectory.yaml, the ROS 2 JointTrajectory, and a rosbag2 directory)."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import nutarm
from nutarm.cli import arm
from nutarm.cli.common import add_command, fmt, print_json, q_in_si, table
from nutarm.cli.motion_common import add_timing_options, file_job

FORMATS = ("csv", "json", "ros")


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "job", help="every nut of a joint, in a pattern and passes, timed")
    p.add_argument("scene", metavar="SCENE", help="a TOML scene file")
    p.add_argument("--name", help="the scene's [[job]] to start from (default: its first)")
    p.add_argument("--nuts", nargs="+", metavar="NUT", help="the nuts (default: the job's, or all)")
    p.add_argument("--pattern", choices=("star", "given", "optimize"), help="default: the job's")
    p.add_argument(
        "--passes",
        nargs="+",
        type=float,
        metavar="PERCENT",
        help="torque per pass, %% of the nut's, unitless (default: the job's, else 30 60 100)",
    )
    p.add_argument(
        "--check-pass",
        action=argparse.BooleanOptionalAction,
        help="a pass at 100 %% round the circle after the others (default: the job's)",
    )
    p.add_argument(
        "--skip-infeasible", action="store_true", help="plan the rest when some nuts cannot be"
    )
    p.add_argument(
        "--park",
        nargs="+",
        type=float,
        metavar="Q",
        help="the end q: deg (rad with --rad), m for the slider (default: the start)",
    )
    add_timing_options(p)
    p.add_argument("--out", metavar="DIR", help="write job.html and the hand-over files here")
    p.add_argument(
        "--format", nargs="+", choices=FORMATS, default=list(FORMATS), help="files for --out"
    )
    p.set_defaults(run=run)


def arguments(args: argparse.Namespace, scene: nutarm.Scene) -> dict:
    kw = file_job(scene, args.name)
    if args.nuts:
        kw["nuts"] = args.nuts
    if args.pattern:
        kw["pattern"] = args.pattern
    if args.passes:
        kw["passes"] = [p / 100 for p in args.passes]
    if args.check_pass is not None:
        kw["check_pass"] = args.check_pass
    return kw


def run(args: argparse.Namespace) -> int:
    scene = nutarm.Scene.load(args.scene)
    robot = arm.mounted(arm.robot(args, geometry=True), scene, args)
    start = np.zeros(robot.dof) if args.start is None else q_in_si(robot, args.start, args.rad)
    park = None if args.park is None else q_in_si(robot, args.park, args.rad)
    jerk = None if args.jerk is None else args.jerk[0] if len(args.jerk) == 1 else args.jerk
    kw = arguments(args, scene)
    print(f"planning the job in {args.scene}...", file=sys.stderr, flush=True)
    clock = time.perf_counter()
    try:
        plan = robot.plan_job(
            scene,
            start=start,
            park=park,
            dwell=args.dwell,
            skip_infeasible=args.skip_infeasible,
            seed=args.seed,
            rate=args.rate,
            jerk=jerk,
            **kw,
        )
    except nutarm.PlanningError as e:
        if e.reason != "task":
            raise
        report_infeasible(robot, scene, e.infeasible, args.json)
        return 1
    duration = plan.duration
    print(f"  planned and timed in {time.perf_counter() - clock:.3f} s", file=sys.stderr)
    matrix = plan.transfer_matrix()
    if args.out:
        written = write(Path(args.out), plan, args.scene, args.format)
    if args.json:
        print_json(summary(plan, matrix))
        return 0
    print_summary(plan, duration, matrix)
    if args.out:
        print(f"wrote {args.out}/{', '.join(written)}")
    return 0


def report_infeasible(robot: nutarm.Robot, scene: nutarm.Scene, bad: dict, as_json: bool) -> None:
    """The nuts that stop the job: per nut its reasons, the verified suggestions and why
    a kind gave none (as ``nutarm task`` prints them)."""
    from nutarm.advice import advice, suggestion_text, unsuggested_text, worth_saying

    found = {k: advice(robot, scene, k, a) for k, a in bad.items()}
    if as_json:
        rows = [
            {"nut": k, "failures": a.failures, "reasons": a.reasons} | found[k]
            for k, a in bad.items()
        ]
        print_json({"feasible": False, "infeasible": rows})
        return
    print(f"{len(bad)} nuts cannot be tightened; no job planned (--skip-infeasible plans the rest)")
    for k, a in bad.items():
        print(f"  {k}: {'; '.join(a.reasons)}")
        for s in found[k]["suggestions"]:
            print(f"    try {suggestion_text(s, robot)}")
        for u in worth_saying(found[k]):
            print(f"    {unsuggested_text(u)}")


def summary(plan, matrix: np.ndarray) -> dict:
    return {
        "pattern": plan.pattern,
        "order": plan.order,
        "passes": plan.passes,
        "duration_s": plan.duration,
        "pass_s": plan.pass_times(),
        "nut_s": plan.nut_times(),
        "skipped": {k: a.reasons for k, a in plan.skipped.items()},
        "transfer_s": {
            "from": ["start", *plan.nuts],
            "to": [*plan.nuts, "park"],
            "times": np.where(np.isnan(matrix), None, matrix).tolist(),
        },
        "timing": "ruckig" if plan.jerk is not None else "toppra",
    }


def print_summary(plan, duration: float, matrix: np.ndarray) -> None:
    timing = "time-optimal" if plan.jerk is None else "jerk-limited"
    tightenings = len(plan.steps)
    print(f"{plan.pattern} job of {len(plan.nuts)} nuts, {tightenings} tightenings")
    for k, (names, f, t) in enumerate(zip(plan.order, plan.passes, plan.pass_times(), strict=True)):
        check = " (check)" if plan.check_pass and k == len(plan.order) - 1 else ""
        print(f"  pass {k + 1} at {f * 100:g} %{check}: {' '.join(names)}  {fmt(t, 3)} s")
    print(f"cycle time {fmt(duration, 3)} s ({timing})")
    for name, reasons in ((k, a.reasons) for k, a in plan.skipped.items()):
        print(f"  skipped {name}: {'; '.join(reasons)}")
    print("per nut (transfers, approaches, dwells, retracts), s:")
    print(table(list(plan.nut_times()), [[fmt(t, 3) for t in plan.nut_times().values()]]))
    print("transfer times, s (rows from, columns to):")
    rows = [
        [who] + ["-" if np.isnan(x) else fmt(x, 3) for x in row]
        for who, row in zip(["start", *plan.nuts], matrix, strict=True)
    ]
    print(table(["from", *plan.nuts, "park"], rows))


def write(out: Path, plan, scene_path: str, formats: list[str]) -> list[str]:
    from nutarm.job.page import page

    out.mkdir(parents=True, exist_ok=True)
    (out / "job.html").write_text(page(plan, scene_path))
    written = ["job.html"]
    if "csv" in formats:
        plan.to_csv(out / "trajectory.csv")
        written.append("trajectory.csv")
    if "json" in formats:
        plan.to_json(out / "job.json")
        written.append("job.json")
    if "ros" in formats:
        plan.to_ros_yaml(out / "trajectory.yaml")
        written.append("trajectory.yaml")
        try:
            import rosbags  # noqa: F401
        except ImportError:
            print("  no rosbag2 file: install rosbags (requirements/job.txt)", file=sys.stderr)
        else:
            import shutil

            shutil.rmtree(out / "trajectory_bag", ignore_errors=True)
            plan.to_rosbag(out / "trajectory_bag")
            written.append("trajectory_bag")
    return written
