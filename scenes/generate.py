"""Writes the shipped scenes: ``python scenes/generate.py`` (seeded, so the files are
reproducible). Hand-written scenes (flange, under-shelf) are laid out here too, so that
their numbers are explained once.

The nut arm stands at the origin: shoulder at 0.5 m, reach about 1.1–2.6 m along the
boom from the shoulder, tool along +x of the tool frame.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

HERE = Path(__file__).parent
HEADER = 'units = { length = "m", angle = "deg" }\n'


def fmt(v: object) -> str:
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, list | tuple | np.ndarray):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    return f"{float(v):.6g}"


def table(kind: str, **keys: object) -> str:
    return f"\n[[{kind}]]\n" + "".join(f"{k} = {fmt(v)}\n" for k, v in keys.items())


def floor() -> str:
    return table("obstacle", name="floor", type="plane", point=[0, 0, 0], normal=[0, 0, 1])


def flange() -> str:
    """A vertical pipe flange facing the arm at x = 1.85 m, centre 0.7 m up, with a
    ring of 8 bolts on a 0.24 m circle; each bolt's nut faces the arm (axis −x)."""
    out = "# A pipe flange with a ring of 8 bolts, facing the arm.\n" + HEADER + floor()
    out += table(
        "obstacle",
        name="pipe",
        type="cylinder",
        radius=0.15,
        length=1.0,
        position=[2.4, 0, 0.7],
        rpy=[0, 90, 0],
    )
    out += table(
        "obstacle",
        name="flange",
        type="cylinder",
        radius=0.32,
        length=0.05,
        position=[1.875, 0, 0.7],
        rpy=[0, 90, 0],
    )
    for k in range(8):
        a = 2 * math.pi * k / 8
        y, z = 0.24 * math.cos(a), 0.7 + 0.24 * math.sin(a)
        # The nut stands 3 cm proud of the flange face (x = 1.85); its outer face is
        # where the socket seats.
        out += table(
            "obstacle",
            name=f"nut{k}",
            type="cylinder",
            radius=0.015,
            length=0.03,
            position=[1.835, y, z],
            rpy=[0, 90, 0],
        )
        out += table(
            "nut",
            name=f"bolt{k}",
            position=[1.82, y, z],
            axis=[-1, 0, 0],
            torque=25,
            push=10,
            standoff=0.05,
        )
    return out


def flange_job() -> str:
    """A vertical pipe's top flange, face up, its 8 bolts on a 0.24 m circle round
    (1.5, 0) at 0.6 m (nuts 3 cm proud, axis +z): the nut arm's tool reaches down onto
    every one of them (its tool axis stays in the vertical plane through its base, which
    any vertical bolt lies in). With the joint's job: star, 30/60/100 %, a check pass."""
    out = "# A pipe's top flange, face up, with 8 bolts and its job.\n" + HEADER + floor()
    cx, top = 1.5, 0.6
    out += table(
        "obstacle",
        name="pipe",
        type="cylinder",
        radius=0.15,
        length=top - 0.05,
        position=[cx, 0, (top - 0.05) / 2],
    )
    out += table(
        "obstacle",
        name="flange",
        type="cylinder",
        radius=0.32,
        length=0.05,
        position=[cx, 0, top - 0.025],
    )
    for k in range(8):
        a = 2 * math.pi * k / 8
        x, y = cx + 0.24 * math.cos(a), 0.24 * math.sin(a)
        out += table(
            "obstacle",
            name=f"nut{k}",
            type="cylinder",
            radius=0.015,
            length=0.03,
            position=[x, y, top + 0.015],
        )
        out += table(
            "nut",
            name=f"bolt{k}",
            position=[x, y, top + 0.03],
            axis=[0, 0, 1],
            torque=25,
            push=10,
            standoff=0.05,
        )
    return (
        out
        + table("job", name="flange", pattern="star", passes=[30, 60, 100])
        + ("check_pass = true\n")
    )


def under_shelf() -> str:
    """A nut on a plate under a shelf 0.75 m up: the arm must reach in below it."""
    out = "# A nut under a shelf.\n" + HEADER + floor()
    out += table(
        "obstacle",
        name="shelf",
        type="box",
        size=[0.6, 1.2, 0.04],
        position=[1.5, 0, 0.75],
    )
    for side in (-1, 1):
        out += table(
            "obstacle",
            name=f"leg{'lr'[side > 0]}",
            type="box",
            size=[0.6, 0.04, 0.73],
            position=[1.5, 0.58 * side, 0.365],
        )
    out += table(
        "obstacle",
        name="plate",
        type="box",
        size=[0.3, 0.3, 0.02],
        position=[1.6, 0, 0.3],
    )
    out += table(
        "obstacle", name="nut_body", type="box", size=[0.03, 0.03, 0.02], position=[1.6, 0, 0.32]
    )
    out += table("nut", name="n1", position=[1.6, 0, 0.33], axis=[0, 0, 1], torque=12, push=5)
    return out


