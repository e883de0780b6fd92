"""Time-optimal motion along a plan's path (TOPP-RA, ``toppra``).

A path is timed piece by piece, each from rest to rest:

- a free-motion edge is the straight joint-space line q(s) = a + s (b − a), s in [0, 1]
  (a corner between two edges can only be passed at rest: bounded acceleration);
- a Cartesian segment (a task's approach or retract) is the cubic spline through its IK
  postures, parameterised by the tool point's distance along the bolt (``curve.py``), so
  the tool slides along the bolt without stopping at every posture;
- a dwell holds its posture for its duration, the efforts including the tool's wrench.

TOPP-RA gives the largest path speed ṡ at N + 1 grid points and a constant path
acceleration u on each interval under the joints' velocity, acceleration and effort
limits (efforts τ(q, q̇, q̈) from nutarm's inverse dynamics, so a heavy posture slows the
motion). Between grid points the motion is integrated exactly with that constant u:
s = sᵢ + ṡᵢ τ + u τ²/2, q = q(s), q̇ = q′(s) ṡ, q̈ = q″(s) ṡ² + q′(s) u. So

- positions stay on the path (edges: q = a + s (b − a) exactly; Cartesian segments: on
  the spline through the IK postures, which it meets exactly);
- on edges, velocities and accelerations hold everywhere (ṡ² is linear in s between grid
  points, q″ = 0, u constant); the constraints are imposed at ``1 − MARGIN`` of every
  limit, which covers what the spline's curvature and the dynamics' variation add
  between grid points;
- ``Trajectory.grid`` holds the points where TOPP-RA imposed its constraints.

The sampling is toppra's own constant-acceleration parametrisation
(``ParametrizeConstAccel``) written vectorised, with the last sample exactly at rest on
the path's end: toppra's loops in Python per sample (about 47 times slower on 10,000
samples) and may land a rounding past the end. A test holds the two equal.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from nutarm import NutarmError
from nutarm.motion.trajectory import Trajectory, check_dwell, check_rate, finite_limits, phases

if TYPE_CHECKING:
    from nutarm import Robot

# Grid intervals per piece: TOPP-RA's cost is linear in it.
GRID = 100
# The constraints are imposed at (1 − MARGIN) × each limit, at the grid points; between
# them the motion changes by far less over one interval (checked in the tests).
MARGIN = 1e-3


class _Line:
    """q(s) = a + s (b − a), s in [0, 1], as a toppra geometric path."""

    def __init__(self, a: np.ndarray, b: np.ndarray):
        self.a, self.d = a, b - a

    def __call__(self, s, order=0):
        s = np.atleast_1d(np.asarray(s, dtype=float))
        if order == 0:
            return self.a + s[:, None] * self.d
        return np.tile(self.d if order == 1 else np.zeros_like(self.a), (len(s), 1))

    def eval(self, s):
        return self(s, 0)

    def evald(self, s):
        return self(s, 1)

    def evaldd(self, s):
        return self(s, 2)

    @property
    def dof(self):
        return len(self.a)

    @property
    def path_interval(self):
        return np.array([0.0, 1.0])


@dataclass(frozen=True)
class _Piece:
    """One timed piece: its geometric path, grid s, ṡ at the grid, u per interval, the
    grid times from its start, and the wrench the tool applies (dwell) or None."""

    path: object
    s: np.ndarray
    sd: np.ndarray
    u: np.ndarray
    times: np.ndarray
    wrench: np.ndarray | None = None
    name: str = "free"

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def states(self, local: np.ndarray, end: np.ndarray) -> tuple[np.ndarray, ...]:
        """(q, q̇, q̈) at times ``local`` from the start; ``end`` marks samples at rest at
        the piece's end (its last point exactly)."""
        n = len(self.s) - 1
        i = np.clip(np.searchsorted(self.times, local, side="right") - 1, 0, n - 1)
        tau = local - self.times[i]
        u = self.u[i]
        s = np.minimum(self.s[i] + self.sd[i] * tau + 0.5 * u * tau**2, self.s[-1])
        sdot = self.sd[i] + u * tau
        s, sdot, u = np.where(end, self.s[-1], s), np.where(end, 0.0, sdot), np.where(end, 0, u)
        d1, d2 = self.path(s, 1), self.path(s, 2)
        q = self.path(s)
        return q, d1 * sdot[:, None], d2 * (sdot**2)[:, None] + d1 * u[:, None]

    def grid_states(self) -> tuple[np.ndarray, ...]:
        u = np.append(self.u, 0.0)
        d1 = self.path(self.s, 1)
        qdd = self.path(self.s, 2) * (self.sd**2)[:, None] + d1 * u[:, None]
        return self.times, self.path(self.s), d1 * self.sd[:, None], qdd


def _constraints(robot: Robot) -> list:
    import toppra.constraint as constraint

    v, acc, tau = (x * (1.0 - MARGIN) for x in finite_limits(robot))
    cons = [
        constraint.JointVelocityConstraint(np.stack([-v, v], axis=1)),
        constraint.JointAccelerationConstraint(np.stack([-acc, acc], axis=1)),
    ]
    if np.isfinite(tau).any():
        # An unlimited joint's effort is left free by a bound no motion reaches.
        big = np.where(np.isfinite(tau), tau, 1e15)

        def inverse_dynamics(q, qd, qdd):
            return robot.inverse_dynamics(q, qd, qdd, limits="ignore")

        cons.append(
            constraint.JointTorqueConstraint(
                inverse_dynamics, np.stack([-big, big], axis=1), np.zeros(robot.dof)
            )
        )
    return cons


