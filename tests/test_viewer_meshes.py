"""The viewer's tessellations: closed, wound outwards, of the volume the shape has (by the
divergence theorem, against the closed-form volumes), and hulls that hold every point."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from nutarm.viewer import meshes


def volume(v: np.ndarray, f: np.ndarray) -> float:
    """Signed volume by the divergence theorem: positive when the faces wind outwards."""
    v = np.asarray(v, float)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


def assert_closed(f: np.ndarray) -> None:
    """Every directed edge once, and its reverse once: a closed, consistently wound surface."""
    edges = [(int(x), int(y)) for t in f for x, y in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))]
    assert len(set(edges)) == len(edges)
    assert all((y, x) in set(edges) for x, y in edges)


def test_box():
    v, f = meshes.box([0.3, 0.5, 0.7])
    assert_closed(f)
    assert volume(v, f) == pytest.approx(0.3 * 0.5 * 0.7, rel=1e-12)


@pytest.mark.parametrize("sides", [6, 24])
def test_prism(sides):
    r, z0, z1 = 0.02, -0.015, 0.01
    v, f = meshes.prism(r, z0, z1, sides)
    assert_closed(f)
    polygon = sides / 2 * r * r * math.sin(2 * math.pi / sides)
    assert volume(v, f) == pytest.approx(polygon * (z1 - z0), rel=1e-12)


def test_sphere_volume_within_the_tessellation_error():
    v, f = meshes.sphere(0.1, (0.2, 0, 0))
    assert volume(v, f) == pytest.approx(4 / 3 * math.pi * 0.1**3, rel=0.03)
    np.testing.assert_allclose(np.linalg.norm(v - [0.2, 0, 0], axis=1), 0.1, rtol=1e-12)


def test_capsule_spans_its_segment():
    v, _ = meshes.capsule([0, 0, 0], [0.4, 0, 0], 0.05)
    assert v[:, 0].min() == pytest.approx(-0.05, abs=1e-9)
    assert v[:, 0].max() == pytest.approx(0.45, abs=1e-9)


def test_hull_of_a_box_with_points_inside_is_the_box():
    rng = np.random.default_rng(1)
    corners = np.array([[x, y, z] for x in (0, 1) for y in (0, 2) for z in (0, 3)], float)
    pts = np.vstack([rng.uniform([0, 0, 0], [1, 2, 3], size=(40, 3)), corners])
    rng.shuffle(pts)
    v, f = meshes.convex_hull(pts)
    assert_closed(f)
    assert volume(v, f) == pytest.approx(6.0, rel=1e-9)


@given(st.integers(0, 10_000))
def test_hull_holds_every_point(seed):
    pts = np.random.default_rng(seed).normal(size=(30, 3))
    v, f = meshes.convex_hull(pts)
    assert_closed(f)
    assert volume(v, f) > 0
    for t in f:
        n = np.cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]])
        assert np.all((pts - v[t[0]]) @ n <= 1e-9 * np.linalg.norm(n))


def test_unknown_shape_is_named():
    with pytest.raises(ValueError, match="'torus'"):
        meshes.shape_mesh({"type": "torus"})
