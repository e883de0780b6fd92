"""Orders of a pass: ``star`` (PCC-1's legacy cross pattern round the bolt circle the core
fits from the nuts' positions and axes), ``given`` (as written), ``optimize`` (the least
transfer time over the matrix of planned transfer times: the core's exact search up to
16 seats, OR-Tools' routing beyond, ``nutarm.job.routing``).

The star pattern exists for bolt counts that are multiples of 4 (4, 8, 12, 16, 20, …):
four bolts a quarter turn apart at a time. Other counts are refused with a
``NutarmError`` saying so; give ``pattern="given"`` or ``"optimize"`` for them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from nutarm import NutarmError, _core
from nutarm.job import routing

if TYPE_CHECKING:
    from nutarm import Nut

PATTERNS = ("star", "given", "optimize")


BoltCircle = _core.BoltCircle
"""The fitted circle (the core's): ``center`` (m), unit ``normal`` (the nuts' mean
axis), ``radius`` (m), ``rms`` distance of the nuts from it (m), each nut's ``angles``
round it (rad, counter-clockwise about the normal from the first nut), and
``numbering()``: the nut indices round the circle, bolt 1 (the first nut) first."""


def star_order(nuts: list[Nut]) -> tuple[list[int], BoltCircle]:
    """The nuts' indices in PCC-1's legacy cross order, and the circle they were numbered
    round (bolt 1 = the first nut, counter-clockwise about the mean axis)."""
    star = _core._star_order([list(n.position) for n in nuts], [list(n.axis) for n in nuts])
    return list(star.order), star.circle


def legacy_cross(count: int) -> list[int]:
    """PCC-1's legacy cross pattern for ``count`` bolts numbered round the circle: the
    bolt numbers (from 1) in the order tightened."""
    return list(_core._legacy_cross(count))


def fastest_order(
    entry: np.ndarray,
    transfer: np.ndarray,
    exit: np.ndarray,
    seconds: float = routing.ROUTING_SECONDS,
) -> tuple[list[int], float]:
    """The order through every seat of least ``entry[first] + Σ transfer[a][b] +
    exit[last]`` (times in s) and that time (s): exact up to ``routing.EXACT_MOST``
    seats, OR-Tools' routing for more (never slower than the given order; it searches
    for ``seconds``, s)."""
    entry, exit = np.asarray(entry, dtype=float), np.asarray(exit, dtype=float)
    transfer = np.asarray(transfer, dtype=float)
    if len(entry) > routing.EXACT_MOST:
        if transfer.shape != (len(entry),) * 2 or exit.shape != entry.shape:
            raise NutarmError(
                f"transfer has shape {transfer.shape} and exit {exit.shape}: give one row, "
                f"column and exit time per seat ({len(entry)})"
            )
        if not all(np.all(np.isfinite(x)) for x in (entry, transfer, exit)):
            raise NutarmError("the transfer times must be finite (s)")
        return routing.routing_order(entry, transfer, exit, seconds)
    best = _core._fastest_order(
        [float(x) for x in entry], transfer.tolist(), [float(x) for x in exit]
    )
    return best.order, best.seconds
