"""URDF trees with joints a serial chain cannot hold (issue item 12): floating, planar and
mimic joints are read anywhere off the chosen chain and refused on it, naming the joint;
and reading is linear in the file's length."""

import time

import numpy as np
import pytest

import nutarm

# A mobile base (floating world → base), an arm of two revolute joints, a planar puck on
# the base, and a gripper whose fingers are fixed joints carrying <mimic> of a joint the
# file does not have (as in Talos' reduced models).
TREE = """<robot name="mobile">
  <link name="world"/>
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="0.25 0 0"/><mass value="2"/></inertial></link>
  <link name="tool"/>
  <link name="puck"><inertial><mass value="5"/></inertial></link>
  <link name="finger"><inertial><origin xyz="0 0.1 0"/><mass value="0.5"/></inertial></link>
  <joint name="float" type="floating"><parent link="world"/><child link="base"/>
    <origin xyz="0 0 1"/></joint>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="tool"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2"/></joint>
  <joint name="slide" type="planar"><parent link="base"/><child link="puck"/>
    <origin xyz="0 0 -0.5"/><axis xyz="0 0 1"/></joint>
  <joint name="grip" type="fixed"><parent link="upper"/><child link="finger"/>
    <origin xyz="0.5 0 0"/><mimic joint="gripper_motor" multiplier="-1"/></joint>
</robot>
"""


def test_floating_planar_and_fixed_mimic_joints_off_the_chain_are_read():
    robot = nutarm.Robot.from_urdf(TREE, base="base", tip="tool")
    assert robot.joint_names == ["shoulder", "elbow"]
    q = np.array([0.4, -0.7])
    # Planar 2R by trigonometry: the tool 0.5 m along the upper link, then 0 beyond the elbow.
    np.testing.assert_allclose(robot.fk(q)[:3, 3], [0.5 * np.cos(0.4), 0.5 * np.sin(0.4), 0])
    # Masses below the base ride along: the puck (on the frozen planar joint) at the base,
    # the upper link's own, and the finger on the fixed joint at the elbow.
    kg = sorted(m.mass for m in robot.masses)
    assert kg == [0.5, 2.0, 5.0]
    # From the root, the chain runs through the floating joint's frame at 0 (1 m up).
    below = nutarm.Robot.from_urdf(TREE, base="base", tip="finger")
    assert below.dof == 1


def test_a_floating_joint_on_the_chain_is_refused_naming_it():
    with pytest.raises(nutarm.ParseError, match="floating joint") as info:
        nutarm.Robot.from_urdf(TREE, tip="tool")
    assert info.value.element == '<joint name="float">' and info.value.line == 8
    assert "choose a base link below it" in str(info.value)


def test_a_planar_joint_on_the_chain_is_refused_naming_it():
    with pytest.raises(nutarm.ParseError, match="planar joint .3 degrees of freedom") as info:
        nutarm.Robot.from_urdf(TREE, base="base", tip="puck")
    assert info.value.element == '<joint name="slide">'


def test_a_moving_mimic_joint_on_the_chain_is_refused_naming_both_joints():
    text = TREE.replace('type="fixed"', 'type="revolute"').replace(
        '<mimic joint="gripper_motor"',
        '<axis xyz="0 0 1"/><limit lower="0" upper="1"/><mimic joint="gripper_motor"',
    )
    with pytest.raises(nutarm.ParseError, match="mimics joint 'gripper_motor', which this robot"):
        nutarm.Robot.from_urdf(text, base="base", tip="finger")
    assert nutarm.Robot.from_urdf(text, base="base", tip="tool").dof == 2


def test_an_unknown_joint_type_is_still_an_error():
    with pytest.raises(nutarm.ParseError, match='type = "spherical" is not a URDF joint type'):
        nutarm.Robot.from_urdf(
            TREE.replace('type="planar"', 'type="spherical"'), base="base", tip="tool"
        )


def name(i: int) -> str:
    """A short name (base 36), to keep 100,000 joints under the 10 MiB bound."""
    digits = ""
    while True:
        i, d = divmod(i, 36)
        digits = "0123456789abcdefghijklmnopqrstuvwxyz"[d] + digits
        if i == 0:
            return digits


def chain_text(n: int) -> str:
    """A chain of n continuous joints turning about x, every 1000th one 1 m up along z;
    one line per joint, so that line numbers are exercised."""
    parts = ['<robot name="long">', '<link name="0"/>']
    for i in range(1, n + 1):
        origin = '<origin xyz="0 0 1"/>' if i % 1000 == 0 else ""
        parts.append(
            f'<link name="{name(i)}"/><joint name="{name(i)}" type="continuous">'
            f'<parent link="{name(i - 1)}"/><child link="{name(i)}"/>{origin}</joint>'
        )
    parts.append("</robot>")
    return "\n".join(parts)


def best_of_three(text: str) -> float:
    """The fastest of three reads: a pause of the machine only ever slows one run down."""
    times = []
    for _ in range(3):
        start = time.perf_counter()
        nutarm.Robot.from_urdf(text)
        times.append(time.perf_counter() - start)
    return min(times)


def test_reading_grows_linearly_with_the_chain():
    # A ratio of two times, not a time: the machine's speed cancels. Eight times the
    # joints take about 8 times as long when reading is linear (up to ~10 with cache
    # misses, n log n gives ~10) and 64 times when it is quadratic (the bug this guards
    # took 19 s for 20,000 joints). The bound, 24, sits a factor of ~3 from both, and the
    # best of three runs keeps a busy machine from inflating either time.
    small, large = best_of_three(chain_text(5_000)), best_of_three(chain_text(40_000))
    assert large / small < 24, f"5,000 joints: {small:.4f} s, 40,000: {large:.4f} s"


def test_a_100000_joint_chain_loads_with_line_numbers_at_the_far_end():
    text = chain_text(100_000)
    robot = nutarm.Robot.from_urdf(text)
    assert robot.dof == 100_000
    np.testing.assert_allclose(robot.home[:3, 3], [0, 0, 100.0], rtol=1e-12)
    # Errors still carry the right line number at the far end of the file.
    bad = text.replace(
        '<origin xyz="0 0 1"/></joint>\n</robot>', '<origin xyz="0 0 x"/></joint>\n</robot>'
    )
    with pytest.raises(nutarm.ParseError, match="'x' is not a number") as info:
        nutarm.Robot.from_urdf(bad)
    assert info.value.line == 100_002
