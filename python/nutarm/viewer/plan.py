"""Plans shown with a time slider: anything with ``trajectory.t`` and ``trajectory.q``
(the motion planner's result), or a ``(t, q)`` pair of arrays."""

from __future__ import annotations

import numpy as np

import nutarm


def plan_samples(plan) -> tuple[np.ndarray, np.ndarray]:
    """(t (n,), q (n, dof)) of a plan, checked: increasing times, one row per time."""
    traj = getattr(plan, "trajectory", None)
    t, q = (traj.t, traj.q) if traj is not None else plan
    t, q = np.asarray(t, float), np.atleast_2d(np.asarray(q, float))
    if t.ndim != 1 or len(t) == 0 or len(q) != len(t):
        raise nutarm.ShapeError(
            f"a plan needs times (n,) and postures (n, dof); got t {t.shape}, q {q.shape}"
        )
    if np.any(np.diff(t) <= 0) or not (np.all(np.isfinite(t)) and np.all(np.isfinite(q))):
        raise nutarm.NonFiniteError("a plan's times must increase and every value be finite")
    return t, q


def posture_at(t: np.ndarray, q: np.ndarray, time: float) -> np.ndarray:
    """The plan's posture at `time`, linear between samples, held past the ends."""
    return np.array([np.interp(time, t, q[:, j]) for j in range(q.shape[1])])
