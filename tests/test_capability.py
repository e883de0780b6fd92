"""Capability maps: against a brute-force search over the tool pitch with the
position+pitch closed form and FK, the area identity of a band about a great circle,
the yaw symmetry, bad input, and agreement with check_tasks on 10,000 random nuts."""

import numpy as np
import pytest

import nutarm
from nutarm.drawing.capability import figure

TOL = np.radians(10)


@pytest.fixture(scope="module")
def arm():
    return nutarm.nut_arm()


@pytest.fixture(scope="module")
def cmap(arm):
    return arm.capability_map(resolution=0.05, directions=500, tolerance=TOL)


def turned(position, axis):
    """Point (r, 0, z) and axis turned by the point's −yaw (the map's half-plane)."""
    yaw = np.arctan2(position[:, 1], position[:, 0])
    c, s = np.cos(yaw), np.sin(yaw)
    a = np.column_stack(
        [c * axis[:, 0] + s * axis[:, 1], -s * axis[:, 0] + c * axis[:, 1], axis[:, 2]]
    )
    return np.hypot(position[:, 0], position[:, 1]), position[:, 2], a


def test_cells_match_a_search_over_the_pitch(arm, cmap):
    """For cells picked at random: every pitch on a 0.05° grid through the closed form
    (position + pitch), kept when within the limits, its tool axis taken from FK; a
    direction is capable when one of them is within the tolerance of −axis."""
    rng = np.random.default_rng(7)
    phis = np.radians(np.arange(-180, 180, 0.05))
    d, capable = cmap.directions, cmap.capable
    checked = 0
    for _ in range(12):
        j, i = rng.integers(len(cmap.z)), rng.integers(len(cmap.r))
        p = np.array([cmap.r[i], 0.0, cmap.z[j]])
        batch = arm.ik_closed_form_batch(np.tile(p, (len(phis), 1)), pitch=phis)
        q = batch.q[batch.reachable]
        axes = arm.fk(q, limits="ignore")[:, :3, 0] if len(q) else np.empty((0, 3))
        best = (-d @ axes.T).max(axis=1) if len(q) else np.full(len(d), -np.inf)
        angle = np.arccos(np.clip(best, -1, 1))
        clear = np.abs(angle - TOL) > np.radians(0.1)  # not on the tolerance's edge
        np.testing.assert_array_equal(capable[j, i][clear], (angle <= TOL)[clear])
        checked += clear.sum()
    assert checked > 5000


def test_a_dexterous_cell_holds_the_band_about_a_great_circle(cmap):
    # Directions within TOL of a great circle cover sin(TOL) of the sphere; the nut
    # arm's tool axis sweeps one great circle (its vertical plane) at best, so no cell
    # exceeds it, and cells where every pitch is allowed reach it.
    band = np.sin(TOL)
    assert cmap.index.max() <= band + 0.02
    assert abs(cmap.index.max() - band) < 0.02
    assert cmap.index.min() == 0.0


def test_directions_are_uniform_on_the_sphere(cmap):
    d = cmap.directions
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1, atol=1e-12)
    np.testing.assert_allclose(d.mean(axis=0), 0, atol=0.01)
    # Any cap holds its area's share (1 − cos θ)/2, to a few directions.
    for axis in np.eye(3):
        assert abs((d @ axis > np.cos(0.5)).mean() - (1 - np.cos(0.5)) / 2) < 0.01


def test_lookup_is_the_same_at_every_yaw(cmap):
    rng = np.random.default_rng(3)
    p = np.column_stack([rng.uniform(0.5, 2.0, 300), np.zeros(300), rng.uniform(-0.5, 2, 300)])
    a = rng.normal(size=(300, 3))
    base = cmap.lookup(p, a)
    for yaw in (0.7, -2.1, np.pi):
        c, s = np.cos(yaw), np.sin(yaw)
        rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        np.testing.assert_array_equal(cmap.lookup(p @ rz.T, a @ rz.T), base)
    assert isinstance(cmap.lookup(p[0], a[0]), bool)
    assert cmap.lookup([10.0, 0, 0], [1, 0, 0]) is False  # beyond the grid


def test_bad_input(arm, cmap):
    with pytest.raises(nutarm.NutarmError, match="resolution"):
        arm.capability_map(resolution=0.0)
    with pytest.raises(nutarm.NutarmError, match="directions"):
        arm.capability_map(directions=0)
    with pytest.raises(nutarm.NutarmError, match="tolerance"):
        arm.capability_map(tolerance=-0.1)
    with pytest.raises(nutarm.NutarmError, match="zero length"):
        cmap.lookup([1, 0, 1], [0, 0, 0])
    with pytest.raises(nutarm.NonFiniteError):
        cmap.lookup([np.nan, 0, 1], [1, 0, 0])
    limited = nutarm.nut_arm(limits=[[-1, 1], [-1.5, 1.5], [0, 1], [-3, 3]])
    with pytest.raises(nutarm.NutarmError, match="full circle"):
        limited.capability_map()


def test_figure_draws(cmap, tmp_path):
    fig = figure(cmap)
    fig.savefig(tmp_path / "map.png")
    assert len(fig.axes) == 3  # section, top view, colour bar


def near_boundary(cmap, position, axis) -> np.ndarray:
    """Nuts within one grid cell of the map's boundary: the 3×3 cells around theirs and
    the sampled directions within one direction spacing of the axis do not all agree."""
    r, z, a = turned(position, axis)
    res = cmap.resolution
    i = np.floor(r / res).astype(int)
    j = np.floor((z - (cmap.z[0] - res / 2)) / res).astype(int)
    spacing = np.sqrt(4 * np.pi / len(cmap.directions))
    close = (a / np.linalg.norm(a, axis=1)[:, None]) @ cmap.directions.T > np.cos(1.5 * spacing)
    out = np.zeros(len(position), dtype=bool)
    capable = cmap.capable  # a copy per access: take it once
    for n in range(len(position)):
        jj = slice(max(j[n] - 1, 0), j[n] + 2)
        ii = slice(max(i[n] - 1, 0), i[n] + 2)
        flags = capable[jj, ii][..., close[n]]
        out[n] = flags.size == 0 or flags.any() != flags.all() or i[n] + 1 >= len(cmap.r)
    return out


def test_lookup_agrees_with_check_tasks_on_random_nuts(arm, cmap):
    """10,000 random nuts in an empty scene (no effort limits, no self-collision, no
    approach: what the map describes). Away from the map's boundaries the two agree on
    every nut; the rates over all nuts are stated."""
    rng = np.random.default_rng(20261215)
    n = 10_000
    position = np.column_stack([rng.uniform(-2.7, 2.7, (n, 2)), rng.uniform(-2.2, 3.2, n)])
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1)[:, None]
    results = arm.check_tasks(
        nutarm.Scene(),
        positions=position,
        axes=axis,
        tolerance=TOL,
        standoff=0.0,
        self_collision=False,
    )
    task = np.array([r.feasible for r in results])
    mapped = cmap.lookup(position, axis)
    edge = near_boundary(cmap, position, axis)
    false_pos = (mapped & ~task).mean()
    false_neg = (~mapped & task).mean()
    print(
        f"feasible {task.mean():.3f}; false positives {false_pos:.4f}, false negatives "
        f"{false_neg:.4f}; near a boundary {edge.mean():.3f}"
    )
    assert 0.02 < task.mean() < 0.5
    np.testing.assert_array_equal(mapped[~edge], task[~edge])
    assert (~edge).mean() > 0.5
    assert false_pos < 0.02 and false_neg < 0.02
