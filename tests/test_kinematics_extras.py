"""Kinematics extras against independent computations: manipulability and the inverse
condition number against NumPy's SVD (1e-12 relative), `with_tool` against composing
the pose by hand, and `nutarm.lie` against Pinocchio's SE(3) helpers (1e-12)."""

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_pinocchio import ARMS, erd_robots

import nutarm
import nutarm.lie as lie

ARM = nutarm.nut_arm()
UR5 = nutarm.Robot.from_urdf(erd_robots() / ARMS["ur5"][0], tip="tool0")
PANDA = nutarm.Robot.from_urdf(erd_robots() / ARMS["panda"][0], tip="panda_hand_tcp")
ROBOTS = {"nut_arm": ARM, "ur5": UR5, "panda": PANDA}


def configs(robot, n, seed):
    lo, hi = robot.limits.T
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, robot.dof))


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_manipulability_is_the_product_of_singular_values(name):
    robot = ROBOTS[name]
    q = configs(robot, 50, 1)
    for frame in ("space", "body", "world"):
        j = robot.jacobian(q, frame)
        for rows, sl in (("all", slice(0, 6)), ("angular", slice(0, 3)), ("linear", slice(3, 6))):
            ref = np.prod(np.linalg.svd(j[:, sl, :], compute_uv=False), axis=-1)
            got = robot.manipulability(q, frame, rows)
            np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-15)
    # √det(J_v J_vᵀ) of the linear rows, as the report computes it for the nut arm.
    jv = robot.jacobian(q, "world")[:, 3:, :]
    if robot.dof >= 3:
        det = np.linalg.det(jv @ np.swapaxes(jv, -1, -2))
        np.testing.assert_allclose(robot.manipulability(q, rows="linear"), np.sqrt(det), rtol=1e-9)


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_inverse_condition_number_of_the_length_normalised_jacobian(name):
    robot = ROBOTS[name]
    q = configs(robot, 50, 2)
    length = 0.7
    j = robot.jacobian(q, "world").copy()
    j[:, 3:, :] /= length
    prismatic = np.array(robot.joint_types) == "prismatic"
    j[:, :, prismatic] *= length
    s = np.linalg.svd(j, compute_uv=False)
    ref = s[:, -1] / s[:, 0]
    np.testing.assert_allclose(robot.inverse_condition_number(q, length), ref, rtol=1e-11)
    assert ((ref >= 0) & (ref <= 1)).all()


def test_measures_vanish_at_a_singular_pose():
    # UR5 at q = 0: shoulder, elbow and wrist-1 axes parallel and coplanar → rank < 6.
    q = np.zeros(6)
    assert UR5.manipulability(q) < 1e-12
    assert UR5.inverse_condition_number(q, 0.5) < 1e-12
    with pytest.raises(nutarm.NutarmError, match="length = -1"):
        UR5.inverse_condition_number(q, -1.0)
    with pytest.raises(nutarm.NutarmError, match="rows='top'"):
        UR5.manipulability(q, rows="top")


def test_with_tool_moves_the_tool_frame():
    offset = lie.exp([0.1, -0.2, 0.3, 0.05, 0.0, 0.12])
    longer = ARM.with_tool(offset)
    q = configs(ARM, 20, 3)
    np.testing.assert_allclose(longer.fk(q), ARM.fk(q) @ offset, rtol=0, atol=1e-14)
    # The body Jacobian changes frame by the adjoint of the offset's inverse.
    ad = lie.adjoint(np.linalg.inv(offset))
    np.testing.assert_allclose(
        longer.jacobian(q, "body"), ad @ ARM.jacobian(q, "body"), rtol=0, atol=1e-13
    )
    np.testing.assert_array_equal(longer.jacobian(q, "space"), ARM.jacobian(q, "space"))
    with pytest.raises(nutarm.ModelError, match="not a rigid transform"):
        ARM.with_tool(np.diag([2.0, 1, 1, 1]))


def swap(x):
    return np.r_[x[3:], x[:3]]


