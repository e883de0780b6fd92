"""``nutarm report``: the arm's analysis — model, kinematics, IK, statics, workspace —
written as report.html (self-contained) and report.md with PNG figures, plus a short
summary here. For the built-in nut arm the seed's printed numbers are checked after it."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from nutarm.cli.common import (
    UsageError,
    add_command,
    add_limits_option,
    add_model_option,
    check_limits,
    load_robot,
    q_in_si,
)
from nutarm.cli.statics import FRAME_HELP


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub, "report", help="the arm's analysis (and, for the nut arm, the seed's numbers checked)"
    )
    add_model_option(p)
    p.add_argument(
        "--out",
        metavar="DIR",
        type=Path,
        default=Path("nutarm-report"),
        help="where report.html, report.md and the figures go (default: ./nutarm-report)",
    )
    p.add_argument(
        "--q",
        nargs="+",
        type=float,
        metavar="Q",
        help="the pose for statics and velocities (degrees unless --rad, sliders in m); "
        "default: the seed's for the nut arm, else revolute joints at 30°",
    )
    p.add_argument(
        "--rad", action="store_true", help="--q's revolute joints in radians (default: degrees)"
    )
    p.add_argument(
        "--wrench",
        nargs=6,
        type=float,
        metavar=("MX", "MY", "MZ", "FX", "FY", "FZ"),
        help="the tool wrench for statics (N·m, N); default: the nut task for the nut arm, "
        "else 10 N down",
    )
    p.add_argument("--frame", choices=["space", "body", "world"], default="world", help=FRAME_HELP)
    add_limits_option(p)
    p.add_argument(
        "--quick", action="store_true", help="coarse sweeps, for CI (seconds instead of a minute)"
    )
    p.set_defaults(run=run)


def model_name(args: argparse.Namespace) -> str | None:
    """'ur5_robot.urdf (base_link → tool0)': the file and the chain the user chose."""
    if args.model is None:
        return None
    chain = {
        (True, True): f" ({args.base} → {args.tip})",
        (True, False): f" (from {args.base})",
        (False, True): f" (tool link {args.tip})",
        (False, False): "",
    }[(args.base is not None, args.tip is not None)]
    return Path(args.model).name + chain


def run(args: argparse.Namespace) -> int:
    try:
        from nutarm.report.build import build_report  # matplotlib only when reporting
    except ImportError as e:
        print(
            f"nutarm report: needs matplotlib ({e}); pip install 'nutarm[report]'", file=sys.stderr
        )
        return 2

    robot = load_robot(args)
    q = None
    if args.q is not None:
        q = q_in_si(robot, args.q, args.rad)
        check_limits(robot, q, args)
    elif args.rad:
        raise UsageError("--rad says how to read --q; give --q too")
    report = build_report(
        robot,
        args.out,
        is_nut_arm=args.model is None,
        quick=args.quick,
        name=model_name(args),
        q=q,
        wrench=None if args.wrench is None else np.array(args.wrench),
        frame=args.frame,
    )
    print(report.summary, end="")
    return 0
