"""Bad input raises a typed NutarmError (a ValueError) or TypeError naming the problem."""

import warnings

import numpy as np
import pytest

import nutarm


def test_errors_are_value_errors():
    for cls in (
        nutarm.ShapeError,
        nutarm.NonFiniteError,
        nutarm.JointLimitError,
        nutarm.ModelError,
        nutarm.ConventionError,
    ):
        assert issubclass(cls, nutarm.NutarmError) and issubclass(cls, ValueError)
    assert issubclass(nutarm.ConventionError, nutarm.ModelError)
    assert issubclass(nutarm.JointLimitWarning, UserWarning)


def test_wrong_shapes(arm):
    with pytest.raises(nutarm.ShapeError, match=r"^q has 3 values, the arm has 4 joints$"):
        arm.fk([0, 0, 0])
    with pytest.raises(nutarm.ShapeError, match=r"q has shape \(10, 3\): its last axis has 3"):
        arm.jacobian(np.zeros((10, 3)))
    with pytest.raises(nutarm.ShapeError, match="q is a single number"):
        arm.fk(1.0)
    with pytest.raises(nutarm.ShapeError, match="wrench has 5 values"):
        arm.joint_torques(np.zeros(4), np.zeros(5))
    with pytest.raises(nutarm.ShapeError, match=r"wrench has shape \(3, 6\) but q has shape"):
        arm.joint_torques(np.zeros((2, 4)), np.zeros((3, 6)))
    with pytest.raises(nutarm.ShapeError, match="g has shape"):
        arm.gravity_torques(np.zeros(4), [0, 1])


def test_non_finite(arm):
    with pytest.raises(nutarm.NonFiniteError, match=r"^q\[1\] = NaN"):
        arm.fk([0, np.nan, 0, 0])
    q = np.zeros((3, 2, 4))
    q[2, 1, 3] = np.inf
    with pytest.raises(nutarm.NonFiniteError, match=r"^q\[2, 1, 3\] = inf"):
        arm.fk(q)
    with pytest.raises(nutarm.NonFiniteError, match=r"wrench\[4\]"):
        arm.joint_torques(np.zeros(4), [0, 0, 0, 0, np.nan, 0])
    with pytest.raises(nutarm.NonFiniteError, match=r"g\[2\]"):
        arm.gravity_torques(np.zeros(4), np.nan)


def test_limit_policies(arm):
    q = [0, 0, 1.5, 0]
    with pytest.warns(
        nutarm.JointLimitWarning, match=r"q\[2\] = 1.5 is outside the limits \[0, 1\]"
    ):
        arm.fk(q)
    with pytest.raises(nutarm.JointLimitError, match="joint 'boom_extension'"):
        arm.fk(q, limits="raise")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        arm.fk(q, limits="ignore")
        arm.fk(np.radians([180, 90, 0, 179]) + [0, 0, 1, 0], limits="raise")  # limits inclusive
    batch = np.zeros((5, 4))
    batch[3, 1] = -1.6
    with pytest.raises(nutarm.JointLimitError, match=r"q\[3, 1\] = -1.6.*\(1 of 5 configurations"):
        arm.gravity_torques(batch, limits="raise")
    with pytest.raises(nutarm.NutarmError, match="limits='sometimes'"):
        arm.fk(np.zeros(4), limits="sometimes")


def test_array_likes_work(arm):
    q = np.array([0.1, 0.2, 0.3, 0.4])
    expected = arm.fk(q)
    assert np.array_equal(arm.fk(list(q)), expected)
    assert np.array_equal(arm.fk(tuple(q)), expected)
    assert np.array_equal(arm.fk(q.astype(np.float32)), arm.fk(q.astype(np.float32).astype(float)))
    assert np.array_equal(arm.fk([0, 0, 1, 0]), arm.fk([0.0, 0.0, 1.0, 0.0]))  # ints
    strided = np.zeros((4, 8))
    strided[:, ::2] = q
    assert np.array_equal(arm.fk(strided[:, ::2]), np.broadcast_to(expected, (4, 4, 4)))
    fortran = np.asfortranarray(np.tile(q, (3, 1)))
    assert np.array_equal(arm.jacobian(fortran), arm.jacobian(np.ascontiguousarray(fortran)))
    assert np.array_equal(arm.fk([[0.1, 0.2, 0.3, 0.4]])[0], expected)


