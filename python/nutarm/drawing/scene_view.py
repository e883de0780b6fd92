"""Drawings of a scene with an arm in it: a side view (x–z) and a top view (x–y), each
shape drawn as the outline of its projection (the convex hull of points on it; meshes
triangle by triangle), planes as lines. Every shape and pose comes from the core."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

import nutarm  # noqa: E402

VIEWS = [
    ("side view (projected on x–z)", 0, 2, "x (m)", "z (m)"),
    ("top view (projected on x–y)", 0, 1, "x (m)", "y (m)"),
]


def _circle(n: int = 24) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([np.cos(t), np.sin(t)])


def _ball(c: np.ndarray, r: float) -> np.ndarray:
    rng = np.random.default_rng(0)
    d = rng.normal(size=(200, 3))
    return c + r * d / np.linalg.norm(d, axis=1, keepdims=True)


def shape_points(d: dict) -> np.ndarray:
    """Points (in the shape's frame) whose convex hull is the shape, near enough."""
    kind = d["type"]
    if kind == "box":
        h = np.asarray(d["size"]) / 2
        return np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
    if kind == "sphere":
        return _ball(np.zeros(3), d["radius"])
    if kind == "cylinder":
        ring = _circle() * d["radius"]
        h = d["length"] / 2
        return np.vstack([np.column_stack([ring, np.full(len(ring), z)]) for z in (-h, h)])
    if kind == "capsule":
        a, b = np.asarray(d["a"]), np.asarray(d["b"])
        return np.vstack([_ball(a, d["radius"]), _ball(b, d["radius"])])
    return np.asarray(d.get("vertices", d.get("points")), float)


def _hull(points: np.ndarray) -> np.ndarray:
    """The 2-D convex hull (Andrew's monotone chain), counter-clockwise."""
    pts = sorted(set(map(tuple, np.round(points, 12))))
    if len(pts) < 3:
        return np.array(pts)

    def turn(o, a, b) -> float:
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(seq):
        out: list[tuple[float, float]] = []
        for p in seq:
            while len(out) >= 2 and turn(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(pts[::-1]))


def _world(d: dict, frame: np.ndarray) -> np.ndarray:
    p = shape_points(d)
    return p @ frame[:3, :3].T + frame[:3, 3]


def polygons(items, i: int, j: int) -> list[np.ndarray]:
    """The outlines of (shape, world pose) items projected on axes i, j."""
    polys = []
    for d, frame in items:
        if d["type"] == "mesh":
            v = _world(d, frame)[:, [i, j]]
            polys += [v[t] for t in np.asarray(d["triangles"])]
        else:
            polys.append(_hull(_world(d, frame)[:, [i, j]]))
    return polys


def _draw_shapes(ax, items, i: int, j: int, face: str, edge: str, alpha: float) -> None:
    polys = polygons(items, i, j)
    ax.add_collection(PolyCollection(polys, facecolors=face, edgecolors=edge, alpha=alpha, lw=0.6))


def arm_shapes(robot: nutarm.Robot, q: np.ndarray) -> list[tuple[dict, np.ndarray]]:
    """The robot's collision shapes at q with their world poses (the core's, as its
    collision queries place them)."""
    return list(zip(robot.collision_shapes, robot.shape_poses(q), strict=True))


NUT_LABEL_GAP = 0.03
"""Nuts whose projections are closer than this (m) share one label ("bolt1, bolt3")."""

NUT_LABEL_NEAR = 0.15
"""Labels of nut groups closer than this (m) are set in one column, a line each."""


def _label_nuts(ax, nuts, i: int, j: int) -> None:
    """Each nut's name beside it, on the side its axis points to; nuts that one view
    shows at the same place (a flange's bolts seen edge on) are named together."""
    groups: list[tuple[np.ndarray, float, list[str]]] = []
    for n in nuts:
        p = np.asarray(n.position)[[i, j]]
        for at, _, names in groups:
            if np.linalg.norm(at - p) < NUT_LABEL_GAP:
                names.append(n.name)
                break
        else:
            groups.append((p, float(np.asarray(n.axis)[i]), [n.name]))
    # Labels of groups near each other (nuts a few cm apart) form one column beside the
    # highest of them, top to bottom in the order of the nuts' heights in the view.
    columns: list[list] = []  # [anchor, side, lines used]
    for at, out, names in sorted(groups, key=lambda g: -g[0][1]):
        side = -1.0 if out < 0 else 1.0
        column = next(
            (c for c in columns if c[1] == side and np.linalg.norm(at - c[0]) < NUT_LABEL_NEAR),
            None,
        )
        if column is None:
            column = [at, side, 0]
            columns.append(column)
        else:
            column[2] += 1
        anchor, line = column[0], column[2]
        ax.annotate(", ".join(names), tuple(anchor), xytext=(8 * side, 3 - 9 * line),
                    textcoords="offset points", fontsize=7, color="#8e2a1f",
                    ha="left" if side > 0 else "right", va="bottom")  # fmt: skip


def draw(scene: nutarm.Scene, robot: nutarm.Robot, q: np.ndarray | None = None, title: str = ""):
    """A figure with the side and top views of `scene` and `robot` at `q` (home)."""
    q = np.zeros(robot.dof) if q is None else np.asarray(q, float)
    arm = arm_shapes(robot, q)
    obstacles = [o for o in scene.obstacles if o["type"] != "plane"]
    planes = [o for o in scene.obstacles if o["type"] == "plane"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.5))
    for ax, (name, i, j, xl, yl) in zip(axes, VIEWS, strict=True):
        _draw_shapes(
            ax, [(o, np.asarray(o["pose"])) for o in obstacles], i, j, "#9aa5b1", "#52606d", 0.45
        )
        _draw_shapes(ax, arm, i, j, "#e07a1f", "#8a4300", 0.85)
        tool = robot.fk(q, limits="ignore")[:3, 3]
        ax.plot(tool[i], tool[j], "k+", ms=10)
        for n in scene.nuts:
            p, a = np.asarray(n.position), np.asarray(n.axis)
            ax.plot(p[i], p[j], "o", color="#c0392b", ms=4)
            ax.annotate(
                "",
                (p[i] + 0.1 * a[i], p[j] + 0.1 * a[j]),
                (p[i], p[j]),
                arrowprops={"arrowstyle": "->", "color": "#c0392b"},
            )

        _label_nuts(ax, scene.nuts, i, j)
        ax.autoscale_view()
        ax.set_aspect("equal", adjustable="datalim")
        lo, hi = ax.get_xlim()
        for pl in planes:
            n, p0 = np.asarray(pl["normal"]), np.asarray(pl["pose"])[:3, 3]
            if abs(n[j]) > 1e-9 and abs(n[3 - i - j]) < 1e-9:
                xs = np.array([lo, hi])
                ys = p0[j] - (n[i] * (xs - p0[i])) / n[j]
                ax.plot(xs, ys, color="#52606d", lw=1.5)
                ax.fill_between(xs, ys, ys - 0.05 * np.sign(n[j]), color="#52606d", alpha=0.25)
        ax.set_title(name)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return fig
