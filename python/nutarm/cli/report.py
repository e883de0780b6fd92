"""``nutarm report``: the seed's analysis on the arm, printed."""

from __future__ import annotations

import argparse

from nutarm.cli.common import add_model_option, load_robot
from nutarm.report import terminal_report


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="the seed's analysis redone on the arm")
    add_model_option(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    robot = load_robot(args)
    print(terminal_report(robot, is_nut_arm=args.model is None), end="")
    return 0
