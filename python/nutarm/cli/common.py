"""What every subcommand shares: the model option, joint values in the user's units,
and output as aligned tables or JSON."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Sequence

import numpy as np

import nutarm
from nutarm import Robot


def add_model_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--model",
        metavar="FILE",
        help="the arm to use (default: the built-in nut arm)",
    )


def add_q_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("q", nargs="+", type=float, metavar="Q", help="joint values, base first")
    p.add_argument(
        "--rad", action="store_true", help="revolute joints in radians (default: degrees)"
    )
    p.add_argument(
        "--limits",
        choices=["raise", "warn", "ignore"],
        default="warn",
        help="what q outside the joint limits does (default: warn)",
    )
    add_output_options(p)


def add_output_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print JSON instead of tables")


def load_robot(args: argparse.Namespace) -> Robot:
    """The arm named by ``--model``, else the built-in nut arm."""
    if getattr(args, "model", None):
        from nutarm.models import load

        return load(args.model)
    return nutarm.nut_arm()


def q_in_si(robot: Robot, values: Sequence[float], rad: bool) -> np.ndarray:
    """Joint values from the command line in rad and m (degrees → rad for rotations)."""
    q = np.array(values, dtype=float)
    if len(q) != robot.dof:
        raise nutarm.ShapeError(f"q has {len(q)} values, the arm has {robot.dof} joints")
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
