"""Tool deflection δ = −C F (F: the wrench the tool applies to its environment), with
C = J K⁻¹ Jᵀ + the links' beams, against independent computations:

- one straight tube against the cantilever formulas δ = F L³/3EI, θ = F L²/2EI, θ = T L/GJ,
  δ = F L/EA (1e-12 relative);
- joints only against finite differences of the elastic equilibrium: the q that solves
  K (q − q₀) = −J(q)ᵀ F, pushed through FK (central differences; 1e-6 relative);
- frames: the same deflection in space, body and world frames (1e-12);
- the flange's top bolt (README's nut-to-motors walkthrough) with its deflection printed.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_dynamics_pinocchio import load

import nutarm
from nutarm.lie import log3

STEEL = {"youngs_modulus": 210e9, "shear_modulus": 81e9}
OUTER, INNER = 0.05, 0.04
SECOND_MOMENT = np.pi * (OUTER**4 - INNER**4) / 64
A = np.pi * (OUTER**2 - INNER**2) / 4
E, G = STEEL["youngs_modulus"], STEEL["shear_modulus"]


def forearm_robot(q):
    """The nut arm, rigid but for its forearm as one steel tube from elbow to tool."""
    arm = nutarm.nut_arm()
    frames = arm.fk_frames(q)
    elbow, tool = frames[3], frames[4]
    to_link = np.linalg.inv(elbow)
    root = (to_link @ np.r_[elbow[:3, 3], 1])[:3]
    tip = (to_link @ np.r_[tool[:3, 3], 1])[:3]
    return arm.with_beam(
        "forearm", (4, root), (4, tip), outer_diameter=OUTER, inner_diameter=INNER, **STEEL
    )


@settings(max_examples=40, deadline=None)
@given(
    st.floats(-1.5, 1.5),
    st.floats(-1.5, 1.0),
    st.floats(0, 1),
    st.floats(-3, 3),
    st.floats(-200, 200),
    st.floats(-200, 200),
)
def test_one_tube_is_a_cantilever(q0, q1, q2, q3, side, along):
    q = np.array([q0, q1, q2, q3])
    robot = forearm_robot(q)
    tool = robot.fk(q)
    x, y = tool[:3, 0], tool[:3, 2]  # the forearm's axis, a direction across it
    L = 0.5
    # Pushing the work with f (across and along the tube): the tube gives against it.
    f = side * y + along * x
    d = robot.deflection(q, np.r_[0, 0, 0, f])
    want = -(side * L**3 / (3 * E * SECOND_MOMENT) * y + along * L / (E * A) * x)
    np.testing.assert_allclose(d[3:], want, rtol=0, atol=1e-12 * max(1, np.abs(want).max()))
    slope = -side * L**2 / (2 * E * SECOND_MOMENT) * np.cross(x, y)
    np.testing.assert_allclose(d[:3], slope, rtol=0, atol=1e-12 * max(1, np.abs(slope).max()))
    # A torque about the tube's axis twists it by T L / GJ and moves the tool not at all.
    t = robot.deflection(q, np.r_[side * x, 0, 0, 0])
    np.testing.assert_allclose(t[:3], -side * L / (G * 2 * SECOND_MOMENT) * x, atol=1e-15)
    np.testing.assert_allclose(t[3:], 0, atol=1e-15)


def equilibrium(robot, q0, k, wrench):
    """The q where the springs hold the tool's reaction −F: K (q − q₀) = −J(q)ᵀ F."""
    q = q0.copy()
    for _ in range(200):
        nxt = q0 - robot.joint_torques(q, wrench, frame="world", limits="ignore") / k
        if np.abs(nxt - q).max() < 1e-15:
            break
        q = nxt
    return nxt


def displacement(robot, q0, q):
    """The tool's small displacement from q0 to q: (rotation in base axes, origin)."""
    a, b = robot.fk(q0, limits="ignore"), robot.fk(q, limits="ignore")
    return np.r_[log3(b[:3, :3] @ a[:3, :3].T), b[:3, 3] - a[:3, 3]]


