"""`nutarm.doctor`, the model doctor behind `nutarm check`, called as a library: joints
as lines in space against hand-computed lines of the nut arm, and two models compared."""

from __future__ import annotations

import math

import numpy as np
import pytest

import nutarm
from nutarm import doctor


def test_the_nut_arms_joints_at_home_are_the_lines_of_its_design():
    # The nut arm at home (DESIGN.md): base yaw about z at the origin, the shoulder pitch
    # about −y through (0, 0, l0), the slide along the boom (+x), the wrist pitch about −y.
    arm = nutarm.nut_arm()
    lines = doctor.axis_lines(arm, np.zeros(4))
    assert [line["kind"] for line in lines] == arm.joint_types
    np.testing.assert_allclose(lines[0]["direction"], [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(lines[0]["point"], [0, 0, 0], atol=1e-12)
    # The shoulder's line through (0, 0, L0 = 0.5): its point nearest the origin.
    np.testing.assert_allclose(np.abs(lines[1]["direction"]), [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(lines[1]["point"], [0, 0, 0.5], atol=1e-12)
    np.testing.assert_allclose(lines[2]["direction"], [1, 0, 0], atol=1e-12)
    assert lines[2]["point"] is None
    # The elbow at home: about ±y through (L1, 0, L0) = (1.1, 0, 0.5), nearest the origin.
    np.testing.assert_allclose(lines[3]["point"], [1.1, 0, 0.5], atol=1e-12)


def test_line_difference_of_skew_and_parallel_lines():
    a = {"kind": "revolute", "direction": np.array([1.0, 0, 0]), "point": np.zeros(3)}
    skew = {"kind": "revolute", "direction": np.array([0, 1.0, 0]), "point": np.array([0, 0, 2.0])}
    assert doctor.line_difference(a, skew) == pytest.approx((math.pi / 2, 2.0))
    parallel = {
        "kind": "revolute",
        "direction": np.array([1.0, 0, 0]),
        "point": np.array([5, 3.0, 4]),
    }
    assert doctor.line_difference(a, parallel) == pytest.approx((0.0, 5.0))


def test_an_arm_agrees_with_itself_and_not_with_a_longer_boom():
    rng = np.random.default_rng(0)
    arm = nutarm.nut_arm()
    assert doctor.compare(arm, nutarm.nut_arm(), 50, rng)["agree"]
    r = doctor.compare(arm, nutarm.nut_arm(lengths=(0.65, 1.1, 0.5)), 50, rng)
    assert not r["agree"] and r["first_difference"]["joint"] == 1
    assert r["tool_position_at_home"] == pytest.approx(0.15, abs=1e-9)


def test_random_q_stay_within_the_sampling_limits():
    arm = nutarm.nut_arm()
    qs = doctor.random_q(arm, 500, np.random.default_rng(1))
    lo, hi = arm.sampling_limits.T
    assert qs.shape == (500, 4) and np.all(qs >= lo) and np.all(qs <= hi)
