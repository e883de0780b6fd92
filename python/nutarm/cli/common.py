"""What every subcommand shares: the parser, the model options, joint values and limits
in the user's units, and output as aligned tables or JSON."""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from collections.abc import Sequence

import numpy as np

import nutarm
from nutarm import Robot

NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-inf(inity)?$", re.IGNORECASE)
"""A negative number as a user types it: argparse alone takes '-1e308' for an option."""

LIMIT_SLACK = 1e-9
"""Joint values within this much (rad or m) of a limit count as inside, as in the core."""


class Parser(argparse.ArgumentParser):
    """argparse that reads every negative number (-1e308, -.5) as a value."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NUMBER


class UsageError(Exception):
    """A bad combination of arguments found after parsing: reported with the command's
    usage line and exit status 2, like the errors argparse finds itself."""


def add_command(sub: argparse._SubParsersAction, name: str, **kwargs) -> argparse.ArgumentParser:
    """A subcommand's parser, remembered in the namespace so that `UsageError`s can
    print its usage."""
    p = sub.add_parser(name, **kwargs)
    p.set_defaults(parser=p)
    return p


def positive_int(text: str) -> int:
    """An argparse type: an integer ≥ 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not an integer") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"{n}: must be at least 1")
    return n


def add_model_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--model",
        metavar="FILE",
        help="the arm to use: a URDF or TOML model file (default: the built-in nut arm)",
    )
    add_chain_options(p)


def add_chain_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--base", metavar="LINK", help="URDF: the chain's base link (default: the root)")
    p.add_argument(
        "--tip", metavar="LINK", help="URDF: the chain's tool link (default: the only leaf)"
    )


def add_q_options(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "q",
        nargs="+",
        type=float,
        metavar="Q",
        help="joint values, base first: deg (rad with --rad), m for the slider (prismatic joints)",
    )
    p.add_argument(
        "--rad", action="store_true", help="revolute joints in radians (default: degrees)"
    )
    add_limits_option(p)
    add_output_options(p)


def add_limits_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--limits",
        choices=["raise", "warn", "ignore"],
        default="warn",
        help="what q outside the joint limits does: an error, a warning (default) or nothing",
    )


def add_output_options(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--json", action="store_true", help="print JSON instead of tables (with a units key)"
    )


def load_model(path: str, base: str | None, tip: str | None) -> Robot:
    """A model file, with errors that speak of the command line's flags."""
    from nutarm.models import load

    if not path.strip():
        raise UsageError("--model needs a file name, not an empty string")
    try:
        return load(path, base=base, tip=tip)
    except nutarm.ParseError as e:
        # The reader names the Python keywords; here the user typed flags.
        message = str(e).replace("with tip=", "with --tip LINK")
        if message == str(e):
            raise
        raise nutarm.ParseError(message) from None


def load_robot(args: argparse.Namespace) -> Robot:
    """The arm named by ``--model`` (and ``--base``, ``--tip``), else the built-in nut arm."""
    if args.model is not None:
        return load_model(args.model, args.base, args.tip)
    if args.base is not None or args.tip is not None:
        raise UsageError("--base and --tip choose a chain of a URDF --model")
    return nutarm.nut_arm()


def q_in_si(robot: Robot, values: Sequence[float], rad: bool) -> np.ndarray:
    """Joint values from the command line in rad and m (degrees → rad for rotations)."""
    q = np.array(values, dtype=float)
    if len(q) != robot.dof:
        raise UsageError(f"q has {len(q)} values, the arm has {robot.dof} joints")
    if not rad:
        for i, kind in enumerate(robot.joint_types):
            if kind != "prismatic":
                q[i] = math.radians(q[i])
    return q


def q_in_user_units(robot: Robot, q: np.ndarray, rad: bool) -> list[float]:
    out = []
    for value, kind in zip(q, robot.joint_types, strict=True):
        out.append(float(value) if rad or kind == "prismatic" else math.degrees(value))
    return out


def joint_units(robot: Robot, rad: bool) -> list[str]:
    return ["m" if k == "prismatic" else ("rad" if rad else "deg") for k in robot.joint_types]


def effort_units(robot: Robot) -> list[str]:
    return ["N" if k == "prismatic" else "N·m" for k in robot.joint_types]


def limit_violations(robot: Robot, q: np.ndarray, rad: bool) -> list[str]:
    """One sentence per joint of q (rad, m) outside its limits, in the user's units."""
    out = []
    user = q_in_user_units(robot, q, rad)
    lows = q_in_user_units(robot, robot.limits[:, 0], rad)
    highs = q_in_user_units(robot, robot.limits[:, 1], rad)
    units = joint_units(robot, rad)
    for i, (value, (lo, hi)) in enumerate(zip(q, robot.limits, strict=True)):
        if lo - LIMIT_SLACK <= value <= hi + LIMIT_SLACK:
            continue
        u = units[i]
        out.append(
            f"joint {i} '{robot.joint_names[i]}' = {user[i]:g} {u} is outside its limits "
            f"[{lows[i]:g}, {highs[i]:g}] {u}"
        )
    return out


def robot_at_q(args: argparse.Namespace) -> tuple[Robot, np.ndarray]:
    """The robot of ``--model`` and q (rad, m) of the command line, ``--limits`` applied:
    what every command that evaluates one configuration starts with."""
    robot = load_robot(args)
    q = q_in_si(robot, args.q, args.rad)
    check_limits(robot, q, args)
    return robot, q


def check_limits(robot: Robot, q: np.ndarray, args: argparse.Namespace) -> None:
    """Applies ``--limits`` to q (rad, m): raise, one warning line per joint, or nothing.
    The core is then called with limits="ignore"."""
    if args.limits == "ignore":
        return
    problems = limit_violations(robot, q, args.rad)
    if problems and args.limits == "raise":
        raise nutarm.JointLimitError("; ".join(problems))
    for p in problems:
        print(
            f"nutarm {args.command}: warning: {p} (--limits raise makes this an error, "
            "--limits ignore silences it)",
            file=sys.stderr,
        )


def fmt(x: float, digits: int = 6) -> str:
    """A number for a table: fixed digits, and no "-0"."""
    s = f"{x:.{digits}f}"
    return s[1:] if s.startswith("-") and float(s) == 0 else s


def matrix(m: np.ndarray, digits: int = 6, indent: str = "  ") -> str:
    cells = [[fmt(v, digits) for v in row] for row in np.atleast_2d(m)]
    width = max(len(c) for row in cells for c in row)
    return "\n".join(indent + "  ".join(c.rjust(width) for c in row) for row in cells)


def table(headers: Sequence[str], rows: Sequence[Sequence[object]], indent: str = "  ") -> str:
    cells = [[str(h) for h in headers]] + [[str(c) for c in r] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(headers))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(indent + line.rstrip() for line in lines)


def print_json(obj: object) -> None:
    print(json.dumps(obj, indent=2, default=_json_default))


def _json_default(o: object) -> object:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(f"cannot write {type(o).__name__} as JSON")
