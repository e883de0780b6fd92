"""The drag gizmo's inverse kinematics: each target is solved from the current posture so
that the arm follows without jumping to another branch.

The nut arm's family (base yaw, then pitch–slide–pitch in a vertical plane) has a closed
form: the gizmo gives the tool point and the tool axis' pitch, and of the branches within
the limits the one nearest the current posture wins. Other chains use the core's
Levenberg–Marquardt solver started at the current posture, without random restarts (a
restart could land on another branch). A target that cannot be reached leaves the posture
as it was and says why."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import nutarm


@dataclass(frozen=True)
class Follow:
    q: np.ndarray
    """The posture to show: the solution, or the posture before the drag."""
    reached: bool
    reason: str | None
    """Why the target was not reached (the core's sentence), else None."""


def has_closed_form(robot: nutarm.Robot) -> bool:
    """Whether the core's closed form takes this chain (it says so by refusing)."""
    try:
        robot.ik_closed_form(robot.home[:3, 3], pitch=0.0)
    except nutarm.NutarmError:
        return False
    return True


def front_pitch(target: np.ndarray) -> float:
    """The closed form's pitch φ of a target pose: the elevation of its tool axis (the
    nut arm's tool x axis, along the boom at home) in the vertical plane through the
    target, measured from the horizontal direction that points away from the base."""
    p, axis = target[:3, 3], target[:3, 0]
    horizontal = np.hypot(p[0], p[1])
    u = p[:2] / horizontal if horizontal > 1e-12 else axis[:2] / (np.hypot(*axis[:2]) or 1.0)
    return math.atan2(axis[2], float(np.dot(axis[:2], u)))


def joint_gap(robot: nutarm.Robot, a: np.ndarray, b: np.ndarray) -> float:
    """How far apart two postures are, revolute joints compared modulo 2π."""
    d = np.asarray(a, float) - np.asarray(b, float)
    for i, kind in enumerate(robot.joint_types):
        if kind != "prismatic":
            d[i] = math.remainder(d[i], 2 * math.pi)
    return float(np.linalg.norm(d))


class Follower:
    def __init__(self, robot: nutarm.Robot) -> None:
        self.robot = robot
        self.closed_form = has_closed_form(robot)

    def solve(self, target: np.ndarray, q_now: np.ndarray) -> Follow:
        target = np.asarray(target, float)
        q_now = np.asarray(q_now, float)
        if self.closed_form:
            return self._closed_form(target, q_now)
        return self._numeric(target, q_now)

    def _closed_form(self, target: np.ndarray, q_now: np.ndarray) -> Follow:
        sol = self.robot.ik_closed_form(target[:3, 3], pitch=front_pitch(target), q_near=q_now)
        within = [b.q for b in sol.branches if b.within_limits]
        if not within:
            return Follow(q_now, False, sol.reason or "no branch within the joint limits")
        best = min(within, key=lambda q: joint_gap(self.robot, q, q_now))
        return Follow(np.asarray(best, float), True, None)

    def _numeric(self, target: np.ndarray, q_now: np.ndarray) -> Follow:
        res = self.robot.ik(target, task="pose", q0=q_now, restarts=0)
        if res.converged:
            return Follow(np.asarray(res.q, float), True, None)
        return Follow(q_now, False, res.reason)
