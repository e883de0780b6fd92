"""What ``nutarm simulate --out`` writes: sim.json (``SimResult.summary``), sim.html with
the tracking error and the torques against their limits over time, and a frame of the
arm at the seat by MuJoCo's offscreen renderer (skipped, with one line on the page,
where neither EGL nor OSMesa works)."""

from __future__ import annotations

import base64
import io
import json
import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from nutarm.drawing.motion_figures import SHADES
from nutarm.sim import render

if TYPE_CHECKING:
    from nutarm import Scene
    from nutarm.sim.run import SimResult


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
    return buf.getvalue()


def _shade(ax, result: SimResult) -> None:
    for name, a, b in result.trajectory.phases:
        if name in SHADES:
            ax.axvspan(a, b, color=SHADES[name], alpha=0.12, label=name)


def figures(result: SimResult) -> bytes:
    """Tool tracking error (position and angle) and each joint's torque as a fraction of
    its limit, over time, the task's phases shaded."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    dof = result.robot.dof
    fig, axes = plt.subplots(2 + dof, 1, figsize=(9, 2.0 * (2 + dof)), sharex=True)
    t = result.t
    axes[0].plot(t, 1e3 * result.tool_error, color="C0")
    axes[0].set_ylabel("tool error\n(mm)")
    axes[1].plot(t, np.degrees(result.angle_error), color="C1")
    axes[1].set_ylabel("tool angle\nerror (°)")
    for ax in axes[:2]:
        _shade(ax, result)
    axes[0].legend(loc="upper right", fontsize=8)
    for j, ax in enumerate(axes[2:]):
        name, limit = result.robot.joint_names[j], result.limits[j]
        unit = "N" if result.robot.joint_types[j] == "prismatic" else "N·m"
        ax.plot(t, result.trajectory.efforts[:, j], color="0.6", lw=1, label="planned")
        ax.plot(t, result.torques[:, j], color="C2", lw=1.2, label="applied")
        label = f"{name}\n({unit})"
        peak = np.abs(result.torques[:, j]).max()
        if math.isfinite(limit) and peak >= 0.5 * limit:
            ax.axhline(limit, color="red", ls="--", lw=1, label="limit")
            ax.axhline(-limit, color="red", ls="--", lw=1)
            sat = result.saturated[:, j]
            if sat.any():
                ax.fill_between(t, -limit, limit, where=sat, color="red", alpha=0.15)
        elif math.isfinite(limit):
            # Far inside the limit: the torque keeps its own scale, the limit is named.
            label += f"\nlimit ±{limit:g}"
            if peak < 0.01 * limit:  # rounding noise about 0 would fill the plot
                ax.set_ylim(-0.01 * limit, 0.01 * limit)
        ax.set_ylabel(label, fontsize=8)
        _shade(ax, result)
    axes[2].legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle("MuJoCo run of the plan: tracking error and torques against the limits")
    out = _png(fig)
    plt.close(fig)
    return out


def write(out: Path, result: SimResult, scene: Scene) -> bool:
    """Writes sim.json, sim.html and (where offscreen OpenGL works) frame.png into out;
    whether the frame was made."""
    out.mkdir(parents=True, exist_ok=True)
    summary = result.summary()
    (out / "sim.json").write_text(json.dumps(summary, indent=2))
    model = result.robot.to_mjcf(out / "sim_model.xml", scene)
    dwell = [(a, b) for n, a, b in result.trajectory.phases if n == "dwell"]
    at = 0.5 * sum(dwell[0]) if dwell else result.t[-1]
    k = int(np.argmin(np.abs(result.t - at)))
    tool = result.robot.fk(result.q[k], limits="ignore")[:3, 3]
    lookat = 0.5 * (tool + np.array([0.0, 0.0, tool[2]]))
    backend = render.frame(Path(model), out / "frame.png", result.q[k], lookat)
    if backend is None:
        frame = "<p>No rendered frame: neither EGL nor OSMesa offscreen OpenGL works here.</p>"
    else:
        img = base64.b64encode((out / "frame.png").read_bytes()).decode()
        frame = (
            f"<h2>The arm at {result.t[k]:.3f} s</h2><p>MuJoCo's offscreen renderer "
            f"({backend}).</p><p><img src='data:image/png;base64,{img}'></p>"
        )
    plots = base64.b64encode(figures(result)).decode()
    rows = "".join(
        f"<tr><td>{j['name']}</td><td>{j['peak_torque']:.4g}</td>"
        f"<td>{'∞' if j['limit'] is None else format(j['limit'], '.4g')}</td>"
        f"<td>{j['saturated_s']:.3f}</td></tr>"
        for j in summary["joints"]
    )
    seat = summary["seat"]
    seat_line = (
        ""
        if seat is None
        else f"<p>Socket on {seat['nut']}: {'seated' if seat['seated'] else 'NOT seated'} "
        f"through the dwell (peak position error {1e3 * seat['peak_position_error_m']:.3f} mm, "
        f"misalignment {math.degrees(seat['peak_misalignment_rad']):.3f}°).</p>"
    )
    contacts = summary["unexpected_contacts"]
    contact_line = (
        "<p>No contact other than the socket on its nut.</p>"
        if not contacts
        else "<ul>"
        + "".join(
            f"<li>{c['robot']} – {c['other']}: {c['start_s']:.3f} to {c['stop_s']:.3f} s, "
            f"{1e3 * c['depth']:.3f} mm deep</li>"
            for c in contacts
        )
        + "</ul>"
    )
    (out / "sim.html").write_text(
        "<!doctype html><meta charset=utf-8><title>nutarm simulate</title>"
        f"<h1>The plan in MuJoCo</h1><p>{summary['steps']} steps at {summary['rate_hz']:g} Hz "
        f"({summary['duration_s']:.3f} s), {summary['wall_s']:.3f} s of wall time. Peak tool "
        f"tracking error {1e3 * summary['peak_tool_error_m']:.3f} mm.</p>{seat_line}"
        f"{contact_line}<table><tr><th>joint</th><th>peak torque</th><th>limit</th>"
        f"<th>saturated (s)</th></tr>{rows}</table>"
        f"<p><img src='data:image/png;base64,{plots}'></p>{frame}"
    )
    return backend is not None
