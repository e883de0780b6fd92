"""Builds the whole report: sections, figures, report.md (PNGs beside it), report.html
(self-contained) and a short summary for the terminal."""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from nutarm import Robot
from nutarm.report import sections
from nutarm.report.document import Section, to_html, to_markdown
from nutarm.report.terminal import terminal_summary

NUT_ARM_TITLE = "nutarm report: the nut arm, analysed, and the seed's numbers checked"

STEPS = [
    ("model", sections.model_section, False),
    ("forward kinematics", sections.fk_section, False),
    ("inverse kinematics", sections.ik_section, False),
    ("velocity kinematics", sections.velocity_section, False),
    ("statics", sections.statics_section, False),
    ("workspace", sections.workspace_section, False),
    ("seed vs nutarm", sections.forensics_section, True),
]
"""(name, section builder, nut arm only): the arm's own results first, then the seed's
numbers checked against them."""


@dataclass
class Report:
    sections: list[Section]
    markdown: Path
    html: Path
    figures: list[Path]
    summary: str


def build_report(
    robot: Robot,
    out: Path,
    *,
    is_nut_arm: bool = True,
    quick: bool = False,
    log=None,
    name: str | None = None,
    q=None,
    wrench=None,
    frame: str = "world",
) -> Report:
    """Writes report.md, report.html and the PNG figures into `out`; returns what it wrote.
    `log` receives progress lines (default: stderr). `name` names the arm in the title;
    `q` (rad, m) is the pose statics and velocities are evaluated at, `wrench` (m, f) the
    tool wrench in `frame` (defaults: the seed's for the nut arm, else a default pose and
    10 N down)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()

    def progress(msg: str) -> None:
        line = f"[{time.perf_counter() - start:5.1f} s] {msg}"
        if log is None:
            print(line, file=sys.stderr, flush=True)
        else:
            log(line)

    ctx = sections.Context(
        robot,
        is_nut_arm,
        out,
        quick,
        progress,
        name=name or ("the nut arm" if is_nut_arm else "the arm"),
        q=None if q is None else np.asarray(q, dtype=float),
        wrench=None if wrench is None else np.asarray(wrench, dtype=float),
        frame=frame,
    )
    title = NUT_ARM_TITLE if is_nut_arm else f"nutarm report: {ctx.name}"
    built = []
    for k, (name, make, nut_arm_only) in enumerate(STEPS, 1):
        if nut_arm_only and not is_nut_arm:
            continue
        progress(f"{k}/{len(STEPS)} {name}")
        built.append(make(ctx))
    md = out / "report.md"
    md.write_text(to_markdown(title, built), encoding="utf-8")
    html = out / "report.html"
    html.write_text(to_html(title, built), encoding="utf-8")
    figures = sorted(out.glob("*.png"))
    progress(f"done: {md}, {html}, {len(figures)} figures")
    summary = terminal_summary(robot, is_nut_arm, built, out, ctx.q)
    return Report(built, md, html, figures, summary)
