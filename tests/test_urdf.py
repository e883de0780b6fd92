"""Robot.from_urdf and Robot.to_urdf through the Python face. References: the nut arm's
closed form (conftest), and models built by another door (PoE) read back from URDF.
Tolerance 1e-12 (the writer's decimals round-trip exactly; only rpy extraction rounds)."""

import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import nutarm
from conftest import closed_form_pose

MODELS = Path(__file__).resolve().parent.parent / "models"
SHIPPED = MODELS / "nut_arm.urdf"


def test_shipped_urdf_is_what_the_writer_writes():
    expected = nutarm.nut_arm().to_urdf("nut_arm")
    assert SHIPPED.read_text() == expected, (
        "models/nut_arm.urdf drifted from Robot.to_urdf; regenerate it with\n"
        "python -c \"import nutarm; print(nutarm.nut_arm().to_urdf('nut_arm'), end='')\" "
        "> models/nut_arm.urdf"
    )


@pytest.mark.parametrize("source", ["str", "path", "text"])
def test_shipped_urdf_is_the_nut_arm(source, random_q):
    arg = {"str": str(SHIPPED), "path": SHIPPED, "text": SHIPPED.read_text()}[source]
    robot = nutarm.Robot.from_urdf(arg)
    arm = nutarm.nut_arm()
    assert robot.joint_names == arm.joint_names
    assert robot.joint_types == arm.joint_types
    np.testing.assert_allclose(robot.limits, arm.limits, rtol=0, atol=0)
    np.testing.assert_allclose(robot.fk(random_q), closed_form_pose(random_q), atol=1e-12)
    for frame in ("space", "body", "world"):
        np.testing.assert_allclose(
            robot.jacobian(random_q, frame), arm.jacobian(random_q, frame), atol=1e-12
        )
    np.testing.assert_allclose(
        robot.gravity_torques(random_q), arm.gravity_torques(random_q), atol=1e-12
    )


def test_os_pathlike_and_relative_paths(monkeypatch):
    monkeypatch.chdir(MODELS)
    assert nutarm.Robot.from_urdf("nut_arm.urdf").dof == 4
    assert nutarm.Robot.from_urdf(Path("nut_arm.urdf")).dof == 4
    with pytest.raises(FileNotFoundError):
        nutarm.Robot.from_urdf(os.path.join("no", "such.urdf"))


TREE = """<?xml version='1.0' encoding='ISO-8859-1'?>
<robot name="tree">
  <link name="base"/>
  <link name="a"><inertial><origin xyz="0.1 0 0"/><mass value="2"/></inertial></link>
  <link name="b"/>
  <link name="finger"><inertial><origin xyz="0 0.2 0"/><mass value="1"/></inertial></link>
  <joint name="ja" type="continuous">
    <parent link="base"/><child link="a"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="jb" type="revolute">
    <parent link="a"/><child link="b"/><origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="jf" type="prismatic">
    <parent link="a"/><child link="finger"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
"""


def test_chains_and_off_chain_masses():
    with pytest.raises(nutarm.ParseError, match=r"2 leaf links \(b, finger\)"):
        nutarm.Robot.from_urdf(TREE)
    robot = nutarm.Robot.from_urdf(TREE, tip="b")
    assert robot.joint_names == ["ja", "jb"]
    assert robot.limits[0].tolist() == [-np.inf, np.inf]
    # At q = 0 the finger (off the chain, frozen at 0) hangs at (0.5, 0.2, 1) on link a.
    # Joint ja pitches about +y through (0, 0, 1): lifting x-offset masses needs
    # τ = -Σ m g x (a positive rotation about +y lowers +x), g = 9.81.
    tau = robot.gravity_torques([0.0, 0.0])
    assert tau[0] == pytest.approx(-(2 * 0.1 + 1 * 0.5) * 9.81, abs=1e-12)
    assert tau[1] == pytest.approx(0.0, abs=1e-12)
    # Tool frame = link b: at (1, 0, 1), turned 90° about z.
    t = robot.fk([0.0, 0.0])
    np.testing.assert_allclose(t[:3, 3], [1, 0, 1], atol=1e-15)
    np.testing.assert_allclose(t[:3, 0], [0, 1, 0], atol=1e-15)
    with pytest.raises(nutarm.ParseError, match="not below the base link 'b'"):
        nutarm.Robot.from_urdf(TREE, base="b", tip="finger")
    with pytest.raises(nutarm.ParseError, match="the tip link 'nope' is not a <link>"):
        nutarm.Robot.from_urdf(TREE, tip="nope")


def test_mimic_joint_in_the_chain_is_refused_but_off_the_chain_is_frozen():
    text = TREE.replace(
        '<axis xyz="0 0 1"/><limit',
        '<mimic joint="jb"/><axis xyz="0 0 1"/><limit',
    )
    assert nutarm.Robot.from_urdf(text, tip="b").dof == 2
    with pytest.raises(nutarm.ParseError, match="mimics joint 'jb'") as info:
        nutarm.Robot.from_urdf(text, tip="finger")
    assert info.value.element == '<joint name="jf">'


def test_helical_joints_cannot_be_written():
    screws = [[0, 0, 1, 0, 0, 0.01]]
    robot = nutarm.Robot.from_poe(screws, np.eye(4))
    assert robot.joint_types == ["helical"]
    with pytest.raises(nutarm.ModelError, match="helical"):
        robot.to_urdf()


unit = st.floats(-1, 1)


@given(
    st.lists(
        st.tuples(st.booleans(), st.tuples(unit, unit, unit), st.tuples(unit, unit, unit)),
        min_size=1,
        max_size=6,
    ),
    st.integers(0, 2**32 - 1),
)
def test_any_poe_arm_round_trips(joints, seed):
    """Arms built from random screws survive to_urdf → from_urdf: same FK, Jacobians
    and gravity torques at random q."""
    screws = []
    for prismatic, w, r in joints:
        w = np.array(w)
        if np.linalg.norm(w) < 1e-3:
            w = np.array([0.0, 0.0, 1.0])
        w /= np.linalg.norm(w)
        screws.append(np.r_[0, 0, 0, w] if prismatic else np.r_[w, -np.cross(w, r)])
    rng = np.random.default_rng(seed)
    home = np.eye(4)
    home[:3, 3] = rng.uniform(-1, 1, 3)
    n = len(screws)
    masses = [(k, 1.0 + k, tuple(rng.uniform(-1, 1, 3))) for k in range(n + 1)]
    robot = nutarm.Robot.from_poe(np.array(screws), home, limits=[[-3, 3]] * n, masses=masses)
    back = nutarm.Robot.from_urdf(robot.to_urdf("random"))
    q = rng.uniform(-3, 3, (20, n))
    np.testing.assert_allclose(back.fk(q), robot.fk(q), atol=1e-12)
    for frame in ("space", "body", "world"):
        np.testing.assert_allclose(back.jacobian(q, frame), robot.jacobian(q, frame), atol=1e-12)
    np.testing.assert_allclose(back.gravity_torques(q), robot.gravity_torques(q), atol=1e-11)
