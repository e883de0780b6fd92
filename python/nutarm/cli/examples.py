"""``nutarm examples DIR``: copies the shipped example scenes, design sweeps, drive
catalogues and models (``nutarm.examples``) into DIR, to run the other commands on."""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

import nutarm
from nutarm.cli.common import UsageError, add_command

FOLDERS = ("scenes", "designs", "catalogues", "models")
SKIPPED = shutil.ignore_patterns("bad", "generate.py", "__pycache__")
"""The readers' bad-input fixtures and the scene generator are for the tests."""


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub, "examples", help="copy the shipped example scenes, sweeps, catalogues and models"
    )
    p.add_argument("dir", metavar="DIR", help="the folder to copy them into (made if missing)")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    out = Path(args.dir)
    taken = [f for f in FOLDERS if (out / f).exists()]
    if taken:
        raise UsageError(f"{out}: already holds {', '.join(taken)}; give a new or empty folder")
    for folder in FOLDERS:
        shutil.copytree(nutarm.examples / folder, out / folder, ignore=SKIPPED)
    files = sum(1 for _ in out.rglob("*") if _.is_file())
    print(f"copied {files} files to {out}: {', '.join(FOLDERS)}")
    print(f"  try: nutarm task {out / 'scenes' / 'flange.toml'}")
    return 0
