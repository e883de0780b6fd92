"""The short summary `nutarm report` prints: the arm, the verdict on the seed's numbers,
a few headline values, and where the full report was written."""

from __future__ import annotations

from pathlib import Path

from nutarm import Robot
from nutarm.report.document import Section
from nutarm.report.forensics import AGREES, REPRODUCED, UNEXPLAINED, seed_vs_nutarm
from nutarm.report.sections import configurations, q_text, vec


def terminal_summary(robot: Robot, is_nut_arm: bool, sections: list[Section], out: Path) -> str:
    lines = [f"{robot!r}"]
    if is_nut_arm:
        rows = seed_vs_nutarm()
        count = {s: sum(r.status == s for r in rows) for s in (AGREES, REPRODUCED, UNEXPLAINED)}
        lines.append(
            f"seed vs nutarm: {len(rows)} printed quantities — {count[AGREES]} agree, "
            f"{count[REPRODUCED]} reproduced by the seed's error re-run, "
            f"{count[UNEXPLAINED]} unexplained:"
        )
        lines += [f"  unexplained: {r.item}" for r in rows if r.status == UNEXPLAINED]
    for name, q in configurations(robot, is_nut_arm).items():
        p = robot.fk(q, limits="ignore")[:3, 3]
        line = f"  tool at {name} {q_text(robot, q)}: {vec(p)} m"
        if robot.masses:
            line += f"; gravity τ {vec(robot.gravity_torques(q, limits='ignore'), 3)}"
        lines.append(line)
    lines.append(f"sections: {', '.join(s.title for s in sections)}")
    lines.append(f"report: {Path(out) / 'report.html'} (self-contained), {Path(out) / 'report.md'}")
    return "\n".join(lines) + "\n"
