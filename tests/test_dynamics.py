"""Dynamics through the Python face: identities over seeded hypothesis inputs on the nut
arm and on a URDF arm with rotational inertias (UR5), the limit and inertia views, the
URDF <inertial> frame, batching over leading axes, and bad input.

Tolerances: identities between algorithms to 1e-10 relative (max(1, |ref|∞) scale);
forward(inverse(q̈)) = q̈ to 1e-8 (M's conditioning enters); Ṁ − 2C skew to 1e-6 with
Ṁ by central differences (h = 1e-6).
"""

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_pinocchio import ARMS, erd_robots

import nutarm

ARM = nutarm.nut_arm()
UR5 = nutarm.Robot.from_urdf(erd_robots() / ARMS["ur5"][0], tip="tool0")


def state(robot: nutarm.Robot):
    """Strategy for (q, q̇, q̈): q within the limits (±π where unlimited), rates in ±3."""
    lo, hi = robot.limits.T
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    unit = st.floats(0, 1)
    rate = st.floats(-3, 3)
    n = robot.dof
    return st.tuples(
        st.lists(unit, min_size=n, max_size=n).map(lambda u: lo + (hi - lo) * np.array(u)),
        st.lists(rate, min_size=n, max_size=n).map(np.array),
        st.lists(rate, min_size=n, max_size=n).map(np.array),
    )


def close(a, b, tol):
    assert np.abs(np.asarray(a) - b).max() <= tol * max(1.0, np.abs(b).max()), (a, b)


@pytest.mark.parametrize("robot", [ARM, UR5], ids=["nut_arm", "ur5"])
@settings(max_examples=200)
@given(data=st.data())
def test_dynamics_identities(robot, data):
    q, qd, qdd = data.draw(state(robot))
    m = robot.mass_matrix(q)
    n = robot.nonlinear_effects(q, qd)
    tau = robot.inverse_dynamics(q, qd, qdd)
    close(m, m.T, 1e-14)
    close(tau, m @ qdd + n, 1e-10)
    if np.linalg.cond(m) < 1e6:  # the nut arm's point masses leave M singular at some q
        close(robot.forward_dynamics(q, qd, tau), qdd, 1e-8)
    zero = np.zeros(robot.dof)
    close(robot.inverse_dynamics(q, zero, zero), robot.gravity_torques(q), 1e-10)
    c = robot.coriolis_matrix(q, qd)
    close(c @ qd + robot.gravity_torques(q), n, 1e-10)
    h = 1e-6
    shifted = [robot.mass_matrix(q + s * h * qd, limits="ignore") for s in (1, -1)]
    m_dot = (shifted[0] - shifted[1]) / (2 * h)
    s = m_dot - 2 * c
    close(s + s.T, np.zeros_like(s), 1e-6)


@settings(max_examples=100)
@given(data=st.data(), wrench=st.lists(st.floats(-10, 10), min_size=6, max_size=6))
def test_wrench_at_rest_is_the_statics(data, wrench):
    q, _, _ = data.draw(state(ARM))
    zero = np.zeros(4)
    for frame in ("space", "body", "world"):
        tau = ARM.inverse_dynamics(q, zero, zero, wrench=wrench, frame=frame)
        close(tau, ARM.gravity_torques(q) + ARM.joint_torques(q, wrench, frame), 1e-10)


def test_mass_matrix_is_positive_definite_away_from_singular_poses():
    rng = np.random.default_rng(3)
    lo, hi = UR5.limits.T
    for m in UR5.mass_matrix(rng.uniform(lo, hi, size=(200, 6))):
        assert np.linalg.eigvalsh(m).min() > 0


def test_the_nut_arm_has_point_masses_and_no_limits_beyond_position():
    assert [(b.link, b.inertia.mass) for b in ARM.inertias] == [(1, 0.05), (3, 0.10), (4, 0.05)]
    assert all(np.array_equal(b.inertia.rotational, np.zeros((3, 3))) for b in ARM.inertias)
    assert [(m.link, m.mass) for m in ARM.masses] == [(1, 0.05), (3, 0.10), (4, 0.05)]
    for limits in (ARM.effort_limits, ARM.velocity_limits, ARM.acceleration_limits):
        assert limits.shape == (4,) and np.isinf(limits).all()


def test_nut_arm_motion_limits():
    arm = nutarm.nut_arm(efforts=[10, 20, None, 5], velocities=[1, 1, 0.5, 2], accelerations=None)
    np.testing.assert_array_equal(arm.effort_limits, [10, 20, np.inf, 5])
    np.testing.assert_array_equal(arm.velocity_limits, [1, 1, 0.5, 2])
    assert np.isinf(arm.acceleration_limits).all()
    more = arm.with_motion_limits(accelerations=[5, 5, 2, 9])
    np.testing.assert_array_equal(more.acceleration_limits, [5, 5, 2, 9])
    np.testing.assert_array_equal(more.effort_limits, arm.effort_limits)
    with pytest.raises(nutarm.ModelError, match=r"joint 1 \('shoulder_pitch'\): effort limit = -1"):
        nutarm.nut_arm(efforts=[1, -1, 1, 1])
    with pytest.raises(nutarm.ModelError, match="velocity limit = 0"):
        nutarm.nut_arm(velocities=[1, 0, 1, 1])
    with pytest.raises(nutarm.ShapeError, match="velocities has 3 values, the arm has 4 joints"):
        nutarm.nut_arm(velocities=[1, 1, 1])


