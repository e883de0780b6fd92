"""What ``nutarm plan`` and ``nutarm size`` share: the scene, the start and the goal (a q
or a nut), the motion limits of the built-in arm, and planning with progress on stderr."""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

import nutarm
from nutarm.cli.common import UsageError, add_model_option, load_robot, q_in_si
from nutarm.motion import Plan


def add_motion_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE", help="a TOML scene file")
    target = p.add_mutually_exclusive_group(required=True)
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
    p.add_argument(
        "--dwell", type=float, default=1.0, help="time held tightening, s (--nut; default 1)"
    )
    p.add_argument(
        "--from",
        dest="start",
        nargs="+",
        type=float,
        metavar="Q",
        help="the start q: deg (rad with --rad), m for the slider (default 0: home)",
    )
    p.add_argument("--rad", action="store_true", help="revolute joints in radians (default: deg)")
    p.add_argument("--seed", type=int, default=0, help="the planner's seed, unitless (default 0)")
    p.add_argument(
        "--rate", type=float, default=100.0, help="trajectory samples per second, Hz (default 100)"
    )
    for name, unit in (("efforts", "N·m (N for the slider)"), ("velocities", "rad/s (m/s)")):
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


def robot_with_limits(args: argparse.Namespace) -> nutarm.Robot:
    given = {k: getattr(args, k) for k in ("efforts", "velocities", "accelerations")}
    if all(v is None for v in given.values()):
        return load_robot(args)
    if args.model is not None:
        raise UsageError("--efforts/--velocities/--accelerations set the built-in arm's limits")
    return nutarm.nut_arm(**{k: v for k, v in given.items() if v is not None})


def make_plan(args: argparse.Namespace) -> tuple[nutarm.Robot, Plan]:
    robot = robot_with_limits(args)
    scene = nutarm.Scene.load(args.scene)
    start = np.zeros(robot.dof) if args.start is None else q_in_si(robot, args.start, args.rad)
    what = f"nut '{args.nut}'" if args.nut else "the goal"
    print(
        f"planning to {what} in {args.scene} ({len(scene)} obstacles)...",
        file=sys.stderr,
        flush=True,
    )
    t = time.perf_counter()
    jerk = None if args.jerk is None else args.jerk[0] if len(args.jerk) == 1 else args.jerk
    options = {"seed": args.seed, "rate": args.rate, "jerk": jerk}
    if args.nut:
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
