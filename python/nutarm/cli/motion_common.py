"""What ``nutarm plan`` and ``nutarm size`` share: the scene, the start and the goal (a q
or a nut), the motion limits of the built-in arm, and planning with progress on stderr."""

from __future__ import annotations

import argparse
import importlib
import sys
import time

import numpy as np

import nutarm
from nutarm.cli import arm
from nutarm.cli.common import UsageError, add_model_option, q_in_si
from nutarm.motion import Plan


def add_motion_options(p: argparse.ArgumentParser, plan_file: bool = False) -> None:
    """The options above; with ``plan_file``, ``--plan PLAN.json`` (a plan ``nutarm plan
    --out`` wrote) may stand for the goal."""
    p.add_argument("scene", metavar="SCENE", help="a TOML scene file")
    target = p.add_mutually_exclusive_group(required=True)
    if plan_file:
        target.add_argument(
            "--plan", metavar="PLAN.json", help="the plan that nutarm plan --out wrote"
        )
    target.add_argument(
        "--to",
        nargs="+",
        type=float,
        metavar="Q",
        help="the goal q: deg (rad with --rad), m for the slider (no default: this or --nut)",
    )
    target.add_argument(
        "--nut",
        metavar="NAME",
        help="the scene's nut to tighten: free motion, approach, dwell, retract",
    )
    target.add_argument(
        "--job",
        nargs="?",
        const="",
        metavar="NAME",
        help="the scene file's [[job]] (its first without NAME): every nut in its pattern and "
        "passes",
    )
    add_timing_options(p)


def add_timing_options(p: argparse.ArgumentParser) -> None:
    """The start, dwell, seed, rate, motion limits and output options of a motion."""
    p.add_argument(
        "--dwell", type=float, default=1.0, help="time held tightening, s (--nut; default 1)"
    )
    add_start_options(p)
    p.add_argument("--seed", type=int, default=0, help="the planner's seed, unitless (default 0)")
    p.add_argument(
        "--rate", type=float, default=100.0, help="trajectory samples per second, Hz (default 100)"
    )
    add_limit_options(p)
    p.add_argument(
        "--jerk",
        nargs="+",
        type=float,
        metavar="X",
        help="jerk limits, rad/s³ or m/s³ (one, or one per joint): a jerk-limited motion "
        "(ruckig) instead of the time-optimal one (default: none, time-optimal)",
    )
    p.add_argument("--json", action="store_true", help="JSON output")
    add_model_option(p)
    arm.add_arm_options(p, efforts=False)


def add_start_options(p: argparse.ArgumentParser) -> None:
    """--from Q... and --rad: the motion's start."""
    p.add_argument(
        "--from",
        dest="start",
        nargs="+",
        type=float,
        metavar="Q",
        help="the start q: deg (rad with --rad), m for the slider (default 0: home)",
    )
    p.add_argument("--rad", action="store_true", help="revolute joints in radians (default: deg)")


def add_limit_options(p: argparse.ArgumentParser, efforts: bool = True) -> None:
    """--velocities, --accelerations (timing needs them) and, unless told, --efforts."""
    limits = [("velocities", "rad/s (m/s)")]
    if efforts:
        limits.insert(0, ("efforts", "N·m (N for the slider)"))
    for name, unit in limits:
        p.add_argument(
            f"--{name}",
            nargs="+",
            type=float,
            metavar="X",
            help=f"limits of the built-in arm, one per joint, {unit} (default: unlimited)",
        )
    p.add_argument(
        "--accelerations",
        nargs="+",
        type=float,
        metavar="X",
        help="limits of the built-in arm, one per joint, rad/s² (m/s² for the slider) "
        "(default: unlimited)",
    )


def check_motion_limits(args: argparse.Namespace, robot: nutarm.Robot) -> None:
    """Timing needs finite velocity and acceleration limits: say so before planning,
    in the command line's words."""
    for name, flag, lim in (
        ("velocity", "--velocities", robot.velocity_limits),
        ("acceleration", "--accelerations", robot.acceleration_limits),
    ):
        bad = np.flatnonzero(~np.isfinite(lim))
        if bad.size == 0:
            continue
        k = int(bad[0])
        how = (
            f"give {name} limits for every joint in the model file"
            if args.model is not None
            else f"give {flag} with {robot.dof} values"
        )
        raise UsageError(
            f"joint {k} '{robot.joint_names[k]}' has no {name} limit, and timing the motion "
            f"needs one: {how}"
        )


