"""MkDocs hook: the manual's figures, drawn at build time from the shipped scenes by the
package's own figure code, so that a picture cannot show what the code no longer does.

Each figure becomes `figures/NAME.png` in the site (pages link `figures/NAME.png` relative
to docs/). Nothing is written into docs/. A figure is drawn again only when what it is
drawn from changes: it is kept in `.cache/figures/` under the hash of the package's
sources and extension, the shipped scenes, designs and catalogues, and this file.
"""

from __future__ import annotations

import functools
import hashlib
import io
import time
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[2]
CACHE = ROOT / ".cache" / "figures"
INPUTS = ("python/nutarm/**/*.py", "python/nutarm/*.so", "scenes/**/*.toml", "designs/*",
          "catalogues/*", "docs/hooks/figures.py")  # fmt: skip
"""What the figures are drawn from (globs under the root): their hash keys the cache."""


def inputs_hash() -> str:
    h = hashlib.sha256()
    for pattern in INPUTS:
        for path in sorted(ROOT.glob(pattern)):
            if path.is_file():
                h.update(str(path.relative_to(ROOT)).encode())
                h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _fig_png(fig) -> bytes:
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()


def task_posture() -> bytes:
    """The plinth's `top` nut: the chosen posture, its approach line, side and top views."""
    import nutarm
    from nutarm.drawing import task_view

    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(ROOT / "scenes/tasks/plinth.toml")
    nut = next(n for n in scene.nuts if n.name == "side")
    r = arm.check_task(scene, nut)
    shown = task_view.failing_posture(arm, scene, nut, r)
    return _fig_png(task_view.posture_figure(scene, arm, nut, r, shown))


@functools.cache
def _bolt2_plan():
    import numpy as np

    import nutarm

    arm = nutarm.nut_arm(
        velocities=[1, 1, 0.5, 2], accelerations=[2, 2, 1, 4], efforts=[60, 60, 80, 30]
    )
    scene = nutarm.Scene.load(ROOT / "scenes/flange.toml")
    return arm, scene, arm.plan_task(scene, "bolt2", start=np.zeros(4))


def plan_views() -> bytes:
    """The flange's bolt2: the tool's path in side and top views."""
    from nutarm.drawing import motion_figures as figures

    arm, scene, plan = _bolt2_plan()
    return figures.views(arm, scene, plan)


def plan_timeline() -> bytes:
    """The same plan's positions, speeds and efforts against their limits over time."""
    from nutarm.drawing import motion_figures as figures

    arm, _, plan = _bolt2_plan()
    return figures.timeline(arm, plan)


def capability_map() -> bytes:
    """The nut arm's reachability index, 5 cm cells, 200 bolt directions, 10° tolerance."""
    import numpy as np

    import nutarm
    from nutarm.drawing import capability

    cmap = nutarm.nut_arm().capability_map(
        resolution=0.05, directions=200, tolerance=np.radians(10)
    )
    return _fig_png(capability.figure(cmap, title="nut arm, 5 cm cells, 10° tolerance"))


def pareto_front() -> bytes:
    """designs/flange_sweep.toml cut to 32 designs: coverage against length and effort."""
    import dataclasses

    from nutarm import design
    from nutarm.design import report, spec

    s = spec.load(ROOT / "designs/flange_sweep.toml")
    s = dataclasses.replace(s, count=32)
    return report.plot(design.sweep(s))


@functools.cache
def _flange_job():
    """docs/job.md's job: scenes/flange_job.toml's [[job]], its arm and start."""
    import numpy as np

    import nutarm
    from nutarm.cli.job import file_job

    arm = nutarm.nut_arm(
        velocities=[1, 1, 0.5, 2], accelerations=[2, 2, 1, 4], efforts=[60, 60, 80, 30]
    )
    scene = nutarm.Scene.load(ROOT / "scenes/flange_job.toml")
    start = np.radians([0, 30, 0, -30])
    return arm.plan_job(scene, start=start, **file_job(scene, None))


def job_timeline() -> bytes:
    """The flange job's timeline: nut by nut, pass by pass, coloured by segment."""
    from nutarm.drawing import job_figures as figures

    return figures.timeline(_flange_job())


def job_order() -> bytes:
    """The flange job's first pass drawn on its fitted bolt circle."""
    from nutarm.drawing import job_figures as figures

    return figures.order_on_circle(_flange_job(), 0)


def placement_map() -> bytes:
    """The wheel hub's coverage map: `nutarm place` as docs/placement.md runs it."""
    import nutarm
    from nutarm.cli.place import coverage_figure

    scene = nutarm.Scene.load(ROOT / "scenes/tasks/wheel_hub.toml")
    p = nutarm.place(nutarm.nut_arm(), scene, region=(0, 1.6, -0.6, 0.8), yaws=8, resolution=0.05)
    return coverage_figure(p, scene, scene.nuts)


FIGURES = {
    "task-plinth-side": task_posture,
    "plan-bolt2-views": plan_views,
    "plan-bolt2-timeline": plan_timeline,
    "capability-map": capability_map,
    "pareto-front": pareto_front,
    "job-timeline": job_timeline,
    "job-order": job_order,
    "placement-map": placement_map,
}


def on_files(files, config):
    import matplotlib

    matplotlib.use("Agg")
    key = inputs_hash()
    CACHE.mkdir(parents=True, exist_ok=True)
    for name, make in FIGURES.items():
        t = time.perf_counter()
        kept = CACHE / f"{name}-{key}.png"
        if kept.is_file():
            png, how = kept.read_bytes(), "cached"
        else:
            png, how = make(), "drawn"
            for old in CACHE.glob(f"{name}-*.png"):
                old.unlink()
            kept.write_bytes(png)
        files.append(File.generated(config, f"figures/{name}.png", content=png))
        print(f"figure {name}: {how} in {time.perf_counter() - t:.1f} s")
    return files
