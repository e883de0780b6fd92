"""`Robot.shape_poses`: each collision shape's pose at q (the core places it for its
queries), against the composition done here from `fk_frames` and the shapes' placements
(1e-12), on the nut arm and a URDF arm; a robot without shapes has none."""

from __future__ import annotations

from importlib.metadata import distribution
from pathlib import Path

import numpy as np
import pytest

import nutarm


def ur5_with_meshes() -> nutarm.Robot:
    """example-robot-data's UR5 with its 8 collision meshes."""
    share = Path(
        str(distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data"))
    )
    urdf = share / "robots/ur_description/urdf/ur5_robot.urdf"
    return nutarm.Robot.from_urdf(urdf, tip="tool0", package_dirs={"example-robot-data": share})


def composed(robot: nutarm.Robot, q: np.ndarray) -> np.ndarray:
    frames = robot.fk_frames(q, limits="ignore")
    links = [robot.base, *frames[:-1]]
    return np.array([links[s["link"]] @ np.asarray(s["pose"]) for s in robot.collision_shapes])


@pytest.mark.parametrize("which", ["nut_arm", "ur5"])
def test_poses_are_link_frames_times_placements(which):
    robot = nutarm.nut_arm() if which == "nut_arm" else ur5_with_meshes()
    assert robot.collision_shapes
    lo, hi = robot.limits.T
    lo, hi = np.maximum(lo, -np.pi), np.minimum(hi, np.pi)
    for q in np.random.default_rng(7).uniform(lo, hi, size=(50, robot.dof)):
        poses = robot.shape_poses(q)
        assert poses.shape == (len(robot.collision_shapes), 4, 4)
        np.testing.assert_allclose(poses, composed(robot, q), rtol=0, atol=1e-12)


def test_a_mounted_arm_places_its_shapes_in_the_world():
    base = np.eye(4)
    base[:3, 3] = [0.8, -0.2, 0.1]
    robot = nutarm.nut_arm().with_base(base)
    q = np.array([0.3, 0.2, 0.4, -0.1])
    np.testing.assert_allclose(robot.shape_poses(q), composed(robot, q), atol=1e-12)


def test_a_robot_without_shapes_has_no_poses():
    bare = nutarm.Robot.from_dh([[0.0, 0.0, 0.5, 0.0]], convention="standard", joint_types="R")
    assert bare.collision_shapes == []
    assert bare.shape_poses([0.2]).shape == (0, 4, 4)


def test_bad_postures_are_typed_errors():
    robot = nutarm.nut_arm()
    with pytest.raises(nutarm.ShapeError):
        robot.shape_poses([0.0, 0.0])
    with pytest.raises(nutarm.NonFiniteError):
        robot.shape_poses([0.0, float("inf"), 0.0, 0.0])
