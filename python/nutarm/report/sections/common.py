"""What the report's sections share: their context, number formats and the seed's
configurations. The sections mirror the seed; every number here is computed, none typed
(the seed's own printed numbers come from `seed.py`).

The seed's configurations are used with its slider value "1" read in its own length unit
(0.1 m), so that these sections and the seed-vs-nutarm table describe the same poses.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from nutarm import Robot
from nutarm.report import seed

G = 9.81


@dataclass
class Context:
    robot: Robot
    is_nut_arm: bool
    out: Path
    quick: bool
    progress: Callable[[str], None]

    def figure(self, name: str) -> Path:
        return self.out / name


def num(x: float, digits: int = 4) -> str:
    s = f"{x:.{digits}f}"
    return s[1:] if s.startswith("-") and float(s) == 0 else s


def vec(v, digits: int = 4) -> str:
    v = np.atleast_1d(np.asarray(v, dtype=float))
    if v.ndim == 1:
        return "(" + ", ".join(num(x, digits) for x in v) + ")"
    return "[" + "; ".join(vec(r, digits) for r in v) + "]"


def mat(m, digits: int = 4) -> str:
    cells = [[num(x, digits) for x in row] for row in np.atleast_2d(m)]
    w = max(len(c) for row in cells for c in row)
    return "\n".join("  ".join(c.rjust(w) for c in row) for row in cells)


def q_text(robot: Robot, q) -> str:
    return (
        "("
        + ", ".join(
            f"{v:.4g} m" if k == "prismatic" else f"{math.degrees(v):.4g}°"
            for v, k in zip(q, robot.joint_types, strict=True)
        )
        + ")"
    )


def effort_unit(kind: str) -> str:
    return "N" if kind == "prismatic" else "N·m"


def seed_q_si(q_seed: np.ndarray) -> np.ndarray:
    """A seed configuration with its slider converted from seed units to metres."""
    q = np.array(q_seed, dtype=float)
    q[2] *= seed.SEED_UNIT_M
    return q


def configurations(robot: Robot, is_nut_arm: bool) -> dict[str, np.ndarray]:
    """The configurations the sections evaluate: the seed's for the nut arm."""
    if is_nut_arm:
        return {
            "home": np.zeros(4),
            "Fig. 7 case 1": seed_q_si(seed.FIG7_CASE1),
            "Fig. 7 case 2 / Fig. 6": seed_q_si(seed.FIG6),
            "statics θ_g": seed_q_si(seed.STATICS),
        }
    lo, hi = finite_limits(robot)
    rng = np.random.default_rng(5)
    return {"home": np.zeros(robot.dof), "random (seed 5)": rng.uniform(lo, hi)}


def finite_limits(robot: Robot) -> tuple[np.ndarray, np.ndarray]:
    """Joint limits, finite where a joint has none (`Robot.sampling_limits`)."""
    lo, hi = robot.sampling_limits.T
    return lo, hi
