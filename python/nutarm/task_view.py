"""Pictures of a nut task: the scene and the arm in its chosen posture (side and top
views, from ``scene_view``) with the approach line drawn and the parts in contact in
red, and a bar chart of the joint efforts against their limits. Numbers come from the
core (the task result, FK, contacts); this module only draws."""

from __future__ import annotations

import base64
import html
import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import nutarm  # noqa: E402
from nutarm import scene_view  # noqa: E402

RED = "#d62728"


def posture_figure(scene: nutarm.Scene, robot: nutarm.Robot, nut: nutarm.Nut, result):
    """Side and top views with the arm at the result's posture (home if none)."""
    q = result.q
    verdict = "feasible" if result.feasible else "infeasible: " + ", ".join(result.failures)
    fig = scene_view.draw(scene, robot, q, f"nut '{nut.name}': {verdict}")
    p, a = np.asarray(nut.position), np.asarray(nut.axis)
    start = p + nut.standoff * a / np.linalg.norm(a)
    hits = set()
    if q is not None:
        hits = {c["shape"] for c in robot.contacts(q, scene) if c["distance"] < -1e-9}
        frames = robot.fk_frames(q, limits="ignore")
        links = [robot.base, *frames[:-1]]
        red = [
            (s, links[s["link"]] @ np.asarray(s["pose"]))
            for s in robot.collision_shapes
            if s["name"] in hits
        ]
    for ax, (_, i, j, _, _) in zip(fig.axes, scene_view.VIEWS, strict=True):
        ax.plot(
            [start[i], p[i]], [start[j], p[j]], color="#1f77b4", lw=2.5, zorder=5, label="approach"
        )
        ax.plot(start[i], start[j], "o", color="#1f77b4", ms=4, zorder=5)
        if q is not None and hits:
            scene_view._draw_shapes(ax, red, i, j, RED, "#7f0000", 0.9)
        ax.annotate(nut.name, (p[i], p[j]), xytext=(6, -10), textcoords="offset points",
                    fontsize=8, color="#1f77b4")  # fmt: skip
        ax.legend(loc="upper right", fontsize=8)
    return fig


def effort_figure(robot: nutarm.Robot, result):
    """|τ| per joint beside its effort limit (limit = |τ| + margin)."""
    fig, ax = plt.subplots(figsize=(6, 0.5 + 0.45 * robot.dof))
    names = robot.joint_names
    if result.efforts is None:
        ax.text(0.5, 0.5, "no posture reaches the nut", ha="center", va="center")
        ax.set_axis_off()
        return fig
    tau = np.abs(result.efforts)
    limit = tau + result.margins
    y = np.arange(robot.dof)
    finite = np.isfinite(limit)
    over = finite & (tau > limit)
    ax.barh(y, tau, color=np.where(over, RED, "#2ca02c"), label="|τ|")
    if finite.any():
        ax.scatter(limit[finite], y[finite], marker="|", s=300, color="k", label="limit")
    for k in y:
        text = f"{tau[k]:.2f}" + ("" if finite[k] else " (no limit)")
        ax.text(tau[k], k, " " + text, va="center", fontsize=8)
    ax.set_yticks(y, names)
    ax.invert_yaxis()
    ax.set_xlabel("effort (N·m, N for prismatic joints)")
    ax.set_title("joint efforts holding the torque, push and gravity")
    if not finite.any():
        ax.set_title("efforts for the torque, push and gravity (no effort limits)")
    # Beside the bars, not over them: the legend sits right of the axes.
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    top = max(float(np.max(np.where(finite, limit, tau))), float(tau.max()), 1e-9)
    ax.set_xlim(0, 1.25 * top)
    fig.tight_layout()
    return fig


def _png(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode()


def summary_table(results, advice) -> str:
    """The table at the top: nut, verdict, failures and the first verified suggestion."""
    from nutarm.cli.task import suggestion_text

    rows = []
    for r, a in zip(results, advice, strict=True):
        cls, verdict = ("ok", "feasible") if r.feasible else ("no", "infeasible")
        best = html.escape(suggestion_text(a[0])) if a else "-"
        rows.append(
            f"<tr><td>{html.escape(r.nut)}</td><td class='{cls}'>{verdict}</td>"
            f"<td>{html.escape(', '.join(r.failures) or '-')}</td><td>{best}</td></tr>"
        )
    head = "<tr><th>nut</th><th>verdict</th><th>failures</th><th>best suggestion</th></tr>"
    return f"<table>{head}{''.join(rows)}</table>"


def page(
    scene_file: str, scene: nutarm.Scene, robot: nutarm.Robot, nuts, results, advice=None
) -> str:
    """A self-contained HTML page: a summary table, then per nut the verdict, reasons,
    suggestions and both figures."""
    advice = advice if advice is not None else [[] for _ in results]
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>nutarm task: {html.escape(scene_file)}</title>",
        "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}"
        ".ok{color:#2ca02c}.no{color:#d62728}img{max-width:100%}"
        "td,th{padding:2px 8px;text-align:left}</style></head><body>",
        f"<h1>Nut task: {html.escape(scene_file)}</h1>",
        f"<p>{sum(r.feasible for r in results)} of {len(results)} nuts feasible.</p>",
        summary_table(results, advice),
    ]
    for nut, r, a in zip(nuts, results, advice, strict=True):
        cls, verdict = ("ok", "feasible") if r.feasible else ("no", "infeasible")
        parts.append(f"<h2>{html.escape(nut.name)}: <span class='{cls}'>{verdict}</span></h2>")
        if r.reasons:
            items = "".join(f"<li>{html.escape(why)}</li>" for why in r.reasons)
            parts.append(f"<ul>{items}</ul>")
        if a:
            from nutarm.cli.task import suggestion_text

            tries = "".join(f"<li>{html.escape(suggestion_text(s))}</li>" for s in a)
            parts.append(f"<p>What would make it feasible (each verified):</p><ul>{tries}</ul>")
        if r.q is not None:
            best = r.candidates[0]
            parts.append(
                f"<p>posture {html.escape(best.label)}, misalignment "
                f"{np.degrees(best.misalignment):.2f}°, clearance {best.clearance:.3f} m</p>"
            )
        parts.append(
            f"<img src='data:image/png;base64,{_png(posture_figure(scene, robot, nut, r))}'>"
        )
        parts.append(f"<img src='data:image/png;base64,{_png(effort_figure(robot, r))}'>")
    parts.append("</body></html>")
    return "\n".join(parts)
