"""summary.html: the sweep's decision in a page. It names the objectives and constraints,
the knee design of the front (written as chosen.toml) and the best design under each
constraint set, shows a coverage bar per design listed, every nut of the knee design with
the failure that blocks it and the best suggestion, and what blocks each coverage plateau."""

from __future__ import annotations

import base64
import html
import math

import numpy as np

from nutarm.design import decide, explain, goals
from nutarm.design.spec import Sweep

BEST = 10
"""Pareto designs shown in the summary's table."""


def choices(result, sweep: Sweep) -> dict[int, str]:
    """The page's rows: the knee, the best under each constraint set, then the front."""
    values = goals.values(sweep.objectives, result.columns, result.rows)
    out: dict[int, str] = {}
    k = decide.chosen(values, result.pareto)
    if k is not None:
        first = sweep.objectives.names(result.columns)[0][0]
        out[k] = f"the knee of the front's best in {first} (chosen)"
    for label, i in decide.decisions(sweep.objectives, result.columns, result.rows):
        if i is not None:
            out[i] = out[i] + f"; best with {label}" if i in out else f"best with {label}"
    front = result.pareto[np.lexsort(values[result.pareto].T[::-1])]
    for i in front[:BEST]:
        out.setdefault(int(i), "on the front")
    return out


def knee(result, sweep: Sweep) -> int | None:
    """The chosen design (see `decide.chosen`)."""
    values = goals.values(sweep.objectives, result.columns, result.rows)
    return decide.chosen(values, result.pareto)


def _fmt(sweep: Sweep, col: str, x: float) -> str:
    if math.isnan(x):
        return "—"
    if col in sweep.choices:
        return html.escape(sweep.drives[sweep.choices[col][int(x)]].name)
    if col == "coverage":
        bar = f'<span class="bar" style="width:{100 * x:.0f}px"></span>'
        return f"{bar} {100 * x:.1f} %"
    return f"{x:.2f}" if col.startswith("effort_") else f"{x:.3f}"


def shown(result, sweep: Sweep) -> list[int]:
    """The page's columns: the variables, coverage, the objectives and constraints' columns
    and length (every column is in designs.csv)."""
    named = [c for c, _ in sweep.objectives.names(result.columns)]
    named += [c for c, _, _ in sweep.objectives.constraints]
    keep = [*sweep.names, "coverage", *named, "length"]
    return [i for i, c in enumerate(result.columns) if c in keep]


def _row(result, sweep, row, name, why="", css="") -> str:
    cells = "".join(
        f"<td>{_fmt(sweep, result.columns[i], row[i])}</td>" for i in shown(result, sweep)
    )
    why = f'<td class="why">{html.escape(why)}</td>'
    return f'<tr class="{css}"><th>{html.escape(name)}</th>{why}{cells}</tr>'


def _nut_table(verdicts: list[explain.NutVerdict]) -> str:
    rows = []
    for v in sorted(verdicts, key=lambda v: v.feasible):
        mark = "covered" if v.feasible else "not covered"
        why = "" if v.feasible else explain.WHY.get(v.failure, v.failure)
        rows.append(
            f'<tr class="{"ok" if v.feasible else "no"}"><td>{html.escape(v.scene)}</td>'
            f"<td>{html.escape(v.nut)}</td><td>{mark}</td><td>{html.escape(why)}</td>"
            f"<td>{html.escape(v.suggestion)}</td></tr>"
        )
    cols = ("scene", "nut", "verdict", "blocked by", "best suggestion")
    head = "<tr>" + "".join(f"<th>{c}</th>" for c in cols) + "</tr>"
    return f'<table class="nuts">{head}{"".join(rows)}</table>'


def _plain(text: str) -> str:
    """A cell's text without its bar."""
    import re

    return re.sub(r"<[^>]+>", "", text).strip()


