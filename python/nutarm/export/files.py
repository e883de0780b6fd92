"""CSV and JSON samples of a timed plan, SI units named in the header."""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from nutarm import NutarmError


class Plan(Protocol):
    """What the writers read of a plan (`nutarm.motion.Plan`; a job's `JobPlan` adds its
    ``order``, ``pattern``, ``passes``, ``steps`` and ``timeline()``). A protocol, so the
    writers depend on no planner module and the planner's ``to_csv`` & co. can call them."""

    robot: Any
    jerk: Any

    @property
    def trajectory(self) -> Any: ...


FIELDS = ("q", "qd", "qdd", "efforts")
UNITS = {
    "revolute": {"q": "rad", "qd": "rad/s", "qdd": "rad/s^2", "efforts": "N*m"},
    "prismatic": {"q": "m", "qd": "m/s", "qdd": "m/s^2", "efforts": "N"},
}


@dataclass(frozen=True)
class Samples:
    """What a file holds: joint names, times ``t`` (T,) in s, and ``q``, ``qd``, ``qdd``,
    ``efforts`` (T, dof) in SI units (rad or m per joint type)."""

    joint_names: list[str]
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    efforts: np.ndarray


def samples(plan: Plan) -> Samples:
    tr = plan.trajectory
    return Samples(list(plan.robot.joint_names), tr.t, tr.q, tr.qd, tr.qdd, tr.efforts)


def _units(plan: Plan) -> list[dict[str, str]]:
    return [UNITS[k] for k in plan.robot.joint_types]


def header(plan: Plan) -> list[str]:
    """``t [s]``, then per field and joint ``q.base_yaw [rad]`` and so on."""
    names, units = plan.robot.joint_names, _units(plan)
    return ["t [s]"] + [
        f"{f}.{n} [{u[f]}]" for f in FIELDS for n, u in zip(names, units, strict=True)
    ]


def to_csv(plan: Plan, path: str | Path) -> Path:
    """The samples as CSV: one row per sample, the header naming joints and units."""
    s = samples(plan)
    path = Path(path)
    rows = np.column_stack([s.t, s.q, s.qd, s.qdd, s.efforts])
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header(plan))
        w.writerows([[repr(float(x)) for x in row] for row in rows])
    return path


def read_csv(path: str | Path) -> Samples:
    """The samples of a file ``to_csv`` wrote."""
    with Path(path).open(newline="") as f:
        rows = list(csv.reader(f))
    if not rows or not rows[0] or rows[0][0] != "t [s]":
        raise NutarmError(f"{path}: not a nutarm trajectory CSV (its first column is not 't [s]')")
    head, data = rows[0], np.array(rows[1:], dtype=float).reshape(len(rows) - 1, len(rows[0]))
    dof = (len(head) - 1) // len(FIELDS)
    names = [h.split(".", 1)[1].rsplit(" [", 1)[0] for h in head[1 : 1 + dof]]
    cols = [data[:, 1 + k * dof : 1 + (k + 1) * dof] for k in range(len(FIELDS))]
    return Samples(names, data[:, 0], *cols)


def document(plan: Plan) -> dict:
    """The JSON document: joint names, units, rate, duration, the samples, the segments
    in time (``phases``) and, for a job, its order, passes and steps."""
    s = samples(plan)
    tr = plan.trajectory
    doc = {
        "joint_names": s.joint_names,
        "units": {"t": "s", **{f: [u[f] for u in _units(plan)] for f in FIELDS}},
        "rate": tr.rate,
        "duration": tr.duration,
        "timing": "ruckig" if plan.jerk is not None else "toppra",
        "phases": [list(p) for p in tr.phases],
        "t": s.t.tolist(),
        **{f: getattr(s, f).tolist() for f in FIELDS},
    }
    if hasattr(plan, "order"):
        doc["job"] = {
            "pattern": plan.pattern,
            "order": plan.order,
            "passes": plan.passes,
            "steps": [list(x) for x in plan.steps],
            "segments": [
                [seg.name, seg.nut, seg.pass_index, t0, t1] for seg, t0, t1 in plan.timeline()
            ],
        }
    return doc


def to_json(plan: Plan, path: str | Path) -> Path:
    path = Path(path)
    path.write_text(json.dumps(document(plan)))
    return path


def read_json(path: str | Path) -> Samples:
    doc = json.loads(Path(path).read_text())
    try:
        return Samples(
            list(doc["joint_names"]), np.asarray(doc["t"], dtype=float),
            *(np.asarray(doc[f], dtype=float) for f in FIELDS),
        )  # fmt: skip
    except KeyError as e:
        raise NutarmError(f"{path}: not a nutarm trajectory JSON (no {e})") from None
