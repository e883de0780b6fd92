"""The engine's properties, one configuration at a time, driven by hypothesis: 10,000
seeded examples within the limits each (the batched tests check the same on arrays)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import adjoint, closed_form_pose
from nutarm.builtin import nut_arm_dh

DEG = np.pi / 180
in_limits = st.tuples(
    st.floats(-180 * DEG, 180 * DEG),
    st.floats(-89 * DEG, 90 * DEG),
    st.floats(0.0, 1.0),
    st.floats(-179 * DEG, 179 * DEG),
).map(np.array)
wrenches = st.lists(st.floats(-100, 100), min_size=6, max_size=6).map(np.array)
DH = nut_arm_dh()


@settings(max_examples=10_000)
@given(q=in_limits)
def test_poe_equals_dh_equals_closed_form(arm, q):
    pose = arm.fk(q)
    assert np.abs(pose - DH.fk(q)).max() < 1e-12
    assert np.abs(pose - closed_form_pose(q)).max() < 1e-12


@settings(max_examples=10_000)
@given(q=in_limits, wrench=wrenches, qdot=st.lists(st.floats(-2, 2), min_size=4, max_size=4))
def test_adjoint_and_virtual_work(arm, q, wrench, qdot):
    js, jb = arm.jacobian(q, "space"), arm.jacobian(q, "body")
    assert np.abs(jb - adjoint(np.linalg.inv(arm.fk(q))) @ js).max() < 1e-12
    tau = arm.joint_torques(q, wrench, "body")
    assert abs(tau @ qdot - wrench @ (jb @ qdot)) < 1e-9 * (1 + np.abs(wrench).sum())
