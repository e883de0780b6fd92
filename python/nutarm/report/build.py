"""Builds the whole report: sections, figures, report.md (PNGs beside it), report.html
(self-contained) and a short summary for the terminal."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path

from nutarm import Robot
from nutarm.report import sections
from nutarm.report.document import Section, to_html, to_markdown
from nutarm.report.terminal import terminal_summary

TITLE = "nutarm report: the seed's nut arm analysis, redone and checked"

STEPS = [
    ("seed vs nutarm", sections.forensics_section, True),
    ("model", sections.model_section, False),
    ("forward kinematics", sections.fk_section, False),
    ("inverse kinematics", sections.ik_section, False),
    ("velocity kinematics", sections.velocity_section, False),
    ("statics", sections.statics_section, False),
    ("workspace", sections.workspace_section, False),
]
"""(name, section builder, nut arm only)."""


@dataclass
class Report:
    sections: list[Section]
    markdown: Path
    html: Path
    figures: list[Path]
    summary: str


def build_report(
    robot: Robot, out: Path, *, is_nut_arm: bool = True, quick: bool = False, log=None
) -> Report:
    """Writes report.md, report.html and the PNG figures into `out`; returns what it wrote.
    `log` receives progress lines (default: stderr)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()

    def progress(msg: str) -> None:
        line = f"[{time.perf_counter() - start:5.1f} s] {msg}"
        if log is None:
            print(line, file=sys.stderr, flush=True)
        else:
            log(line)

    ctx = sections.Context(robot, is_nut_arm, out, quick, progress)
    built = []
    for k, (name, make, nut_arm_only) in enumerate(STEPS, 1):
        if nut_arm_only and not is_nut_arm:
            continue
        progress(f"{k}/{len(STEPS)} {name}")
        built.append(make(ctx))
    md = out / "report.md"
    md.write_text(to_markdown(TITLE, built), encoding="utf-8")
    html = out / "report.html"
    html.write_text(to_html(TITLE, built), encoding="utf-8")
    figures = sorted(out.glob("*.png"))
    progress(f"done: {md}, {html}, {len(figures)} figures")
    return Report(built, md, html, figures, terminal_summary(robot, is_nut_arm, built, out))
