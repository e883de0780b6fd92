"""The job's HTML page (self-contained): the order per pass, the cycle time, the
timeline, per-joint positions, speeds and efforts against their limits over the job, and
the order drawn on the bolt circle."""

from __future__ import annotations

import base64
import html
from typing import TYPE_CHECKING

from nutarm.drawing import motion_figures as figures
from nutarm.drawing.job_figures import order_on_circle, timeline

if TYPE_CHECKING:
    from nutarm.job.plan import JobPlan


def _img(png: bytes) -> str:
    return f'<p><img src="data:image/png;base64,{base64.b64encode(png).decode()}"></p>'


def page(plan: JobPlan, scene_path: str) -> str:
    timing = "time-optimal (TOPP-RA)" if plan.jerk is None else "jerk-limited (ruckig)"
    rows = "".join(
        f"<tr><td>{k + 1}</td><td>{f * 100:g} %</td><td>{html.escape(' '.join(o))}</td>"
        f"<td>{t:.3f} s</td></tr>"
        for k, (o, f, t) in enumerate(zip(plan.order, plan.passes, plan.pass_times(), strict=True))
    )
    skipped = "".join(
        f"<li>{html.escape(k)}: {html.escape('; '.join(a.reasons))}</li>"
        for k, a in plan.skipped.items()
    )
    skipped = f"<h2>Left out</h2><ul>{skipped}</ul>" if skipped else ""
    circle = _img(order_on_circle(plan)) if len(plan.nuts) >= 2 else ""
    return (
        "<!doctype html><meta charset=utf-8><title>nutarm job</title>"
        f"<h1>Job in {html.escape(scene_path)}</h1>"
        f"<p>{plan.pattern} pattern, {len(plan.nuts)} nuts, {len(plan.steps)} tightenings: "
        f"cycle time <b>{plan.duration:.3f} s</b>, {timing}, dwell {plan.dwell:g} s.</p>"
        f"<table border=1 cellpadding=3><tr><th>pass</th><th>torque</th><th>order</th>"
        f"<th>time</th></tr>{rows}</table>{skipped}"
        f"<h2>Timeline</h2>{_img(timeline(plan))}"
        f"<h2>The order on the bolt circle</h2>{circle}"
        f"<h2>Joints against their limits</h2>{_img(figures.timeline(plan.robot, plan))}"
    )
