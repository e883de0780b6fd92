"""``nutarm help FORMAT``: a file format's keys, their types, units and defaults (the
text of the manual's format page, docs/formats/FORMAT.md)."""

from __future__ import annotations

import argparse

from nutarm import formats
from nutarm.cli.common import add_command


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub, "help", help="a file format's keys, types, units and defaults (model, scene, ...)"
    )
    p.add_argument(
        "format", choices=formats.FORMATS, metavar="FORMAT", help=", ".join(formats.FORMATS)
    )
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    print(formats.text(args.format), end="")
    return 0
