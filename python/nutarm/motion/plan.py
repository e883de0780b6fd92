"""The ``Plan`` object and ``Robot.plan``: the path from the core, timed on demand."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from nutarm import NutarmError
from nutarm.motion.timing import assemble, edges, hold, time_piece
from nutarm.motion.trajectory import Trajectory, check_rate

if TYPE_CHECKING:
    from nutarm import PlanOptions, Robot, Scene, TaskResult


@dataclass(frozen=True)
class Segment:
    """A named part of a plan: waypoints ``path[start:stop + 1]``."""

    name: str
    start: int
    stop: int


@dataclass
class Plan:
    """Waypoints (K, dof) joined by straight joint-space edges, and how they were found.

    ``bound`` holds the motion bound's weights (m of point motion per rad or m of each
    joint) that the edge checks advance by; ``resolution`` (m) sets their clearance.
    """

    robot: Robot
    path: np.ndarray
    segments: list[Segment]
    resolution: float
    iterations: int
    nodes: int
    bound: np.ndarray
    rate: float = 100.0
    task: TaskResult | None = None
    """The task check's answer (plans of ``robot.plan_task``)."""
    dwell: float = 0.0
    """Seconds held at the seat while tightening (plans of tasks)."""
    wrench: np.ndarray | None = None
    """What the socket applies during the dwell: (m, f), world frame at the tool point."""
    jerk: np.ndarray | None = None
    """Jerk limits per joint (rad/s³ or m/s³) of ``trajectory``, which ruckig then
    times; None: time-optimal by TOPP-RA."""
    options: PlanOptions | None = None
    """The planner's settings the path was found with (``nutarm.PlanOptions``)."""
    _timed: dict[tuple, Trajectory] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        if self.jerk is not None:
            self.jerk = self._jerk_limits(self.jerk)

    def _jerk_limits(self, jerk: ArrayLike) -> np.ndarray:
        j = np.asarray(jerk, dtype=float)
        if j.shape not in ((), self.path.shape[1:]):
            raise NutarmError(
                f"jerk has shape {j.shape}: give one limit or one per joint ({self.path.shape[1]})"
            )
        return np.broadcast_to(j, self.path.shape[1:])

    def timed(self, rate: float | None = None, *, jerk: ArrayLike | None = None) -> Trajectory:
        """The time-optimal trajectory along the path sampled at ``rate`` Hz (default:
        the plan's); with ``jerk`` limits (per joint, rad/s³ or m/s³), jerk-limited by
        ruckig instead (see ``nutarm.motion.jerk``)."""
        rate = self.rate if rate is None else float(rate)
        check_rate(rate)
        j = None if jerk is None else self._jerk_limits(jerk)
        key = (rate, None if j is None else tuple(j))
        if key not in self._timed:
            self._timed[key] = (
                self._time_optimal(rate) if j is None else self._jerk_limited(rate, j)
            )
        return self._timed[key]

    def _time_optimal(self, rate: float) -> Trajectory:
        def line(path, name):
            return time_piece(self.robot, path, name)

        pieces = self._by_segment(lambda part: edges(self.robot, part), hold, line)
        return assemble(self.robot, pieces, rate, self.path[0])

    def _jerk_limited(self, rate: float, jerk: np.ndarray) -> Trajectory:
        from nutarm.motion import jerk as ruckig_timing

        lim = ruckig_timing.limits(self.robot, jerk)

        def line(path, name):
            return ruckig_timing.along(path, lim, name)

        profiles = self._by_segment(
            lambda part: ruckig_timing.edges(part, lim), ruckig_timing.dwell, line
        )
        return ruckig_timing.sample(self.robot, profiles, rate, self.path[-1])

    def _by_segment(self, free, dwell, line) -> list:
        """The timed pieces of the segments in order, by one timing's three makers:
        ``free(waypoints)`` (a list), ``dwell(q, seconds, wrench)`` and ``line(spline
        path by arc length, segment name)`` for the Cartesian approach and retract."""
        from nutarm.motion.curve import line_path

        pieces = []
        # A segment that repeats another's waypoints (a job's passes) reuses its timing.
        timed: dict[tuple[str, bytes], list] = {}
        for seg in self.segments:
            part = self.path[seg.start : seg.stop + 1]
            key = (seg.name, part.tobytes())
            if seg.name == "dwell":
                pieces.append(dwell(part[0], self.dwell, self.dwell_wrench(seg)))
            elif key in timed:
                pieces += timed[key]
            elif seg.name == "free":
                pieces += timed.setdefault(key, free(part))
            elif len(part) > 1:  # a nut without standoff has no approach to time
                pieces += timed.setdefault(key, [line(line_path(self.robot, part), seg.name)])
        return pieces

    def dwell_wrench(self, seg: Segment) -> np.ndarray | None:
        """What the socket applies during the dwell ``seg`` (a job's passes differ)."""
        return self.wrench

    def holding(self) -> np.ndarray | None:
        """The efforts that hold the seated posture while tightening (gravity and the
        nut's wrench, N·m or N per joint); None for a free motion."""
        if self.task is None:
            return None
        q = self.path[self.segment("dwell").start]
        z = np.zeros_like(q)
        return self.robot.inverse_dynamics(q, z, z, wrench=self.wrench, frame="world")

    def segment(self, name: str) -> Segment:
        """The segment called ``name`` (free, approach, dwell, retract)."""
        for s in self.segments:
            if s.name == name:
                return s
        raise NutarmError(
            f"the plan has no segment '{name}'; it has {[s.name for s in self.segments]}"
        )

    @property
    def trajectory(self) -> Trajectory:
        """The plan's timing: at its ``rate``, within its ``jerk`` limits if it has them."""
        return self.timed(jerk=self.jerk)

    def to_csv(self, path) -> Path:
        """The trajectory's samples as CSV, the header naming joints and SI units."""
        from nutarm.export import to_csv

        return to_csv(self, path)

    def to_json(self, path) -> Path:
        """The trajectory (and a job's order and segments) as JSON."""
        from nutarm.export import to_json

        return to_json(self, path)

    def to_ros_yaml(self, path) -> Path:
        """A ROS 2 trajectory_msgs/msg/JointTrajectory as YAML (``ros2 topic pub``)."""
        from nutarm.export import to_ros_yaml

        return to_ros_yaml(self, path)

    def to_rosbag(self, path) -> Path:
        """A rosbag2 file holding the JointTrajectory (needs ``rosbags``)."""
        from nutarm.export import to_rosbag

        return to_rosbag(self, path)


