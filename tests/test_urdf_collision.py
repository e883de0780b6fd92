"""URDF <collision> elements: shapes placed on the moving link they ride on (through
fixed joints), meshes found through package_dirs or relative to the file, the errors
that name a missing file, SRDF pairs, and the geometry's distances against a closed form."""

from __future__ import annotations

import shutil
from importlib.metadata import distribution
from pathlib import Path

import numpy as np
import pytest

import nutarm

SCENES = Path(__file__).resolve().parent.parent / "scenes"

URDF = """<robot name="probe">
  <link name="base"><collision><origin xyz="0 0 0.05"/>
    <geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3"/></joint>
  <link name="arm"><collision name="beam"><origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.05" length="1.0"/></geometry></collision></link>
  <joint name="mount" type="fixed"><parent link="arm"/><child link="tip"/>
    <origin xyz="1.0 0 0"/></joint>
  <link name="tip">
    <collision name="ball"><geometry><sphere radius="0.08"/></geometry></collision>
    <collision name="bracket"><origin xyz="0 0 0.2"/>
      <geometry><mesh filename="MESH"/></geometry></collision>
  </link>
</robot>
"""


def write(tmp_path: Path, mesh: str) -> Path:
    (tmp_path / "meshes").mkdir(exist_ok=True)
    shutil.copy(SCENES / "meshes" / "bracket.obj", tmp_path / "meshes" / "bracket.obj")
    path = tmp_path / "probe.urdf"
    path.write_text(URDF.replace("MESH", mesh))
    return path


def test_shapes_ride_on_their_moving_link(tmp_path):
    robot = nutarm.Robot.from_urdf(write(tmp_path, "meshes/bracket.obj"), srdf=None)
    shapes = {s["name"]: s for s in robot.collision_shapes}
    assert set(shapes) == {"base/0", "beam", "ball", "bracket"}
    assert shapes["ball"]["link"] == 1 and shapes["ball"]["link_name"] == "arm"
    assert shapes["bracket"]["type"] == "convex"  # a link's mesh is its convex hull
    # The ball sits at the fixed tip, 1 m along the arm: turn the yaw by 90°.
    q = np.array([np.pi / 2])
    frame = robot.fk_frames(q)[0] @ np.array(shapes["ball"]["pose"])
    np.testing.assert_allclose(frame[:3, 3], [0, 1.0, 0.1], atol=1e-12)
    # A wall 0.3 m beyond the tip along y: the ball's surface is 0.22 m from it, the
    # bracket (0.2 m along the tip's x, now y) 0.1 m.
    s = nutarm.Scene()
    s.add_plane("wall", [0, 1.3, 0], [0, -1, 0])
    found = {c["shape"]: c["distance"] for c in robot.contacts(q, s, margin=1.0)}
    assert found["ball"] == pytest.approx(0.22, abs=1e-12)
    assert found["bracket"] == pytest.approx(0.1, abs=1e-12)
    assert robot.distance(q, s) == pytest.approx(0.1, abs=1e-12)


def test_package_paths_resolve_through_package_dirs(tmp_path):
    path = write(tmp_path, "package://probe_description/meshes/bracket.obj")
    robot = nutarm.Robot.from_urdf(path, package_dirs={"probe_description": tmp_path})
    assert any(s["name"] == "bracket" for s in robot.collision_shapes)
    with pytest.raises(nutarm.ParseError, match="'other' is not in package_dirs|probe_description"):
        nutarm.Robot.from_urdf(path, package_dirs={"other": tmp_path})
    # Without package_dirs the robot still loads, for kinematics.
    assert nutarm.Robot.from_urdf(path).collision_shapes == []


def test_missing_mesh_names_the_file(tmp_path):
    path = write(tmp_path, "package://probe_description/meshes/nope.stl")
    with pytest.raises(nutarm.ParseError, match="nope.stl") as err:
        nutarm.Robot.from_urdf(path, package_dirs={"probe_description": tmp_path})
    assert err.value.line == 13


def test_srdf_pairs_are_disabled(tmp_path):
    srdf = tmp_path / "probe.srdf"
    srdf.write_text(
        '<robot name="probe"><disable_collisions link1="base" link2="tip" reason="Never"/></robot>'
    )
    robot = nutarm.Robot.from_urdf(write(tmp_path, "meshes/bracket.obj"), srdf=srdf)
    # "tip" is fixed to "arm": the pair is base–arm, already adjacent, so nothing new.
    pairs = [(p.link1, p.link2, p.reason) for p in robot.disabled_collision_pairs]
    assert ("base", "arm", "adjacent") in pairs


def test_ur5_meshes_from_example_robot_data():
    share = Path(
        str(distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data"))
    )
    urdf = share / "robots/ur_description/urdf/ur5_robot.urdf"
    robot = nutarm.Robot.from_urdf(urdf, tip="tool0", package_dirs={"example-robot-data": share})
    assert len(robot.collision_shapes) == 8
    scene = nutarm.Scene()
    scene.add_sphere("far", 0.1, [5, 0, 0])
    q = np.random.default_rng(0).uniform(-np.pi, np.pi, size=(100, 6))
    d = robot.distance(q, scene, self_collision=False)
    assert np.all(d > 3.5) and np.all(d < 5.0)
