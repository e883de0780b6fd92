"""Figures of a timed plan: joint positions, speeds and efforts against their limits over
time, and the tool's path in the scene's side (x–z) and top (x–y) views. PNG bytes."""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from nutarm import Robot, Scene
    from nutarm.motion import Plan


# The task segments' shading on the time plots (free motion unshaded).
SHADES = {"approach": "green", "dwell": "orange", "retract": "purple"}


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
    return buf.getvalue()


def timeline(robot: Robot, plan: Plan) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tr = plan.trajectory
    rows = [
        ("position", tr.q, robot.limits, "rad / m"),
        (
            "speed",
            tr.qd,
            np.stack([-robot.velocity_limits, robot.velocity_limits], 1),
            "rad/s / m/s",
        ),
        ("effort", tr.efforts, np.stack([-robot.effort_limits, robot.effort_limits], 1), "N·m / N"),
    ]
    fig, axes = plt.subplots(3, robot.dof, figsize=(3.2 * robot.dof, 7), sharex=True)
    for r, (what, y, lim, unit) in enumerate(rows):
        for j in range(robot.dof):
            ax = axes[r, j]
            for name, t0, t1 in tr.phases:
                if name in SHADES:
                    ax.axvspan(t0, t1, color=SHADES[name], alpha=0.15, lw=0)
            ax.plot(tr.t, y[:, j], lw=1.2)
            _mark_limits(ax, y[:, j], lim[j])
            if r == 0:
                ax.set_title(robot.joint_names[j], fontsize=9)
            if j == 0:
                ax.set_ylabel(f"{what} ({unit})", fontsize=8)
            if r == 2:
                ax.set_xlabel("t (s)", fontsize=8)
            ax.tick_params(labelsize=7)
    shaded = ", ".join(f"{n} {c}" for n, c in SHADES.items() if n in {p[0] for p in tr.phases})
    more = f"; shaded: {shaded}" if shaded else ""
    fig.suptitle(
        "joint positions, speeds and efforts, each on its own scale; limits dashed red "
        f"(or written in red where off the scale){more}",
        fontsize=10,
    )
    out = _png(fig)
    plt.close(fig)
    return out


def _mark_limits(ax, y: np.ndarray, bounds) -> None:
    """Scales the axis to the values (small efforts do not look flat against a far
    limit) and marks each finite limit: a dashed line where it is within a third of the
    values' span beyond them, else its value written at that edge."""
    lo, hi = float(np.min(y)), float(np.max(y))
    # A joint that does not move (or carries no load) gets a unit span around its
    # value, not one of rounding noise.
    span = hi - lo if hi - lo > 1e-6 * max(1.0, abs(lo), abs(hi)) else 2.0
    mid = (lo + hi) / 2
    view = [min(lo, mid - span / 2) - 0.08 * span, max(hi, mid + span / 2) + 0.08 * span]
    off = []
    for bound in bounds:
        if not np.isfinite(bound):
            continue
        if lo - span / 3 <= bound <= hi + span / 3:
            view = [min(view[0], bound - 0.04 * span), max(view[1], bound + 0.04 * span)]
            ax.axhline(bound, color="r", ls="--", lw=0.8)
        else:
            off.append(bound)
    ax.set_ylim(*view)
    for bound in off:
        top = bound > hi
        ax.text(0.98, 0.96 if top else 0.04, f"limit {bound:+.3g} {'↑' if top else '↓'}",
                transform=ax.transAxes, ha="right", va="top" if top else "bottom",
                color="r", fontsize=7, bbox={"fc": "white", "alpha": 0.75, "lw": 0})  # fmt: skip
    ax.ticklabel_format(axis="y", useOffset=False)


def views(robot: Robot, scene: Scene, plan: Plan) -> bytes:
    """The scene's side and top views with the arm at the goal, the tool point's path
    over it and the waypoints' tool points."""
    import matplotlib.pyplot as plt

    from nutarm.drawing.scene_view import VIEWS, draw

    if plan.task is None:
        fig = draw(scene, robot, plan.path[-1], title="the tool's path (arm drawn at the goal)")
    else:
        seat = plan.path[plan.segment("dwell").start]
        title = f"the tool's path to nut '{plan.task.nut}' (arm drawn seated)"
        fig = draw(scene, robot, seat, title=title)
    tool = robot.fk(plan.trajectory.q, limits="ignore")[:, :3, 3]
    ways = robot.fk(plan.path, limits="ignore")[:, :3, 3]
    for ax, (_, i, j, _, _) in zip(fig.axes, VIEWS, strict=True):
        ax.plot(tool[:, i], tool[:, j], color="#1f5fbf", lw=1.5, label="tool point")
        ax.plot(ways[:, i], ways[:, j], "o", color="#1f5fbf", ms=4, label="waypoints")
        ax.plot(tool[0, i], tool[0, j], "g*", ms=10, label="start")
        ax.legend(fontsize=7)
    out = _png(fig)
    plt.close(fig)
    return out
