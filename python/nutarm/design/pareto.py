"""The designs that no other design beats: coverage ↑, length ↓ and each joint's effort
↓, an empty effort (no feasible nut) counting as worse than any number."""

from __future__ import annotations

import numpy as np


def objectives(coverage: np.ndarray, length: np.ndarray, efforts: np.ndarray) -> np.ndarray:
    """(n, 2 + joints) values to minimise: −coverage, length, efforts with NaN → +inf."""
    e = np.where(np.isnan(efforts), np.inf, efforts)
    return np.column_stack([-np.asarray(coverage), np.asarray(length), e])


def dominates(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether a dominates b (no worse in every objective, better in one); broadcasts."""
    return np.all(a <= b, axis=-1) & np.any(a < b, axis=-1)


def front(values: np.ndarray) -> np.ndarray:
    """Indices (ascending) of the non-dominated rows of `values` (to minimise).

    Rows are visited in lexicographic order, so any row that dominates another comes
    before it; a row dominated by anything is then dominated by a row already on the
    front (dominance is transitive), and only the front needs checking. Equal rows do
    not dominate each other: both stay."""
    values = np.asarray(values, dtype=float)
    order = np.lexsort(values.T[::-1])
    kept: list[int] = []
    kept_values = np.empty((0, values.shape[1]))
    for i in order:
        if not dominates(kept_values, values[i]).any():
            kept.append(int(i))
            kept_values = np.vstack([kept_values, values[i]])
    return np.sort(np.array(kept, dtype=int))
