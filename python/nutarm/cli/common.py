"""What every subcommand shares: the parser, the model options, joint values and limits
in the user's units, and output as aligned tables or JSON."""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from collections.abc import Sequence

import numpy as np

import nutarm
from nutarm import Robot

NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-inf(inity)?$", re.IGNORECASE)
"""A negative number as a user types it: argparse alone takes '-1e308' for an option."""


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
    p.add_argument(
        "--base",
        nargs="+",
        metavar="LINK | X Y Z YAW",
        help="URDF: the chain's base link (default: the root); or four numbers: where the "
        "arm is mounted in the scene, x y z in m and yaw in degrees (default: the scene's "
        "[base], else the origin)",
    )
    p.add_argument(
        "--tip", metavar="LINK", help="URDF: the chain's tool link (default: the only leaf)"
    )
    p.add_argument(
        "--package-dir",
        dest="package_dirs",
        action="append",
        type=package_dir,
        metavar="NAME=DIR",
        help="URDF: the folder of package NAME, for package://NAME/... meshes (repeatable)",
    )
    p.add_argument(
        "--srdf", metavar="FILE", help="URDF: an SRDF file whose <disable_collisions> pairs apply"
    )


def package_dir(text: str) -> tuple[str, str]:
    """An argparse type: NAME=DIR."""
    name, eq, folder = text.partition("=")
    if not eq or not name or not folder:
        raise argparse.ArgumentTypeError(f"'{text}': give NAME=DIR, e.g. panda_description=./panda")
    return name, folder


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


FLAG_WORDS = (
    (re.compile(r"with tip="), "with --tip LINK"),
    (
        re.compile(
            r"is not in package_dirs \(give from_urdf\(\.\.\., package_dirs=\{'([^']*)'.*\)\)"
        ),
        r"was not given: add --package-dir \1=DIR (the folder holding the package)",
    ),
)
"""The reader's Python words, and the command line's flags that set them."""


def load_model(
    path: str,
    base: str | None,
    tip: str | None,
    package_dirs: Sequence[tuple[str, str]] | None = None,
    srdf: str | None = None,
    geometry: bool = False,
) -> Robot:
    """A model file, with errors that speak of the command line's flags. With
    ``geometry`` (a command that checks collisions), a URDF whose ``<collision>``
    elements cannot be read is an error saying why, not a robot without geometry."""
    from nutarm.models import load

    if not path.strip():
        raise UsageError("--model needs a file name, not an empty string")
    dirs = dict(package_dirs or [])
    try:
        robot = load(path, base=base, tip=tip, package_dirs=dirs or None, srdf=srdf)
        if geometry and not dirs and srdf is None and not robot.collision_shapes:
            _why_no_geometry(path, base, tip)
        return robot
    except nutarm.ParseError as e:
        # The reader names the Python keywords; here the user typed flags.
        message = str(e)
        for word, flag in FLAG_WORDS:
            message = word.sub(flag, message)
        if message == str(e):
            raise
        raise nutarm.ParseError(message) from None


def base_link(args: argparse.Namespace) -> str | None:
    """The URDF base link of ``--base LINK`` (None for ``--base X Y Z YAW``, a pose)."""
    return args.base[0] if args.base is not None and len(args.base) == 1 else None


def base_pose(args: argparse.Namespace) -> np.ndarray | None:
    """world_T_base of ``--base X Y Z YAW`` (m, degrees), or None without four values."""
    values = getattr(args, "base", None)
    if values is None or len(values) == 1:
        return None
    if len(values) != 4:
        raise UsageError(
            f"--base takes a URDF link or four numbers X Y Z YAW, not {len(values)} values"
        )
    try:
        x, y, z, yaw = (float(v) for v in values)
    except ValueError:
        raise UsageError(f"--base {' '.join(values)}: X Y Z YAW must be numbers") from None
    if not all(math.isfinite(v) for v in (x, y, z, yaw)):
        raise UsageError(f"--base {' '.join(values)}: X Y Z YAW must be finite")
    c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    return np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1.0]])


def _why_no_geometry(path: str, base: str | None, tip: str | None) -> None:
    """Raises the reader's error for a URDF with <collision> elements that loaded
    without geometry (the lenient read keeps such a robot for kinematics)."""
    from nutarm.models import load

    with open(path, "rb") as f:
        if b"<collision" not in f.read():
            return
    # A package name no URDF uses makes the read strict without resolving anything:
    # the error is the first mesh that cannot be found, and why.
    load(path, base=base, tip=tip, package_dirs={"": os.path.dirname(path) or "."})


def load_robot(args: argparse.Namespace, geometry: bool = False) -> Robot:
    """The arm named by ``--model`` (and ``--base``, ``--tip``, ``--package-dir``,
    ``--srdf``), else the built-in nut arm. ``geometry``: the command checks collisions."""
    urdf_only = (base_link(args), args.tip, args.package_dirs, args.srdf)
    if args.model is not None:
        return load_model(args.model, *urdf_only, geometry=geometry)
    if any(v is not None for v in urdf_only):
        raise UsageError(
            "--base LINK and --tip choose a chain of a URDF --model, --package-dir and --srdf "
            "its meshes"
        )
    return nutarm.nut_arm()


def q_in_si(robot: Robot, values: Sequence[float], rad: bool, what: str = "q") -> np.ndarray:
    """Joint values from the command line in rad and m (degrees → rad for rotations);
    `what` names them in errors as the user gave them (``--to``)."""
    q = np.array(values, dtype=float)
    if len(q) != robot.dof:
        raise UsageError(f"{what} has {len(q)} values, the arm has {robot.dof} joints")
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
    for i in robot.outside_limits(q):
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
