"""`Robot.posture_gap` (the task check's max-norm over joints, revolute joints modulo a
turn) against the same measure written out in numpy, and `Robot.has_closed_form` against
what `ik_closed_form` accepts."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, seed, settings
from hypothesis import strategies as st
from viewer_helpers import UR5, urdf_arm

import nutarm

ARM = nutarm.nut_arm()  # joints: revolute, revolute, prismatic, revolute
angle = st.floats(-20, 20, allow_nan=False)


def numpy_gap(kinds: list[str], a, b) -> float:
    d = np.asarray(a, float) - np.asarray(b, float)
    turned = np.array([k != "prismatic" for k in kinds])
    # The shortest signed angle: atan2 of (sin, cos), not the core's rem_euclid.
    d[turned] = np.arctan2(np.sin(d[turned]), np.cos(d[turned]))
    return float(np.max(np.abs(d)))


@seed(21)
@settings(max_examples=200, deadline=None)
@given(a=st.lists(angle, min_size=4, max_size=4), b=st.lists(angle, min_size=4, max_size=4))
def test_the_gap_is_the_largest_joint_move_modulo_a_turn(a, b):
    assert ARM.posture_gap(a, b) == pytest.approx(numpy_gap(ARM.joint_types, a, b), abs=1e-9)


def test_corner_cases():
    q = [0.1, 0.2, 0.3, 0.4]
    assert ARM.posture_gap(q, q) == 0.0
    # A whole turn on a revolute joint is no move; on the slide 2π metres are.
    turned = [0.1 + 2 * math.pi, 0.2, 0.3, 0.4 - 4 * math.pi]
    assert ARM.posture_gap(q, turned) == pytest.approx(0.0, abs=1e-12)
    assert ARM.posture_gap(q, [0.1, 0.2, 0.3 + 2 * math.pi, 0.4]) == pytest.approx(2 * math.pi)
    # Half a turn is as far as a revolute joint gets; the max-norm, not the 2-norm.
    assert ARM.posture_gap(q, [0.1 + math.pi, 0.2 - 1.0, 0.3, 0.4]) == pytest.approx(math.pi)
    assert ARM.posture_gap(q, [0.1 + 0.3, 0.2 + 0.4, 0.3, 0.4]) == pytest.approx(0.4)


def test_bad_postures_are_named():
    with pytest.raises(nutarm.ShapeError, match="b"):
        ARM.posture_gap([0, 0, 0, 0], [0, 0, 0])
    with pytest.raises(nutarm.NonFiniteError, match=r"a\[1\]"):
        ARM.posture_gap([0, math.nan, 0, 0], [0, 0, 0, 0])


def test_has_closed_form_is_what_ik_closed_form_accepts():
    assert ARM.has_closed_form
    ARM.ik_closed_form(ARM.home[:3, 3], pitch=0.0)
    ur5 = urdf_arm(UR5)
    assert not ur5.has_closed_form
    with pytest.raises(nutarm.NutarmError):
        ur5.ik_closed_form(ur5.home[:3, 3], pitch=0.0)
