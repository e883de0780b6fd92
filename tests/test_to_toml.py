"""`Robot.to_toml` writes a model file that reads back to the same robot: exactly
(`==`) for chains in the PoE form's own frames (the built-in arm, the shipped PoE
files, their URDF); for DH and URDF chains, whose joint frames the PoE form places
anew, the same screws, home, limits, bodies, motion limits and tool axis to 1e-12,
checked here through FK and the mass matrix at random q. Random seeded chains
(hypothesis) with helical joints, open limits and rotated inertias likewise."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import nutarm
from nutarm import models

MODELS = Path(__file__).resolve().parent.parent / "models"
TOL = 1e-12


def assert_same_robot(a: nutarm.Robot, b: nutarm.Robot, seed: int = 0) -> None:
    """Every property the file holds, and what follows from them at random q."""
    assert a.joint_names == b.joint_names and a.joint_types == b.joint_types
    np.testing.assert_allclose(b.pitches, a.pitches, atol=TOL)
    np.testing.assert_array_equal(b.limits, a.limits)
    for attr in ["effort_limits", "velocity_limits", "acceleration_limits"]:
        np.testing.assert_array_equal(getattr(b, attr), getattr(a, attr), err_msg=attr)
    np.testing.assert_allclose(b.tool_axis, a.tool_axis, atol=1e-15)
    scale = 1 + np.abs(a.home[:3, 3]).max()
    np.testing.assert_allclose(b.screws(), a.screws(), atol=TOL * scale)
    np.testing.assert_allclose(b.home, a.home, atol=TOL * scale)
    q = np.random.default_rng(seed).uniform(*a.sampling_limits.T, size=(30, a.dof))
    np.testing.assert_allclose(
        b.fk(q, limits="ignore"), a.fk(q, limits="ignore"), atol=TOL * scale * 10
    )
    ma, mb = a.mass_matrix(q, limits="ignore"), b.mass_matrix(q, limits="ignore")
    np.testing.assert_allclose(mb, ma, atol=TOL * max(1.0, np.abs(ma).max()))
    assert len(a.masses) == len(b.masses)
    sa, sb = a.collision_shapes, b.collision_shapes
    assert [s["name"] for s in sa] == [s["name"] for s in sb]
    for x, y in zip(sa, sb, strict=True):
        np.testing.assert_allclose(y["pose"], x["pose"], atol=TOL)


def round_trip(robot: nutarm.Robot, name: str = "robot") -> nutarm.Robot:
    return nutarm.Robot.from_toml(robot.to_toml(name), f"{name}.toml")


@pytest.mark.parametrize(
    "robot",
    [
        nutarm.nut_arm(),
        nutarm.nut_arm(
            (0.4, 1.0, 0.3),
            radii={"socket": 0.015},
            efforts=[20, 20, 50, 5],
            velocities=[1, None, 0.5, 2],
            accelerations=[None, 3, None, None],
        ),
        models.load(MODELS / "nut_arm.toml"),
        models.load(MODELS / "seed_poe_as_printed.toml"),
        models.load(MODELS / "seed_poe_v3_as_printed.toml"),
        models.load(MODELS / "nut_arm.urdf"),
    ],
    ids=["nut_arm", "nut_arm_options", "nut_arm.toml", "seed_poe", "seed_poe_v3", "urdf"],
)
def test_poe_chains_read_back_equal(robot):
    back = round_trip(robot)
    assert back == robot
    assert_same_robot(robot, back)
    assert back.to_toml() == robot.to_toml()


@pytest.mark.parametrize("name", ["seed_dh_corrected.toml", "seed_dh_as_printed.toml"])
def test_dh_models_read_back_as_the_same_arm(name):
    robot = models.load(MODELS / name)
    assert_same_robot(robot, round_trip(robot, name))


@pytest.mark.parametrize("arm", ["ur5", "panda", "tiago", "z1"])
def test_urdf_arms_read_back_as_the_same_arm(arm):
    pytest.importorskip("pinocchio")
    from test_pinocchio import ARMS, erd_robots

    relative, tip = ARMS[arm]
    robot = nutarm.Robot.from_urdf(erd_robots() / relative, tip=tip, tool_axis=[0, 1, 0])
    back = round_trip(robot, arm)
    assert_same_robot(robot, back, seed=7)


def test_names_with_quotes_and_control_characters_survive():
    robot = nutarm.Robot.from_poe(
        [[0, 0, 1, 0, 0, 0]], np.eye(4), names=['say "hi"\\\t\u00e9\u2192']
    )
    text = robot.to_toml('odd "name"')
    assert round_trip(robot).joint_names == robot.joint_names
    assert 'name = "odd \\"name\\""' in text


# --- random chains ------------------------------------------------------------------

finite = st.floats(-2, 2, allow_nan=False)
unit = st.lists(finite, min_size=3, max_size=3).filter(lambda v: np.linalg.norm(v) > 0.1)


@st.composite
def robots(draw):
    dof = draw(st.integers(1, 6))
    screws, limits = [], []
    for _ in range(dof):
        kind = draw(st.sampled_from(["revolute", "prismatic", "helical"]))
        w = np.array(draw(unit))
        w /= np.linalg.norm(w)
        if kind == "prismatic":
            screws.append([0, 0, 0, *w])
        else:
            r = np.array(draw(st.lists(finite, min_size=3, max_size=3)))
            pitch = draw(st.floats(0.01, 0.5)) if kind == "helical" else 0.0
            screws.append([*w, *(-np.cross(w, r) + pitch * w)])
        lo = draw(st.one_of(st.just(-np.inf), st.floats(-3, 0)))
        hi = draw(st.one_of(st.just(np.inf), st.floats(0, 3)))
        limits.append([lo, hi])
    home = np.eye(4)
    rpy = draw(st.lists(st.floats(-3, 3), min_size=3, max_size=3))
    home[:3, :3] = nutarm.lie.rpy_to_rotation(rpy)
    home[:3, 3] = draw(st.lists(finite, min_size=3, max_size=3))
    masses = []
    for _ in range(draw(st.integers(0, 3))):
        # Second moments of a body's mass along its principal axes give principal
        # moments that obey the triangle inequality; a random rotation turns them.
        s = np.array(draw(st.lists(st.floats(0, 0.5), min_size=3, max_size=3)))
        principal = np.diag([s[1] + s[2], s[0] + s[2], s[0] + s[1]])
        rot = nutarm.lie.rpy_to_rotation(draw(st.lists(st.floats(-3, 3), min_size=3, max_size=3)))
        link = draw(st.integers(0, dof))
        kg = draw(st.floats(0, 5))
        com = tuple(draw(st.lists(finite, min_size=3, max_size=3)))
        masses.append((link, kg, com, (rot @ principal @ rot.T).tolist()))
    robot = nutarm.Robot.from_poe(np.array(screws), home, limits=limits, masses=masses)
    axis = draw(unit)
    return robot.with_tool_axis(axis)


@settings(max_examples=60, deadline=None)
@given(robots())
def test_random_chains_read_back_as_the_same_arm(robot):
    back = round_trip(robot)
    assert_same_robot(robot, back)
    # Read back once, the text is its own fixed point up to the last bits of the screws.
    assert_same_robot(back, round_trip(back))
