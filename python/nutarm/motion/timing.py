"""Time-optimal motion along a piecewise-linear joint path (TOPP-RA, ``toppra``).

A corner between two straight joint-space edges can only be passed at rest (bounded
acceleration), so each edge is timed alone, from rest to rest, on its own path
q(s) = a + s (b − a), s in [0, 1]. TOPP-RA gives the largest path speed ṡ at N + 1
grid points and a constant path acceleration u on each interval under the joints'
velocity, acceleration and effort limits (efforts τ(q, q̇, q̈) from nutarm's inverse
dynamics, so a heavy posture slows the motion). Between grid points the motion is
integrated exactly with that constant u:

- positions stay on the edge (q = a + s (b − a) for every sample);
- velocities stay within limits everywhere (ṡ² is linear in s between grid points);
- accelerations stay within limits everywhere (q̈ = u (b − a), u constant per interval);
- efforts are within limits at the grid points (TOPP-RA's collocation constraint); between
  them they follow the dynamics and may exceed the limit by the variation of τ over one
  interval (``Trajectory.grid`` holds the checked points).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from nutarm import NutarmError

if TYPE_CHECKING:
    from nutarm import Robot

# Grid intervals per edge: TOPP-RA's cost is linear in it.
GRID = 100


@dataclass(frozen=True)
class Trajectory:
    """Samples at ``rate`` Hz: ``t`` (T,), ``q``, ``qd``, ``qdd``, ``efforts`` (T, dof).

    ``grid`` holds the same fields at TOPP-RA's grid points (where ``qdd`` is the
    acceleration of the interval that starts there), the points its constraints hold at.
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    efforts: np.ndarray
    duration: float
    rate: float
    grid: dict[str, np.ndarray]


@dataclass(frozen=True)
class _Edge:
    """One timed edge: start time, ends, grid s, ṡ at the grid, u per interval, times."""

    t0: float
    a: np.ndarray
    d: np.ndarray
    s: np.ndarray
    sd: np.ndarray
    u: np.ndarray
    times: np.ndarray  # grid point times, from t0


def _line(a: np.ndarray, b: np.ndarray):
    import toppra

    class Line(toppra.interpolator.AbstractGeometricPath):
        """q(s) = a + s (b − a)."""

        def __call__(self, s, order=0):
            s = np.atleast_1d(np.asarray(s, dtype=float))
            if order == 0:
                return a + s[:, None] * (b - a)
            return np.tile((b - a) if order == 1 else np.zeros_like(a), (len(s), 1))

        @property
        def dof(self):
            return len(a)

        @property
        def path_interval(self):
            return np.array([0.0, 1.0])

    return Line()


def finite_limits(robot: Robot) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    v, acc, tau = robot.velocity_limits, robot.acceleration_limits, robot.effort_limits
    for name, lim in (("velocity", v), ("acceleration", acc)):
        bad = np.flatnonzero(~np.isfinite(lim))
        if bad.size:
            raise NutarmError(
                f"joint {bad[0]} has no {name} limit (inf): timing needs finite velocity and "
                "acceleration limits, e.g. nut_arm(velocities=..., accelerations=...)"
            )
    return v, acc, tau


def _time_edge(robot: Robot, a: np.ndarray, b: np.ndarray, t0: float) -> _Edge:
    import toppra
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    v, acc, tau = finite_limits(robot)
    path = _line(a, b)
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
                inverse_dynamics, np.stack([-big, big], axis=1), np.zeros(len(a))
            )
        )
    s = np.linspace(0.0, 1.0, GRID + 1)
    toppra.setup_logging("WARNING")
    problem = algo.TOPPRA(cons, path, gridpoints=s, solver_wrapper="seidel")
    u, sd, _ = problem.compute_parameterization(0.0, 0.0)
    if sd is None:
        raise NutarmError(
            "TOPP-RA found no motion along the edge within the limits: an effort limit "
            "below what holding the arm still needs somewhere on it"
        )
    sd = np.sqrt(np.maximum(sd**2, 0.0))
    # Constant u per interval takes ṡ from sd[i] to sd[i+1]: Δt = 2 Δs / (ṡ_i + ṡ_{i+1}).
    dt = 2.0 * np.diff(s) / (sd[:-1] + sd[1:])
    times = np.concatenate([[0.0], np.cumsum(dt)])
    return _Edge(t0, a, b - a, s, sd, np.asarray(u), times)


