"""Joint reaction wrenches and bearing loads against Pinocchio 4.1.0.

`robot.joint_wrenches` is, per joint, the wrench (m, f) the parent transmits to the child in
the child's frame at the joint: Pinocchio's `data.f[i]` after `pin.rnea`. A tool wrench F
(what the tool applies to its environment) is, for Pinocchio, the external force −F on the
last joint's body (`fext`, in that joint's frame). Tolerance 1e-9 relative:
|ours − Pinocchio|∞ ≤ 1e-9 · max(1, |Pinocchio|∞) over every joint of a sample.
Pinocchio's forces are (f, m); ours (m, f).
"""

import numpy as np
import pinocchio as pin
import pytest
from test_dynamics_pinocchio import load, relative_error, samples
from test_pinocchio import pin_chain, pin_q

import nutarm

TOL = 1e-9
ARMS = ["nut_arm", "ur5", "panda", "kinova", "tiago"]


def pin_wrenches(model, data, tip, pq, qd, qdd, tool_wrench=None, frame="body"):
    """data.f after rnea as (dof, 6) rows (m, f), with the tool wrench as fext."""
    fext = [pin.Force.Zero() for _ in range(model.njoints)]
    if tool_wrench is not None:
        m, f = tool_wrench[:3], tool_wrench[3:]
        joint = model.frames[tip].parentJoint
        assert joint == model.njoints - 1
        if frame == "body":
            on_tool = pin.Force(-f, -m)  # the environment's reaction, in the tool frame
            fext[joint] = model.frames[tip].placement.act(on_tool)
        else:  # space: base frame, moments about the base origin
            pin.forwardKinematics(model, data, pq)
            fext[joint] = data.oMi[joint].actInv(pin.Force(-f, -m))
    pin.rnea(model, data, pq, qd, qdd, fext)
    return np.array([np.r_[data.f[i].angular, data.f[i].linear] for i in range(1, model.njoints)])


@pytest.mark.parametrize("name", ARMS)
@pytest.mark.parametrize("frame", ["body", "space"])
def test_joint_wrenches_match_pinocchio_data_f(name, frame):
    robot, path, tip = load(name)
    model, tip_id = pin_chain(path, tip, robot.joint_names)
    data = model.createData()
    q, qd, qdd = samples(robot, seed=len(name) + 7)
    q, qd, qdd = q[:60], qd[:60], qdd[:60]
    rng = np.random.default_rng(3)
    wrench = rng.normal(scale=20.0, size=(len(q), 6))
    ours = robot.joint_wrenches(q, qd, qdd, wrench=wrench, frame=frame)
    assert ours.shape == (len(q), robot.dof, 6)
    bare = robot.joint_wrenches(q, qd, qdd)
    worst = 0.0
    for k in range(len(q)):
        pq = pin_q(model, q[k])
        ref = pin_wrenches(model, data, tip_id, pq, qd[k], qdd[k], wrench[k], frame)
        worst = max(worst, relative_error(ours[k], ref))
        ref_bare = pin_wrenches(model, data, tip_id, pq, qd[k], qdd[k])
        worst = max(worst, relative_error(bare[k], ref_bare))
    assert worst < TOL, worst
    # The tool wrench must have mattered, or the comparison proves nothing about it.
    assert np.abs(ours - bare).max() > 1.0


@pytest.mark.parametrize("name", ARMS)
def test_bearing_loads_split_the_wrench_about_each_axis(name):
    """Effort = inverse_dynamics exactly; the bearing's share from Pinocchio's wrench
    split along and across its joint's motion subspace S."""
    robot, path, tip = load(name)
    model, tip_id = pin_chain(path, tip, robot.joint_names)
    data = model.createData()
    q, qd, qdd = samples(robot, seed=11)
    q, qd, qdd = q[:40], qd[:40], qdd[:40]
    wrench = np.array([1.0, -2.0, 3.0, 40.0, -50.0, 60.0])
    loads = robot.bearing_loads(q, qd, qdd, wrench=wrench, frame="body")
    np.testing.assert_array_equal(
        loads[..., 0], robot.inverse_dynamics(q, qd, qdd, wrench=wrench, frame="body")
    )
    kinds = robot.joint_types
    worst = 0.0
    for k in range(len(q)):
        ref = pin_wrenches(model, data, tip_id, pin_q(model, q[k]), qd[k], qdd[k], wrench)
        expected = []
        for i, (m, f) in enumerate(zip(ref[:, :3], ref[:, 3:], strict=True)):
            s = data.joints[i + 1].S.ravel()
            along = s[3:] if kinds[i] == "revolute" else s[:3]
            a = along / np.linalg.norm(along)
            axial = f @ a
            radial = np.linalg.norm(f - axial * a)
            moment = (
                np.linalg.norm(m - (m @ a) * a) if kinds[i] == "revolute" else np.linalg.norm(m)
            )
            expected.append([data.tau[i], axial, radial, moment])
        worst = max(worst, relative_error(loads[k], np.array(expected)))
    assert worst < TOL, worst


def test_axial_component_of_the_wrench_is_the_effort():
    """On the nut arm every axis is a coordinate axis of its joint frame, so the wrench's
    component along it is the effort itself."""
    arm = nutarm.nut_arm()
    rng = np.random.default_rng(5)
    q = rng.uniform(*arm.limits.T, size=(50, 4))
    qd, qdd = rng.standard_normal((2, 50, 4))
    w = arm.joint_wrenches(q, qd, qdd, wrench=[0, 0, 0, 10, 0, -30], frame="world")
    tau = arm.inverse_dynamics(q, qd, qdd, wrench=[0, 0, 0, 10, 0, -30], frame="world")
    # q0 about +z (m_z), q1 about -y (-m_y), q2 along the boom (f_x), q3 about -y.
    axial = np.stack([w[:, 0, 2], -w[:, 1, 1], w[:, 2, 3], -w[:, 3, 1]], axis=1)
    np.testing.assert_array_equal(axial, tau)


def test_world_frame_rotates_each_joint_wrench_into_base_axes():
    arm = nutarm.nut_arm()
    q = np.array([0.4, 0.3, 0.5, -0.8])
    local = arm.joint_wrenches(q, np.zeros(4), np.zeros(4))
    world = arm.joint_wrenches(q, np.zeros(4), np.zeros(4), wrench_frame="world")
    frames = arm.fk_frames(q)
    for i in range(4):
        r = frames[i, :3, :3]
        np.testing.assert_allclose(world[i, :3], r @ local[i, :3], atol=1e-12)
        np.testing.assert_allclose(world[i, 3:], r @ local[i, 3:], atol=1e-12)
    # Standing still, the base joint carries the whole weight, straight down.
    weight = 9.81 * sum(b.inertia.mass for b in arm.inertias)
    np.testing.assert_allclose(world[0, 3:], [0, 0, weight], atol=1e-12)


def test_bad_input_is_named():
    arm = nutarm.nut_arm()
    with pytest.raises(nutarm.NutarmError, match="wrench_frame|frame='local'"):
        arm.joint_wrenches(np.zeros(4), np.zeros(4), np.zeros(4), wrench_frame="local")
    with pytest.raises(nutarm.ShapeError, match="wrench"):
        arm.bearing_loads(np.zeros(4), np.zeros(4), np.zeros(4), wrench=[1, 2, 3])
    with pytest.raises(nutarm.NonFiniteError, match=r"qdd\[2\]"):
        arm.joint_wrenches(np.zeros(4), np.zeros(4), [0, 0, np.nan, 0])