def random_obstacle(rng: np.random.Generator, name: str, centre: np.ndarray) -> str:
    kind = rng.choice(["box", "sphere", "cylinder", "capsule"])
    rpy = rng.uniform(-90, 90, 3)
    if kind == "box":
        return table(
            "obstacle",
            name=name,
            type="box",
            size=rng.uniform(0.03, 0.25, 3),
            position=centre,
            rpy=rpy,
        )
    if kind == "sphere":
        return table(
            "obstacle", name=name, type="sphere", radius=rng.uniform(0.02, 0.1), position=centre
        )
    if kind == "cylinder":
        return table(
            "obstacle",
            name=name,
            type="cylinder",
            radius=rng.uniform(0.02, 0.08),
            length=rng.uniform(0.05, 0.4),
            position=centre,
            rpy=rpy,
        )
    d = rng.normal(size=3)
    d *= rng.uniform(0.05, 0.2) / np.linalg.norm(d)
    return table(
        "obstacle",
        name=name,
        type="capsule",
        a=centre - d,
        b=centre + d,
        radius=rng.uniform(0.02, 0.06),
    )


def engine_bay() -> str:
    """60 parts packed in a 1 m × 1.2 m × 0.6 m bay in front of the arm, and 3 nuts."""
    rng = np.random.default_rng(11)
    out = "# An engine-bay-like clutter of 60 parts (generated, seed 11).\n" + HEADER + floor()
    out += table(
        "obstacle", name="block", type="box", size=[0.5, 0.6, 0.3], position=[1.6, 0, 0.15]
    )
    out += table(
        "obstacle",
        name="bracket",
        type="mesh",
        file="meshes/bracket.obj",
        position=[1.3, -0.45, 0.35],
        rpy=[0, 0, 30],
        scale=1.0,
    )
    out += table(
        "obstacle",
        name="cover",
        type="mesh",
        file="meshes/cover.stl",
        position=[1.9, 0.45, 0.35],
        scale=0.001,
    )
    for k in range(57):
        centre = np.array([rng.uniform(1.1, 2.1), rng.uniform(-0.6, 0.6), rng.uniform(0.3, 0.9)])
        out += random_obstacle(rng, f"part{k}", centre)
    for k, (y, z) in enumerate([(-0.15, 0.3), (0.1, 0.3), (0.2, 0.3)]):
        out += table("nut", name=f"n{k}", position=[1.5 + 0.1 * k, y, z], axis=[0, 0, 1])
    return out


def benchmark(count: int) -> str:
    """20 obstacles around the arm's workspace; beyond 20, the rest in a far shell
    (3–8 m), where the broad phase should make them nearly free."""
    rng = np.random.default_rng(20)
    out = f"# {count} obstacles for benchmarks (generated, seed 20).\n" + HEADER + floor()
    for k in range(count - 1):
        if k < 19:
            r, a = rng.uniform(1.0, 2.4), rng.uniform(-math.pi, math.pi)
            z = rng.uniform(0.2, 1.6)
        else:
            r, a = rng.uniform(3.0, 8.0), rng.uniform(-math.pi, math.pi)
            z = rng.uniform(0.2, 3.0)
        centre = np.array([r * math.cos(a), r * math.sin(a), z])
        out += random_obstacle(rng, f"o{k}", centre)
    return out


def bracket_obj() -> str:
    """An L-shaped bracket (two boxes, 12 triangles each) as Wavefront OBJ."""
    lines = ["# an L bracket, metres"]
    faces = []
    for k, (lo, hi) in enumerate([((0, 0, 0), (0.2, 0.03, 0.15)), ((0, 0, 0), (0.2, 0.12, 0.03))]):
        corners = [
            (x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])
        ]
        lines += [f"v {x} {y} {z}" for x, y, z in corners]
        b = 8 * k + 1
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        faces += [f"f {b + a} {b + c} {b + d} {b + e}" for a, c, d, e in quads]
    return "\n".join(lines + faces) + "\n"


def cover_stl() -> str:
    """A tent-shaped cover in millimetres (scale 0.001 in the scene) as ASCII STL."""
    p = [(-100, -80, 0), (100, -80, 0), (100, 80, 0), (-100, 80, 0), (-100, 0, 90), (100, 0, 90)]
    tris = [(0, 1, 5), (0, 5, 4), (3, 4, 5), (3, 5, 2), (0, 4, 3), (1, 2, 5), (0, 3, 2), (0, 2, 1)]
    out = ["solid cover"]
    for t in tris:
        out += ["  facet normal 0 0 0", "    outer loop"]
        out += [f"      vertex {p[i][0]} {p[i][1]} {p[i][2]}" for i in t]
        out += ["    endloop", "  endfacet"]
    return "\n".join(out + ["endsolid cover"]) + "\n"


def main() -> None:
    (HERE / "meshes").mkdir(exist_ok=True)
    (HERE / "meshes" / "bracket.obj").write_text(bracket_obj())
    (HERE / "meshes" / "cover.stl").write_text(cover_stl())
    files = {
        "flange.toml": flange(),
        "flange_job.toml": flange_job(),
        "under_shelf.toml": under_shelf(),
        "engine_bay.toml": engine_bay(),
        "bench20.toml": benchmark(20),
        "bench500.toml": benchmark(500),
    }
    for name, text in files.items():
        (HERE / name).write_text(text)


if __name__ == "__main__":
    main()
