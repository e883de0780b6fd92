"""``nutarm ik X Y Z [--pitch DEG | --rpy R P Y]``, ``nutarm ik --pose FILE``: joint
values that put the tool at a point, or at a full pose.

Nut-arm-shaped chains get the exact closed form (every branch, with its limit status); any
other chain (``--model``), or ``--numeric``, gets Levenberg–Marquardt. Exit status 1 when
the target cannot be reached within the joint limits.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

import nutarm
from nutarm.cli.common import (
    UsageError,
    add_command,
    add_model_option,
    add_output_options,
    fmt,
    joint_units,
    load_robot,
    print_json,
    q_in_user_units,
    table,
)
from nutarm.cli.pose import read_pose_file, rpy_matrix

ORIENTATION_TOLERANCE = 1e-9
"""rad: a pose reached closer than this is reached, as the numeric solver's default."""

USAGE = """nutarm ik X Y Z [--pitch DEG | --rpy ROLL PITCH YAW] [options]
       nutarm ik --pose FILE [options]"""


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub, "ik", usage=USAGE, help="inverse kinematics: joint values for a tool point or pose"
    )
    p.add_argument("xyz", nargs="*", type=float, metavar="X Y Z", help="tool point x y z in m")
    target = p.add_mutually_exclusive_group()
    target.add_argument(
        "--pitch",
        type=float,
        metavar="DEG",
        help="tool pitch: the tool axis' elevation in the vertical plane through the target "
        "(q1 + q3 of the front branch), deg (rad with --rad); default: the middle of the widest "
        "allowed range",
    )
    target.add_argument(
        "--rpy",
        nargs=3,
        type=float,
        metavar=("ROLL", "PITCH", "YAW"),
        help="the tool orientation too, deg (rad with --rad): R = Rz(yaw) Ry(pitch) Rx(roll) as in "
        "URDF (default: position and tool axis only)",
    )
    target.add_argument(
        "--pose",
        metavar="FILE",
        help="the whole target base_T_tool from a file: 4 rows of 4 numbers, or JSON "
        "(a 4×4 list, or the output of `nutarm fk --json`)",
    )
    p.add_argument("--all", action="store_true", help="print every branch with its limit status")
    p.add_argument(
        "--numeric", action="store_true", help="use Levenberg–Marquardt even for the nut arm"
    )
    p.add_argument("--rad", action="store_true", help="angles in radians (default: degrees)")
    add_output_options(p)
    add_model_option(p)
    p.set_defaults(run=run)


def target_of(args: argparse.Namespace) -> np.ndarray:
    """The target as the solvers take it: a point (3,) or a pose (4, 4)."""
    if args.pose is not None:
        if args.xyz:
            raise UsageError("give X Y Z or --pose FILE, not both")
        return read_pose_file(args.pose)
    if len(args.xyz) != 3:
        raise UsageError(f"the target point needs 3 numbers X Y Z (m), got {len(args.xyz)}")
    point = np.array(args.xyz, dtype=float)
    if args.rpy is None:
        return point
    pose = np.eye(4)
    pose[:3, :3] = rpy_matrix(*(_angle_in(a, args.rad) for a in args.rpy))
    pose[:3, 3] = point
    return pose


def _closed_form_shaped(robot: nutarm.Robot) -> bool:
    try:
        robot.ik_closed_form(robot.home[:3, 3])
    except nutarm.ModelError:
        return False
    return True


def run(args: argparse.Namespace) -> int:
    robot = load_robot(args)
    target = target_of(args)
    pitch = None if args.pitch is None else _angle_in(args.pitch, args.rad)
    if args.numeric or not _closed_form_shaped(robot):
        return _run_numeric(robot, target, pitch, args)
    result = robot.ik_closed_form(target, pitch=pitch)
    branches = [_branch_record(robot, b, target, args.rad) for b in result.branches]
    units = {"q": joint_units(robot, args.rad), "target": "m", "angles": _unit(args.rad)}
    record = {
        "method": "closed form",
        "task": result.task,
        "target": target,
        "reachable": result.reachable,
        "reason": result.reason,
        "yaw_free": result.yaw_free,
        "q": None if result.q is None else q_in_user_units(robot, result.q, args.rad),
        "units": units,
        "branches": branches,
    }
    if result.task == "pose":
        record["orientation_error"] = _angle_out(result.orientation_error, args.rad)
    picked = _picked_branch(result)
    if picked is not None and result.task != "pose":
        record["pitch"] = _angle_out(_front_pitch(picked), args.rad)
        record["pitch_given"] = pitch is not None
    if result.pitch_intervals is not None:
        record["pitch_intervals"] = {
            side: [[_angle_out(a, args.rad), _angle_out(b, args.rad)] for a, b in arcs]
            for side, arcs in result.pitch_intervals.items()
        }
    if args.json:
        print_json(record)
        return 0 if result.reachable else 1
    _print_closed_form(robot, record, picked, args)
    return 0 if result.reachable else 1


def _unit(rad: bool) -> str:
    return "rad" if rad else "deg"


def _angle_in(a: float, rad: bool) -> float:
    return a if rad else math.radians(a)


