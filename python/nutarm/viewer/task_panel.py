"""Pick a nut: its task wrench joins the efforts, the core's task check runs, the arm takes
the chosen posture and every candidate is listed with its verdict (any can be shown)."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

import nutarm

NONE = "none"


def candidate_table(result, limited: bool = True) -> str:
    """The candidates in the core's rank order, as a Markdown table. A candidate that
    collides shows no clearance (the check's clearance leaves out the seated socket, so
    a number would contradict "hits"); without effort limits (`limited` False) there is
    no margin ratio to show."""
    rows = [
        f"**{result.nut}: {'feasible' if result.feasible else 'not feasible'}**",
        "",
        "| # | posture | verdict | clearance | margin ratio |",
        "|---|---|---|---|---|",
    ]
    for i, c in enumerate(result.candidates):
        verdict = "ok" if c.feasible else ", ".join(c.failures)
        if "collision" in c.failures:
            clearance = "in contact"
        else:
            clearance = f"{c.clearance * 1000:.1f} mm" if math.isfinite(c.clearance) else "-"
        if not limited:
            ratio = "no limits"
        else:
            ratio = f"{c.margin_ratio:.2f}" if math.isfinite(c.margin_ratio) else "-"
        rows.append(f"| {i} | {c.label} | {verdict} | {clearance} | {ratio} |")
    if not result.feasible:
        rows += ["", *(f"- {r}" for r in result.reasons)]
    return "\n".join(rows)


class TaskPanel:
    """The "Nut" folder. `select(name)` is what picking a nut does; `pose(q)` and
    `wrench(nut)` are the viewer's."""

    def __init__(self, gui, robot: nutarm.Robot, scene: nutarm.Scene, on_pick, pose) -> None:
        self.robot, self.scene = robot, scene
        self._on_pick: Callable[[str | None], None] = on_pick
        self._pose: Callable[[np.ndarray], None] = pose
        self.result = None
        names = [n.name for n in scene.nuts]
        with gui.add_folder("Nut"):
            self.pick = gui.add_dropdown("nut", [NONE, *names], initial_value=NONE)
            self.check = gui.add_button("Check the task and pose the arm")
            self.candidate = gui.add_dropdown("candidate", ["-"], initial_value="-")
            self.table = gui.add_markdown("Pick a nut: its wrench joins the efforts.")
        self.pick.on_update(
            lambda _e: self._on_pick(None if self.pick.value == NONE else self.pick.value)
        )
        self.check.on_click(lambda _e: self.check_task())
        self.candidate.on_update(lambda _e: self._show_candidate())

    def check_task(self) -> nutarm.TaskResult | None:
        """Runs the core's task check for the picked nut and poses the arm in the chosen
        posture (the best candidate); None when no nut is picked."""
        if self.pick.value == NONE:
            self.table.content = "Pick a nut first."
            return None
        try:
            self.result = self.robot.check_task(self.scene, self.pick.value)
        except nutarm.NutarmError as e:
            self.table.content = f"**Task check failed:** {e}"
            return None
        limited = bool(np.isfinite(self.robot.effort_limits).any())
        self.table.content = candidate_table(self.result, limited)
        labels = [f"{i}: {c.label}" for i, c in enumerate(self.result.candidates)] or ["-"]
        self.candidate.options = labels
        self.candidate.value = labels[0]
        if self.result.q is not None:
            self._pose(np.asarray(self.result.q))
        return self.result

    def _show_candidate(self) -> None:
        if self.result is None or self.candidate.value == "-":
            return
        i = int(self.candidate.value.split(":")[0])
        self._pose(np.asarray(self.result.candidates[i].q))
