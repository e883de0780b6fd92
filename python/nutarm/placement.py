"""``nutarm.place``: where to mount the arm so that it tightens the most nuts.

Every number comes from the core (``nutarm_core::place``): the capability test inverted
per nut over the base positions prunes the (pose, nut) pairs, and the full task check
decides the rest. A base pose is ``world_T_base``: the base at (x, y, z) turned ``yaw``
about +z of the scene.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from nutarm._core import Placement, Robot, Scene


def place(
    robot: Robot,
    scene: Scene,
    region: Sequence[float],
    yaws: int = 36,
    resolution: float = 0.02,
    z: float = 0.0,
    nuts: Sequence | None = None,
) -> Placement:
    """Base poses over the floor ``region`` = (x0, x1, y0, y1) (m) every ``resolution``
    (m), at height ``z`` (m) and ``yaws`` yaws evenly over the full turn from 0, each
    scored by the task check on ``nuts`` (the scene's when None; names or ``Nut``\\s).

    The result's ``best`` is world_T_base (4×4) of the pose with the most feasible nuts,
    then the largest worst margin ratio, then the largest approach clearance;
    ``feasible`` says per nut (in order) whether it is feasible there and ``coverage``
    the fraction; ``count_map`` (yaw, y, x) and ``feasible_map`` (yaw, y, x, nut) hold
    every pose's verdicts, with ``x``, ``y`` and ``yaws`` the grid. ``robot.with_base(
    result.best).check_tasks(scene, nuts)`` gives the same verdicts."""
    region = tuple(float(v) for v in region)
    if len(region) != 4:
        from nutarm import ShapeError

        raise ShapeError(f"region has {len(region)} values: give (x0, x1, y0, y1) in m")
    if isinstance(yaws, bool) or not isinstance(yaws, int) or yaws < 1:
        from nutarm import NutarmError

        raise NutarmError(f"yaws = {yaws!r}: give a whole number of yaws, at least 1")
    chosen = list(scene.nuts if nuts is None else nuts)
    return robot._place(
        scene, chosen, region=region, z=float(z), resolution=float(resolution), yaws=yaws
    )


def yaw_degrees(p: Placement) -> float:
    """The best pose's yaw in degrees."""
    return math.degrees(float(p.yaws[p.best_index[0]]))
