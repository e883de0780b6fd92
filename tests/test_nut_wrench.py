"""`Nut.wrench`: the core's wrench of tightening (`task::nut_wrench`), checked against the
formula written out in numpy, and against the task check's efforts (τ = Jᵀ F + g(q))."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, seed, settings
from hypothesis import strategies as st

import nutarm

SCENES = Path(__file__).resolve().parents[1] / "scenes"
finite = st.floats(-500, 500, allow_nan=False)


@seed(21)
@settings(max_examples=60, deadline=None)
@given(
    axis=st.tuples(finite, finite, finite).filter(lambda a: np.linalg.norm(a) > 1e-3),
    torque=finite,
    push=st.floats(0, 500),
    breakaway=st.floats(1, 4),
)
def test_the_wrench_is_minus_torque_times_breakaway_and_minus_push_along_the_axis(
    axis, torque, push, breakaway
):
    scene = nutarm.Scene()
    scene.add_nut("n", [0.4, 0.0, 0.3], list(axis), torque=torque, push=push, breakaway=breakaway)
    nut = scene.nut("n")
    a = np.asarray(axis) / np.linalg.norm(axis)  # the scene keeps the axis normalised
    expected = np.concatenate([-torque * breakaway * a, -push * a])
    np.testing.assert_allclose(nut.wrench, expected, rtol=1e-12, atol=1e-12)


def test_a_loosening_torque_turns_the_moment_about_plus_axis():
    scene = nutarm.Scene()
    scene.add_nut("n", [0.4, 0.0, 0.3], [0, 0, 1], torque=-10.0)
    assert nut_of(scene).wrench == pytest.approx([0, 0, 10.0, 0, 0, 0], abs=0.0)


def nut_of(scene: nutarm.Scene) -> nutarm.Nut:
    return scene.nuts[0]


def test_the_task_checks_efforts_are_the_wrench_through_the_jacobian_plus_gravity():
    # Another path to the same numbers: the check's τ from the bindings' statics.
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    checked = 0
    for nut, r in zip(scene.nuts, arm.check_tasks(scene), strict=True):
        if r.feasible:
            tau = arm.joint_torques(r.q, nut.wrench, frame="world") + arm.gravity_torques(r.q)
            np.testing.assert_allclose(tau, r.efforts, atol=1e-9)
            checked += 1
    assert checked > 0
