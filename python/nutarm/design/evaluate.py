"""One design's answer over the sweep's nuts: the only place the sweep asks the task check.

A design row is: the design variables, then `coverage` (the fraction of the nuts that the
arm can tighten), the effort each joint needs at its worst feasible nut (max |τ|, N·m or
N; NaN where no nut is feasible), then `length` = L0 + L1 + travel + L3 (m), the arm's
reach with the slider out, which the boom's and slider's lengths cost; with a `[job]`,
its `cycle_time` (s, NaN where the design has no plan: `design.cycle`); with drive
variables, then each joint's peak bearing loads (see `evaluate_bearings`), from which
`drives.extend` makes designs.csv's drive columns.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

import nutarm
from nutarm.design.cycle import CycleJob

ROBOT_KEYWORDS = ("masses", "radii", "efforts", "velocities", "accelerations")
"""What `[fixed]` passes straight to nut_arm(...)."""

SLIDER = 2
"""The nut arm's slider: joint 2, whose upper limit is the design's travel."""

WRIST_LIMITS = (-np.pi / 2, np.pi / 2)
"""A design's wrist turns ±90° (the socket never points back along the forearm)."""


@functools.cache
def _seed_limits() -> np.ndarray:
    """The built-in arm's joint limits (built once: a nut arm costs its geometry)."""
    return nutarm.nut_arm().limits


def build_robot(design: dict[str, float], fixed: dict[str, object]) -> nutarm.Robot:
    """The nut arm of one design: lengths (L0, L1, L3), slider limits [0, travel], mounted
    at (base_x, base_y, base_z) turned base_yaw degrees about +z."""
    limits = _seed_limits().copy()
    limits[SLIDER] = (0.0, design["travel"])
    kwargs = {k: fixed[k] for k in ROBOT_KEYWORDS if k in fixed}
    if "masses" in kwargs:
        kwargs["masses"] = tuple(kwargs["masses"])
    if design.get("wrist", 0.0) >= 0.5:
        limits = np.vstack([limits, WRIST_LIMITS])
        kwargs["wrist"] = {"length": design["wrist_length"], "limits": WRIST_LIMITS}
    robot = nutarm.nut_arm((design["L0"], design["L1"], design["L3"]), limits=limits, **kwargs)
    x, y, z, yaw = (design.get(k, 0.0) for k in ("base_x", "base_y", "base_z", "base_yaw"))
    if (x, y, z, yaw) == (0.0, 0.0, 0.0, 0.0):
        return robot
    c, s = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
    return robot.with_base([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1]])


def length(design: dict[str, float]) -> float:
    return design["L0"] + design["L1"] + design["travel"] + design["L3"]


@dataclass(frozen=True)
class Job:
    """What every chunk of a sweep shares; pickled with each chunk sent to a Dask worker."""

    names: tuple[str, ...]
    designs: np.ndarray
    base: dict[str, float]
    """The values of the variables not sampled (fixed, else the seed's)."""
    fixed: dict[str, object]
    scenes: tuple[nutarm.Scene, ...]
    bearings: bool = False
    """Whether each row ends with the peak bearing loads (`evaluate_bearings`)."""
    cycle: CycleJob | None = None
    """The sweep's `[job]`, planned for each design that covers its nuts."""

    def design(self, i: int) -> dict[str, float]:
        return {**self.base, **dict(zip(self.names, map(float, self.designs[i]), strict=True))}


def nut_results(robot: nutarm.Robot, scene: nutarm.Scene) -> tuple[np.ndarray, np.ndarray]:
    """(feasible (nuts,), efforts (nuts, dof); NaN rows where infeasible) for every nut of
    the scene, from the core's verdict-only task check (all nuts in one batch): the same
    verdicts and efforts as `check_tasks`, without the reasons' penetration depths."""
    v = robot.task_verdicts(scene)
    return v.feasible, v.efforts


def evaluate(robot: nutarm.Robot, scenes) -> tuple[float, np.ndarray]:
    """(coverage, max |effort| per joint over the feasible nuts, NaN where none)."""
    feasible, efforts = zip(*(nut_results(robot, s) for s in scenes), strict=True)
    feasible, efforts = np.concatenate(feasible), np.concatenate(efforts)
    worst = np.full(robot.dof, np.nan)
    if feasible.any():
        worst = np.abs(efforts[feasible]).max(axis=0)
    return float(feasible.mean()) if len(feasible) else 0.0, worst


def evaluate_bearings(robot: nutarm.Robot, scenes) -> tuple[float, np.ndarray, np.ndarray]:
    """`evaluate`'s (coverage, worst efforts) from check_tasks' postures, and the peak
    (axial, radial, moment) bearing load per joint over the feasible nuts ((dof, 3);
    NaN where none), held at each nut's posture with its tightening wrench and gravity."""
    feasible, efforts, loads = [], [], []
    for scene in scenes:
        for nut, r in zip(scene.nuts, robot.check_tasks(scene), strict=True):
            feasible.append(r.feasible)
            if r.feasible:
                z = np.zeros(robot.dof)
                w = nut.wrench
                b = robot.bearing_loads(r.q, z, z, wrench=w, frame="world", limits="ignore")
                efforts.append(r.efforts)
                loads.append(np.abs(b[:, 1:]))
    if not efforts:
        nan = np.full(robot.dof, np.nan)
        return 0.0, nan, np.full((robot.dof, 3), np.nan)
    worst = np.abs(np.array(efforts)).max(axis=0)
    return float(np.mean(feasible)), worst, np.max(loads, axis=0)


def evaluate_rows(job: Job, start: int, stop: int) -> np.ndarray:
    """Rows start..stop of the sweep's table (see the module's note); with
    `job.bearings`, each row ends with the (dof, 3) peak bearing loads, joint by joint."""
    rows = []
    for i in range(start, stop):
        design = job.design(i)
        robot = build_robot(design, job.fixed)
        # With a wrist in the sweep the columns have its joint: NaN for an arm without one.
        dof = 5 if "wrist" in job.names or job.fixed.get("wrist", 0) >= 0.5 else robot.dof
        pad = dof - robot.dof
        if job.bearings:
            coverage, worst, loads = evaluate_bearings(robot, job.scenes)
            loads = np.pad(loads, ((0, pad), (0, 0)), constant_values=np.nan)
        else:
            (coverage, worst), loads = evaluate(robot, job.scenes), np.zeros((0, 3))
        worst = np.pad(worst, (0, pad), constant_values=np.nan)
        cycle = [] if job.cycle is None else [job.cycle.cycle_time(robot)]
        rows.append([*job.designs[i], coverage, *worst, length(design), *cycle, *loads.ravel()])
    return np.array(rows, dtype=float)
