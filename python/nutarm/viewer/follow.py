"""The drag gizmo's inverse kinematics: each target is solved from the current posture so
that the arm follows without jumping to another branch.

The nut arm's family (base yaw, then pitch–slide–pitch in a vertical plane) has a closed
form (`robot.has_closed_form`): the core solves the gizmo's pose, the tool point exactly
and the reachable orientation nearest the gizmo's, from the current posture. Other chains
use the core's Levenberg–Marquardt solver started at the current posture, without random
restarts (a restart could land on another branch). A target that cannot be reached leaves
the posture as it was and says why."""

from __future__ import annotations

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


class Follower:
    def __init__(self, robot: nutarm.Robot) -> None:
        self.robot = robot
        self.closed_form = robot.has_closed_form

    def solve(self, target: np.ndarray, q_now: np.ndarray) -> Follow:
        target = np.asarray(target, float)
        q_now = np.asarray(q_now, float)
        if self.closed_form:
            return self._closed_form(target, q_now)
        return self._numeric(target, q_now)

    def _closed_form(self, target: np.ndarray, q_now: np.ndarray) -> Follow:
        # A pose has one solution at most: the core picks its branch and pitch.
        sol = self.robot.ik_closed_form(target, q_near=q_now)
        hit = next((b.q for b in sol.branches if b.within_limits), None)
        if hit is None:
            return Follow(q_now, False, sol.reason or "no branch within the joint limits")
        return Follow(np.asarray(hit, float), True, None)

    def _numeric(self, target: np.ndarray, q_now: np.ndarray) -> Follow:
        res = self.robot.ik(target, task="pose", q0=q_now, restarts=0)
        if res.converged:
            return Follow(np.asarray(res.q, float), True, None)
        return Follow(q_now, False, res.reason)