@pytest.mark.parametrize("name", ["nut_arm", "ur5", "panda"])
def test_joint_compliance_matches_the_elastic_equilibrium(name):
    robot, _, _ = load(name)
    rng = np.random.default_rng(len(name))
    k = rng.uniform(2e3, 5e4, robot.dof)
    stiff = robot.with_joint_stiffness(list(k))
    lo, hi = robot.limits.T
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    worst = 0.0
    for _ in range(10):
        q0 = rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo))
        wrench = rng.normal(size=6) * np.r_[5, 5, 5, 50, 50, 50]
        eps = 1e-3
        plus = displacement(robot, q0, equilibrium(robot, q0, k, eps * wrench))
        minus = displacement(robot, q0, equilibrium(robot, q0, k, -eps * wrench))
        fd = (plus - minus) / (2 * eps)
        ours = stiff.deflection(q0, wrench)
        worst = max(worst, np.abs(ours - fd).max() / np.abs(fd).max())
    assert worst < 1e-6, worst


def test_frames_agree():
    robot = forearm_robot(np.zeros(4)).with_joint_stiffness([2e4, 3e4, 1e6, 5e3])
    q = np.array([0.3, 0.5, 0.4, -0.7])
    tool = robot.fk(q)
    r, p = tool[:3, :3], tool[:3, 3]
    w_world = np.array([1.0, -2.0, 3.0, 40.0, -50.0, 60.0])
    d = robot.deflection(q, w_world)
    body = robot.deflection(q, np.r_[r.T @ w_world[:3], r.T @ w_world[3:]], frame="body")
    np.testing.assert_allclose(body, np.r_[r.T @ d[:3], r.T @ d[3:]], atol=1e-12)
    w_space = np.r_[w_world[:3] + np.cross(p, w_world[3:]), w_world[3:]]
    space = robot.deflection(q, w_space, frame="space")
    np.testing.assert_allclose(space, np.r_[d[:3], d[3:] + np.cross(p, d[:3])], atol=1e-12)
    # Batched like the rest: rows of q, one wrench or one per row.
    qs = np.stack([q, q * 0.5])
    both = robot.deflection(qs, w_world)
    np.testing.assert_allclose(both[0], d, atol=0)
    np.testing.assert_allclose(robot.deflection(qs, np.stack([w_world, w_world]))[1], both[1])


def test_flange_top_bolt_deflection(capsys):
    """The README's bolt: 25 N·m about the horizontal bolt and 10 N of push. The arm with
    example drive stiffness and steel tubes: how far does the socket move?"""
    scene = nutarm.Scene.load("scenes/flange.toml")
    arm = nutarm.nut_arm()
    result = arm.check_task(scene, "bolt2")
    assert result.feasible
    nut = scene.nut("bolt2")
    axis, torque, push = np.asarray(nut.axis), nut.torque, nut.push
    wrench = np.r_[-torque * axis, -push * axis]
    robot = arm.with_joint_stiffness([2e4, 2e4, 5e6, 5e3]).with_tubes(0.06, 0.05)
    d = robot.deflection(result.q, wrench)
    joints_only = arm.with_joint_stiffness([2e4, 2e4, 5e6, 5e3]).deflection(result.q, wrench)
    tubes_only = arm.with_tubes(0.06, 0.05).deflection(result.q, wrench)
    np.testing.assert_allclose(d, joints_only + tubes_only, rtol=1e-12, atol=1e-15)
    with capsys.disabled():
        print(
            f"\nbolt2 at q = {np.round(result.q, 4)}: tool turns "
            f"{np.degrees(np.linalg.norm(d[:3])):.4f}° and moves "
            f"{1e3 * np.linalg.norm(d[3:]):.4f} mm"
            f" (joints {1e3 * np.linalg.norm(joints_only[3:]):.4f} mm,"
            f" tubes {1e3 * np.linalg.norm(tubes_only[3:]):.4f} mm)"
        )
    # The 25 N·m is about the bolt, which no joint turns about: the tubes twist under it.
    assert np.linalg.norm(tubes_only[:3]) > 0 and np.linalg.norm(d[3:]) > 0