def _sample(robot: Robot, edges: list[_Edge], t: np.ndarray) -> dict[str, np.ndarray]:
    starts = np.array([e.t0 for e in edges])
    q, qd, qdd = (np.empty((len(t), len(edges[0].a))) for _ in range(3))
    for k, tk in enumerate(t):
        e = edges[max(0, np.searchsorted(starts, tk, side="right") - 1)]
        local = min(max(tk - e.t0, 0.0), e.times[-1])
        i = min(np.searchsorted(e.times, local, side="right") - 1, GRID - 1)
        tau = local - e.times[i]
        s = e.s[i] + e.sd[i] * tau + 0.5 * e.u[i] * tau**2
        sdot = e.sd[i] + e.u[i] * tau
        at_end = local >= e.times[-1] or k == len(t) - 1  # the last sample: at rest
        s, sdot, u = (1.0, 0.0, 0.0) if at_end else (s, sdot, e.u[i])
        q[k], qd[k], qdd[k] = e.a + s * e.d, sdot * e.d, u * e.d
    efforts = robot.inverse_dynamics(q, qd, qdd, limits="ignore")
    return {"t": t, "q": q, "qd": qd, "qdd": qdd, "efforts": efforts}


def time_path(
    robot: Robot, path: np.ndarray, *, rate: float = 100.0, jerk: np.ndarray | None = None
) -> Trajectory:
    """The time-optimal rest-to-rest motion through ``path``'s waypoints, sampled at
    ``rate`` Hz (the last sample at the end). With ``jerk`` (limits per joint, or one for
    all), jerk-limited by ruckig instead (see ``jerk.py``)."""
    if not np.isfinite(rate) or rate <= 0:
        raise NutarmError(f"rate = {rate}: give a positive sampling rate in Hz")
    path = np.asarray(path, dtype=float)
    if jerk is not None:
        from nutarm.motion.jerk import jerk_limited

        return jerk_limited(robot, path, rate, np.asarray(jerk, dtype=float))
    edges: list[_Edge] = []
    t0 = 0.0
    for a, b in zip(path[:-1], path[1:], strict=True):
        if np.array_equal(a, b):
            continue
        e = _time_edge(robot, a, b, t0)
        edges.append(e)
        t0 += e.times[-1]
    if not edges:
        z = np.zeros((1, path.shape[1]))
        g = {"t": np.zeros(1), "q": path[:1], "qd": z, "qdd": z}
        g["efforts"] = robot.inverse_dynamics(path[:1], z, z, limits="ignore")
        return Trajectory(duration=0.0, rate=rate, grid=g, **g)
    t = np.append(np.arange(0.0, t0, 1.0 / rate), t0)
    samples = _sample(robot, edges, t)
    grid = _grid(robot, edges)
    return Trajectory(duration=t0, rate=rate, grid=grid, **samples)


def _grid(robot: Robot, edges: list[_Edge]) -> dict[str, np.ndarray]:
    """Each edge's grid points with the acceleration of the interval that starts there."""
    t, q, qd, qdd = [], [], [], []
    for e in edges:
        u = np.append(e.u, 0.0)
        t.append(e.t0 + e.times)
        q.append(e.a + e.s[:, None] * e.d)
        qd.append(e.sd[:, None] * e.d)
        qdd.append(u[:, None] * e.d)
    q_, qd_, qdd_ = (np.concatenate(x) for x in (q, qd, qdd))
    efforts = robot.inverse_dynamics(q_, qd_, qdd_, limits="ignore")
    return {"t": np.concatenate(t), "q": q_, "qd": qd_, "qdd": qdd_, "efforts": efforts}
