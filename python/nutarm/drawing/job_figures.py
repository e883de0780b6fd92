"""Figures of a job (PNG bytes): its timeline, nut by nut and pass by pass coloured by
segment, and the order of a pass drawn on the fitted bolt circle."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from nutarm.drawing.motion_figures import _png

if TYPE_CHECKING:
    from nutarm.job.plan import JobPlan

COLOURS = {"free": "#9aa5b1", "approach": "#2e8b57", "dwell": "#e08a00", "retract": "#7b4fa0"}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def timeline(plan: JobPlan) -> bytes:
    """One row per nut and pass (pass 1 at the top of each nut's group), bars of its
    segments in time; the last free motion to park on its own row."""
    from matplotlib.patches import Patch

    plt = _pyplot()
    nuts, passes = plan.nuts, len(plan.passes)
    row = {(n, p): k * passes + p for k, n in enumerate(nuts) for p in range(passes)}
    park_row = len(row)
    fig, ax = plt.subplots(figsize=(11, 0.22 * (len(row) + 1) + 1.4))
    for seg, t0, t1 in plan.timeline():
        if t1 <= t0:
            continue
        y = park_row if seg.nut is None else row[(seg.nut, seg.pass_index)]
        ax.barh(y, t1 - t0, left=t0, height=0.8, color=COLOURS[seg.name], lw=0)
    labels = [f"{n} · pass {p + 1} ({plan.passes[p] * 100:g} %)" for (n, p) in row] + ["park"]
    ax.set_yticks(range(len(labels)), labels, fontsize=7)
    ax.invert_yaxis()
    for k in range(1, len(nuts)):
        ax.axhline(k * passes - 0.5, color="k", lw=0.4, alpha=0.3)
    ax.set_xlabel("t (s)")
    ax.set_xlim(0, plan.duration)
    ax.set_title(f"{plan.pattern} job: cycle time {plan.duration:.2f} s", fontsize=10)
    ax.legend(
        handles=[Patch(color=c, label=n) for n, c in COLOURS.items()],
        loc="upper center",
        bbox_to_anchor=(0.5, -0.6 / (0.22 * (len(row) + 1) + 1.4) - 0.04),
        ncol=4,
        fontsize=8,
        frameon=False,
    )
    return _png(fig)


def order_on_circle(plan: JobPlan, pass_index: int = 0) -> bytes:
    """The nuts seen along the bolt circle's axis (from the tool's side), numbered round
    the circle, the pass's order drawn as numbered steps."""
    from nutarm.job.pattern import star_order

    plt = _pyplot()
    nuts = [plan.scene.nut(n) for n in plan.nuts]
    circle = plan.circle or star_order(nuts)[1] if len(nuts) >= 3 else None
    p = np.array([n.position for n in nuts])
    if circle is not None:
        nrm = circle.normal
        c = circle.center
    else:
        nrm, c = np.array([0.0, 0, 1]), p.mean(axis=0)
    u = np.cross(nrm, [1.0, 0, 0] if abs(nrm[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(nrm, u)
    xy = np.column_stack([(p - c) @ u, (p - c) @ v])
    fig, ax = plt.subplots(figsize=(5.2, 5.2))
    if circle is not None:
        a = np.linspace(0, 2 * np.pi, 200)
        ax.plot(circle.radius * np.cos(a), circle.radius * np.sin(a), color="#bbb", lw=1)
    names = plan.nuts
    seq = [names.index(n) for n in plan.order[pass_index]]
    for a, b in zip(seq[:-1], seq[1:], strict=True):
        ax.annotate(
            "", xy=xy[b], xytext=xy[a], arrowprops=dict(arrowstyle="-|>", color="#c0392b", lw=1.2,
            shrinkA=11, shrinkB=11),
        )  # fmt: skip
    ax.scatter(*xy.T, s=300, color="white", edgecolor="k", zorder=3)
    for step, i in enumerate(seq):
        ax.text(*xy[i], str(step + 1), ha="center", va="center", fontsize=10, color="#c0392b",
                weight="bold", zorder=4)  # fmt: skip
    ring = circle.numbering() if circle is not None else list(range(len(nuts)))
    radius = circle.radius if circle is not None else np.abs(xy).max()
    for bolt, i in enumerate(ring):
        out = xy[i] / max(np.linalg.norm(xy[i]), 1e-9)
        ax.text(*(xy[i] + 0.25 * radius * out), f"{names[i]}\nbolt {bolt + 1}", ha="center",
                va="center", fontsize=8, color="#333")  # fmt: skip
    lim = 1.45 * radius
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.axis("off")
    f = plan.passes[pass_index] * 100
    ax.set_title(
        f"pass {pass_index + 1} ({f:g} %) seen from the tool: the order tightened (red), "
        "bolts numbered round the circle",
        fontsize=9,
    )
    return _png(fig)
