"""URDF visual meshes in the viewer: every `<visual>` of UR5 and Panda (COLLADA files
under package:// names) is drawn on the link node that carries it, at the pose the
core's forward kinematics gives its URDF link times the visual's `<origin>` (read here
with the standard library's XML parser, independently of the core's reader); a visual
that cannot be drawn leaves the collision geometry, and says why."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from viewer_helpers import PANDA, UR5, robots, viewing

import nutarm
from nutarm import lie
from nutarm.viewer import visuals
from nutarm.viewer.poses import pose_of

TOL = 1e-6


def origin(element) -> np.ndarray:
    """An element's <origin xyz rpy> as a 4×4 (identity when absent)."""
    t = np.eye(4)
    o = element.find("origin")
    if o is not None:
        t[:3, :3] = lie.rpy_to_rotation([float(x) for x in o.get("rpy", "0 0 0").split()])
        t[:3, 3] = [float(x) for x in o.get("xyz", "0 0 0").split()]
    return t


def visual_origins(path) -> list[tuple[str, np.ndarray]]:
    """(URDF link, visual origin) of every <visual>, in file order."""
    root = ET.parse(path).getroot()
    return [(link.get("name"), origin(v)) for link in root.findall("link")
            for v in link.findall("visual")]  # fmt: skip


@pytest.mark.parametrize("which", [UR5, PANDA], ids=["ur5", "panda"])
def test_every_visual_rides_its_link_at_fk(which):
    path, tip = robots() / which[0], which[1]
    robot = nutarm.Robot.from_urdf(path, tip=tip)
    expected = visual_origins(path)
    if which is PANDA:  # the fingers hang off panda_hand below the chain's tip
        assert {link for link, _ in expected} >= {"panda_leftfinger", "panda_hand"}
    with viewing(robot, urdf=path, tip=tip) as v:
        assert v.drawn == "visual" and v.drawing_note is None
        parts, nodes = v.robot_nodes.parts, v.robot_nodes.meshes
        assert [p.name.split("/")[0] for p in parts] == [link for link, _ in expected]
        assert all(len(p.faces) > 500 for p in parts)  # the DAE meshes, not boxes
        lo, hi = np.maximum(robot.limits.T[0], -math.pi), np.minimum(robot.limits.T[1], math.pi)
        for q in np.random.default_rng(5).uniform(lo, hi, size=(4, robot.dof)):
            v.q = q
            for (link, o), p, node in zip(expected, parts, nodes, strict=True):
                drawn = pose_of(v.robot_nodes.links[p.link]) @ pose_of(node)
                np.testing.assert_allclose(drawn, robot.fk(q, link=link) @ o, atol=TOL)


def test_a_urdf_of_primitives_keeps_sizes_and_material_colours(tmp_path):
    urdf = tmp_path / "two.urdf"
    urdf.write_text("""<robot name="two">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base"><visual><origin xyz="0 0 0.1"/>
    <geometry><box size="0.2 0.3 0.2"/></geometry><material name="blue"/></visual></link>
  <link name="arm"><visual><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.04" length="0.5"/></geometry>
    <material name="own"><color rgba="1 0.5 0 1"/></material></visual></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>""")
    parts = visuals.load_visuals(urdf)
    assert [(p.link, p.color) for p in parts] == [(0, (0, 0, 255)), (1, (255, 128, 0))]
    box, cylinder = parts
    np.testing.assert_allclose(np.ptp(box.vertices, axis=0), [0.2, 0.3, 0.2], atol=1e-7)
    assert np.ptp(cylinder.vertices[:, 2]) == pytest.approx(0.5, abs=1e-7)  # along z
    robot = nutarm.Robot.from_urdf(urdf)
    with viewing(robot, urdf=urdf) as v:
        v.q = [0.7]
        tip = pose_of(v.robot_nodes.links[1]) @ pose_of(v.robot_nodes.meshes[1])
        # The cylinder's axis (its z) lies along the arm's x at yaw 0.7.
        np.testing.assert_allclose(tip[:3, 2], [math.cos(0.7), math.sin(0.7), 0], atol=1e-9)


