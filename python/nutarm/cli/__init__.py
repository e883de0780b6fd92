"""The ``nutarm`` command line: one module per subcommand, each with ``register``.

Angles are in degrees unless ``--rad`` is given; prismatic joints are always in metres.
Exit status: 0 done, 1 a negative answer (unreachable target, models that disagree),
2 a usage error or bad input (the message says which).
"""

from __future__ import annotations

import argparse
import importlib.metadata
import os
import sys
import warnings

from nutarm import NutarmError
from nutarm.cli import (
    check,
    collide,
    design,
    fk,
    ik,
    jacobian,
    plan,
    report,
    scene,
    size,
    statics,
    task,
    view,
)
from nutarm.cli import help as help_formats
from nutarm.cli.common import Parser, UsageError

COMMANDS = [
    fk,
    jacobian,
    statics,
    ik,
    report,
    check,
    collide,
    scene,
    task,
    plan,
    size,
    design,
    view,
    help_formats,
]

SIGPIPE_STATUS = 128 + 13
"""What a shell reports for a tool stopped by SIGPIPE (`... | head`)."""


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="nutarm",
        description="Kinematics and statics of serial arms (URDF or TOML models); the seed's "
        "RRPR nut arm is built in.",
    )
    parser.add_argument(
        "--version", action="version", version=f"nutarm {importlib.metadata.version('nutarm')}"
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        command.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _one_line_warning(args.command)
            code = int(args.run(args) or 0)
        sys.stdout.flush()
        return code
    except BrokenPipeError:
        # The reader stopped reading: end quietly, and keep Python from complaining
        # again when it flushes stdout at exit.
        _silence_stdout()
        return SIGPIPE_STATUS
    except UsageError as e:
        # As argparse reports its own errors: the usage line, then the message.
        args.parser.print_usage(sys.stderr)
        print(f"{args.parser.prog}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"nutarm {args.command}: error: {_os_error(e)}", file=sys.stderr)
        return 2
    except NutarmError as e:
        print(f"nutarm {args.command}: error: {e}", file=sys.stderr)
        return 2


def _os_error(e: OSError) -> str:
    """'PATH: No such file or directory', naming the file whenever Python knows it."""
    if e.filename is not None and e.strerror:
        return f"{e.filename}: {e.strerror}"
    return str(e)


def _one_line_warning(command: str):
    def show(message, category, filename, lineno, file=None, line=None) -> None:
        print(f"nutarm {command}: warning: {message}", file=sys.stderr)

    return show


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass  # not a real file (a test's capture): nothing left to flush
