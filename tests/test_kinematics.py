"""FK and Jacobians through the Python face, against NumPy references."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import array_shapes

import nutarm
from conftest import adjoint, closed_form_pose, poe
from nutarm.builtin import dh_table, nut_arm_dh

# Tolerances: poses are sums of a few products of numbers below 3, so PoE, DH and the
# closed form agree to a few ulps; 1e-12 m leaves room and still catches any real slip.
POSE_TOL = 1e-12
FD_STEP, FD_TOL = 1e-6, 1e-7


def test_poe_dh_closed_form_agree(arm, random_q):
    by_poe = arm.fk(random_q)
    by_dh = nut_arm_dh().fk(random_q)
    by_hand = closed_form_pose(random_q)
    assert by_poe.shape == (len(random_q), 4, 4)
    assert np.abs(by_poe - by_dh).max() < POSE_TOL
    assert np.abs(by_poe - by_hand).max() < POSE_TOL


def test_model_equals_literal_poe_of_its_screws(arm, random_q):
    screws, home = arm.screws("space"), arm.home
    expected = np.array([poe(screws, home, q) for q in random_q[:500]])
    assert np.abs(arm.fk(random_q[:500]) - expected).max() < POSE_TOL


def test_seed_poe_table_has_a_sign_error(arm):
    """The seed prints v3 = (L0, 0, L1) for the elbow; −ω × r with r = (L1, 0, L0)
    and ω = (0, −1, 0) is (L0, 0, −L1). With the printed sign the elbow's axis passes
    through (−L1, 0, L0), behind the base, and FK disagrees with the arm."""
    l0, l1, _ = 0.5, 1.1, 0.5
    printed = arm.screws().copy()
    printed[3] = [0, -1, 0, l0, 0, l1]
    omega, r = np.array([0, -1, 0.0]), np.array([l1, 0, l0])
    assert np.allclose(arm.screws()[3, 3:], -np.cross(omega, r))
    q = np.array([0.2, 0.3, 0.4, 0.5])
    wrong = poe(printed, arm.home, q)
    assert np.abs(wrong[:3, 3] - arm.fk(q)[:3, 3]).max() > 0.1


def test_seed_dh_table_as_printed_points_the_boom_down():
    as_printed = nut_arm_dh(as_printed=True)
    tool = as_printed.fk(np.zeros(4))[:3, 3]
    # Without θ1's +90° offset the slider's axis is −z and the last row's a = L3 is too:
    # the tool hangs straight below the shoulder at z = L0 − L1 − L3.
    assert np.abs(tool - [0, 0, 0.5 - 1.1 - 0.5]).max() < 1e-12
    assert dh_table()[1]["theta"] == 90.0 and dh_table(as_printed=True)[1]["theta"] == 0.0


def central_difference_jacobian(robot, q):
    """Space Jacobian columns from log(T(q + h e_i) T(q − h e_i)⁻¹) / 2h.

    Moving joint i alone gives T(q + h eᵢ) = exp([Sᵢ] h) T(q) exactly, so the quotient
    is exp([Sᵢ] 2h). Its log to third order in θ = 2h‖ω‖: ω from the skew part, and
    v = p − ½ ω × p + (1/12) ω × (ω × p) (the series of V⁻¹).
    """
    n = robot.dof
    steps = np.eye(n) * FD_STEP
    plus = robot.fk(q[:, None, :] + steps, limits="ignore")
    minus = robot.fk(q[:, None, :] - steps, limits="ignore")
    d = plus @ np.linalg.inv(minus)  # (N, n, 4, 4), each ≈ exp([S_i] 2h)
    w = 0.5 * np.stack(
        [d[..., 2, 1] - d[..., 1, 2], d[..., 0, 2] - d[..., 2, 0], d[..., 1, 0] - d[..., 0, 1]],
        -1,
    )
    p = d[..., :3, 3]
    v = p - 0.5 * np.cross(w, p) + np.cross(w, np.cross(w, p)) / 12
    return np.moveaxis(np.concatenate([w, v], -1) / (2 * FD_STEP), -1, -2)


def test_space_jacobian_is_derivative_of_fk(arm, random_q):
    q = random_q[:, :]
    fd = central_difference_jacobian(arm, q)
    assert np.abs(arm.jacobian(q, "space") - fd).max() < FD_TOL


def test_body_and_world_frames(arm, random_q):
    q = random_q[:2000]
    t = arm.fk(q)
    js, jb, jw = (arm.jacobian(q, f) for f in ("space", "body", "world"))
    for k in range(0, len(q), 97):
        assert np.abs(jb[k] - adjoint(np.linalg.inv(t[k])) @ js[k]).max() < 1e-12
    # world: ω as in space, v = velocity of the tool origin = d p / d q.
    steps = np.eye(4) * FD_STEP
    dp = (
        arm.fk(q[:, None, :] + steps, limits="ignore")[..., :3, 3]
        - arm.fk(q[:, None, :] - steps, limits="ignore")[..., :3, 3]
    ) / (2 * FD_STEP)
    assert np.abs(jw[:, 3:, :] - np.moveaxis(dp, -1, -2)).max() < FD_TOL
    assert np.array_equal(jw[:, :3], js[:, :3])


def test_fk_frames_end_with_the_tool(arm, random_q):
    frames = arm.fk_frames(random_q[:100])
    assert frames.shape == (100, 5, 4, 4)
    assert np.abs(frames[:, -1] - arm.fk(random_q[:100])).max() == 0
    # The elbow frame (after the slider) sits (L1 + q2) along the boom from the shoulder
    # in the corrected PoE model; its origin is where joint 3's axis passes.
    elbow_axis_point = frames[:, 2, :3, :3] @ arm.masses[1].com + frames[:, 2, :3, 3]
    q0, q1, q2 = random_q[:100, 0], random_q[:100, 1], random_q[:100, 2]
    boom = np.stack([np.cos(q0) * np.cos(q1), np.sin(q0) * np.cos(q1), np.sin(q1)], -1)
    expected = np.array([0, 0, 0.5]) + (1.1 + q2)[:, None] * boom
    assert np.abs(elbow_axis_point - expected).max() < 1e-12


@given(shape=array_shapes(min_dims=0, max_dims=3, max_side=4))
def test_broadcasting_over_leading_axes(arm, shape):
    rng = np.random.default_rng(sum(shape) + len(shape))
    lo, hi = arm.limits.T
    q = rng.uniform(lo, hi, size=shape + (4,))
    assert arm.fk(q).shape == shape + (4, 4)
    assert arm.fk_frames(q).shape == shape + (5, 4, 4)
    assert arm.jacobian(q).shape == shape + (6, 4)
    assert arm.gravity_torques(q).shape == shape + (4,)
    assert arm.potential_energy(q).shape == shape
    flat = q.reshape(-1, 4)
    one_by_one = np.array([arm.fk(x) for x in flat]).reshape(shape + (4, 4))
    assert np.array_equal(arm.fk(q), one_by_one)


def test_large_batches_match_single_calls(arm, random_q):
    """Batches past the parallel threshold (rayon, GIL released) give bit-identical results."""
    batch = arm.jacobian(random_q, "body")
    for k in (0, 255, 256, 4097, len(random_q) - 1):
        assert np.array_equal(batch[k], arm.jacobian(random_q[k], "body"))


@pytest.mark.parametrize("lengths", [(5.0, 11.0, 5.0), (0.0, 0.3, 0.0), (0.2, 2.0, 0.05)])
def test_other_lengths(lengths, random_q):
    robot = nutarm.nut_arm(lengths)
    q = random_q[:1000]
    assert np.abs(robot.fk(q) - closed_form_pose(q, lengths)).max() < 1e-11 * max(lengths)
    assert np.abs(nut_arm_dh(lengths).fk(q) - robot.fk(q)).max() < 1e-11 * max(lengths)


def test_hand_derived_seed_configurations(arm):
    """q = (0, 90°, 1, ±90°): the boom points straight up, the elbow is at
    (0, 0, L0 + L1 + 1) = (0, 0, 2.6), and the forearm points along ∓x... with
    q3 = +90° its pitch is 180° (tool at (−0.5, 0, 2.6), x axis along −x, rotation
    diag(−1, 1, −1)); with q3 = −90° it is level (tool at (0.5, 0, 2.6), identity)."""
    up_back = arm.fk(np.radians([0, 90, 0, 90]) + [0, 0, 1, 0])
    expected = np.diag([-1.0, 1, -1, 1])
    expected[:3, 3] = [-0.5, 0, 2.6]
    assert np.abs(up_back - expected).max() < 1e-15
    up_front = arm.fk(np.radians([0, 90, 0, -90]) + [0, 0, 1, 0])
    expected = np.eye(4)
    expected[:3, 3] = [0.5, 0, 2.6]
    assert np.abs(up_front - expected).max() < 1e-15
    # Statics case q = (0, 45°, 1, −45°): elbow at 0.5 + 2.1 (cos 45°, 0, sin 45°).
    c = np.cos(np.pi / 4)
    pose = arm.fk([0, np.pi / 4, 1, -np.pi / 4])
    assert np.abs(pose[:3, 3] - [2.1 * c + 0.5, 0, 0.5 + 2.1 * c]).max() < 1e-15


def test_standard_dh_planar_two_link():
    """Standard DH of a planar RR arm: x = a1 cos q1 + a2 cos(q1 + q2), y likewise."""
    a1, a2 = 0.7, 0.4
    robot = nutarm.Robot.from_dh(
        [(a1, 0, 0, 0), (a2, 0, 0, 0)], convention="standard", joint_types="RR"
    )
    modified = nutarm.Robot.from_dh(
        [(0, 0, 0, 0), (a1, 0, 0, 0), (a2, 0, 0, 0)], convention="modified", joint_types="RRF"
    )
    q = np.random.default_rng(3).uniform(-3, 3, (1000, 2))
    x = a1 * np.cos(q[:, 0]) + a2 * np.cos(q.sum(1))
    y = a1 * np.sin(q[:, 0]) + a2 * np.sin(q.sum(1))
    for r in (robot, modified):
        p = r.fk(q)[:, :3, 3]
        assert np.abs(p - np.stack([x, y, np.zeros_like(x)], -1)).max() < 1e-14


def test_standard_dh_against_textbook_matrix():
    """One standard row against the printed matrix of Spong et al. (eq. 3.10)."""
    a, alpha, d, theta = 0.3, 0.7, 0.2, 0.0
    q = 1.1
    robot = nutarm.Robot.from_dh([(a, alpha, d, theta)], convention="standard", joint_types="R")
    ct, st_, ca, sa = np.cos(q), np.sin(q), np.cos(alpha), np.sin(alpha)
    expected = np.array(
        [
            [ct, -st_ * ca, st_ * sa, a * ct],
            [st_, ct * ca, -ct * sa, a * st_],
            [0, sa, ca, d],
            [0, 0, 0, 1],
        ]
    )
    assert np.abs(robot.fk([q]) - expected).max() < 1e-15


@given(
    st.lists(
        st.tuples(
            st.sampled_from(["R", "P", "H"]),
            st.lists(st.floats(-1, 1), min_size=3, max_size=3),
            st.lists(st.floats(-1, 1), min_size=3, max_size=3),
        ),
        min_size=1,
        max_size=6,
    )
)
def test_from_poe_random_chains(spec):
    """Any valid screw list: FK is the literal PoE product; the model's screws come back."""
    screws = []
    for kind, w, r in spec:
        w = np.array(w)
        if np.linalg.norm(w) < 0.1:
            w = np.array([0.0, 0.0, 1.0])
        w /= np.linalg.norm(w)
        if kind == "P":
            screws.append(np.concatenate([[0, 0, 0], w]))
        else:
            pitch = 0.05 if kind == "H" else 0.0
            screws.append(np.concatenate([w, -np.cross(w, r) + pitch * w]))
    screws = np.array(screws)
    home = np.eye(4)
    home[:3, 3] = [0.3, -0.1, 0.8]
    robot = nutarm.Robot.from_poe(screws, home)
    assert np.abs(robot.screws("space") - screws).max() < 1e-12
    assert np.abs(robot.screws("body") - (adjoint(np.linalg.inv(home)) @ screws.T).T).max() < 1e-12
    q = np.random.default_rng(len(spec)).uniform(-2, 2, (20, len(spec)))
    expected = np.array([poe(screws, home, qi) for qi in q])
    assert np.abs(robot.fk(q) - expected).max() < 1e-11
    kinds = {"R": "revolute", "P": "prismatic", "H": "helical"}
    assert robot.joint_types == [kinds[k] for k, _, _ in spec]
