"""The surfaces the viewer draws (`nutarm.surface`, the collision library's tessellation):
closed, wound outwards, of the volume the shape has (by the divergence theorem, against
closed-form volumes and scipy's own convex hull), with every vertex on the solid's
boundary. They come from the very collider collision queries use (`Collider::surface`)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

import nutarm
from nutarm.viewer import meshes

SEGMENTS = 24  # the core's facets around a round shape (geometry::SEGMENTS)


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


def surface(shape: dict) -> tuple[np.ndarray, np.ndarray]:
    m = nutarm.surface(shape)
    assert m["type"] == "mesh" and m["triangles"].dtype == np.uint32
    return m["vertices"], m["triangles"]


def test_box():
    v, f = surface({"type": "box", "size": [0.3, 0.5, 0.7]})
    assert_closed(f)
    assert volume(v, f) == pytest.approx(0.3 * 0.5 * 0.7, rel=1e-12)
    np.testing.assert_allclose(np.abs(v), np.tile([0.15, 0.25, 0.35], (8, 1)), rtol=1e-15)


def test_cylinder_is_an_inscribed_prism_along_z():
    r, length = 0.02, 0.3
    v, f = surface({"type": "cylinder", "radius": r, "length": length})
    assert_closed(f)
    polygon = SEGMENTS / 2 * r * r * math.sin(2 * math.pi / SEGMENTS)
    assert volume(v, f) == pytest.approx(polygon * length, rel=1e-12)
    np.testing.assert_allclose(np.hypot(v[:, 0], v[:, 1]), r, rtol=1e-12)  # round about z
    np.testing.assert_allclose(np.abs(v[:, 2]), length / 2, rtol=1e-12)


def test_sphere_vertices_on_the_sphere_and_volume_within_the_tessellation_error():
    v, f = surface({"type": "sphere", "radius": 0.1})
    assert_closed(f)
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 0.1, rtol=1e-12)
    assert volume(v, f) == pytest.approx(4 / 3 * math.pi * 0.1**3, rel=0.03)


def test_capsule_vertices_at_its_radius_from_its_segment():
    a, b, r = np.array([0.0, 0, 0]), np.array([0.4, 0.1, 0]), 0.05
    v, f = surface({"type": "capsule", "a": a.tolist(), "b": b.tolist(), "radius": r})
    assert_closed(f)
    d = b - a
    t = np.clip((v - a) @ d / (d @ d), 0, 1)
    np.testing.assert_allclose(np.linalg.norm(v - (a + t[:, None] * d), axis=1), r, rtol=1e-9)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10_000))
def test_hull_is_scipys_hull(seed):
    """The drawn hull has the volume of scipy's (Qhull's) hull of the same points, to 1e-9,
    and holds every point."""
    pts = np.random.default_rng(seed).normal(size=(30, 3))
    v, f = surface({"type": "convex", "points": pts.tolist()})
    assert_closed(f)
    assert volume(v, f) == pytest.approx(ConvexHull(pts).volume, rel=1e-9)
    for t in f:
        n = np.cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]])
        assert np.all((pts - v[t[0]]) @ n <= 1e-9 * np.linalg.norm(n))


def test_mesh_is_its_own_triangles():
    v0 = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    f0 = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    v, f = surface({"type": "mesh", "vertices": v0, "triangles": f0})
    np.testing.assert_array_equal(v, v0)
    np.testing.assert_array_equal(f, f0)
    assert volume(v, f) == pytest.approx(1 / 6, rel=1e-15)


def test_plane_has_no_surface_and_is_drawn_as_a_square():
    assert nutarm.surface({"type": "plane", "normal": [0, 0, 1]}) is None
    v, f = meshes.shape_mesh({"type": "plane", "normal": [0, 0, 1]})
    assert len(f) == 2 and np.all(v[:, 2] == 0)


def test_bad_shapes_are_typed_errors():
    with pytest.raises(nutarm.NutarmError, match="torus"):
        nutarm.surface({"type": "torus"})
    with pytest.raises(nutarm.NutarmError, match="radius"):
        nutarm.surface({"type": "sphere", "radius": -1.0})
    with pytest.raises(nutarm.NutarmError, match="points"):
        nutarm.surface({"type": "convex", "points": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]})
