"""``nutarm report``: the seed's analysis redone on the arm, written as report.html
(self-contained) and report.md with PNG figures, plus a short summary here."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from nutarm.cli.common import add_model_option, load_robot


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="the seed's analysis redone on the arm, as HTML and Markdown")
    add_model_option(p)
    p.add_argument(
        "--out",
        metavar="DIR",
        type=Path,
        default=Path("nutarm-report"),
        help="where report.html, report.md and the figures go (default: ./nutarm-report)",
    )
    p.add_argument(
        "--quick", action="store_true", help="coarse sweeps, for CI (seconds instead of a minute)"
    )
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    try:
        from nutarm.report.build import build_report  # matplotlib only when reporting
    except ImportError as e:
        print(
            f"nutarm report: needs matplotlib ({e}); pip install 'nutarm[report]'", file=sys.stderr
        )
        return 2

    robot = load_robot(args)
    report = build_report(robot, args.out, is_nut_arm=args.model is None, quick=args.quick)
    print(report.summary, end="")
    return 0
