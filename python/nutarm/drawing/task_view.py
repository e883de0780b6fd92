"""Pictures of a nut task: the scene and the arm at the posture that answers (side and
top views, from ``scene_view``, and a view along the bolt) with the approach line drawn
and the parts in contact in red, and a bar chart of the joint efforts against their
limits. A failed nut is drawn where it fails: a blocked approach at the posture it
stops at (``Robot.approach_stop``), any other failure at its seat. Numbers come from the
core (the task result, FK, the task's collision); this module only draws."""

from __future__ import annotations

import base64
import html
import io
from types import SimpleNamespace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import nutarm  # noqa: E402
from nutarm.drawing import scene_view  # noqa: E402

RED = "#d62728"
BLUE = "#1f77b4"

BOLT_WINDOW = 0.6
"""Half the side (m) of the view along the bolt, about the nut."""


def failing_posture(robot: nutarm.Robot, scene: nutarm.Scene, nut: nutarm.Nut, result):
    """The posture a picture shows (None when no posture reaches the nut): where a
    blocked approach stops, else the chosen seat; and the task's collision there (a
    ``seat_collision`` dict, or None)."""
    if result.q is None:
        return None, None
    q = np.asarray(result.q)
    if "approach" in result.failures:
        stop = robot.approach_stop(scene, nut)
        q = q if stop is None else np.asarray(stop)
    return q, robot.seat_collision(q, scene, nut)


def _red(robot: nutarm.Robot, scene: nutarm.Scene, q, hit) -> list:
    """The shapes in the collision `hit` at q (the robot's part, and the obstacle or
    the robot's own part it hits) with their world poses."""
    if hit is None:
        return []
    other = str(hit["other"])
    names = {hit["part"]}
    if other.startswith("its own "):
        names.add(other.removeprefix("its own "))
    red = [(d, f) for d, f in scene_view.arm_shapes(robot, q) if d["name"] in names]
    hit_obstacle = other.strip("'")
    red += [(o, np.asarray(o["pose"])) for o in scene.obstacles if o["name"] == hit_obstacle]
    return [(d, f) for d, f in red if d["type"] != "plane"]


def _title(nut: nutarm.Nut, result, stopped: bool) -> str:
    if result.feasible:
        return f"nut '{nut.name}': feasible"
    if result.q is None:
        return f"nut '{nut.name}': infeasible ({', '.join(result.failures)}), no posture reaches it"
    where = "where the approach stops" if stopped else "at the seat"
    return f"nut '{nut.name}': infeasible ({', '.join(result.failures)}), drawn {where}"


def posture_figure(scene: nutarm.Scene, robot: nutarm.Robot, nut: nutarm.Nut, result, shown):
    """Side and top views with the arm at `shown` = (q, hit) from ``failing_posture``
    (home if no posture reaches the nut)."""
    q, hit = shown
    stopped = q is not None and result.q is not None and not np.allclose(q, result.q)
    fig = scene_view.draw(scene, robot, q, _title(nut, result, stopped))
    p, a = np.asarray(nut.position), np.asarray(nut.axis)
    start = p + nut.standoff * a / np.linalg.norm(a)
    red = _red(robot, scene, q, hit) if q is not None else []
    tool = None if q is None else robot.fk(q, limits="ignore")[:3, 3]
    for ax, (_, i, j, _, _) in zip(fig.axes, scene_view.VIEWS, strict=True):
        ax.plot([start[i], p[i]], [start[j], p[j]], color=BLUE, lw=2.5, zorder=5,
                label="approach")  # fmt: skip
        ax.plot(start[i], start[j], "o", color=BLUE, ms=4, zorder=5)
        if red:
            scene_view._draw_shapes(ax, red, i, j, RED, "#7f0000", 0.9)
            ax.plot([], [], "s", color=RED, label="in contact")
        if stopped:
            ax.plot(tool[i], tool[j], "x", color=RED, ms=9, mew=2.5, zorder=6,
                    label="approach stops")  # fmt: skip
        ax.legend(loc="upper right", fontsize=8)
    return fig


