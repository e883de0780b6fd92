"""Motor sizing from timed motions: per joint the peak and RMS effort, the peak speed,
the peak mechanical power and the holding effort, and the smallest catalogue drive that
covers them with a safety factor.

A drive covers a joint when, at its output (motor × ratio × efficiency for torque,
speed / ratio for speed):
  rated ≥ SF · max(RMS effort, holding effort)   (continuous duty: heating),
  peak  ≥ SF · peak effort,
  speed ≥ SF · peak joint speed.
"Smallest" is the lowest rated output torque (or force) among those that cover it.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from nutarm import NutarmError

if TYPE_CHECKING:
    from nutarm import Robot
    from nutarm.motion.timing import Trajectory

SAFETY = 1.5
"""The default safety factor on every requirement."""


@dataclass(frozen=True)
class JointDuty:
    """What one joint's motor must deliver (N·m or N; rad/s or m/s; W)."""

    joint: str
    peak_effort: float
    rms_effort: float
    peak_speed: float
    peak_power: float
    holding_effort: float


def duty(
    robot: Robot, trajectories: list[Trajectory], holding: np.ndarray | None = None
) -> list[JointDuty]:
    """Per joint over every trajectory; RMS is time-weighted (trapezoid) over all of them.
    `holding`: the efforts while the arm holds still at work (tightening: a task plan's
    ``plan.holding()``); default the gravity efforts at the last trajectory's end."""
    if not trajectories:
        raise NutarmError("sizing needs at least one trajectory")
    tau = np.concatenate([t.efforts for t in trajectories])
    qd = np.concatenate([t.qd for t in trajectories])
    energy = sum(_integral(t.t, t.efforts**2) for t in trajectories)
    total = sum(t.duration for t in trajectories)
    rms = np.sqrt(energy / total) if total > 0 else np.abs(tau).max(axis=0)
    if holding is None:
        holding = robot.gravity_torques(trajectories[-1].q[-1], limits="ignore")
    power = np.abs(tau * qd).max(axis=0)
    return [
        JointDuty(name, *map(float, row))
        for name, *row in zip(
            robot.joint_names,
            np.abs(tau).max(axis=0),
            rms,
            np.abs(qd).max(axis=0),
            power,
            np.abs(np.asarray(holding, dtype=float)),
            strict=True,
        )
    ]


def _integral(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    if len(t) < 2:
        return np.zeros(y.shape[1])
    return (0.5 * (y[1:] + y[:-1]) * np.diff(t)[:, None]).sum(axis=0)


@dataclass(frozen=True)
class Drive:
    """A catalogue entry (see catalogues/example_drives.toml for the fields)."""

    name: str
    kind: str
    rated_torque: float
    peak_torque: float
    speed: float
    ratio: float
    efficiency: float

    @property
    def rated_out(self) -> float:
        return self.rated_torque * self.ratio * self.efficiency

    @property
    def peak_out(self) -> float:
        return self.peak_torque * self.ratio * self.efficiency

    @property
    def speed_out(self) -> float:
        return self.speed / self.ratio


FIELDS = ("rated_torque", "peak_torque", "speed", "ratio", "efficiency")


def load_catalogue(path: str | Path) -> list[Drive]:
    """The drives of a TOML catalogue; a missing or bad field names the entry and key."""
    with open(path, "rb") as f:
        data = tomllib.load(f)
    drives = []
    for i, entry in enumerate(data.get("drive", [])):
        who = f"{path}: drive {i} ('{entry.get('name', '?')}')"
        for key in FIELDS:
            value = entry.get(key)
            if not isinstance(value, int | float) or not np.isfinite(value) or value <= 0:
                raise NutarmError(f"{who}: {key} = {value!r}: give a positive number")
        if entry["efficiency"] > 1:
            raise NutarmError(f"{who}: efficiency = {entry['efficiency']}: at most 1")
        kind = entry.get("kind", "rotary")
        if kind not in ("rotary", "linear"):
            raise NutarmError(f"{who}: kind = {kind!r}: give 'rotary' or 'linear'")
        drives.append(
            Drive(str(entry.get("name", f"drive {i}")), kind, *(entry[k] for k in FIELDS))
        )
    if not drives:
        raise NutarmError(f"{path}: no [[drive]] entries")
    return drives


def pick(
    robot: Robot, duties: list[JointDuty], drives: list[Drive], safety: float = SAFETY
) -> list[Drive | None]:
    """The smallest covering drive per joint (None when none covers it)."""
    kinds = ["linear" if k == "prismatic" else "rotary" for k in robot.joint_types]
    out: list[Drive | None] = []
    for d, kind in zip(duties, kinds, strict=True):
        ok = [
            x
            for x in drives
            if x.kind == kind
            and x.rated_out >= safety * max(d.rms_effort, d.holding_effort)
            and x.peak_out >= safety * d.peak_effort
            and x.speed_out >= safety * d.peak_speed
        ]
        out.append(min(ok, key=lambda x: x.rated_out) if ok else None)
    return out
