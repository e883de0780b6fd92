"""Triangle meshes for the shapes the core describes (``Robot.collision_shapes``,
``Scene.obstacles``), in the shape's own frame: the browser draws triangles only. The sizes
and placements are the core's; here they are only tessellated."""

from __future__ import annotations

import numpy as np

SEGMENTS = 24
"""Facets around a round shape: enough to look round, few enough to stream fast."""

PLANE_HALF_SIZE = 2.5
"""A half-space is drawn as a square of this half-width (m) on its boundary."""


def box(size) -> tuple[np.ndarray, np.ndarray]:
    h = np.asarray(size, float) / 2
    v = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float) * h
    # Vertex i has bits (x, y, z) = (i >> 2, i >> 1, i) & 1; faces wound outwards.
    f = np.array(
        [
            [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5],  # -x, +x
            [0, 4, 5], [0, 5, 1], [2, 3, 7], [2, 7, 6],  # -y, +y
            [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],  # -z, +z
        ]
    )  # fmt: skip
    return v, f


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


def sphere(radius: float, center=(0.0, 0.0, 0.0), rings: int = SEGMENTS // 2):
    """A UV sphere; the poles are rings of coincident vertices (harmless for drawing)."""
    theta = np.linspace(0, np.pi, rings + 1)
    phi = np.linspace(0, 2 * np.pi, SEGMENTS, endpoint=False)
    th, ph = np.meshgrid(theta, phi, indexing="ij")
    v = radius * np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1)
    v = v.reshape(-1, 3) + np.asarray(center, float)
    f = []
    for r in range(rings):
        for s in range(SEGMENTS):
            a, b = r * SEGMENTS + s, r * SEGMENTS + (s + 1) % SEGMENTS
            f += [[a, a + SEGMENTS, b], [b, a + SEGMENTS, b + SEGMENTS]]
    return v, np.array(f)


def capsule(a, b, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Two end spheres and the cylinder between them (overlapping closed surfaces draw
    as one solid)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    length = float(np.linalg.norm(b - a))
    parts = [sphere(radius, a), sphere(radius, b)]
    if length > 0:
        v, f = prism(radius, 0.0, length, SEGMENTS)
        parts.append((v @ z_to(b - a).T + a, f))
    return merge(parts)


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


def convex_hull(points) -> tuple[np.ndarray, np.ndarray]:
    """The convex hull of points, by incremental insertion (hulls here are small)."""
    p = np.asarray(points, float)
    scale = max(float(np.ptp(p, axis=0).max()), 1e-12)
    eps = 1e-9 * scale
    first = _first_tetrahedron(p, eps)
    if first is None:  # flat or degenerate: draw the points' fan, good enough to see
        return p, np.array([[0, i, i + 1] for i in range(1, len(p) - 1)])
    faces = [list(f) for f in first]
    inside = p[list(set(np.ravel(first)))].mean(axis=0)
    faces = [_outward(p, f, inside) for f in faces]
    for k in range(len(p)):
        if k in first.ravel():
            continue
        visible = [f for f in faces if _height(p, f, p[k]) > eps]
        if not visible:
            continue
        edges: dict[tuple[int, int], int] = {}
        for f in visible:
            for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
                edges[e] = edges.get(e, 0) + 1
        horizon = [e for e in edges if (e[1], e[0]) not in edges]
        faces = [f for f in faces if f not in visible] + [[a, b, k] for a, b in horizon]
    return p, np.array(faces)


def _height(p: np.ndarray, f, x: np.ndarray) -> float:
    n = np.cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]])
    return float(np.dot(n / (np.linalg.norm(n) or 1.0), x - p[f[0]]))


def _outward(p: np.ndarray, f, inside: np.ndarray) -> list[int]:
    return [f[0], f[2], f[1]] if _height(p, f, inside) > 0 else list(f)


def _first_tetrahedron(p: np.ndarray, eps: float) -> np.ndarray | None:
    i0 = 0
    i1 = int(np.argmax(np.linalg.norm(p - p[i0], axis=1)))
    d = p[i1] - p[i0]
    if np.linalg.norm(d) <= eps:
        return None
    i2 = int(np.argmax(np.linalg.norm(np.cross(p - p[i0], d), axis=1)))
    n = np.cross(d, p[i2] - p[i0])
    if np.linalg.norm(n) <= eps * np.linalg.norm(d):
        return None
    i3 = int(np.argmax(np.abs((p - p[i0]) @ n)))
    if abs(np.dot(p[i3] - p[i0], n)) <= eps * np.linalg.norm(n):
        return None
    return np.array([[i0, i1, i2], [i0, i1, i3], [i0, i2, i3], [i1, i2, i3]])


def merge(parts) -> tuple[np.ndarray, np.ndarray]:
    vs, fs, n = [], [], 0
    for v, f in parts:
        vs.append(v)
        fs.append(np.asarray(f) + n)
        n += len(v)
    return np.vstack(vs), np.vstack(fs)


def shape_mesh(d: dict) -> tuple[np.ndarray, np.ndarray]:
    """(vertices (n, 3) float32, faces (m, 3) uint32) of a core shape dict, in its frame."""
    kind = d["type"]
    if kind == "box":
        v, f = box(d["size"])
    elif kind == "sphere":
        v, f = sphere(d["radius"])
    elif kind == "cylinder":
        # The core's cylinders are centred on their frame's origin, along z.
        v, f = prism(d["radius"], -d["length"] / 2, d["length"] / 2, SEGMENTS)
    elif kind == "capsule":
        v, f = capsule(d["a"], d["b"], d["radius"])
    elif kind == "plane":
        v, f = plane(d["normal"])
    elif kind == "mesh":
        v, f = np.asarray(d["vertices"], float), np.asarray(d["triangles"])
    elif kind == "convex":
        v, f = convex_hull(d["points"])
    else:
        raise ValueError(f"cannot draw a shape of type '{kind}'")
    return np.asarray(v, np.float32), np.asarray(f, np.uint32)