def _bolt_frame(nut: nutarm.Nut) -> np.ndarray:
    """bolt_T_world: the nut at the origin, +z out along its axis (toward the tool),
    x level where the axis is not vertical, so the view looks down the bolt."""
    w = np.asarray(nut.axis, float)
    w = w / np.linalg.norm(w)
    up = np.array([0.0, 0.0, 1.0]) if abs(w[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(up, w)
    u /= np.linalg.norm(u)
    v = np.cross(w, u)
    t = np.eye(4)
    t[:3, :3] = np.vstack([u, v, w])
    t[:3, 3] = -t[:3, :3] @ np.asarray(nut.position, float)
    return t


def bolt_figure(scene: nutarm.Scene, robot: nutarm.Robot, nut: nutarm.Nut, result, shown):
    """The view along the bolt, from the tool's side: what stands round the approach
    line (which this view shows as the nut's point), within ``BOLT_WINDOW`` of it."""
    q, hit = shown
    t = _bolt_frame(nut)
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    solid = [(o, t @ np.asarray(o["pose"])) for o in scene.obstacles if o["type"] != "plane"]
    scene_view._draw_shapes(ax, solid, 0, 1, "#9aa5b1", "#52606d", 0.45)
    if q is not None:
        arm = [(d, t @ f) for d, f in scene_view.arm_shapes(robot, q)]
        scene_view._draw_shapes(ax, arm, 0, 1, "#e07a1f", "#8a4300", 0.85)
        red = [(d, t @ f) for d, f in _red(robot, scene, q, hit)]
        if red:
            scene_view._draw_shapes(ax, red, 0, 1, RED, "#7f0000", 0.9)
            ax.plot([], [], "s", color=RED, label="in contact")
    seen = []
    for n in scene.nuts:
        at = t[:3, :3] @ np.asarray(n.position, float) + t[:3, 3]
        if np.all(np.abs(at[:2]) <= BOLT_WINDOW):
            ax.plot(*at[:2], "o", color="#c0392b", ms=4)
            seen.append(SimpleNamespace(name=n.name, position=at, axis=t[:3, :3] @ n.axis))
    scene_view._label_nuts(ax, seen, 0, 1)
    ax.plot(0, 0, "o", color=BLUE, ms=7, mfc="none", mew=2, label="approach line")
    ax.set_xlim(-BOLT_WINDOW, BOLT_WINDOW)
    ax.set_ylim(-BOLT_WINDOW, BOLT_WINDOW)
    ax.set_aspect("equal")
    ax.set_xlabel("across the bolt, level (m)")
    ax.set_ylabel("across the bolt, up (m)")
    ax.set_title(f"along the bolt of '{nut.name}', from the tool's side", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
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


def best_suggestion(a: dict) -> dict | None:
    """The suggestion the summary shows: a base pose where one is given (it makes the
    whole nut feasible), else the first."""
    given = a["suggestions"]
    return next((s for s in given if s["kind"] == "base"), given[0] if given else None)


def summary_table(results, advice) -> str:
    """The table at the top: nut, verdict, failures and the best verified suggestion."""
    from nutarm.advice import suggestion_text

    rows = []
    for r, a in zip(results, advice, strict=True):
        cls, verdict = ("ok", "feasible") if r.feasible else ("no", "infeasible")
        s = best_suggestion(a)
        best = "-" if s is None else html.escape(suggestion_text(s))
        rows.append(
            f"<tr><td>{html.escape(r.nut)}</td><td class='{cls}'>{verdict}</td>"
            f"<td>{html.escape(', '.join(r.failures) or '-')}</td><td>{best}</td></tr>"
        )
    head = "<tr><th>nut</th><th>verdict</th><th>failures</th><th>best suggestion</th></tr>"
    return f"<table>{head}{''.join(rows)}</table>"


def _img(fig) -> str:
    return f"<img src='data:image/png;base64,{_png(fig)}'>"


def page(
    scene_file: str, scene: nutarm.Scene, robot: nutarm.Robot, nuts, results, advice=None
) -> str:
    """A self-contained HTML page: a summary table, then per nut the verdict, reasons,
    suggestions (and why a kind gave none) and the figures."""
    from nutarm.advice import suggestion_text, unsuggested_text

    none = {"suggestions": [], "unsuggested": []}
    advice = advice if advice is not None else [none for _ in results]
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>nutarm task: {html.escape(scene_file)}</title>",
        "<style>body{font-family:sans-serif;max-width:1200px;margin:auto}"
        ".ok{color:#2ca02c}.no{color:#d62728}img{max-width:100%;vertical-align:top}"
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
        if a["suggestions"]:
            tries = "".join(f"<li>{html.escape(suggestion_text(s))}</li>" for s in a["suggestions"])
            parts.append(f"<p>What would make it feasible (each verified):</p><ul>{tries}</ul>")
        if a["unsuggested"]:
            nots = "".join(f"<li>{html.escape(unsuggested_text(u))}</li>" for u in a["unsuggested"])
            parts.append(f"<p>No suggestion of these kinds:</p><ul>{nots}</ul>")
        if r.q is not None:
            best = r.candidates[0]
            parts.append(
                f"<p>posture {html.escape(best.label)}, misalignment "
                f"{np.degrees(best.misalignment):.2f}°, clearance {best.clearance:.3f} m</p>"
            )
        shown = failing_posture(robot, scene, nut, r)
        parts.append(_img(posture_figure(scene, robot, nut, r, shown)))
        parts.append(_img(bolt_figure(scene, robot, nut, r, shown)))
        parts.append(_img(effort_figure(robot, r)))
    parts.append("</body></html>")
    return "\n".join(parts)
