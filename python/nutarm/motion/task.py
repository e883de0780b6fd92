"""``Robot.plan_task``: the motion that tightens a nut, from the core (free motion to the
standoff, the approach along the bolt, the dwell, the retract), as a :class:`Plan`."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from nutarm.motion.plan import Plan, Segment

if TYPE_CHECKING:
    from nutarm import Nut, PlanOptions, Robot, Scene


def plan_task(
    robot: Robot,
    scene: Scene,
    nut: Nut | str,
    start: ArrayLike,
    *,
    dwell: float = 1.0,
    rate: float = 100.0,
    gravity: ArrayLike | None = None,
    jerk: ArrayLike | None = None,
    options: PlanOptions | None = None,
    **planner: Any,
) -> Plan:
    """Free motion from ``start`` to the standoff of the posture ``robot.check_task``
    chooses, the straight approach along the bolt into the seat, ``dwell`` seconds of
    tightening (the efforts hold the nut's wrench and gravity), and the retract; the
    ``trajectory`` is jerk-limited (ruckig) when ``jerk`` limits are given.

    Raises ``nutarm.PlanningError`` with ``reason == "task"`` (and the task's
    ``failures`` and ``reasons``) when the nut is infeasible, or the free motion's
    reason when the standoff cannot be reached.

    Args:
        start: the first posture, rad (m for prismatic joints).
        rate: trajectory samples per second, Hz.
        jerk: jerk limits, rad/s³ (m/s³ for prismatic joints), one or one per joint.
        gravity: (3,) the acceleration of gravity, m/s² (None: 9.81 m/s² down).
        options: a ``nutarm.PlanOptions`` (default: its defaults, the core's).
        planner: ``PlanOptions`` fields by keyword (seed, resolution m, step m of the
            chain's motion bound, max_iterations, max_time s, self_collision, ...),
            replacing those of ``options``.
    """
    raw = robot._plan_task(
        scene,
        nut,
        list(np.asarray(start, dtype=float)),
        gravity=gravity,
        options=options,
        **planner,
    )
    return Plan(
        robot=robot,
        path=raw.path,
        segments=[Segment(s.name, s.start, s.stop) for s in raw.segments],
        resolution=raw.options.resolution,
        iterations=raw.iterations,
        nodes=raw.nodes,
        bound=raw.bound,
        rate=rate,
        task=raw.task,
        dwell=float(dwell),
        wrench=raw.wrench,
        jerk=jerk,
        options=raw.options,
    )
