"""What ``nutarm plan`` and ``nutarm size`` share: the scene, the start and the goal (a q
or a nut), the motion limits of the built-in arm, and planning with progress on stderr."""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

import nutarm
from nutarm.cli import arm
from nutarm.cli.common import add_model_option, q_in_si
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
    target.add_argument("--to", nargs="+", type=float, metavar="Q", help="the goal q")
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
        "--dwell", type=float, default=1.0, help="seconds held tightening (--nut; default 1)"
    )
    p.add_argument(
        "--from", dest="start", nargs="+", type=float, metavar="Q", help="the start q (default 0)"
    )
    p.add_argument("--rad", action="store_true", help="revolute joints in radians (default: deg)")
    p.add_argument("--seed", type=int, default=0, help="the planner's seed (default 0)")
    p.add_argument("--rate", type=float, default=100.0, help="samples per second (default 100)")
    for name, unit in (("efforts", "N·m or N"), ("velocities", "rad/s or m/s")):
        p.add_argument(f"--{name}", nargs="+", type=float, metavar="X", help=f"limits, {unit}")
    p.add_argument("--accelerations", nargs="+", type=float, metavar="X", help="limits, SI")
    p.add_argument(
        "--jerk",
        nargs="+",
        type=float,
        metavar="X",
        help="jerk limits, rad/s³ or m/s³ (one, or one per joint): a jerk-limited motion "
        "(ruckig) instead of the time-optimal one",
    )
    p.add_argument("--json", action="store_true", help="JSON output")
    add_model_option(p)
    arm.add_arm_options(p, efforts=False)


def make_plan(args: argparse.Namespace) -> tuple[nutarm.Robot, Plan]:
    scene = nutarm.Scene.load(args.scene)
    robot = arm.mounted(arm.robot(args), scene, args)
    start = np.zeros(robot.dof) if args.start is None else q_in_si(robot, args.start, args.rad)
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
        from nutarm.cli.job import file_job

        plan = robot.plan_job(
            scene, start=start, dwell=args.dwell, **file_job(scene, args.job), **options
        )
    elif args.nut:
        plan = robot.plan_task(scene, args.nut, start=start, dwell=args.dwell, **options)
    else:
        goal = q_in_si(robot, args.to, args.rad)
        plan = robot.plan(scene, start=start, goal=goal, **options)
    print(
        f"  path: {len(plan.path)} waypoints, {plan.iterations} iterations, "
        f"{time.perf_counter() - t:.3f} s; timing...",
        file=sys.stderr,
        flush=True,
    )
    return robot, plan
