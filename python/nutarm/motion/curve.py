"""A Cartesian segment as a geometric path for TOPP-RA: the cubic spline through the IK
postures of the approach (or retract), parameterised by the tool point's distance along
the bolt. The postures come from the core, tracked along the line and checked free; the
spline meets each of them exactly, and between two of them (≤ a few mm apart near the
nut) it stays on the line to far below the collision checks' resolution (the tests
measure the tool point's distance from the line along the timed samples)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from nutarm import NutarmError

if TYPE_CHECKING:
    from nutarm import Robot


def line_path(robot: Robot, postures: np.ndarray):
    """The spline q(s) through ``postures``, s the tool point's distance from the first."""
    from toppra.interpolator import SplineInterpolator

    tool = robot.fk(postures, limits="ignore")[:, :3, 3]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(tool, axis=0), axis=1))])
    if len(s) < 2 or np.any(np.diff(s) <= 0):
        raise NutarmError("a Cartesian segment needs postures that move the tool along the line")
    return SplineInterpolator(s, postures)