def check_motion_args(args: argparse.Namespace, robot: nutarm.Robot, scene) -> tuple:
    """Every argument checked before the first computation: the start and goal (their
    flags named), the nut, the rate, dwell and jerk, and the limits timing needs.
    Returns (start, goal) in rad and m."""
    start = (
        np.zeros(robot.dof)
        if args.start is None
        else q_in_si(robot, args.start, args.rad, "--from")
    )
    goal = None if args.to is None else q_in_si(robot, args.to, args.rad, "--to")
    if args.nut:
        scene.nut(args.nut)
    if not np.isfinite(args.rate) or args.rate <= 0:
        raise UsageError(f"--rate {args.rate:g}: give a positive sampling rate in Hz")
    if not np.isfinite(args.dwell) or args.dwell < 0:
        raise UsageError(f"--dwell {args.dwell:g}: give a duration in seconds, ≥ 0")
    if args.jerk is not None:
        if len(args.jerk) not in (1, robot.dof):
            raise UsageError(
                f"--jerk has {len(args.jerk)} values: give one, or one per joint ({robot.dof})"
            )
        if not all(np.isfinite(j) and j > 0 for j in args.jerk):
            raise UsageError(
                f"--jerk {' '.join(f'{j:g}' for j in args.jerk)}: give positive limits"
            )
    check_motion_limits(args, robot)
    # The timing's library (an extra): missing, it is named now, not after planning.
    importlib.import_module("ruckig" if args.jerk is not None else "toppra")
    return start, goal


def make_plan(args: argparse.Namespace) -> tuple[nutarm.Robot, Plan]:
    scene = nutarm.Scene.load(args.scene)
    robot = arm.mounted(arm.robot(args, geometry=True), scene, args)
    start, goal = check_motion_args(args, robot, scene)
    what = (
        f"nut '{args.nut}'"
        if args.nut
        else "the job's nuts"
        if args.job is not None
        else "the goal"
    )
    print(
        f"planning to {what} in {args.scene} ({len(scene)} obstacles)...",
        file=sys.stderr,
        flush=True,
    )
    t = time.perf_counter()
    jerk = None if args.jerk is None else args.jerk[0] if len(args.jerk) == 1 else args.jerk
    options = {"seed": args.seed, "rate": args.rate, "jerk": jerk}
    if getattr(args, "job", None) is not None:
        job = file_job(scene, args.job)
        if getattr(args, "nuts", None):  # simulate's --nuts, --pattern and --passes
            job["nuts"] = args.nuts
        if getattr(args, "pattern", None):
            job["pattern"] = args.pattern
        if getattr(args, "passes", None):
            job["passes"] = [p / 100 for p in args.passes]
        plan = robot.plan_job(scene, start=start, dwell=args.dwell, **job, **options)
    elif args.nut:
        plan = robot.plan_task(scene, args.nut, start=start, dwell=args.dwell, **options)
    else:
        plan = robot.plan(scene, start=start, goal=goal, **options)
    print(
        f"  path: {len(plan.path)} waypoints, {plan.iterations} iterations, "
        f"{time.perf_counter() - t:.3f} s; timing...",
        file=sys.stderr,
        flush=True,
    )
    return robot, plan


def file_job(scene: nutarm.Scene, name: str | None) -> dict:
    """The keyword arguments of ``plan_job`` from the scene's [[job]] called ``name``
    (its first when ``name`` is empty or None; every nut in a star when it has none)."""
    jobs = scene.jobs
    if name:
        found = [j for j in jobs if j["name"] == name]
        if not found:
            known = ", ".join(j["name"] for j in jobs) or "none"
            raise UsageError(f"the scene has no [[job]] named '{name}' (its jobs: {known})")
        job = found[0]
    elif jobs:
        job = jobs[0]
    else:
        return {}
    return {
        "nuts": job["nuts"] or None,
        "pattern": job["pattern"],
        "passes": job["passes"],
        "check_pass": job["check_pass"],
    }
