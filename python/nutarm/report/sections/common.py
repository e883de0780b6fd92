"""What the report's sections share: their context, number formats, the poses they
evaluate and the manipulability index. Every number here is computed, none typed (the
seed's own printed numbers come from `seed.py`).

For the nut arm the sections evaluate the seed's configurations, with its slider value "1"
read in its own length unit (0.1 m), so that they and the seed-vs-nutarm table describe
the same poses. For any other arm they evaluate home and one analysis pose: the user's
(`--q`), else `default_q`.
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


DEFAULT_WRENCH = np.array([0.0, 0.0, 0.0, 0.0, 0.0, -10.0])
"""Any arm's default tool wrench, world frame: the tool presses 10 N straight down."""


@dataclass
class Context:
    robot: Robot
    is_nut_arm: bool
    out: Path
    quick: bool
    progress: Callable[[str], None]
    name: str = "the arm"
    """How the text names the arm (the model file, its chain)."""
    q: np.ndarray | None = None
    """The analysis pose chosen by the user (rad, m), or None for the default."""
    wrench: np.ndarray | None = None
    """The tool wrench (m, f) chosen by the user, in `frame`; None for the default."""
    frame: str = "world"

    def figure(self, name: str) -> Path:
        return self.out / name

    def pose(self, nut_arm_default: str) -> tuple[str, np.ndarray]:
        """(name, q) of the pose a section analyses: the user's, else the seed's
        configuration `nut_arm_default` for the nut arm, else `default_q`."""
        if self.q is not None:
            return "the chosen pose", self.q
        if self.is_nut_arm:
            return nut_arm_default, configurations(self.robot, True)[nut_arm_default]
        return DEFAULT_POSE, default_q(self.robot)


DEFAULT_POSE = "the default pose"
DEFAULT_POSE_RULE = (
    "revolute joints at 30° (or mid-range where 30° is outside the limits), sliders "
    "mid-range; `--q` chooses another"
)


def default_q(robot: Robot) -> np.ndarray:
    """A generic pose away from home, whose straight-out or folded links are often
    singular: see `DEFAULT_POSE_RULE`."""
    lo, hi = finite_limits(robot)
    q = (lo + hi) / 2
    for i, kind in enumerate(robot.joint_types):
        if kind != "prismatic" and lo[i] <= math.radians(30) <= hi[i]:
            q[i] = math.radians(30)
    return q


def characteristic_length(robot: Robot) -> float:
    """The arm's length at home: the summed distances between successive joint origins
    and the tool (m), at least 1 mm."""
    frames = robot.fk_frames(np.zeros(robot.dof), limits="ignore")
    points = np.vstack([np.zeros(3), frames[:, :3, 3]])
    return max(float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum()), 1e-3)


def manipulability_index(robot: Robot, q: np.ndarray, length: float) -> np.ndarray:
    """Dimensionless translational manipulability, shape q.shape[:-1]: √det(J̃ J̃ᵀ) (or
    √det(J̃ᵀ J̃) for fewer than 3 joints), J̃ the world Jacobian's v rows with each
    revolute column (m/rad) divided by `length` and prismatic columns (m/m) kept."""
    jv = robot.jacobian(q, "world", limits="ignore")[..., 3:, :]
    scale = np.array([1.0 if k == "prismatic" else 1.0 / length for k in robot.joint_types])
    j = jv * scale
    jt = np.swapaxes(j, -1, -2)
    gram = j @ jt if robot.dof >= 3 else jt @ j
    return np.sqrt(np.abs(np.linalg.det(gram)))


def wrench_text(wrench: np.ndarray, frame: str) -> str:
    m, f = wrench[:3], wrench[3:]
    return f"F = (m {vec(m, 3)} N·m, f {vec(f, 3)} N) in the {frame} frame"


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


def configurations(
    robot: Robot, is_nut_arm: bool, chosen: np.ndarray | None = None
) -> dict[str, np.ndarray]:
    """The configurations the sections evaluate: the seed's for the nut arm, home and the
    default pose for another; the user's chosen pose added to either."""
    if is_nut_arm:
        configs = {
            "home": np.zeros(4),
            "Fig. 7 case 1": seed_q_si(seed.FIG7_CASE1),
            "Fig. 7 case 2 / Fig. 6": seed_q_si(seed.FIG6),
            "statics θ_g": seed_q_si(seed.STATICS),
        }
    else:
        configs = {"home": np.zeros(robot.dof)}
        if chosen is None:
            configs[DEFAULT_POSE] = default_q(robot)
    if chosen is not None:
        configs["the chosen pose"] = np.asarray(chosen, dtype=float)
    return configs


def finite_limits(robot: Robot) -> tuple[np.ndarray, np.ndarray]:
    """Joint limits, finite where a joint has none (`Robot.sampling_limits`)."""
    lo, hi = robot.sampling_limits.T
    return lo, hi
