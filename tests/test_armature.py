"""Armature (reflected rotor inertia J_rotor·N²) against Pinocchio 4.1.0's `model.armature`:
`inverse_dynamics`, `mass_matrix` and `forward_dynamics` at random (q, q̇, q̈) within the
limits, to 1e-9 relative (|ours − Pinocchio|∞ ≤ 1e-9 · max(1, |Pinocchio|∞)); then the doors
in: the model file's `armature` key, the URDF's `<dynamics armature>` and `with_armature`.
"""

import numpy as np
import pinocchio as pin
import pytest
from test_dynamics_pinocchio import load, relative_error, samples
from test_pinocchio import pin_chain, pin_q

import nutarm

TOL = 1e-9


@pytest.mark.parametrize("name", ["nut_arm", "ur5", "panda", "kinova", "tiago"])
def test_armature_matches_pinocchio(name):
    robot, path, tip = load(name)
    model, _ = pin_chain(path, tip, robot.joint_names)
    rng = np.random.default_rng(len(name))
    # Rotor inertias of the order of the links' own, so that they change every result.
    armature = rng.uniform(0.05, 2.0, robot.dof)
    model.armature = armature
    data = model.createData()
    geared = robot.with_armature(list(armature))
    np.testing.assert_array_equal(geared.armature, armature)
    q, qd, qdd = samples(robot, seed=len(name) + 1)
    q, qd, qdd = q[:100], qd[:100], qdd[:100]
    tau = geared.inverse_dynamics(q, qd, qdd)
    mass = geared.mass_matrix(q)
    acc = geared.forward_dynamics(q, qd, tau)
    worst = dict.fromkeys(["rnea", "crba", "aba"], 0.0)
    for k in range(len(q)):
        pq = pin_q(model, q[k])
        ref_tau = pin.rnea(model, data, pq, qd[k], qdd[k])
        worst["rnea"] = max(worst["rnea"], relative_error(tau[k], ref_tau))
        m = pin.crba(model, data, pq)
        m = np.triu(m) + np.triu(m, 1).T
        worst["crba"] = max(worst["crba"], relative_error(mass[k], m))
        ref_acc = pin.aba(model, data, pq, qd[k], ref_tau)
        worst["aba"] = max(worst["aba"], relative_error(acc[k], ref_acc))
    assert max(worst.values()) < TOL, worst
    # The armature must have mattered: without it the efforts differ by armature · q̈.
    np.testing.assert_allclose(
        tau - robot.inverse_dynamics(q, qd, qdd), armature * qdd, rtol=1e-9, atol=1e-9
    )
    np.testing.assert_allclose(
        np.diagonal(mass - robot.mass_matrix(q), axis1=-2, axis2=-1),
        np.broadcast_to(armature, q.shape),
        atol=1e-12,
    )


def test_joint_wrenches_leave_the_rotor_out():
    """The rotor's inertia loads its motor, not the links: the wrenches stay, and the
    effort column gains armature · q̈."""
    arm = nutarm.nut_arm()
    geared = arm.with_armature([0.5, 0.4, 3.0, 0.1])
    q, qd, qdd = np.array([0.1, 0.3, 0.2, -0.4]), np.ones(4), np.array([1.0, -2.0, 0.5, 3.0])
    np.testing.assert_array_equal(geared.joint_wrenches(q, qd, qdd), arm.joint_wrenches(q, qd, qdd))
    loads = geared.bearing_loads(q, qd, qdd)
    np.testing.assert_array_equal(loads[:, 0], geared.inverse_dynamics(q, qd, qdd))
    np.testing.assert_array_equal(loads[:, 1:], arm.bearing_loads(q, qd, qdd)[:, 1:])


def test_model_file_and_urdf_carry_the_armature(tmp_path):
    arm = nutarm.nut_arm().with_armature([0.5, 0.25, 3.0, 0.125])
    toml = tmp_path / "arm.toml"
    toml.write_text(arm.to_toml("geared"))
    assert "armature = 3" in toml.read_text()
    np.testing.assert_array_equal(nutarm.Robot.load_toml(toml).armature, arm.armature)
    urdf = tmp_path / "arm.urdf"
    urdf.write_text(arm.to_urdf("geared"))
    assert '<dynamics armature="0.125"/>' in urdf.read_text()
    np.testing.assert_array_equal(nutarm.Robot.from_urdf(urdf).armature, arm.armature)


def test_model_file_armature_is_in_the_files_units(tmp_path):
    text = """
[model]
kind = "poe"
[units]
length = "cm"
angle = "deg"
mass = "g"
[home]
xyz = [100, 0, 0]
[[joint]]
screw = [0, 0, 1, 0, 0, 0]
limits = [-90, 90]
armature = 20000
[[joint]]
screw = [0, 0, 0, 1, 0, 0]
limits = [0, 50]
armature = 300
"""
    path = tmp_path / "units.toml"
    path.write_text(text)
    robot = nutarm.Robot.load_toml(path)
    # 20000 g·cm² = 20 kg · 1e-4 m² = 0.002 kg·m²; 300 g = 0.3 kg.
    np.testing.assert_allclose(robot.armature, [0.002, 0.3], rtol=1e-12)


def test_bad_armature_is_named(tmp_path):
    arm = nutarm.nut_arm()
    with pytest.raises(nutarm.ModelError, match=r"joint 2 \('boom_extension'\) armature = -1"):
        arm.with_armature([0, 0, -1, 0])
    with pytest.raises(nutarm.ShapeError, match="armature"):
        arm.with_armature([0, 0])
    with pytest.raises(nutarm.ModelError, match="armature = NaN"):
        arm.with_armature([0, 0, float("nan"), 0])
    bad = arm.to_urdf("x").replace("<axis", '<dynamics armature="-2"/>\n    <axis', 1)
    path = tmp_path / "bad.urdf"
    path.write_text(bad)
    with pytest.raises(nutarm.ParseError, match="armature = -2"):
        nutarm.Robot.from_urdf(path)
