"""The sweep's verdict-only task check (`Robot.task_verdicts`) against `check_tasks`:
the same feasibility and, where feasible, bit-identical efforts of the chosen posture,
on the shipped sweep's scenes for several of its designs and on seeded random nuts
(some near the base, where folded postures hit themselves)."""

import tomllib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import nutarm
from nutarm.design.evaluate import build_robot

ROOT = Path(__file__).resolve().parent.parent
SWEEP = ROOT / "designs" / "flange_sweep.toml"
DESIGNS = [
    {"L0": 0.5, "L1": 1.1, "travel": 1.0, "L3": 0.5},
    {"L0": 0.3, "L1": 0.8, "travel": 0.4, "L3": 0.3},
    {"L0": 0.7, "L1": 1.4, "travel": 1.2, "L3": 0.6},
    {"L0": 0.3, "L1": 1.4, "travel": 1.2, "L3": 0.3},
]


def sweep_scenes() -> list[nutarm.Scene]:
    tasks = tomllib.loads(SWEEP.read_text())["tasks"]["scenes"]
    return [nutarm.Scene.load(SWEEP.parent / s) for s in tasks]


def assert_same(robot: nutarm.Robot, scene: nutarm.Scene) -> int:
    results = robot.check_tasks(scene)
    v = robot.task_verdicts(scene)
    feasible, efforts = v.feasible, v.efforts
    assert feasible.shape == (len(results),)
    assert efforts.shape == (len(results), robot.dof)
    assert feasible.tolist() == [r.feasible for r in results]
    for r, e in zip(results, efforts, strict=True):
        expected = r.efforts if r.feasible else [np.nan] * robot.dof
        np.testing.assert_array_equal(e, expected)
    return int(feasible.sum())


def test_the_shipped_sweep_scenes_give_check_tasks_verdicts():
    fixed = tomllib.loads(SWEEP.read_text()).get("fixed", {})
    scenes = sweep_scenes()
    feasible = sum(assert_same(build_robot(d, fixed), s) for d in DESIGNS for s in scenes)
    assert feasible > 0  # a comparison of infeasible nuts alone would compare no efforts


def random_scene(seed: int, count: int = 60) -> nutarm.Scene:
    rng = np.random.default_rng(seed)
    scene = nutarm.Scene.load(ROOT / "scenes" / "flange.toml") if seed % 2 else nutarm.Scene()
    scene.add_plane("floor", (0, 0, 0), (0, 0, 1)) if not seed % 2 else None
    for i in range(count):
        r, yaw, z = rng.uniform(0.2, 2.4), rng.uniform(-np.pi, np.pi), rng.uniform(0.05, 1.6)
        toward = -np.array([np.cos(yaw), np.sin(yaw), 0.0])
        axis = toward + rng.normal(scale=0.3, size=3)
        if i % 4 == 0:  # over the base, any bolt: where both branches may seat
            r, z, axis = rng.uniform(0.05, 0.5), rng.uniform(1.2, 1.6), rng.normal(size=3)
        scene.add_nut(
            f"r{i}",
            (r * np.cos(yaw), r * np.sin(yaw), z),
            tuple(axis),
            torque=float(rng.uniform(0, 30)),
            push=float(rng.uniform(0, 20)),
            # Wide tolerances let both branches seat: the ranking then decides.
            tolerance=float(rng.uniform(0, 0.3 if i % 2 else 1.5)),
            standoff=float(rng.uniform(0, 0.2)),
        )
    return scene


LIMITED = {"efforts": (25.0, 40.0, 60.0, 15.0)}
"""Effort limits that some random nuts exceed: the margin ratio then ranks candidates
(without limits every ratio is 1 and the clearance decides)."""


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(DESIGNS), st.sampled_from([{}, LIMITED]))
def test_random_nuts_give_check_tasks_verdicts(seed, design, fixed):
    assert_same(build_robot(design, fixed), random_scene(seed))


def test_no_nuts_give_empty_arrays():
    v = nutarm.nut_arm().task_verdicts(nutarm.Scene())
    feasible, efforts = v.feasible, v.efforts
    assert feasible.shape == (0,) and efforts.shape == (0, 4)


def test_two_feasible_branches_are_ranked_as_check_tasks_ranks_them():
    # Over the base with a wide tolerance both branches seat; without effort limits
    # their margin ratios tie at 1 and the clearance picks the posture.
    scene = nutarm.Scene()
    scene.add_plane("floor", (0, 0, 0), (0, 0, 1))
    scene.add_nut("a", (-0.131, -0.192, 1.3026), (0.5642, 0.3124, 0.7643), tolerance=0.83)
    scene.add_nut("b", (0.4005, -0.0224, 1.522), (-0.9038, 0.3026, 0.3026), tolerance=1.17)
    arm = nutarm.nut_arm()
    for r in arm.check_tasks(scene):
        assert [c.feasible for c in r.candidates] == [True, True]
    assert assert_same(arm, scene) == 2


def test_options_reach_the_verdicts_as_they_reach_check_tasks():
    # Without gravity the efforts are the nut's wrench alone, and the numeric solver
    # finds its own postures: both visibly change the answer, so the options arrive.
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(ROOT / "scenes" / "flange.toml")
    options = nutarm.TaskOptions(gravity=0.0, method="numeric")
    v = arm.task_verdicts(scene, options=options)
    results = arm.check_tasks(scene, options=options)
    assert v.feasible.tolist() == [r.feasible for r in results] and v.feasible.any()
    for r, e in zip(results, v.efforts, strict=True):
        np.testing.assert_array_equal(e, r.efforts if r.feasible else [np.nan] * 4)
    default = arm.task_verdicts(scene)
    assert not np.allclose(v.efforts[v.feasible], default.efforts[v.feasible], equal_nan=True)
    by_keyword = arm.task_verdicts(scene, gravity=[0, 0, 0], method="numeric")
    np.testing.assert_array_equal(by_keyword.efforts, v.efforts)
    with pytest.raises(TypeError, match="task_verdicts"):
        arm.task_verdicts(scene, resolutoin=1e-3)