def test_bad_stiffness_and_tubes_are_named():
    arm = nutarm.nut_arm()
    with pytest.raises(nutarm.ModelError, match=r"stiffness = 0"):
        arm.with_joint_stiffness([1e4, 0, 1e4, 1e4])
    with pytest.raises(nutarm.ModelError, match="outer must exceed the inner"):
        arm.with_tubes(0.04, 0.05)
    with pytest.raises(nutarm.ModelError, match="moduli"):
        arm.with_tubes(0.05, youngs_modulus=-1)
    with pytest.raises(nutarm.ModelError, match="nut-arm-shaped"):
        nutarm.Robot.from_urdf(load("ur5")[1], tip="tool0").with_tubes(0.05)
    with pytest.raises(nutarm.ShapeError, match="wrench"):
        arm.deflection(np.zeros(4), [1, 2, 3])


def test_model_file_beams_round_trip(tmp_path):
    """`[[beam]]` tables: ends at home in the base frame, length units for the section."""
    arm = nutarm.nut_arm().with_joint_stiffness([2e4, 2e4, 5e6, 5e3]).with_tubes(0.06, 0.05)
    path = tmp_path / "arm.toml"
    path.write_text(arm.to_toml("tubes"))
    assert path.read_text().count("[[beam]]") == 4
    back = nutarm.Robot.load_toml(path)
    q = np.array([0.3, 0.4, 0.6, -0.5])
    w = np.array([1.0, 2.0, -3.0, 40.0, 10.0, -20.0])
    np.testing.assert_allclose(back.deflection(q, w), arm.deflection(q, w), rtol=1e-12)
    assert [b.name for b in back.beams] == ["column", "sleeve", "slider", "forearm"]
    # One tube in centimetres on a one-joint arm: 50 cm long, 6/5 cm, loaded at its tip.
    cm = tmp_path / "cm.toml"
    cm.write_text(
        '[model]\nkind = "poe"\n[units]\nlength = "cm"\nangle = "deg"\nmass = "kg"\n'
        "[home]\nxyz = [50, 0, 0]\n[[joint]]\nscrew = [0, 0, 1, 0, 0, 0]\nlimits = [-90, 90]\n"
        '[[beam]]\nname = "arm"\nroot_link = 1\nroot = [0, 0, 0]\ntip_link = 1\n'
        "tip = [50, 0, 0]\nouter_diameter = 6\ninner_diameter = 5\n"
        "youngs_modulus = 210e9\nshear_modulus = 81e9\n"
    )
    tube = nutarm.Robot.load_toml(cm)
    bent = tube.deflection(np.zeros(1), [0, 0, 0, 0, 0, -100])
    second_moment = np.pi * (0.06**4 - 0.05**4) / 64
    np.testing.assert_allclose(bent[5], 100 * 0.5**3 / (3 * 210e9 * second_moment), rtol=1e-12)
    cm.write_text(cm.read_text().replace("root_link = 1", "root_link = 9"))
    with pytest.raises(nutarm.ParseError, match="root_link"):
        nutarm.Robot.load_toml(cm)


def test_nut_arm_tubes_run_base_shoulder_mouth_elbow_tool():
    """The four parts' ends at home in the base frame, and the slider's exposed length
    following q2 (a telescopic boom: the slider leaves the sleeve's mouth)."""
    arm = nutarm.nut_arm().with_tubes(0.06, 0.05)
    for q2 in (0.0, 0.3):
        q = np.array([0.0, 0.0, q2, 0.0])
        frames = np.concatenate([np.eye(4)[None], arm.fk_frames(q)[:-1]])
        ends = [
            [(frames[e.link] @ np.r_[e.point, 1])[:3] for e in (b.root, b.tip)] for b in arm.beams
        ]
        want = [
            [[0, 0, 0], [0, 0, 0.5]],
            [[0, 0, 0.5], [1.1, 0, 0.5]],
            [[1.1, 0, 0.5], [1.1 + q2, 0, 0.5]],
            [[1.1 + q2, 0, 0.5], [1.6 + q2, 0, 0.5]],
        ]
        np.testing.assert_allclose(ends, want, atol=1e-12)
