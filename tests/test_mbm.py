"""MotionBenchMaker problems (five, tests/fixtures/mbm): the spherized Panda plans each
with VAMP-like options, and every path is re-checked collision-free by coal on a grid of
5 mrad per joint (benchmarks/bench_mbm.py's re-check: coal's broad phase against the
scene, the spheres' closed form for self pairs); the planner's new options are
validated."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

import nutarm

ROOT = Path(__file__).resolve().parents[1]
FIXTURE = ROOT / "tests/fixtures/mbm"
sys.path.insert(0, str(ROOT / "benchmarks"))
import bench_mbm  # noqa: E402
import mbm_problems  # noqa: E402

PROBLEMS = [
    mbm_problems.Problem.from_json(d)
    for d in json.loads((FIXTURE / "problems.json").read_text())["problems"]
]


@pytest.fixture(scope="module")
def panda():
    return nutarm.Robot.from_urdf(
        FIXTURE / "panda_spherized.urdf", tip="panda_hand", srdf=FIXTURE / "panda.srdf"
    )


def test_the_fixture_is_the_spherized_panda(panda):
    shapes = panda.collision_shapes
    assert panda.dof == 7
    assert len(shapes) == 59
    assert all(s["type"] == "sphere" for s in shapes)


@pytest.mark.parametrize("problem", PROBLEMS, ids=lambda p: f"{p.set}{p.index}")
def test_solved_and_free_on_recheck(panda, problem):
    scene = mbm_problems.scene(problem)
    raw = panda._plan_path(scene, problem.start, problem.goal, max_time=30.0, **bench_mbm.VAMP_LIKE)
    path = raw.path
    assert np.allclose(path[0], problem.start) and np.allclose(path[-1], problem.goal)
    assert raw.search_seconds >= 0 and raw.shortcut_seconds >= 0
    dense = bench_mbm.grid(np.asarray(path), 0.005)
    hits = bench_mbm.Recheck(panda, scene).collides(dense)
    assert not hits.any(), f"{hits.sum()} of {len(dense)} grid points collide"


def test_the_recheck_finds_collisions(panda):
    # Not vacuous: at seeded random postures in each scene the coal re-check and
    # nutarm's own check agree, and many collide (with the scene and with itself).
    rng = np.random.default_rng(0)
    for problem in PROBLEMS:
        scene = mbm_problems.scene(problem)
        q = rng.uniform(*panda.limits.T, size=(200, 7))
        coal = bench_mbm.Recheck(panda, scene).collides(q)
        assert coal.mean() > 0.1
        assert (coal == panda.collides(q, scene)).mean() > 0.99


@pytest.mark.parametrize(
    ("key", "value"), [("dynamic_domain", -1.0), ("dynamic_domain", float("nan"))]
)
def test_bad_options_are_refused(panda, key, value):
    p = PROBLEMS[0]
    with pytest.raises(nutarm.NutarmError, match=key):
        panda._plan_path(mbm_problems.scene(p), p.start, p.goal, **{key: value})


def test_yaml_reader_matches_the_fixture():
    # The tarball's MoveIt YAML for one problem, read again, gives the fixture's numbers.
    doc = {
        "world": {
            "collision_objects": [
                {
                    "id": "b",
                    "primitives": [{"type": "box", "dimensions": [0.2, 0.4, 0.6]}],
                    "primitive_poses": [
                        {"position": [1, 2, 3], "orientation": [0, 0, np.sin(0.5), np.cos(0.5)]}
                    ],
                },
                {
                    "id": "c",
                    "primitives": [{"type": "cylinder", "dimensions": [0.5, 0.1]}],
                    "primitive_poses": [{"position": [0, 0, 1], "orientation": [0, 0, 0, 1]}],
                },
            ]
        }
    }
    boxes, cylinders = mbm_problems._objects(doc)
    pose = np.array(boxes[0]["pose"])
    # A turn of 1 rad about z (the quaternion's half angle is 0.5).
    assert np.allclose(
        pose[:3, :3], [[np.cos(1), -np.sin(1), 0], [np.sin(1), np.cos(1), 0], [0, 0, 1]]
    )
    assert boxes[0]["size"] == [0.2, 0.4, 0.6]
    assert cylinders[0]["length"] == 0.5 and cylinders[0]["radius"] == 0.1
    # VAMP's Euler angles for it: R = Rz(c) Ry(b) Rx(a) with c = 1.
    assert np.allclose(bench_mbm.euler_xyz(pose[:3, :3]), [0, 0, 1])


def test_the_table_counts_invalid_problems(capsys):
    # One invalid problem (start or goal in collision) is counted, not planned, and
    # the solved count is over the valid ones.
    rows = [
        {"model": "spheres", "set": "box", "index": 1, "valid": False},
        {"model": "spheres", "set": "box", "index": 2, "valid": True, "solved": False},
        {
            "model": "spheres",
            "set": "box",
            "index": 3,
            "valid": True,
            "solved": True,
            "plan": 0.002,
            "simplify": 0.001,
            "cpu": 0.003,
            "length": 4.0,
            "collisions": 0,
        },
    ]
    vamp = {
        ("box", i): {"valid": True, "solved": True, "plan": 1e-4, "simplify": 2e-4} for i in (2, 3)
    }
    bench_mbm.report(rows, vamp, ["box"])
    line = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("| box |"))
    cells = [c.strip() for c in line.strip("|").split("|")]
    assert cells[:4] == ["box", "spheres", "1", "1/2"]
    # Ratios to VAMP: 2 ms / 100 µs and 1 ms / 200 µs.
    assert cells[-2:] == ["20.0", "5.0"]
