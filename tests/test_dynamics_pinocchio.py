"""Dynamics against Pinocchio 4.1.0: `rnea`, `crba`, `nonLinearEffects`,
`computeCoriolisMatrix` and `aba` on the nut arm's URDF and on UR5, Panda, Kinova, Tiago
(prismatic torso) and Z1 from example-robot-data, at random (q, q̇, q̈) within the joint
limits (q̇, q̈ standard normal), to 1e-9 relative: |ours − Pinocchio|∞ ≤ 1e-9 ·
max(1, |Pinocchio|∞). 200 samples per arm in CI; NUTARM_DYNAMICS_SAMPLES=1000 for the
issue's count. Then the URDF round trip: every inertial and limit value read back the
same by nutarm and by Pinocchio.

Pinocchio's twists are (v, ω) but joint-space quantities (τ, M, C, q̈) need no reordering.
Its `crba` fills the upper triangle only.
"""

import os

import numpy as np
import pinocchio as pin
import pytest
from test_pinocchio import ARMS, MODELS, erd_robots, pin_chain, pin_q, robot_tip

import nutarm

TOL = 1e-9
N = int(os.environ.get("NUTARM_DYNAMICS_SAMPLES", "200"))
DYNAMICS_ARMS = ["nut_arm", "ur5", "panda", "kinova", "tiago", "z1"]


def load(name: str):
    """(nutarm robot, URDF path, tip link) of an arm."""
    if name == "nut_arm":
        path = MODELS / "nut_arm.urdf"
        return nutarm.nut_arm(), path, "tool"
    relative, tip = ARMS[name]
    path = erd_robots() / relative
    return nutarm.Robot.from_urdf(path, tip=tip), path, tip or robot_tip(path)


def samples(robot: nutarm.Robot, seed: int):
    rng = np.random.default_rng(seed)
    lo, hi = robot.limits.T
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    q = rng.uniform(lo, hi, size=(N, robot.dof))
    return q, rng.standard_normal((N, robot.dof)), rng.standard_normal((N, robot.dof))


def relative_error(ours: np.ndarray, ref: np.ndarray) -> float:
    return float(np.abs(ours - ref).max() / max(1.0, np.abs(ref).max()))


@pytest.mark.parametrize("name", DYNAMICS_ARMS)
def test_dynamics_match_pinocchio(name):
    robot, path, tip = load(name)
    model, _ = pin_chain(path, tip, robot.joint_names)
    data = model.createData()
    q, qd, qdd = samples(robot, seed=len(name))
    # Ours in one batch each (the batched path), Pinocchio one configuration at a time.
    tau = robot.inverse_dynamics(q, qd, qdd)
    mass = robot.mass_matrix(q)
    nle = robot.nonlinear_effects(q, qd)
    cor = robot.coriolis_matrix(q, qd)
    worst = dict.fromkeys(["rnea", "crba", "nle", "coriolis", "aba"], 0.0)
    acc = np.empty_like(q)
    for k in range(N):
        pq = pin_q(model, q[k])
        ref_tau = pin.rnea(model, data, pq, qd[k], qdd[k])
        worst["rnea"] = max(worst["rnea"], relative_error(tau[k], ref_tau))
        m = pin.crba(model, data, pq)
        m = np.triu(m) + np.triu(m, 1).T
        worst["crba"] = max(worst["crba"], relative_error(mass[k], m))
        ref_nle = pin.nonLinearEffects(model, data, pq, qd[k])
        worst["nle"] = max(worst["nle"], relative_error(nle[k], ref_nle))
        ref_c = pin.computeCoriolisMatrix(model, data, pq, qd[k])
        worst["coriolis"] = max(worst["coriolis"], relative_error(cor[k], ref_c))
        acc[k] = pin.aba(model, data, pq, qd[k], ref_tau)
    ours_acc = robot.forward_dynamics(q, qd, robot.inverse_dynamics(q, qd, qdd))
    worst["aba"] = max(relative_error(a, b) for a, b in zip(ours_acc, acc, strict=True))
    assert max(worst.values()) < TOL, worst
    # A comparison of zeros would prove nothing: the arms must have inertia and weight.
    assert np.abs(mass).max() > 1e-3 and np.abs(nle).max() > 1e-3


@pytest.mark.parametrize("name", ["ur5", "panda", "tiago"])
def test_urdf_round_trip_keeps_inertials_and_limits(name, tmp_path):
    robot, path, tip = load(name)
    written = tmp_path / f"{name}.urdf"
    written.write_text(robot.to_urdf(name))
    back = nutarm.Robot.from_urdf(written)
    np.testing.assert_array_equal(back.effort_limits, robot.effort_limits)
    np.testing.assert_array_equal(back.velocity_limits, robot.velocity_limits)
    assert np.isfinite(robot.effort_limits).all() and (robot.effort_limits > 0).all()
    q, qd, qdd = samples(robot, seed=5)
    q, qd, qdd = q[:20], qd[:20], qdd[:20]
    np.testing.assert_allclose(back.mass_matrix(q), robot.mass_matrix(q), rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        back.inverse_dynamics(q, qd, qdd), robot.inverse_dynamics(q, qd, qdd), rtol=0, atol=1e-11
    )
    # Pinocchio reads the written file's inertias and limits as it reads the original's.
    original, _ = pin_chain(path, tip, robot.joint_names)
    again = pin.buildModelFromUrdf(str(written))
    for i in range(1, original.njoints):
        a, b = original.inertias[i], again.inertias[i]
        assert abs(a.mass - b.mass) < 1e-12
        np.testing.assert_allclose(a.lever, b.lever, rtol=0, atol=1e-12)
        np.testing.assert_allclose(a.inertia, b.inertia, rtol=0, atol=1e-12)
    for limits in ("effortLimit", "velocityLimit"):
        ref = getattr(original, limits)
        np.testing.assert_array_equal(getattr(again, limits), ref)
        assert len(ref) == robot.dof


def test_nut_arm_urdf_round_trip_in_pinocchio_keeps_its_limits(tmp_path):
    arm = nutarm.nut_arm(efforts=[20, 30, 100, 5], velocities=[1, 2, 0.5, 3])
    path = tmp_path / "arm.urdf"
    path.write_text(arm.to_urdf("arm"))
    model = pin.buildModelFromUrdf(str(path))
    np.testing.assert_array_equal(model.effortLimit, [20, 30, 100, 5])
    np.testing.assert_array_equal(model.velocityLimit, [1, 2, 0.5, 3])
    back = nutarm.Robot.from_urdf(path)
    np.testing.assert_array_equal(back.effort_limits, arm.effort_limits)
    np.testing.assert_array_equal(back.velocity_limits, arm.velocity_limits)
    # URDF has no acceleration limit.
    assert np.isinf(back.acceleration_limits).all()