@settings(max_examples=200)
@given(st.lists(st.floats(-4, 4), min_size=6, max_size=6))
def test_lie_against_pinocchio(xi):
    xi = np.array(xi)
    t = lie.exp(xi)
    ref = pin.exp6(pin.Motion(swap(xi))).homogeneous
    np.testing.assert_allclose(t, ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(lie.log(t), swap(pin.log6(pin.SE3(ref)).vector), atol=1e-10)
    np.testing.assert_allclose(lie.exp(lie.log(t)), t, rtol=0, atol=1e-12)
    r = t[:3, :3]
    np.testing.assert_allclose(lie.exp3(xi[:3]), pin.exp3(xi[:3]), rtol=0, atol=1e-12)
    np.testing.assert_allclose(lie.exp3(lie.log3(r)), r, rtol=0, atol=1e-12)
    # Pinocchio's action matrix acts on (v, ω); ours on (ω, v).
    p = np.r_[3:6, 0:3]
    action = pin.SE3(ref).action
    np.testing.assert_allclose(lie.adjoint(t), action[np.ix_(p, p)], rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        lie.rpy_to_rotation(xi[:3]), pin.rpy.rpyToMatrix(*xi[:3]), atol=1e-14
    )
    np.testing.assert_allclose(lie.rpy_to_rotation(lie.rotation_to_rpy(r)), r, atol=1e-12)
    quat = lie.rotation_to_quaternion(r)
    coeffs = pin.Quaternion(r).coeffs()
    coeffs = coeffs if coeffs[3] >= 0 else -coeffs
    np.testing.assert_allclose(quat, coeffs, rtol=0, atol=1e-12)
    np.testing.assert_allclose(lie.quaternion_to_rotation(3 * quat), r, rtol=0, atol=1e-12)


def test_lie_corner_cases_and_errors():
    # A half turn: the quaternion's scalar is 0, the logarithm has angle π.
    r = lie.rpy_to_rotation([np.pi, 0, 0])
    np.testing.assert_allclose(lie.rotation_to_quaternion(r), [1, 0, 0, 0], atol=1e-15)
    assert np.isclose(np.linalg.norm(lie.log3(r)), np.pi)
    np.testing.assert_array_equal(lie.exp(np.zeros(6)), np.eye(4))
    with pytest.raises(nutarm.ModelError, match="R is not a rigid transform"):
        lie.log3(np.ones((3, 3)))
    with pytest.raises(nutarm.NutarmError, match="quaternion's length = 0"):
        lie.quaternion_to_rotation([0, 0, 0, 0])
    with pytest.raises(nutarm.ShapeError, match=r"xi has shape \(5,\), it needs \(6,\)"):
        lie.exp(np.zeros(5))


@pytest.mark.parametrize("name", ["panda", "ur5"])
def test_link_poses_and_jacobians_match_pinocchio(name):
    from test_pinocchio import pin_chain, pin_q, swap

    relative, tip = ARMS[name]
    path = erd_robots() / relative
    robot = ROBOTS[name]
    model, _ = pin_chain(path, tip, robot.joint_names)
    data = model.createData()
    frames = {"space": pin.WORLD, "body": pin.LOCAL, "world": pin.LOCAL_WORLD_ALIGNED}
    links = [n for n in robot.link_names if model.existFrame(n)]
    assert len(links) >= robot.dof
    q = configs(robot, 10, 4)
    for link in links:
        fid = model.getFrameId(link)
        poses = robot.fk(q, link=link)
        jac = {f: robot.jacobian(q, f, link=link) for f in frames}
        for k in range(len(q)):
            pq = pin_q(model, q[k])
            pin.computeJointJacobians(model, data, pq)
            pin.updateFramePlacements(model, data)
            np.testing.assert_allclose(poses[k], data.oMf[fid].homogeneous, rtol=0, atol=1e-12)
            for f, ref in frames.items():
                j = swap(pin.getFrameJacobian(model, data, fid, ref))
                np.testing.assert_allclose(jac[f][k], j, rtol=0, atol=1e-12)


def test_the_tool_is_a_link_and_unknown_links_are_named():
    q = configs(ARM, 5, 6)
    assert ARM.link_names == ["link0", "link1", "link2", "link3", "link4", "tool"]
    np.testing.assert_array_equal(ARM.fk(q, link="tool"), ARM.fk(q))
    np.testing.assert_array_equal(ARM.jacobian(q, "body", link="tool"), ARM.jacobian(q, "body"))
    # The elbow's link (moved by joint 3) does not move with joint 3's successors: none.
    j = ARM.jacobian(q, "space", link="link3")
    np.testing.assert_array_equal(j[..., 3], 0.0)
    np.testing.assert_array_equal(j[..., :3], ARM.jacobian(q, "space")[..., :3])
    shifted = ARM.with_tool(lie.exp([0, 0, 0, 0.1, 0, 0]))
    np.testing.assert_array_equal(shifted.fk(q, link="tool"), shifted.fk(q))
    with pytest.raises(nutarm.NutarmError, match="no link 'forearm'; its links are: link0, "):
        ARM.fk(q, link="forearm")
    np.testing.assert_allclose(
        UR5.fk(q[:, :1].repeat(6, axis=1), link="tool0"), UR5.fk(q[:, :1].repeat(6, axis=1))
    )
