"""Errors carry the index, the name, the expected and the found values as attributes,
so that programs branch on them without parsing the message; each expected value here
is the one the call was given, not one read back from the library."""

import numpy as np
import pytest

import nutarm

Z = [0, 0, 1, 0, 0, 0]  # a revolute screw about z through the origin


def test_a_shape_error_names_the_input_and_both_counts(arm):
    with pytest.raises(nutarm.ShapeError) as info:
        arm.fk([0, 0, 0])
    assert (info.value.what, info.value.got, info.value.expected) == ("q", 3, 4)
    with pytest.raises(nutarm.ShapeError) as info:
        arm.jacobian(np.zeros((10, 3)))
    assert (info.value.what, info.value.got, info.value.expected) == ("q", 3, 4)
    with pytest.raises(nutarm.ShapeError) as info:
        nutarm.Robot.from_poe([Z, Z], np.eye(4), names=["a"])
    assert (info.value.what, info.value.got, info.value.expected) == ("names", 1, 2)
    with pytest.raises(nutarm.ShapeError) as info:
        nutarm.Robot.from_dh([(0, 0, 0, 0)], convention="standard", joint_types="RR")
    assert (info.value.what, info.value.got, info.value.expected) == ("joint_types", 2, 1)


def test_dynamics_inputs_name_their_counts(arm):
    q = np.zeros((3, 4))
    with pytest.raises(nutarm.ShapeError) as info:
        arm.inverse_dynamics(q, np.zeros(4), np.zeros((3, 3)))
    assert info.value.got in (3, 9) and info.value.expected in (4, 12)


def test_a_non_finite_entry_is_named_with_the_callers_axes(arm):
    q = np.zeros((2, 3, 4))
    w = np.zeros((2, 3, 6))
    w[1, 2, 4] = np.inf
    with pytest.raises(nutarm.NonFiniteError, match=r"^wrench\[1, 2, 4\] = inf") as info:
        arm.joint_torques(q, w)
    assert info.value.what == "wrench[1, 2, 4]" and info.value.value == np.inf
    with pytest.raises(nutarm.NonFiniteError, match=r"^wrench\[4\] = NaN") as info:
        arm.joint_torques(q, [0, 0, 0, 0, np.nan, 0])
    assert np.isnan(info.value.value)


def test_bad_limits_name_the_joint_and_both_bounds():
    with pytest.raises(nutarm.ModelError, match="lower limit must not exceed") as info:
        nutarm.Robot.from_poe([Z, Z], np.eye(4), limits=[[-1, 1], [2, -3]], names=["a", "b"])
    e = info.value
    assert (e.index, e.joint, e.lower, e.upper) == (1, "b", 2.0, -3.0)


def test_model_errors_carry_their_numbers():
    with pytest.raises(nutarm.ModelError) as info:
        nutarm.Robot.from_poe([Z, [0, 0, 2, 0, 0, 0]], np.eye(4))
    assert (info.value.index, info.value.value) == (1, 2.0)
    with pytest.raises(nutarm.ModelError) as info:
        nutarm.Robot.from_poe([Z, [0] * 6], np.eye(4))
    assert info.value.index == 1
    with pytest.raises(nutarm.ModelError) as info:
        nutarm.Robot.from_poe([Z, Z], np.eye(4), names=["a", "a"])
    assert (info.value.first, info.value.index, info.value.name) == (0, 1, "a")
    with pytest.raises(nutarm.ModelError) as info:
        nutarm.nut_arm((0.5, -1.0, 0.5))
    assert (info.value.index, info.value.value) == (1, -1.0)
    home = np.eye(4)
    home[3] = [0, 0, 1, 1]
    with pytest.raises(nutarm.ModelError) as info:
        nutarm.Robot.from_poe([Z], home)
    assert info.value.value == [0.0, 0.0, 1.0, 1.0]


def test_a_joint_limit_error_names_the_joint_and_value(arm):
    lo, hi = arm.limits[2]
    q = np.zeros((3, 4))
    q[1, 2] = hi + 0.5
    with pytest.raises(nutarm.JointLimitError, match=r"^q\[1, 2\]") as info:
        arm.fk(q, limits="raise")
    e = info.value
    assert (e.index, e.joint, e.lower, e.upper) == (2, arm.joint_names[2], lo, hi)
    assert e.value == hi + 0.5


def test_an_unknown_word_names_the_option_and_the_word(arm):
    with pytest.raises(nutarm.NutarmError, match="frame='spatial'") as info:
        arm.jacobian(np.zeros(4), "spatial")
    assert (info.value.name, info.value.value) == ("frame", "spatial")
    assert '"space"' in info.value.expected
    with pytest.raises(nutarm.NutarmError) as info:
        arm.fk(np.zeros(4), limits="sometimes")
    assert (info.value.name, info.value.value) == ("limits", "sometimes")


def test_an_unknown_nut_lists_the_scene_nuts():
    s = nutarm.Scene()
    s.add_nut("m8", [1, 0, 1], [0, 0, 1])
    s.add_nut("m10", [1, 0.2, 1], [0, 0, 1])
    with pytest.raises(nutarm.NutarmError, match="no nut named 'm12'") as info:
        nutarm.nut_arm().check_task(s, "m12")
    assert (info.value.name, info.value.known) == ("m12", ["m8", "m10"])