def page(result, sweep: Sweep, png: bytes, scenes, lead: str) -> str:

    listed = choices(result, sweep)
    k = knee(result, sweep)
    names = result.headers()
    head = "".join(f"<th>{html.escape(names[i])}</th>" for i in shown(result, sweep))
    rows = [_row(result, sweep, result.seed, "the seed's arm", "for comparison", "seed")]
    rows += [
        _row(result, sweep, result.rows[i], f"design {i}", why, "knee" if i == k else "")
        for i, why in listed.items()
    ]
    nuts = ""
    if k is not None:
        picked = ", ".join(
            f"{c} {_fmt(sweep, c, result.rows[k][result.columns.index(c)])}"
            for c, _ in sweep.objectives.names(result.columns)
        )
        first = sweep.objectives.names(result.columns)[0][0]
        lead += f" Chosen: design {k}, the knee of the front's best in {first} ({_plain(picked)})."
        v = explain.verdicts(sweep, result.rows[k], scenes)
        covered = sum(x.feasible for x in v)
        nuts = (
            f"<h2>Design {k}, nut by nut</h2><p>It covers {covered} of {len(v)} nuts; each "
            "uncovered nut with the check that blocks it and the task check's best verified "
            f"suggestion for this design. Its model: chosen.toml.</p>{_nut_table(v)}"
        )
    flat = explain.plateaus(sweep, result.column("coverage"), result.rows, scenes)
    plateau = "".join(f"<li>{html.escape(p.text())}</li>" for p in flat)
    ranges = ", ".join(
        f"{n} ∈ [{lo:g}, {hi:g}] {'deg' if n == 'base_yaw' else 'm'}"
        for n, (lo, hi) in sweep.variables.items()
    )
    ranges += "".join(f", {n} among {len(c)} drives" for n, c in sweep.choices.items())
    feasible = int(goals.feasible(sweep.objectives, result.columns, result.rows).sum())
    what = "budget" if sweep.optimises else "designs"
    scene_names = ", ".join(html.escape(p.name) for p in sweep.scenes)
    image = base64.b64encode(png).decode()
    objectives = html.escape(sweep.objectives.text(result.columns))
    return f"""<!doctype html>
<html><head><meta charset="utf-8"><title>nutarm design: {html.escape(sweep.path.name)}</title>
<style>
body {{ font-family: sans-serif; max-width: 1250px; margin: 2em auto; color: #222; }}
table {{ border-collapse: collapse; font-size: 0.85em; margin-bottom: 1em; }}
td, th {{ border: 1px solid #ccc; padding: 3px 6px; text-align: right; }}
td.why {{ text-align: left; font-size: 0.9em; color: #555; }}
tr.seed {{ background: #fde2e4; }}
tr.knee {{ background: #e2f0fd; font-weight: bold; }}
table.nuts td {{ text-align: left; }}
tr.no td:nth-child(3) {{ color: #b00; }}
tr.ok td:nth-child(3) {{ color: #070; }}
.bar {{ display: inline-block; height: 0.8em; background: #4a8; vertical-align: middle; }}
p.lead {{ font-size: 1.15em; }}
</style></head><body>
<h1>Which arm should we build?</h1>
<p class="lead">{html.escape(lead)}</p>
<p>{len(result.rows)} designs evaluated ({sweep.method}, {what} {sweep.count}, seed {sweep.seed}):
{ranges}; every nut of {scene_names}. Objectives: {objectives}.
{feasible} designs meet every constraint; {len(result.pareto)} of them are on the front. The knee is
the front's design nearest the ideal point, each objective scaled to [0, 1] over the front.</p>
<h2>The designs to choose from</h2>
<table><tr><th></th><th>why listed</th>{head}</tr>
{chr(10).join(rows)}
</table>
{nuts}
<h2>Coverage plateaus</h2>
<ul>{plateau or "<li>No coverage is shared by enough designs to make a plateau.</li>"}</ul>
<h2>Pareto plot</h2>
<img alt="coverage against length and shoulder effort" src="data:image/png;base64,{image}">
</body></html>
"""