def plan(
    robot: Robot,
    scene: Scene,
    start: np.ndarray,
    goal: np.ndarray,
    *,
    rate: float = 100.0,
    jerk: ArrayLike | None = None,
    options: PlanOptions | None = None,
    **planner: Any,
) -> Plan:
    """A collision-free path from ``start`` to ``goal`` in ``scene``; its
    ``trajectory`` is jerk-limited (ruckig) when ``jerk`` limits are given.

    Raises ``nutarm.PlanningError`` (``reason``: ``start_collision``,
    ``goal_collision``, ``limits`` or ``exhausted``) when there is none to give. Every
    edge is free continuously (conservative advancement on the chain's motion bound),
    keeping ``resolution`` metres from contact (less only next to a start or goal that is
    itself closer). ``start`` and ``goal`` are postures in rad (m for prismatic joints).

    Args:
        rate: trajectory samples per second, Hz.
        jerk: jerk limits, rad/s³ (m/s³ for prismatic joints), one or one per joint.
        options: a ``nutarm.PlanOptions`` (default: its defaults, the core's).
        planner: ``PlanOptions`` fields by keyword (seed, resolution m, step m of the
            chain's motion bound, max_iterations, max_time s, self_collision, ...),
            replacing those of ``options``.
    """
    raw = robot._plan_path(
        scene,
        list(np.asarray(start, dtype=float)),
        list(np.asarray(goal, dtype=float)),
        options=options,
        **planner,
    )
    return Plan(
        robot=robot,
        path=raw.path,
        segments=[Segment("free", 0, len(raw.path) - 1)],
        resolution=raw.options.resolution,
        iterations=raw.iterations,
        nodes=raw.nodes,
        bound=raw.bound,
        rate=rate,
        jerk=jerk,
        options=raw.options,
    )
