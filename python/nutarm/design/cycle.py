"""The job's cycle time as a design column (`[job]` in a sweep file).

```toml
[job]
scene = "../scenes/flange_job.toml"   # default: the first [tasks] scene
name = "flange"            # the scene's [[job]] (default: its first; none: every nut, star)
nuts = ["bolt0", "bolt4"]  # or the job's nuts, its pattern and passes (%), as `nutarm job`
start = [0, 28.6, 0, -28.6]  # deg, m for the slider (default 0: home)
dwell = 1.0                # s held at each seat
seed = 0                   # the planner's
```

Each design whose arm can tighten every one of the job's nuts (the sweep's verdict-only
task check, cheap) gets the job planned and timed (`robot.plan_job`, as `nutarm job` does);
`cycle_time` is that plan's duration in seconds, empty (NaN) where the design misses a nut
of the job or the planner finds no plan. Timing needs the arm's velocity and acceleration
limits: `[fixed] velocities`, `accelerations`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import nutarm

KEYS = ("scene", "name", "nuts", "pattern", "passes", "check_pass", "start", "dwell", "seed")
COLUMN = "cycle_time"


@dataclass(frozen=True)
class CycleJob:
    """A checked `[job]`: the scene, plan_job's keyword arguments and the start (rad, m)."""

    path: Path
    scene: nutarm.Scene
    options: dict
    start: tuple[float, ...]
    """In the units of the first design's joints (rad, m); a wrist design's wrist starts
    at 0 where `start` names only the four joints."""

    @property
    def nuts(self) -> list[str]:
        return list(self.options.get("nuts") or [n.name for n in self.scene.nuts])

    def start_for(self, robot: nutarm.Robot) -> np.ndarray:
        q = np.zeros(robot.dof)
        q[: min(len(self.start), robot.dof)] = self.start[: robot.dof]
        return q

    def plan(self, robot: nutarm.Robot):
        """The design's job plan (raises PlanningError where it has none)."""
        return robot.plan_job(self.scene, start=self.start_for(robot), **self.options)

    def cycle_time(self, robot: nutarm.Robot) -> float:
        """The plan's duration (s); NaN where a nut of the job is infeasible for this arm
        (checked first, without planning) or no plan is found."""
        feasible = robot.task_verdicts(self.scene).feasible
        names = [n.name for n in self.scene.nuts]
        if not all(feasible[names.index(n)] for n in self.nuts):
            return math.nan
        try:
            return float(self.plan(robot).duration)
        except nutarm.PlanningError:
            return math.nan


def read(table: dict, folder: Path, scenes: tuple[Path, ...], arm: nutarm.Robot, fail) -> CycleJob:
    """`[job]` checked against its scene and the sweep's first arm (`arm`)."""
    from nutarm.job.pattern import PATTERNS

    scene_name = table.get("scene")
    if scene_name is None:
        path = scenes[0]
    elif not isinstance(scene_name, str):
        raise fail("job.scene", f"{scene_name!r}: give a scene file name")
    else:
        path = (folder / scene_name).resolve()
        if not path.is_file():
            raise fail("job.scene", f"'{scene_name}' (read as {path}): no such file")
    try:
        scene = nutarm.Scene.load(path)
    except nutarm.NutarmError as e:
        raise fail("job.scene", str(e)) from None
    options = _scene_job(scene, table.get("name"), fail)
    known = [n.name for n in scene.nuts]
    if "nuts" in table:
        nuts = table["nuts"]
        if not (isinstance(nuts, list) and nuts and all(isinstance(n, str) for n in nuts)):
            raise fail("job.nuts", f"{nuts!r}: give a list of nut names")
        for n in nuts:
            if n not in known:
                raise fail("job.nuts", f"'{n}': the scene has no such nut ({', '.join(known)})")
        options["nuts"] = nuts
    if "pattern" in table:
        if table["pattern"] not in PATTERNS:
            raise fail("job.pattern", f"{table['pattern']!r}: give one of {', '.join(PATTERNS)}")
        options["pattern"] = table["pattern"]
    if "passes" in table:
        p = table["passes"]
        if not (isinstance(p, list) and p and all(_number(x) and 0 < x <= 100 for x in p)):
            raise fail("job.passes", f"{p!r}: give the torque per pass in % of the nut's, (0, 100]")
        options["passes"] = [x / 100 for x in p]
    if "check_pass" in table:
        if not isinstance(table["check_pass"], bool):
            raise fail("job.check_pass", f"{table['check_pass']!r}: give true or false")
        options["check_pass"] = table["check_pass"]
    dwell, seed = table.get("dwell", 1.0), table.get("seed", 0)
    if not (_number(dwell) and dwell >= 0):
        raise fail("job.dwell", f"{dwell!r}: give a duration in seconds, ≥ 0")
    if not (isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0):
        raise fail("job.seed", f"{seed!r}: give a whole number ≥ 0")
    options |= {"dwell": float(dwell), "seed": seed}
    start = _start(table.get("start"), arm, fail)
    for k, kind in enumerate(("velocity", "acceleration")):
        limits = arm.velocity_limits if k == 0 else arm.acceleration_limits
        if not np.all(np.isfinite(limits)):
            key = "fixed.velocities" if k == 0 else "fixed.accelerations"
            raise fail(key, f"the job's cycle time needs every joint's {kind} limit: give them")
    job = CycleJob(path, scene, options, start)
    try:  # the pattern's own checks (a star needs a multiple of 4 nuts), before any work
        if options.get("pattern", "star") == "star":
            from nutarm.job.pattern import star_order

            star_order([scene.nut(n) for n in job.nuts])
    except nutarm.NutarmError as e:
        raise fail("job.pattern", str(e)) from None
    return job


def _number(x) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)


def _scene_job(scene: nutarm.Scene, name, fail) -> dict:
    """plan_job's arguments from the scene's [[job]] (as `nutarm job --name`)."""
    jobs = scene.jobs
    if name is not None:
        found = [j for j in jobs if j["name"] == name]
        if not found:
            have = ", ".join(j["name"] for j in jobs) or "none"
            raise fail("job.name", f"'{name}': the scene has no such [[job]] (its jobs: {have})")
        jobs = found
    if not jobs:
        return {}
    j = jobs[0]
    return {k: j[k] for k in ("pattern", "passes", "check_pass")} | (
        {"nuts": j["nuts"]} if j["nuts"] else {}
    )


def _start(value, arm: nutarm.Robot, fail) -> tuple[float, ...]:
    """`start` in degrees (m for the slider) → rad, m; default home (zeros)."""
    if value is None:
        return (0.0,) * arm.dof
    if not (isinstance(value, list) and all(_number(x) for x in value)) or len(value) not in (
        4,
        arm.dof,
    ):
        raise fail("job.start", f"{value!r}: give {arm.dof} numbers, deg (m for the slider)")
    return tuple(
        float(x) if t == "prismatic" else math.radians(x)
        for x, t in zip(value, arm.joint_types, strict=False)
    )
