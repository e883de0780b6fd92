"""Triangle meshes for the shapes the core describes (``Robot.collision_shapes``,
``Scene.obstacles``), in the shape's own frame: the browser draws triangles only. Every
solid's surface is the core's (`nutarm.surface`: the collision library's own tessellation
and hull), so the viewer draws what collision tests; here are only a half-space's square
and the nut markers' hexagonal prism."""

from __future__ import annotations

import numpy as np

from nutarm._core import surface

PLANE_HALF_SIZE = 2.5
"""A half-space is drawn as a square of this half-width (m) on its boundary."""


def prism(radius: float, z0: float, z1: float, sides: int) -> tuple[np.ndarray, np.ndarray]:
    """A right prism along z with a regular `sides`-gon of circumradius `radius`: a
    cylinder when `sides` is large, a hexagonal nut when it is 6."""
    t = np.linspace(0, 2 * np.pi, sides, endpoint=False)
    ring = np.column_stack([radius * np.cos(t), radius * np.sin(t)])
    v = np.vstack(
        [
            np.column_stack([ring, np.full(sides, z0)]),
            np.column_stack([ring, np.full(sides, z1)]),
            [[0, 0, z0], [0, 0, z1]],
        ]
    )
    i = np.arange(sides)
    j = (i + 1) % sides
    bottom, top = 2 * sides, 2 * sides + 1
    f = np.vstack(
        [
            np.column_stack([i, j, j + sides]),
            np.column_stack([i, j + sides, i + sides]),
            np.column_stack([np.full(sides, bottom), j, i]),
            np.column_stack([np.full(sides, top), i + sides, j + sides]),
        ]
    )
    return v, f


def z_to(d: np.ndarray) -> np.ndarray:
    """A rotation taking +z to the direction of d (any of them; the shapes it places are
    round about z)."""
    z = d / np.linalg.norm(d)
    helper = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def plane(normal) -> tuple[np.ndarray, np.ndarray]:
    """The boundary of a half-space as a square facing out of it (drawn double-sided: a
    second, reversed copy of the faces would cancel the vertex normals and light it black)."""
    r = z_to(np.asarray(normal, float))
    s = PLANE_HALF_SIZE
    v = np.array([[-s, -s, 0], [s, -s, 0], [s, s, 0], [-s, s, 0]], float) @ r.T
    return v, np.array([[0, 1, 2], [0, 2, 3]])


def shape_mesh(d: dict) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) float32, faces (m, 3) uint32) of a core shape dict, in its frame."""
    if d.get("type") == "plane":
        v, f = plane(d["normal"])
    else:
        m = surface(d)
        v, f = m["vertices"], m["triangles"]
    return np.asarray(v, np.float32), np.asarray(f, np.uint32)
