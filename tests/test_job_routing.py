"""The fastest order beyond the exact search (nutarm.job.routing, OR-Tools): never slower
than the given order; equal to the core's exact Held–Karp search (and to exhaustive
search on 7) on small passes; the known best on a planted case of 24 and 40 seats
(seats round a circle, the pass entered and left from its centre: the best open path
goes round the circle, a closed form); a permutation of the seats with its time
recomputed here from the matrix."""

import itertools

import numpy as np
import pytest

import nutarm
from nutarm import _core
from nutarm.job import fastest_order
from nutarm.job.routing import EXACT_MOST, routing_order

SEARCH = 0.3
"""Seconds of routing search per case: small passes need far less."""


def cost(order, entry, m, exit):
    # Written out here, not the module's path_time: the test's own sum.
    return entry[order[0]] + sum(m[a][b] for a, b in itertools.pairwise(order)) + exit[order[-1]]


def joint_space_case(n, seed):
    """Transfer times between n random seats of a 4-joint arm: per joint, rest to rest at
    its speed and acceleration limits (the slowest joint decides), a metric matrix."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-1.5, 1.5, size=(n + 1, 4))
    vmax, amax = np.array([1, 1, 0.5, 2]), np.array([2, 2, 1, 4])
    d = np.abs(q[:, None, :] - q[None, :, :])
    t = np.where(d < vmax**2 / amax, 2 * np.sqrt(d / amax), d / vmax + vmax / amax).max(axis=2)
    return t[0, 1:], t[1:, 1:], t[1:, 0]


@pytest.mark.parametrize("n", [5, 7, 9, 12])
@pytest.mark.parametrize("seed", [0, 1])
def test_routing_equals_the_exact_search_on_small_passes(n, seed):
    entry, m, exit = joint_space_case(n, seed)
    best = _core._fastest_order(list(entry), m.tolist(), list(exit)).seconds
    order, total = routing_order(entry, m, exit, seconds=SEARCH)
    assert sorted(order) == list(range(n))
    assert total == pytest.approx(best, abs=1e-5)  # the solver's costs are whole µs
    assert cost(order, entry, m, exit) == pytest.approx(total, abs=1e-12)
    if n == 7:
        brute = min(cost(p, entry, m, exit) for p in itertools.permutations(range(n)))
        assert total == pytest.approx(brute, abs=1e-5)


@pytest.mark.parametrize("n", [20, 24, 30])
def test_never_slower_than_given_on_20_and_more(n):
    for seed in range(3):
        entry, m, exit = joint_space_case(n, 10 + seed)
        order, total = fastest_order(entry, m, exit, seconds=SEARCH)  # > 16: routing
        assert sorted(order) == list(range(n))
        assert total == pytest.approx(cost(order, entry, m, exit), abs=1e-12)
        assert total <= cost(list(range(n)), entry, m, exit) + 1e-12


@pytest.mark.parametrize("n", [24, 40])
def test_the_planted_best_round_the_circle(n):
    rng = np.random.default_rng(n)
    angles = rng.permutation(n) * 2 * np.pi / n  # seat k at a shuffled place on the ring
    p = np.column_stack([np.cos(angles), np.sin(angles)])
    m = np.linalg.norm(p[:, None] - p[None], axis=2)
    entry = exit = np.ones(n)  # from and back to the centre
    order, total = fastest_order(entry, m, exit, seconds=1.0)
    chord = 2 * np.sin(np.pi / n)
    assert total == pytest.approx(2 + (n - 1) * chord, abs=1e-5)
    assert total < cost(list(range(n)), entry, m, exit) - 1.0  # the given order is far worse


def test_the_exact_search_ends_where_routing_starts():
    entry, m, exit = joint_space_case(EXACT_MOST + 1, 3)
    with pytest.raises(nutarm.NutarmError, match=f"at most {EXACT_MOST}"):
        _core._fastest_order(list(entry), m.tolist(), list(exit))
    e, m16, x = joint_space_case(EXACT_MOST, 3)
    assert _core._fastest_order(list(e), m16.tolist(), list(x)).seconds > 0


def test_bad_matrices_beyond_the_exact_search_are_named():
    entry, m, exit = joint_space_case(20, 4)
    with pytest.raises(nutarm.NutarmError, match="one row, column and exit time per seat"):
        fastest_order(entry, m[:, :-1], exit)
    m[3, 4] = np.nan
    with pytest.raises(nutarm.NutarmError, match="must be finite"):
        fastest_order(entry, m, exit)


def test_a_job_ordered_by_routing_equals_the_exact_one(monkeypatch):
    """The job's `optimize` through the routing path (the exact search's bound lowered to
    2 seats) on 5 bolts of the top flange: the same pass times as the exact search's,
    and never slower than the given order."""
    from pathlib import Path

    from nutarm.job import routing

    arm = nutarm.nut_arm(efforts=[60, 60, 80, 30], velocities=[1, 1, 0.5, 2],
                         accelerations=[2, 2, 1, 4])  # fmt: skip
    scene = nutarm.Scene.load(Path(__file__).resolve().parents[1] / "scenes/flange_job.toml")
    nuts = ["bolt3", "bolt0", "bolt5", "bolt1", "bolt6"]
    kw = dict(start=np.array([0.0, 0.5, 0.0, -0.5]), passes=(0.5, 1.0), dwell=0.2)
    exact = arm.plan_job(scene, nuts, pattern="optimize", **kw)
    given = arm.plan_job(scene, nuts, pattern="given", **kw)
    monkeypatch.setattr(routing, "EXACT_MOST", 2)
    routed = arm.plan_job(scene, nuts, pattern="optimize", **kw)
    assert routed.duration == pytest.approx(exact.duration, abs=1e-5)
    assert routed.duration <= given.duration + 1e-9
