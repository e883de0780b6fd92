"""`Robot.outside_limits`: the core's limit rule (1e-9 of slack, rad or m) that every
check and the command line's messages use, against the limits read back and compared
here, and against the checks that raise on the same postures."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import nutarm


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-4.0, 4.0), min_size=4, max_size=4))
def test_the_joints_outside_are_those_beyond_the_slack(q):
    arm = nutarm.nut_arm()
    lo, hi = arm.limits.T
    expected = [i for i, v in enumerate(q) if v < lo[i] - 1e-9 or v > hi[i] + 1e-9]
    assert arm.outside_limits(q) == expected
    if expected:
        with pytest.raises(nutarm.JointLimitError):
            arm.fk(np.array(q), limits="raise")
    else:
        arm.fk(np.array(q), limits="raise")


def test_the_slack_at_a_limit():
    arm = nutarm.nut_arm()
    hi = arm.limits[2, 1]  # the slider's upper limit, m
    assert arm.outside_limits([0, 0, hi + 0.5e-9, 0]) == []
    assert arm.outside_limits([0, 0, hi + 2e-9, 0]) == [2]
    lo = arm.limits[1, 0]
    assert arm.outside_limits([0, lo - 2e-9, hi + 2e-9, 0]) == [1, 2]


def test_bad_postures_are_typed_errors():
    arm = nutarm.nut_arm()
    with pytest.raises(nutarm.ShapeError):
        arm.outside_limits([0.0, 0.0])
    with pytest.raises(nutarm.NonFiniteError):
        arm.outside_limits([0.0, float("nan"), 0.0, 0.0])
