"""The side panel: a slider and a number field per joint (degrees for revolute joints,
metres for prismatic ones, within the joint limits), the follow status, the clearance and
one effort bar per joint against its effort limit."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

import nutarm
from nutarm.viewer.readout import Readout

UNLIMITED_SPAN = {"prismatic": 2.0, "revolute": 2 * math.pi}
"""Slider half-range (m, rad) for a joint without limits."""


def joint_scale(kind: str) -> float:
    """Slider units per SI unit: degrees for rotations, metres for slides."""
    return 1.0 if kind == "prismatic" else 180 / math.pi


def slider_range(robot: nutarm.Robot, i: int) -> tuple[float, float]:
    lo, hi = robot.limits[i]
    span = UNLIMITED_SPAN["prismatic" if robot.joint_types[i] == "prismatic" else "revolute"]
    lo = lo if math.isfinite(lo) else -span
    hi = hi if math.isfinite(hi) else span
    s = joint_scale(robot.joint_types[i])
    return lo * s, hi * s


class JointControls:
    """One slider per joint (viser's slider carries its own number box, so a second
    field would show each value twice); `on_change(q)` gets SI values when the user
    moves one."""

    def __init__(self, gui, robot: nutarm.Robot, on_change: Callable[[np.ndarray], None]):
        self.robot = robot
        self._on_change = on_change
        self._syncing = False
        self.sliders = []
        with gui.add_folder("Joints"):
            for i, (name, kind) in enumerate(
                zip(robot.joint_names, robot.joint_types, strict=True)
            ):
                lo, hi = slider_range(robot, i)
                unit = "m" if kind == "prismatic" else "deg"
                step = 0.001 if kind == "prismatic" else 0.1
                start = min(max(0.0, lo), hi)  # the viewer starts at q = 0 within the limits
                slider = gui.add_slider(f"{name} ({unit})", lo, hi, step, start)
                slider.on_update(self._moved(i, slider))
                self.sliders.append(slider)

    def _moved(self, i: int, handle):
        def callback(_event) -> None:
            if self._syncing:
                return
            q = self.values()
            q[i] = handle.value / joint_scale(self.robot.joint_types[i])
            self._on_change(q)

        return callback

    def values(self) -> np.ndarray:
        return np.array(
            [
                s.value / joint_scale(k)
                for s, k in zip(self.sliders, self.robot.joint_types, strict=True)
            ]
        )

    def show(self, q: np.ndarray) -> None:
        """Puts q (SI) in the sliders without calling back."""
        self._syncing = True
        try:
            for i, kind in enumerate(self.robot.joint_types):
                lo, hi = slider_range(self.robot, i)
                v = float(np.clip(q[i] * joint_scale(kind), lo, hi))
                self.sliders[i].value = v
        finally:
            self._syncing = False


class StatusPanel:
    """Text about the posture, and the effort bars."""

    def __init__(self, gui, robot: nutarm.Robot, drawing_note: str | None = None) -> None:
        self.robot = robot
        with gui.add_folder("Status"):
            self.follow = gui.add_markdown("Drag the gizmo at the tool, or move a slider.")
            self.clearance = gui.add_markdown("")
            if drawing_note:
                gui.add_markdown(drawing_note)
        with gui.add_folder("Efforts (gravity + task) / limit"):
            self.efforts = gui.add_markdown("")
            self.bars = [gui.add_progress_bar(0.0, color="teal") for _ in range(robot.dof)]

    def show_follow(self, reached: bool, reason: str | None) -> None:
        self.follow.content = (
            "**Following the target.**" if reached else f"**Target not reached:** {reason}"
        )

    def show(self, r: Readout) -> None:
        if r.distance is None:
            self.clearance.content = "No collision geometry: clearance not computed."
        elif math.isinf(r.distance):
            self.clearance.content = "Clear: no obstacle and no link pair to measure."
        else:
            state = "**in collision**" if r.collides else "clear"
            if r.collision:
                state += f" ({r.collision})"
            elif not r.collides and r.distance <= 0:  # a nut picked, its seat excused
                state += " (touching only where the socket seats)"
            self.clearance.content = (
                f"{state}; minimum distance {r.distance * 1000:.1f} mm"
                f"{' (links ' + ', '.join(sorted(r.touching)) + ')' if r.touching else ''}. "
                f"nutarm time per update: {r.seconds * 1e3:.3f} ms"
            )
        units = ["N" if k == "prismatic" else "N·m" for k in self.robot.joint_types]
        rows = ["| joint | gravity | task | total | limit |", "|---|---|---|---|---|"]
        for i, name in enumerate(self.robot.joint_names):
            limit = self.robot.effort_limits[i]
            lim = f"{limit:g} {units[i]}" if math.isfinite(limit) else "none"
            # Round-off (1e-16 N·m where a joint bears nothing) reads as zero.
            g, t, total = (
                0.0 if abs(x) < 1e-12 else x for x in (r.gravity[i], r.task[i], r.effort[i])
            )
            rows.append(f"| {name} | {g:.3g} | {t:.3g} | {total:.3g} {units[i]} | {lim} |")
            share = abs(total) / limit if math.isfinite(limit) and limit > 0 else 0.0
            self.bars[i].value = float(min(100.0, 100.0 * share))
            self.bars[i].color = "red" if share > 1 else "teal"
        self.efforts.content = "\n".join(rows)
