"""nutarm's collision queries against coal 3.0.3 (the collision library Pinocchio uses)
on the same robot geometry and scenes: random q over the shipped scenes and random
scenes of boxes, spheres, cylinders and capsules. Wherever coal's |d| > 1e-9 m both agree
on the verdict; for separated configurations the minimum distances agree within 1e-6 m,
and so does every pair's distance (contacts with a wide margin).

CI runs the issue's 10,000 configurations in all (about 5 s); NUTARM_COAL_SAMPLES sets
another count.
"""

from __future__ import annotations

import os
import zlib
from pathlib import Path

import numpy as np
import pytest

import nutarm

coal_scene = pytest.importorskip("coal_scene", reason="needs coal (requirements/collision.txt)")

SCENES = Path(__file__).parent.parent / "scenes"
TOTAL = int(os.environ.get("NUTARM_COAL_SAMPLES", "10000"))
SHIPPED = ["flange", "under_shelf", "engine_bay", "bench20"]
TOL = 1e-6
TOUCH = 1e-9


def random_scene(rng: np.random.Generator, count: int) -> nutarm.Scene:
    s = nutarm.Scene()
    s.add_plane("floor", [0, 0, rng.uniform(-0.2, 0.1)], [0, 0, 1])
    for k in range(count):
        r, a = rng.uniform(0.6, 2.4), rng.uniform(-np.pi, np.pi)
        c = np.array([r * np.cos(a), r * np.sin(a), rng.uniform(0.0, 1.6)])
        kind = k % 4
        pose = np.eye(4)
        pose[:3, :3] = np.linalg.qr(rng.normal(size=(3, 3)))[0] * [1, 1, 1]
        if np.linalg.det(pose[:3, :3]) < 0:
            pose[:3, 0] *= -1
        pose[:3, 3] = c
        if kind == 0:
            s.add_box(f"box{k}", rng.uniform(0.05, 0.4, 3), pose)
        elif kind == 1:
            s.add_sphere(f"sphere{k}", rng.uniform(0.03, 0.2), c)
        elif kind == 2:
            s.add_cylinder(f"cyl{k}", rng.uniform(0.02, 0.15), rng.uniform(0.05, 0.6), pose)
        else:
            d = rng.normal(size=3)
            d *= rng.uniform(0.0, 0.3) / np.linalg.norm(d)
            s.add_capsule(f"cap{k}", c - d, c + d, rng.uniform(0.02, 0.1))
    return s


def cases():
    rng = np.random.default_rng(11)
    per = TOTAL // (len(SHIPPED) + 4)
    for name in SHIPPED:
        yield name, nutarm.Scene.load(SCENES / f"{name}.toml"), per
    for k in range(4):
        yield f"random{k}", random_scene(rng, 12), per


@pytest.fixture(scope="module")
def arm():
    return nutarm.nut_arm()


@pytest.mark.parametrize(
    "name,scene,count", list(cases()), ids=lambda v: v if isinstance(v, str) else ""
)
def test_minimum_distance_and_verdict_match_coal(arm, name, scene, count):
    world = coal_scene.CoalWorld(arm, scene)
    rng = np.random.default_rng(zlib.crc32(name.encode()))
    q = rng.uniform(*arm.limits.T, size=(count, 4))
    d = arm.distance(q, scene)
    hit = arm.collides(q, scene)
    worst = 0.0
    for k in range(count):
        pairs = world.pair_distances(q[k])
        d_coal = min(pairs.values())
        if abs(d_coal) > TOUCH:
            assert hit[k] == (d_coal < 0), (name, q[k], d[k], d_coal)
            assert (d[k] < 0) == (d_coal < 0), (name, q[k], d[k], d_coal)
        if d_coal > TOUCH:
            worst = max(worst, abs(d[k] - d_coal))
            assert abs(d[k] - d_coal) <= TOL, (name, q[k], d[k], d_coal)
    print(f"{name}: {count} q, worst |d_nutarm - d_coal| over separated q = {worst:.2e} m")


@pytest.mark.parametrize("name", ["engine_bay", "flange"])
def test_every_pair_distance_matches_coal(arm, name):
    scene = nutarm.Scene.load(SCENES / f"{name}.toml")
    world = coal_scene.CoalWorld(arm, scene)
    rng = np.random.default_rng(5)
    for q in rng.uniform(*arm.limits.T, size=(40, 4)):
        expected = world.pair_distances(q)
        found = {
            (c["shape"], c["other"]): c["distance"] for c in arm.contacts(q, scene, margin=100)
        }
        assert set(found) == set(expected)
        for key, d_coal in expected.items():
            if d_coal > TOUCH:
                assert abs(found[key] - d_coal) <= TOL, (q, key, found[key], d_coal)
            elif d_coal < -TOUCH:
                assert found[key] < 0, (q, key, found[key], d_coal)
