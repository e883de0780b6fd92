"""The benchmarks' one stopwatch: the median wall time of a call over repeats (medians,
as the project quotes; a mean would carry a host's hiccups)."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def median_seconds(f: Callable[[], object], repeat: int) -> float:
    """The median of `repeat` timings of `f()`, in seconds."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)
