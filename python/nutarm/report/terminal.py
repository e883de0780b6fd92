"""The short summary `nutarm report` prints: the arm, the verdict on the seed's numbers,
a few headline values, and where the full report was written."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nutarm import Robot
from nutarm.builtin import nut_arm_dh
from nutarm.report.document import Section
from nutarm.report.forensics import AGREES, REPRODUCED, UNEXPLAINED, seed_vs_nutarm
from nutarm.report.sections import configurations, q_text, vec


def terminal_summary(
    robot: Robot, is_nut_arm: bool, sections: list[Section], out: Path, chosen=None
) -> str:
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
    dh_robot = nut_arm_dh() if is_nut_arm else None
    for name, q in configurations(robot, is_nut_arm, chosen).items():
        pose = robot.fk(q, limits="ignore")
        lines.append(f"{name} {q_text(robot, q)}: tool at {vec(pose[:3, 3])} m")
        if dh_robot is not None:
            diff = np.abs(pose - dh_robot.fk(q, limits="ignore")).max()
            lines.append(f"  max |PoE − DH| = {diff:.1e}")
        if robot.masses:
            tau = robot.gravity_torques(q, limits="ignore")
            lines.append(f"  gravity torques {vec(tau, 3)} (N·m; N for prismatic joints)")
    lines.append(f"sections: {', '.join(s.title for s in sections)}")
    lines.append(f"report: {Path(out) / 'report.html'} (self-contained), {Path(out) / 'report.md'}")
    return "\n".join(lines) + "\n"
