"""``nutarm ik X Y Z [--pitch DEG] [--all] [--json]``: joint values that put the tool at a point.

Nut-arm-shaped chains get the exact closed form (every branch, with its limit status); any
other chain (``--model``), or ``--numeric``, gets Levenberg–Marquardt on the position.
Exit status 1 when the target cannot be reached within the joint limits.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

import nutarm
from nutarm.cli.common import (
    add_model_option,
    add_output_options,
    fmt,
    joint_units,
    load_robot,
    print_json,
    q_in_user_units,
    table,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("ik", help="inverse kinematics: joint values for a tool position")
    p.add_argument("xyz", nargs=3, type=float, metavar=("X", "Y", "Z"), help="tool point, m")
    p.add_argument(
        "--pitch",
        type=float,
        metavar="DEG",
        help="tool pitch: the tool axis' elevation in the vertical plane through the target "
        "(q1 + q3 of the front branch); default: free, the solver picks one",
    )
    p.add_argument("--all", action="store_true", help="print every branch with its limit status")
    p.add_argument(
        "--numeric", action="store_true", help="use Levenberg–Marquardt even for the nut arm"
    )
    p.add_argument("--rad", action="store_true", help="angles in radians (default: degrees)")
    add_output_options(p)
    add_model_option(p)
    p.set_defaults(run=run)


def _closed_form_shaped(robot: nutarm.Robot) -> bool:
    try:
        robot.ik_closed_form(robot.home[:3, 3])
    except nutarm.ModelError:
        return False
    return True


def run(args: argparse.Namespace) -> int:
    robot = load_robot(args)
    target = np.array(args.xyz, dtype=float)
    pitch = None
    if args.pitch is not None:
        pitch = args.pitch if args.rad else math.radians(args.pitch)
    if args.numeric or not _closed_form_shaped(robot):
        return _run_numeric(robot, target, pitch, args)
    result = robot.ik_closed_form(target, pitch=pitch)
    branches = [_branch_record(robot, b, target, args.rad) for b in result.branches]
    record = {
        "method": "closed form",
        "target_m": target,
        "reachable": result.reachable,
        "reason": result.reason,
        "yaw_free": result.yaw_free,
        "q": None if result.q is None else q_in_user_units(robot, result.q, args.rad),
        "units": joint_units(robot, args.rad),
        "branches": branches,
    }
    if result.pitch_intervals is not None:
        record["pitch_intervals"] = {
            side: [[_angle(a, args.rad), _angle(b, args.rad)] for a, b in arcs]
            for side, arcs in result.pitch_intervals.items()
        }
    if args.json:
        print_json(record)
        return 0 if result.reachable else 1
    _print_closed_form(robot, record, args)
    return 0 if result.reachable else 1


def _angle(a: float, rad: bool) -> float:
    return a if rad else math.degrees(a)


def _branch_record(robot: nutarm.Robot, b, target: np.ndarray, rad: bool) -> dict:
    reached = robot.fk(b.q, limits="ignore")[:3, 3]
    return {
        "branch": b.branch,
        "q": q_in_user_units(robot, b.q, rad),
        "within_limits": b.within_limits,
        "blocked_by": b.blocked_by,
        "message": b.message,
        "fk_error_m": float(np.linalg.norm(reached - target)),
    }


def _print_closed_form(robot: nutarm.Robot, record: dict, args: argparse.Namespace) -> None:
    units = record["units"]
    if not record["reachable"]:
        print(f"unreachable: {record['reason']}")
    else:
        q = record["q"]
        print("q (closed form):")
        print(
            table(
                ["joint", "value", "unit"],
                [[n, fmt(v), u] for n, v, u in zip(robot.joint_names, q, units, strict=True)],
            )
        )
        if record["yaw_free"]:
            print("note: the target is on the base axis, so the yaw is free; it was set to 0")
    if args.all:
        unit = "rad" if args.rad else "deg"
        if "pitch_intervals" in record:
            print(f"allowed tool pitch ({unit}), per branch:")
            for side, arcs in record["pitch_intervals"].items():
                text = ", ".join(f"[{fmt(a, 3)}, {fmt(b, 3)}]" for a, b in arcs) or "none"
                print(f"  {side}: {text}")
        print("branches:")
        rows = [
            [
                b["branch"],
                "  ".join(fmt(v, 4) for v in b["q"]),
                "yes" if b["within_limits"] else f"no: {b['message']}",
                f"{b['fk_error_m']:.1e}",
            ]
            for b in record["branches"]
        ]
        print(
            table(["branch", "q (" + ", ".join(units) + ")", "within limits", "FK error m"], rows)
        )


def _run_numeric(robot: nutarm.Robot, target: np.ndarray, pitch, args) -> int:
    if pitch is not None:
        raise nutarm.NutarmError("--pitch needs the closed form (a nut-arm-shaped chain)")
    result = robot.ik(target, task="position", all_solutions=args.all)
    q = q_in_user_units(robot, result.q, args.rad)
    record = {
        "method": "levenberg-marquardt",
        "target_m": target,
        "converged": result.converged,
        "reason": result.reason,
        "q": q,
        "units": joint_units(robot, args.rad),
        "position_error_m": result.position_error,
        "solutions": [q_in_user_units(robot, s, args.rad) for s in result.solutions],
    }
    if args.json:
        print_json(record)
        return 0 if result.converged else 1
    print(f"q (Levenberg–Marquardt): {result.reason}")
    units = record["units"]
    print(
        table(
            ["joint", "value", "unit"],
            [[n, fmt(v), u] for n, v, u in zip(robot.joint_names, q, units, strict=True)],
        )
    )
    if args.all:
        print(f"{result.solutions_summary}:")
        for s in record["solutions"]:
            print("  " + "  ".join(fmt(v, 4) for v in s))
    return 0 if result.converged else 1
