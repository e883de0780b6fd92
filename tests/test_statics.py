"""Statics through the Python face: virtual work, potential-energy gradients, hand values."""

import numpy as np
import pytest

import nutarm


def test_gravity_is_gradient_of_potential(arm, random_q):
    h = 1e-6
    steps = np.eye(4) * h
    v_plus = arm.potential_energy(random_q[:, None, :] + steps, limits="ignore")
    v_minus = arm.potential_energy(random_q[:, None, :] - steps, limits="ignore")
    grad = (v_plus - v_minus) / (2 * h)
    assert np.abs(arm.gravity_torques(random_q) - grad).max() < 1e-7


def test_potential_energy_by_hand(arm, random_q):
    """V = g Σ m z with z from the closed form of each mass's height."""
    q0, q1, q2, q3 = random_q.T
    z_shoulder = 0.5
    z_elbow = 0.5 + (1.1 + q2) * np.sin(q1)
    z_tool = z_elbow + 0.5 * np.sin(q1 + q3)
    expected = 9.81 * (0.05 * z_shoulder + 0.10 * z_elbow + 0.05 * z_tool)
    assert np.abs(arm.potential_energy(random_q) - expected).max() < 1e-13


@pytest.mark.parametrize("frame", ["space", "body", "world"])
def test_virtual_work(arm, random_q, frame):
    rng = np.random.default_rng(7)
    wrench = rng.normal(size=(len(random_q), 6))
    qdot = rng.normal(size=(len(random_q), 4))
    tau = arm.joint_torques(random_q, wrench, frame)
    twist = np.einsum("nij,nj->ni", arm.jacobian(random_q, frame), qdot)
    motor = np.einsum("ni,ni->n", tau, qdot)
    tool = np.einsum("ni,ni->n", wrench, twist)
    assert np.abs(motor - tool).max() < 1e-10


def test_one_wrench_broadcasts(arm, random_q):
    w = np.array([0.1, -0.2, 0.3, 1.0, 2.0, -3.0])
    many = arm.joint_torques(random_q[:50], w, "world")
    each = np.array([arm.joint_torques(q, w, "world") for q in random_q[:50]])
    assert np.array_equal(many, each)


def test_seed_statics_by_hand(arm):
    """q = (0, 45°, 1, −45°), c = cos 45°: shoulder τ1 = g (0.10·2.1c + 0.05(2.1c + 0.5))
    (weights' moment arms about the shoulder are their x); slider τ2 = g·0.15·sin 45°;
    elbow τ3 = g·0.05·0.5; base τ0 = 0 (vertical forces, vertical axis)."""
    q = [0, np.pi / 4, 1, -np.pi / 4]
    g, c = 9.81, np.cos(np.pi / 4)
    expected = [0, g * (0.10 * 2.1 * c + 0.05 * (2.1 * c + 0.5)), g * 0.15 * c, g * 0.025]
    assert np.abs(arm.gravity_torques(q) - expected).max() < 1e-14
    # On the Moon the torques scale with g; sideways gravity loads the base yaw.
    assert np.abs(arm.gravity_torques(q, 1.62) - np.array(expected) * 1.62 / 9.81).max() < 1e-14
    sideways = arm.gravity_torques(q, [0, -9.81, 0])
    assert abs(sideways[0] - 9.81 * (0.10 * 2.1 * c + 0.05 * (2.1 * c + 0.5))) < 1e-13


def test_helical_joint_statics():
    """A nut on a thread of pitch h: a pure axial force f on the nut needs τ = h·f·(−1)
    of turning effort to hold (τ = Jᵀ F with J = (ω, hω) along the axis)."""
    h = 0.001
    robot = nutarm.Robot.from_poe([[0, 0, 1, 0, 0, h]], np.eye(4))
    tau = robot.joint_torques([0.3], [0, 0, 0, 0, 0, -50.0], "space")
    assert abs(tau[0] - (-50.0 * h)) < 1e-15
    tau = robot.joint_torques([0.3], [0, 0, 2.0, 0, 0, 0], "space")
    assert abs(tau[0] - 2.0) < 1e-15
