"""Design points inside the sweep's ranges: Sobol (scrambled, seeded), a full grid, or
uniform random; the same seed gives the same designs on every machine."""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import qmc

from nutarm.design.spec import Sweep


def sample(sweep: Sweep) -> np.ndarray:
    """(count, variables) design values, columns in `sweep.names` order.

    A grid puts ⌈count^(1/d)⌉ levels on each variable's range (ends included), so it
    holds at least `count` designs; Sobol and random give exactly `count`."""
    low = np.array([sweep.variables[n][0] for n in sweep.names])
    high = np.array([sweep.variables[n][1] for n in sweep.names])
    d = len(sweep.names)
    if sweep.method == "grid":
        levels = max(1, math.ceil(sweep.count ** (1 / d) - 1e-9))
        axes = [np.linspace(lo, hi, levels) for lo, hi in zip(low, high, strict=True)]
        return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, d)
    if sweep.method == "sobol":
        # Sobol points are balanced in blocks of 2^m; other counts are allowed and simply
        # take the first `count` (scipy warns about the balance, which is no error here).
        engine = qmc.Sobol(d, scramble=True, seed=sweep.seed)
        m = math.ceil(math.log2(sweep.count)) if sweep.count > 1 else 0
        unit = engine.random_base2(m)[: sweep.count]
    else:
        unit = np.random.default_rng(sweep.seed).random((sweep.count, d))
    # Not qmc.scale: a variable may have low == high (held at one value).
    return low + unit * (high - low)
