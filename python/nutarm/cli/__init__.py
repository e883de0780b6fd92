"""The ``nutarm`` command line: one module per subcommand, each with ``register``.

Angles are in degrees unless ``--rad`` is given; prismatic joints are always in metres.
"""

from __future__ import annotations

import argparse
import sys

from nutarm import NutarmError
from nutarm.cli import check, collide, fk, ik, jacobian, report, scene, statics, task

COMMANDS = [fk, jacobian, statics, ik, report, check, collide, scene, task]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="nutarm",
        description="Kinematics and statics of serial arms; the seed's RRPR nut arm is built in.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        command.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except (NutarmError, OSError) as e:
        print(f"nutarm {args.command}: error: {e}", file=sys.stderr)
        return 2
