"""Orders of a pass: ``star`` (PCC-1's legacy cross pattern round the bolt circle the core
fits from the nuts' positions and axes), ``given`` (as written), ``optimize`` (the least
transfer time, by the core's exact search over the matrix of planned transfer times).

The star pattern exists for bolt counts that are multiples of 4 (4, 8, 12, 16, 20, …):
four bolts a quarter turn apart at a time. Other counts are refused with a
``NutarmError`` saying so; give ``pattern="given"`` or ``"optimize"`` for them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from nutarm import _core

if TYPE_CHECKING:
    from nutarm import Nut

PATTERNS = ("star", "given", "optimize")


@dataclass(frozen=True)
class BoltCircle:
    """The fitted circle: centre (m), unit normal (the nuts' mean axis), radius (m), the
    RMS distance of the nuts from it (m), and each nut's angle round it (rad,
    counter-clockwise about the normal from the first nut)."""

    center: np.ndarray
    normal: np.ndarray
    radius: float
    rms: float
    angles: np.ndarray

    def numbering(self) -> list[int]:
        """Nut indices round the circle: bolt 1 (the first nut) first."""
        return [int(i) for i in np.argsort(self.angles, kind="stable")]


def star_order(nuts: list[Nut]) -> tuple[list[int], BoltCircle]:
    """The nuts' indices in PCC-1's legacy cross order, and the circle they were numbered
    round (bolt 1 = the first nut, counter-clockwise about the mean axis)."""
    order, center, normal, radius, rms, angles = _core._star_order(
        [list(n.position) for n in nuts], [list(n.axis) for n in nuts]
    )
    circle = BoltCircle(np.asarray(center), np.asarray(normal), radius, rms, np.asarray(angles))
    return list(order), circle


def legacy_cross(count: int) -> list[int]:
    """PCC-1's legacy cross pattern for ``count`` bolts numbered round the circle: the
    bolt numbers (from 1) in the order tightened."""
    return list(_core._legacy_cross(count))


def fastest_order(
    entry: np.ndarray, transfer: np.ndarray, exit: np.ndarray
) -> tuple[list[int], float]:
    """The order through every seat of least ``entry[first] + Σ transfer[a][b] +
    exit[last]`` (exact; up to 16 seats) and that time."""
    order, total = _core._fastest_order(
        [float(x) for x in entry],
        np.asarray(transfer, dtype=float).tolist(),
        list(map(float, exit)),
    )
    return list(order), total
