"""Closed-form inverse kinematics of the nut arm, for the report's IK section.

The tool position is p = (0, 0, L0) + (L1 + q2)·u(q0, q1) + L3·u(q0, q1 + q3) with
u(a, b) = (cos a cos b, sin a cos b, sin b), and the tool's pitch is φ = q1 + q3. A
position alone leaves a one-parameter family (4 joints, 3 equations); fixing the pitch φ
makes it finite: the elbow is then e = p − L3·u(q0, φ), and q0 is atan2(y, x) or that
plus π (reaching over the top), each giving one (q1, q2, q3). Every branch is returned;
`in_limits` says which the joints allow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Branch:
    name: str
    q: np.ndarray
    in_limits: bool


def nut_arm_lengths(robot) -> tuple[float, float, float]:
    """(L0, L1, L3) of a nut arm, read from its screws and home pose: the shoulder screw
    is (0, −1, 0, L0, 0, 0), the elbow's (0, −1, 0, L0, 0, −L1), and M's x is L1 + L3."""
    screws = robot.screws()
    l0, l1 = screws[1][3], -screws[3][5]
    return float(l0), float(l1), float(robot.home[0, 3] - l1)


def wrap(angle: float) -> float:
    """Angle in (−π, π]."""
    return float(np.pi - (np.pi - angle) % (2 * np.pi))


def nut_arm_ik(position, pitch: float, lengths, limits: np.ndarray) -> list[Branch]:
    """All q with tool position `position` and tool pitch q1 + q3 = `pitch`."""
    l0, l1, l3 = lengths
    x, y, z = np.asarray(position, dtype=float)
    base = np.arctan2(y, x) if np.hypot(x, y) > 0 else 0.0
    branches = []
    for name, q0, reach_sign in (("front", base, 1.0), ("over the top", base + np.pi, -1.0)):
        # In the arm's vertical plane at yaw q0: radial r (signed) and height h.
        radial = reach_sign * np.hypot(x, y) - l3 * np.cos(pitch)
        height = z - l0 - l3 * np.sin(pitch)
        q1 = np.arctan2(height, radial)
        q2 = np.hypot(radial, height) - l1
        q = np.array([wrap(q0), q1, q2, wrap(pitch - q1)])
        ok = bool(np.all((q >= limits[:, 0] - 1e-12) & (q <= limits[:, 1] + 1e-12)))
        branches.append(Branch(name, q, ok))
    return branches