@pytest.mark.parametrize("bad", ["abcd", [1, "x", 3, 4], [[1, 2], [3]], {"a": 1}, [1 + 2j] * 4])
def test_non_numbers_are_type_errors(arm, bad):
    with pytest.raises(TypeError, match="q must be an array of real numbers"):
        arm.fk(bad)


def test_bad_poe():
    with pytest.raises(nutarm.ModelError, match=r"screws\[0\] has zero length"):
        nutarm.Robot.from_poe([[0, 0, 0, 0, 0, 0]], np.eye(4))
    with pytest.raises(nutarm.ModelError, match="‖ω‖ = 2"):
        nutarm.Robot.from_poe([[0, 0, 2, 0, 0, 0]], np.eye(4))
    with pytest.raises(nutarm.ShapeError, match="a screw has 6 values"):
        nutarm.Robot.from_poe([[0, 0, 1, 0, 0]], np.eye(4))
    sheared = np.eye(4)
    sheared[0, 1] = 0.2
    with pytest.raises(nutarm.ModelError, match="home pose M is not a rigid transform"):
        nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0]], sheared)
    bottom = np.eye(4)
    bottom[3, 0] = 1
    with pytest.raises(nutarm.ModelError, match="bottom row"):
        nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0]], bottom)
    with pytest.raises(nutarm.ShapeError, match="names has 2 values, the arm has 1 joints"):
        nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0]], np.eye(4), names=["a", "b"])
    with pytest.raises(nutarm.ModelError, match="lower limit must not exceed"):
        nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0]], np.eye(4), limits=[[1, -1]])
    with pytest.raises(nutarm.ModelError, match="link 3"):
        nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0]], np.eye(4), masses=[(3, 1.0, (0, 0, 0))])


def test_bad_dh():
    with pytest.raises(nutarm.ConventionError, match="unknown DH convention 'craig'"):
        nutarm.Robot.from_dh([(0, 0, 0, 0)], convention="craig", joint_types="R")
    with pytest.raises(TypeError, match="convention"):
        nutarm.Robot.from_dh([(0, 0, 0, 0)], joint_types="R")  # the convention is required
    with pytest.raises(
        nutarm.ShapeError, match="joint_types has 2 values, the DH table has 1 rows"
    ):
        nutarm.Robot.from_dh([(0, 0, 0, 0)], convention="standard", joint_types="RR")
    with pytest.raises(nutarm.NutarmError, match="joint_types='X'"):
        nutarm.Robot.from_dh([(0, 0, 0, 0)], convention="standard", joint_types="X")
    with pytest.raises(nutarm.ModelError, match="give a joint's offset once"):
        nutarm.Robot.from_dh(
            [(0, 0, 0, 0.5)], convention="standard", joint_types="R", offsets=[0.1]
        )
    with pytest.raises(nutarm.ModelError, match="DH row 0 has no 'alpha' column"):
        nutarm.Robot.from_dh([{"a": 0, "d": 0, "theta": 0}], convention="standard", joint_types="R")


def test_offsets_are_the_same_as_row_values():
    rows = [(0.3, 0.2, 0.1, 0.0), (0.2, 0.0, 0.0, 0.0)]
    by_offsets = nutarm.Robot.from_dh(
        rows, convention="modified", joint_types="RP", offsets=[30, 0.25], degrees=True
    )
    in_rows = nutarm.Robot.from_dh(
        [(0.3, 0.2, 0.1, 30.0), (0.2, 0.0, 0.25, 0.0)],
        convention="modified",
        joint_types="RP",
        degrees=True,
    )
    q = [0.4, 0.1]
    assert np.array_equal(by_offsets.fk(q), in_rows.fk(q))


def test_bad_nut_arm_and_frames(arm):
    with pytest.raises(nutarm.ModelError, match=r"lengths\[1\] = -1"):
        nutarm.nut_arm((0.5, -1.0, 0.5))
    with pytest.raises(nutarm.NutarmError, match="frame='spatial'"):
        arm.jacobian(np.zeros(4), "spatial")
    with pytest.raises(nutarm.NutarmError, match="frame='tool': give"):
        arm.screws("tool")
