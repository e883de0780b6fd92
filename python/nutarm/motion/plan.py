"""The ``Plan`` object and ``Robot.plan``: the path from the core, timed on demand."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from nutarm.motion.timing import Trajectory, time_path

if TYPE_CHECKING:
    from nutarm import Robot, Scene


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
    joint) that set the edges' check resolution ``resolution`` (m).
    """

    robot: Robot
    path: np.ndarray
    segments: list[Segment]
    resolution: float
    iterations: int
    nodes: int
    bound: np.ndarray
    rate: float = 100.0
    _timed: dict[tuple, Trajectory] = field(default_factory=dict, repr=False)

    def timed(self, rate: float | None = None, *, jerk: ArrayLike | None = None) -> Trajectory:
        """The time-optimal trajectory along the path sampled at ``rate`` Hz (default:
        the plan's); with ``jerk`` limits (per joint, rad/s³ or m/s³), jerk-limited by ruckig."""
        rate = float(rate or self.rate)
        j = None if jerk is None else np.broadcast_to(np.asarray(jerk, float), self.path.shape[1:])
        key = (rate, None if j is None else tuple(j))
        if key not in self._timed:
            self._timed[key] = time_path(self.robot, self.path, rate=rate, jerk=j)
        return self._timed[key]

    @property
    def trajectory(self) -> Trajectory:
        return self.timed()


def plan(
    robot: Robot,
    scene: Scene,
    start: np.ndarray,
    goal: np.ndarray,
    *,
    seed: int = 0,
    resolution: float = 0.002,
    rate: float = 100.0,
    step: float = 0.25,
    max_iterations: int = 20_000,
    max_time: float = 10.0,
    self_collision: bool = True,
) -> Plan:
    """A collision-free path from ``start`` to ``goal`` in ``scene``.

    Raises ``nutarm.PlanningError`` (``reason``: ``start_collision``,
    ``goal_collision``, ``limits`` or ``exhausted``) when there is none to give. Between
    two collision checks no point of the robot moves more than ``resolution`` metres.
    """
    path, iterations, nodes, bound = robot._plan_path(
        scene,
        list(np.asarray(start, dtype=float)),
        list(np.asarray(goal, dtype=float)),
        seed=seed,
        resolution=resolution,
        step=step,
        max_iterations=max_iterations,
        max_time=max_time,
        self_collision=self_collision,
    )
    return Plan(
        robot=robot,
        path=path,
        segments=[Segment("free", 0, len(path) - 1)],
        resolution=resolution,
        iterations=iterations,
        nodes=nodes,
        bound=np.asarray(bound),
        rate=rate,
    )
