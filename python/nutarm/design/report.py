"""What a sweep leaves behind: designs.csv, pareto.csv, pareto.png, summary.html (see
`nutarm.design.summary`) and chosen.toml, the chosen design's model file (`decide.chosen`);
with a `[job]`, chosen_job.json, the chosen design's job plan (`plan.to_json`), where it
has one."""

from __future__ import annotations

import io
import math
from pathlib import Path

import numpy as np

from nutarm.design.spec import Sweep


def cell(x: float) -> str:
    """A CSV cell: the shortest text that reads back as the same double; empty for NaN."""
    return "" if math.isnan(x) else repr(float(x))


def write_csv(path: Path, columns: list[str], rows: np.ndarray, index: np.ndarray) -> None:
    with path.open("w", encoding="utf-8", newline="\n") as f:
        f.write(",".join(["design", *columns]) + "\n")
        for i, row in zip(index, rows, strict=True):
            f.write(",".join([str(int(i)), *map(cell, row)]) + "\n")


def write(result, sweep: Sweep, folder: Path) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    index = np.arange(len(result.rows))
    write_csv(folder / "designs.csv", result.headers(), result.rows, index)
    write_csv(folder / "pareto.csv", result.headers(), result.rows[result.pareto], result.pareto)
    import nutarm
    from nutarm.design import explain, summary

    knee = summary.knee(result, sweep)
    png = plot(result, sweep, knee)
    (folder / "pareto.png").write_bytes(png)
    scenes = [nutarm.Scene.load(p) for p in sweep.scenes]
    page = summary.page(result, sweep, png, scenes, comparison(result))
    (folder / "summary.html").write_text(page, encoding="utf-8")
    if knee is not None:
        text = explain.model_file(sweep, result.rows[knee], f"design_{knee}")
        (folder / "chosen.toml").write_text(text, encoding="utf-8")
    write_job(sweep, result, knee, folder / "chosen_job.json")


def write_job(sweep: Sweep, result, design: int | None, path: Path) -> None:
    """The design's job plan, planned again (the same seed, so the same plan whose
    duration is its cycle_time); nothing where the sweep has no job or it has no plan."""
    import nutarm
    from nutarm.design.evaluate import build_robot

    path.unlink(missing_ok=True)
    if sweep.job is None or design is None or not np.isfinite(result.column("cycle_time")[design]):
        return
    row = result.rows[design]
    robot = build_robot(sweep.design(row[: len(sweep.names)]), sweep.fixed)
    try:
        plan = sweep.job.plan(robot)
    except nutarm.PlanningError:
        return
    plan.to_json(path)


def _effort_columns(result) -> list[str]:
    return [c for c in result.columns if c.startswith("effort_") and c != "effort_ratio"]


def plot(result, sweep: Sweep | None = None, knee: int | None = None) -> bytes:
    """Coverage against two minimised columns (the sweep's first two minimised
    objectives; by default length and the shoulder's effort): every design in grey, the
    Pareto designs coloured by the second, the seed's arm as a star, the knee ringed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    shoulder = next(
        (c for c in _effort_columns(result) if "shoulder" in c), _effort_columns(result)[0]
    )
    cols = ["length", shoulder]
    if sweep is not None and sweep.objectives.given:
        own = [c for c in sweep.objectives.minimize if c != "coverage"]
        cols = (own + [c for c in cols if c not in own])[:2]
    cov = result.column("coverage")
    xs = [result.column(c) for c in cols]
    front = result.pareto
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), constrained_layout=True)
    for ax, x, col in zip(axes, xs, cols, strict=True):
        unit = result.units[result.columns.index(col)]
        ax.scatter(x, 100 * cov, s=9, c="0.75", label="designs")
        sc = ax.scatter(
            x[front],
            100 * cov[front],
            s=26,
            c=xs[1][front],
            cmap="viridis",
            edgecolors="k",
            linewidths=0.4,
            label="Pareto designs",
        )
        ax.scatter(
            [result.seed[result.columns.index(col)]],
            [100 * result.seed[result.columns.index("coverage")]],
            marker="*",
            s=220,
            c="crimson",
            edgecolors="k",
            label="the seed's arm",
        )
        if knee is not None:
            ring = {"s": 260, "facecolors": "none", "edgecolors": "C3", "linewidths": 2}
            ax.scatter([x[knee]], [100 * cov[knee]], label=f"chosen (design {knee})", **ring)
        ax.set_xlabel(
            "total length L0 + L1 + travel + L3 (m)" if col == "length" else f"{col} ({unit})"
        )
        ax.set_ylabel("coverage (% of nuts feasible)")
        ax.grid(alpha=0.3)
    fig.colorbar(sc, ax=axes[1], label=f"{cols[1]} ({result.units[result.columns.index(cols[1])]})")
    axes[0].legend(loc="lower right", fontsize=8)
    what = (
        sweep.objectives.text(result.columns)
        if sweep is not None and sweep.objectives.given
        else "coverage ↑, length ↓, efforts ↓"
    )
    fig.suptitle(f"{len(result.rows)} designs, {len(front)} on the Pareto front ({what})")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def best(result) -> np.ndarray:
    """The Pareto designs by coverage (highest first), then length (shortest first)."""
    front = result.pareto
    cov, length = result.column("coverage")[front], result.column("length")[front]
    return front[np.lexsort((length, -cov))]


def comparison(result) -> str:
    """One sentence: the seed's coverage, and the best design's beside it."""
    c = result.columns.index("coverage")
    seed_cov = result.seed[c]
    text = f"The seed's arm tightens {100 * seed_cov:.0f} % of these nuts"
    if not len(result.pareto):
        return text + "."
    top = result.rows[best(result)[0]]
    # Every objective the front ranks on is named (coverage, each effort, length).
    changes = []
    for col in _effort_columns(result):
        j = result.columns.index(col)
        joint = col.removeprefix("effort_").replace("_", " ")
        unit = result.units[j]
        if math.isnan(top[j]):
            changes.append(f"no {joint} effort known (no feasible nut)")
        elif math.isnan(result.seed[j]) or abs(result.seed[j]) < 1e-6:
            # An effort the seed's arm barely needs (a yaw joint facing a vertical
            # bolt's plane, 1e-16 N·m) makes no ratio worth reading: give the value.
            seed = "none feasible" if math.isnan(result.seed[j]) else "about 0"
            changes.append(f"{joint} effort {top[j]:.2f} {unit} (the seed's arm: {seed})")
        else:
            r = top[j] / result.seed[j] - 1
            changes.append(
                f"{abs(100 * r):.0f} % {'less' if r < 0 else 'more'} {joint} effort "
                f"({top[j]:.2f} {unit} against {result.seed[j]:.2f})"
            )
    length = result.columns.index("length")
    r = top[length] / result.seed[length] - 1
    changes.append(f"{abs(100 * r):.0f} % {'shorter' if r < 0 else 'longer'}")
    if "cycle_time" in result.columns:
        j = result.columns.index("cycle_time")
        own, seed = (
            f"{x:.2f} s" if math.isfinite(x) else "no plan" for x in (top[j], result.seed[j])
        )
        changes.append(f"its job {own} (the seed's arm: {seed})")
    return text + f"; the best design here {100 * top[c]:.0f} %, with " + ", ".join(changes) + "."