def test_package_names_resolve_through_package_dirs_or_a_folder_above(tmp_path):
    urdf = tmp_path / "pkg_a" / "urdf" / "r.urdf"
    assert visuals.resolve("package://pkg_a/m/x.stl", urdf, {}) == tmp_path / "pkg_a/m/x.stl"
    assert visuals.resolve("package://q/x.dae", urdf, {"q": "/opt/q"}) == visuals.Path(
        "/opt/q/x.dae"
    )
    assert visuals.resolve("meshes/x.obj", urdf, {}) == urdf.parent / "meshes/x.obj"
    with pytest.raises(visuals.VisualError, match="the package 'nowhere' is not in package_dirs"):
        visuals.resolve("package://nowhere/x.stl", urdf, {})


def test_a_missing_mesh_falls_back_to_the_collision_geometry_and_says_why(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text("""<robot name="r">
  <link name="a"><visual><geometry><mesh filename="gone.stl"/></geometry></visual>
    <collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="b"><collision><geometry><box size="0.1 0.1 0.4"/></geometry></collision></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>""")
    robot = nutarm.Robot.from_urdf(urdf)
    with viewing(robot, urdf=urdf) as v:
        assert v.drawn == "collision"
        assert "gone.stl" in v.drawing_note
        assert len(v.robot_nodes.parts) == len(robot.collision_shapes) == 2


def test_visuals_of_another_chain_are_not_drawn_on_this_robot():
    path = robots() / UR5[0]
    robot = nutarm.Robot.from_urdf(path, tip="tool0")
    with viewing(robot, urdf=path, tip="wrist_3_link") as v:
        assert v.drawn == "stick"  # this URDF's collision meshes need package_dirs
        assert "its chain is not this robot's" in v.drawing_note


def test_a_collada_file_with_a_dtd_is_refused(tmp_path):
    dae = tmp_path / "bomb.dae"
    dae.write_text('<?xml version="1.0"?><!DOCTYPE x [<!ENTITY a "aaaa">]><COLLADA/>')
    with pytest.raises(visuals.VisualError, match="DTD"):
        visuals.mesh_file(dae, [1, 1, 1])


def test_a_bad_visual_names_the_file_and_line(tmp_path):
    urdf = tmp_path / "bad.urdf"
    urdf.write_text('<robot name="r">\n<link name="a">\n<visual/>\n</link>\n</robot>')
    with pytest.raises(
        nutarm.ParseError, match=r"bad.urdf: line 3, .*a <visual> needs a <geometry>"
    ):
        nutarm.Robot.urdf_visuals(urdf)


def test_visuals_of_a_link_in_contact_turn_red(tmp_path):
    from nutarm.viewer.robot_nodes import CONTACT_COLOR

    urdf = tmp_path / "stick.urdf"
    urdf.write_text("""<robot name="r">
  <link name="a"/>
  <link name="b">
    <visual><origin xyz="0.5 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></visual>
    <collision><origin xyz="0.5 0 0"/><geometry><box size="1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>""")
    robot = nutarm.Robot.from_urdf(urdf, package_dirs={})
    scene = nutarm.Scene()
    scene.add_sphere("ball", 0.1, (0.8, 0.0, 0.0))  # on the bar at q = 0, clear at q = 1.5
    with viewing(robot, scene, urdf=urdf) as v:
        assert v.drawn == "visual"
        for q, red in ((0.0, True), (1.5, False)):
            v.q = [q]
            assert bool(robot.collides([q], scene)) == red
            assert v.robot_nodes.red_links() == ({1} if red else set())
            color = tuple(v.robot_nodes.meshes[0].color)
            assert (color == CONTACT_COLOR) == red