def _angle_out(a: float, rad: bool) -> float:
    return a if rad else math.degrees(a)


def _picked_branch(result):
    """The branch whose q is the result's (None when unreachable)."""
    if result.q is None:
        return None
    return next((b for b in result.branches if np.array_equal(b.q, result.q)), None)


def _front_pitch(branch) -> float:
    """The tool pitch as the solver takes it: the front branch's q1 + q3; the back branch
    reaches the same tool axis with the mirrored pitch π − (q1 + q3)."""
    s = branch.q[1] + branch.q[3]
    pitch = s if branch.branch == "front" else math.pi - s
    return math.remainder(pitch, 2 * math.pi)


def _branch_record(robot: nutarm.Robot, b, target: np.ndarray, rad: bool) -> dict:
    reached = robot.fk(b.q, limits="ignore")[:3, 3]
    point = target[:3, 3] if target.shape == (4, 4) else target
    return {
        "branch": b.branch,
        "q": q_in_user_units(robot, b.q, rad),
        "within_limits": b.within_limits,
        "blocked_by": b.blocked_by,
        "blocked": None if b.within_limits else _blocked_text(robot, b, rad),
        "fk_error_m": float(np.linalg.norm(reached - point)),
    }


def _blocked_text(robot: nutarm.Robot, b, rad: bool) -> str:
    """'shoulder_pitch would need 141.046 deg, its limits are [-89, 90] deg', in the
    user's units."""
    if b.blocked_by not in robot.joint_names:
        return b.message or "outside the joint limits"
    i = robot.joint_names.index(b.blocked_by)
    value = q_in_user_units(robot, b.q, rad)[i]
    lo, hi = (q_in_user_units(robot, robot.limits[:, k], rad)[i] for k in (0, 1))
    unit = joint_units(robot, rad)[i]
    return f"{b.blocked_by} would need {value:.6g} {unit}, its limits are [{lo:g}, {hi:g}] {unit}"


def _print_closed_form(robot: nutarm.Robot, record: dict, picked, args) -> None:
    units = record["units"]["q"]
    angle = _unit(args.rad)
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
        if "orientation_error" in record:
            error = record["orientation_error"]
            exact = _angle_in(error, args.rad) <= ORIENTATION_TOLERANCE
            note = (
                ""
                if exact
                else (
                    " (a 4-joint arm reaches every position but not every orientation: this is "
                    "the nearest)"
                )
            )
            print(f"orientation error {error:.3g} {angle}{note}")
        if "pitch" in record and not record["pitch_given"]:
            arcs = record["pitch_intervals"][picked.branch]
            where = ", ".join(f"[{a:.6g}, {b:.6g}]" for a, b in arcs)
            print(
                f"tool pitch {record['pitch']:.6g} {angle}: --pitch was not given, so the "
                f"middle of the widest allowed range ({picked.branch} branch: {where} {angle})"
            )
        if record["yaw_free"]:
            print(
                "note: the target is on the base axis, so every base yaw reaches it; "
                f"this solution has {robot.joint_names[0]} = {fmt(q[0])} {units[0]}"
            )
    if args.all:
        if "pitch_intervals" in record:
            print(f"allowed tool pitch ({angle}), per branch:")
            for side, arcs in record["pitch_intervals"].items():
                text = ", ".join(f"[{fmt(a, 3)}, {fmt(b, 3)}]" for a, b in arcs) or "none"
                print(f"  {side}: {text}")
        print("branches:")
        rows = [
            [
                b["branch"],
                "  ".join(fmt(v, 4) for v in b["q"]),
                f"{b['fk_error_m']:.1e}",
                "yes" if b["within_limits"] else f"no: {b['blocked_by']}",
            ]
            for b in record["branches"]
        ]
        print(
            table(["branch", "q (" + ", ".join(units) + ")", "FK error m", "within limits"], rows)
        )
        for b in record["branches"]:
            if not b["within_limits"]:
                print(f"  {b['branch']}: {b['blocked']}")


def _run_numeric(robot: nutarm.Robot, target: np.ndarray, pitch, args) -> int:
    if pitch is not None:
        raise UsageError("--pitch needs the closed form (a nut-arm-shaped chain); give --rpy")
    task = "pose" if target.shape == (4, 4) else "position"
    result = robot.ik(target, task=task, all_solutions=args.all)
    q = q_in_user_units(robot, result.q, args.rad)
    record = {
        "method": "levenberg-marquardt",
        "task": task,
        "target": target,
        "converged": result.converged,
        "reason": result.reason,
        "q": q,
        "units": {"q": joint_units(robot, args.rad), "target": "m", "angles": _unit(args.rad)},
        "position_error_m": result.position_error,
        "solutions": [q_in_user_units(robot, s, args.rad) for s in result.solutions],
    }
    if task == "pose":
        record["orientation_error"] = _angle_out(result.orientation_error, args.rad)
    if args.json:
        print_json(record)
        return 0 if result.converged else 1
    print(f"q (Levenberg–Marquardt): {result.reason}")
    units = record["units"]["q"]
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