INERTIAL_URDF = """<robot name="one">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.5 1.2"/>
      <mass value="2.0"/>
      <inertia ixx="0.4" ixy="0.01" ixz="-0.02" iyy="0.3" iyz="0.03" izz="0.2"/>
    </inertial>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="7" velocity="0.5"/>
  </joint>
</robot>"""


def rpy_matrix(r, p, y):
    cx, sx, cy, sy, cz, sz = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def test_urdf_inertial_origin_rotates_the_inertia(tmp_path):
    robot = nutarm.Robot.from_urdf(INERTIAL_URDF)
    [body] = robot.inertias
    link, mass, com, rot = body.link, body.inertia.mass, body.inertia.com, body.inertia.rotational
    own = np.array([[0.4, 0.01, -0.02], [0.01, 0.3, 0.03], [-0.02, 0.03, 0.2]])
    r = rpy_matrix(0.3, -0.5, 1.2)
    assert (link, mass) == (1, 2.0)
    np.testing.assert_allclose(com, [0.1, 0.2, 0.3], rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot, r @ own @ r.T, rtol=0, atol=1e-15)
    path = tmp_path / "one.urdf"
    path.write_text(INERTIAL_URDF)
    model = pin.buildModelFromUrdf(str(path))
    np.testing.assert_allclose(rot, model.inertias[1].inertia, rtol=0, atol=1e-15)
    # M of one joint about z: I_zz about the axis, by the parallel-axis theorem.
    expected = np.asarray(rot)[2, 2] + mass * (0.1**2 + 0.2**2)
    np.testing.assert_allclose(robot.mass_matrix([0.3]), [[expected]], rtol=1e-14)
    assert robot.effort_limits.tolist() == [7.0] and robot.velocity_limits.tolist() == [0.5]
    back = nutarm.Robot.from_urdf(robot.to_urdf("one"))
    np.testing.assert_allclose(back.inertias[0].inertia.rotational, rot, rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ('ixx="0.4"', 'ixx="-0.4"'),
        ('izz="0.2"', 'izz="0.9"'),
        ('effort="7"', 'effort="-7"'),
    ],
)
def test_bad_inertia_and_limits_are_parse_errors(change, message):
    with pytest.raises(nutarm.ParseError, match=r"line \d+, <(inertia|limit)> in <(link|joint)"):
        nutarm.Robot.from_urdf(INERTIAL_URDF.replace(change, message))


def test_batches_broadcast_and_match_single_calls():
    rng = np.random.default_rng(0)
    lo, hi = ARM.limits.T
    q = rng.uniform(lo, hi, size=(2, 3, 4))
    qd, qdd = rng.standard_normal((2, 3, 4)), rng.standard_normal(4)
    tau = ARM.inverse_dynamics(q, qd, qdd)
    assert tau.shape == (2, 3, 4)
    assert ARM.mass_matrix(q).shape == (2, 3, 4, 4)
    assert ARM.coriolis_matrix(q, qd).shape == (2, 3, 4, 4)
    np.testing.assert_array_equal(tau[1, 2], ARM.inverse_dynamics(q[1, 2], qd[1, 2], qdd))
    wrenches = rng.standard_normal((2, 3, 6))
    batch = ARM.inverse_dynamics(q, qd, qdd, wrench=wrenches, frame="world")
    one = ARM.inverse_dynamics(q[0, 1], qd[0, 1], qdd, wrench=wrenches[0, 1], frame="world")
    np.testing.assert_array_equal(batch[0, 1], one)
    acc = ARM.forward_dynamics(q, qd, tau)
    np.testing.assert_allclose(acc, np.broadcast_to(qdd, q.shape), rtol=0, atol=1e-8)


def test_bad_dynamics_input_is_named():
    q = np.zeros((5, 4))
    shape = r"qd has shape \(4, 4\) but q has leading shape \(5,\)"
    with pytest.raises(nutarm.ShapeError, match=shape):
        ARM.inverse_dynamics(q, np.zeros((4, 4)), np.zeros(4))
    with pytest.raises(nutarm.ShapeError, match="qdd has 3 values, the arm has 4 joints"):
        ARM.inverse_dynamics(q[0], np.zeros(4), np.zeros(3))
    bad = np.zeros((5, 4))
    bad[3, 2] = np.nan
    with pytest.raises(nutarm.NonFiniteError, match=r"qdd\[3, 2\] = NaN"):
        ARM.inverse_dynamics(q, np.zeros(4), bad)
    with pytest.raises(nutarm.NutarmError, match="frame='tool'"):
        ARM.inverse_dynamics(q, np.zeros(4), np.zeros(4), wrench=np.zeros(6), frame="tool")
    # At q = 0 with the boom level, joint 0 still moves the elbow and tool masses; a
    # massless arm leaves every acceleration undetermined.
    massless = ARM.with_masses([])
    with pytest.raises(nutarm.NutarmError, match=r"joint \d \('\w+'\) moves no mass"):
        massless.forward_dynamics(np.zeros(4), np.zeros(4), np.ones(4))
