"""Jerk-limited timing with ruckig: each straight edge from rest to rest under velocity,
acceleration and the given jerk limits. Ruckig's phase synchronisation makes every joint
follow the same normalised profile, so from rest to rest the motion stays on the edge.
Efforts are computed at the samples (inverse dynamics) but not constrained: ruckig knows
no dynamics; compare them with ``robot.effort_limits``."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from nutarm import NutarmError

if TYPE_CHECKING:
    from nutarm import Robot
    from nutarm.motion.timing import Trajectory


def jerk_limited(robot: Robot, path: np.ndarray, rate: float, jerk: np.ndarray) -> Trajectory:
    import ruckig

    from nutarm.motion.timing import Trajectory, finite_limits

    v, acc, _ = finite_limits(robot)
    jerk = np.broadcast_to(np.asarray(jerk, dtype=float), v.shape)
    if not np.all(np.isfinite(jerk) & (jerk > 0)):
        raise NutarmError(f"jerk limits {jerk.tolist()}: give positive finite values")
    dof = len(v)
    pieces = []
    for a, b in zip(path[:-1], path[1:], strict=True):
        if np.array_equal(a, b):
            continue
        inp = ruckig.InputParameter(dof)
        inp.current_position, inp.target_position = list(a), list(b)
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = list(v), list(acc), list(jerk)
        inp.synchronization = ruckig.Synchronization.Phase
        traj = ruckig.Trajectory(dof)
        result = ruckig.Ruckig(dof).calculate(inp, traj)
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise NutarmError("ruckig found no jerk-limited motion along an edge")
        pieces.append(traj)
    starts = np.cumsum([0.0] + [p.duration for p in pieces])
    duration = float(starts[-1])
    t = np.append(np.arange(0.0, duration, 1.0 / rate), duration)
    q, qd, qdd = (np.empty((len(t), dof)) for _ in range(3))
    for k, tk in enumerate(t):
        i = min(np.searchsorted(starts, tk, side="right") - 1, len(pieces) - 1)
        pos, vel, accel = pieces[i].at_time(min(tk - starts[i], pieces[i].duration))
        q[k], qd[k], qdd[k] = pos, vel, accel
    qd[-1] = qdd[-1] = 0.0
    q[-1] = path[-1]
    efforts = robot.inverse_dynamics(q, qd, qdd, limits="ignore")
    samples = {"t": t, "q": q, "qd": qd, "qdd": qdd, "efforts": efforts}
    return Trajectory(duration=duration, rate=rate, grid=samples, **samples)