def time_piece(robot: Robot, path, what: str = "free") -> _Piece:
    """The rest-to-rest time-optimal motion along one geometric ``path`` (a toppra path)."""
    import toppra
    import toppra.algorithm as algo

    lo, hi = path.path_interval
    s = np.linspace(lo, hi, GRID + 1)
    toppra.setup_logging("WARNING")
    problem = algo.TOPPRA(_constraints(robot), path, gridpoints=s, solver_wrapper="seidel")
    u, sd, _ = problem.compute_parameterization(0.0, 0.0)
    if sd is None:
        raise NutarmError(
            f"TOPP-RA found no motion along the {what} segment within the limits: an effort limit "
            "below what holding the arm still needs somewhere on it"
        )
    sd = np.sqrt(np.maximum(sd**2, 0.0))
    # Constant u per interval takes ṡ from sd[i] to sd[i+1]: Δt = 2 Δs / (ṡ_i + ṡ_{i+1}).
    dt = 2.0 * np.diff(s) / (sd[:-1] + sd[1:])
    times = np.concatenate([[0.0], np.cumsum(dt)])
    return _Piece(path, s, sd, np.asarray(u), times, name=what)


def hold(q: np.ndarray, duration: float, wrench: np.ndarray | None) -> _Piece:
    """Standing still at ``q`` for ``duration`` s while the tool applies ``wrench``."""
    check_dwell(duration)
    line = _Line(q, q)
    z = np.zeros(2)
    times = np.array([0.0, duration])
    return _Piece(line, np.array([0.0, 1.0]), z, z[:1], times, wrench, "dwell")


def edges(robot: Robot, path: np.ndarray) -> list[_Piece]:
    """Each straight edge of ``path`` timed alone (repeated waypoints skipped)."""
    return [
        time_piece(robot, _Line(a, b))
        for a, b in zip(path[:-1], path[1:], strict=True)
        if not np.array_equal(a, b)
    ]


def assemble(robot: Robot, pieces: list[_Piece], rate: float, start: np.ndarray) -> Trajectory:
    """The pieces one after the other, sampled at ``rate`` Hz (the last sample at the end)."""
    check_rate(rate)
    pieces = [p for p in pieces if p.duration > 0]
    if not pieces:
        z = np.zeros((1, len(start)))
        g = {"t": np.zeros(1), "q": start[None], "qd": z, "qdd": z}
        g["efforts"] = robot.inverse_dynamics(start[None], z, z, limits="ignore")
        return Trajectory(duration=0.0, rate=rate, grid=g, **g)
    starts = np.cumsum([0.0] + [p.duration for p in pieces])
    total = float(starts[-1])
    t = np.append(np.arange(0.0, total, 1.0 / rate), total)
    which = np.clip(np.searchsorted(starts, t, side="right") - 1, 0, len(pieces) - 1)
    samples = _fields(robot, pieces, which, t, starts)
    grid_t, grid_which = [], []
    for k, p in enumerate(pieces):
        grid_t.append(starts[k] + p.times)
        grid_which.append(np.full(len(p.times), k))
    grid = _fields(robot, pieces, np.concatenate(grid_which), np.concatenate(grid_t), starts, True)
    return Trajectory(
        duration=total, rate=rate, grid=grid, phases=phases(pieces, starts), **samples
    )


def _fields(robot, pieces, which, t, starts, on_grid=False) -> dict[str, np.ndarray]:
    dof = robot.dof
    q, qd, qdd, efforts = (np.empty((len(t), dof)) for _ in range(4))
    last = len(t) - 1
    for k, p in enumerate(pieces):
        idx = np.flatnonzero(which == k)
        if not idx.size:
            continue
        if on_grid:
            _, *states = p.grid_states()
        else:
            local = np.clip(t[idx] - starts[k], 0.0, p.duration)
            states = p.states(local, (local >= p.duration) | (idx == last))
        q[idx], qd[idx], qdd[idx] = states
        efforts[idx] = robot.inverse_dynamics(
            q[idx], qd[idx], qdd[idx], wrench=p.wrench, frame="world", limits="ignore"
        )
    return {"t": t, "q": q, "qd": qd, "qdd": qdd, "efforts": efforts}


def time_path(
    robot: Robot, path: np.ndarray, *, rate: float = 100.0, jerk: np.ndarray | None = None
) -> Trajectory:
    """The time-optimal rest-to-rest motion through ``path``'s waypoints (straight edges),
    sampled at ``rate`` Hz. With ``jerk`` (limits per joint, or one for all),
    jerk-limited by ruckig instead (see ``jerk.py``)."""
    check_rate(rate)
    path = np.asarray(path, dtype=float)
    if jerk is not None:
        from nutarm.motion.jerk import jerk_limited

        return jerk_limited(robot, path, rate, np.asarray(jerk, dtype=float))
    return assemble(robot, edges(robot, path), rate, path[0])
