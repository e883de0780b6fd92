"""The robot (and a scene) as MuJoCo MJCF: ``robot.to_mjcf(path, scene)``.

Every number comes from the core: the joints' placements and axes
(``joint_placements``, ``joint_axes``), each link's merged inertia (``link_inertias``),
the named link frames, the collision shapes in their links' frames, the effort limits,
the scene's obstacles and nuts. The writer only spells them in MJCF:

- a static ``<body name="link0">`` for the base (static geoms do not collide with the
  world's, as nutarm does not check the base against the scene), then one
  ``<body name="linkK">`` per moving link K = 1 … dof, at joint K − 1's placement in its
  parent, carrying the joint (``hinge`` or ``slide`` along the axis through the
  body origin), so MuJoCo's body frames are nutarm's link frames;
- ``<inertial>`` with the merged mass, centre of mass and full rotational inertia;
  the compiler's ``inertiafromgeom="false"`` keeps the geoms from adding mass, and
  ``boundmass``/``boundinertia`` (``MIN_INERTIA``) give the links that carry no or only
  point masses the positive mass and inertia MuJoCo requires of a moving body;
- collision primitives as MuJoCo primitives (box half sizes, cylinder half length,
  capsule ``fromto``, a half-space as a ``plane``), convex hulls and triangle meshes as
  OBJ files in ``<stem>_meshes/`` beside the file (MuJoCo collides a mesh as its
  convex hull);
- the scene's obstacles (``scene:<name>``) as geoms of the world body, nuts as
  sites ``nut:<name>`` whose z axis is the nut's axis, a site per named link frame;
- nutarm's disabled self-collision pairs as ``<exclude>`` (MuJoCo's own parent filter
  is turned off, so the two check the same pairs);
- a ``motor`` per joint (gear 1: control = joint effort) whose force and control ranges
  are the joint's effort limit; joint armature from ``armature``;
- with ``drives`` (a catalogue ``Drive`` per joint, or None), a driven joint's motor
  has the drive's gear N·η (control = motor torque, N·m, or force for a linear drive;
  the joint gets N·η times it, as the catalogue's ``peak_out``), force and control
  ranges ± the drive's peak torque, and the joint's armature gains the rotor's J·N²
  (``Drive.armature``, as ``nutarm.motion.sizing.with_drives`` adds it).

A helical joint has no MJCF counterpart (ModelError).
"""

from __future__ import annotations

import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from nutarm import ModelError
from nutarm.lie import rotation_to_quaternion

if TYPE_CHECKING:
    from nutarm import Robot, Scene
    from nutarm.motion.catalogue import Drive

MIN_INERTIA = 1e-12
"""kg and kg·m²: the least mass and principal inertia MuJoCo is given for a moving body
(its bound is 1e-15); well below the 1e-9 the comparisons hold to."""

SCENE_PREFIX = "scene:"
"""Obstacle geoms are named ``scene:<name>`` (robot shapes keep their names)."""
ROBOT_RGBA = "0.85 0.55 0.2 1"
SCENE_RGBA = "0.6 0.62 0.66 1"
FLOOR_RGBA = "0.85 0.83 0.78 1"


def num(x: float) -> str:
    """The shortest text that reads back to exactly ``x``."""
    x = float(x)
    return repr(0.0 if x == 0.0 else x)


def nums(v: ArrayLike) -> str:
    return " ".join(num(x) for x in np.ravel(v))


def quat(rot: np.ndarray) -> str:
    """MuJoCo's (w, x, y, z) of a rotation, by the core's (x, y, z, w)."""
    x, y, z, w = rotation_to_quaternion(rot)
    return nums([w, x, y, z])


def place(el: ET.Element, pose: np.ndarray) -> None:
    el.set("pos", nums(pose[:3, 3]))
    el.set("quat", quat(pose[:3, :3]))


def gravity_vector(gravity: float | ArrayLike | None) -> np.ndarray:
    """As nutarm's dynamics take g: None is 9.81 along −z, a number is along −z."""
    if gravity is None:
        return np.array([0.0, 0.0, -9.81])
    g = np.asarray(gravity, dtype=float)
    return np.array([0.0, 0.0, -float(g)]) if g.ndim == 0 else g.reshape(3)


class _Meshes:
    """The OBJ files written beside the MJCF, and their <asset> entries."""

    def __init__(self, folder: Path, asset: ET.Element):
        self.folder, self.asset, self.count = folder, asset, 0

    def add(self, name: str, vertices: ArrayLike, faces: ArrayLike | None) -> str:
        self.folder.mkdir(parents=True, exist_ok=True)
        self.count += 1
        mesh = f"m{self.count}_{re.sub(r'[^A-Za-z0-9_.-]', '_', name)}"
        lines = [f"v {nums(v)}" for v in np.asarray(vertices, dtype=float)]
        if faces is not None:
            lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in np.asarray(faces)]
        (self.folder / f"{mesh}.obj").write_text("\n".join(lines) + "\n")
        ET.SubElement(self.asset, "mesh", name=mesh, file=f"{mesh}.obj")
        return mesh


def _geom(parent: ET.Element, shape: dict, meshes: _Meshes, name: str, moving: bool) -> None:
    """One nutarm shape (a collision shape or an obstacle) as a geom ``name`` in
    ``parent``."""
    pose = np.asarray(shape["pose"], dtype=float)
    rgba = SCENE_RGBA if name.startswith(SCENE_PREFIX) else ROBOT_RGBA
    g = ET.SubElement(parent, "geom", name=name, rgba=rgba)
    kind = shape["type"]
    if kind == "capsule":
        # fromto is in the body's frame: the segment's ends placed by the shape's pose.
        ends = [pose[:3, :3] @ np.asarray(shape[k], dtype=float) + pose[:3, 3] for k in "ab"]
        g.attrib.update(type="capsule", fromto=nums(ends), size=num(shape["radius"]))
        return
    if kind == "plane":
        if moving:
            raise ModelError(f"shape '{shape['name']}': MuJoCo allows planes only on the world")
        normal = pose[:3, :3] @ np.asarray(shape["normal"], dtype=float)
        g.attrib.update(type="plane", size="0 0 1", pos=nums(pose[:3, 3]), zaxis=nums(normal))
        g.set("rgba", FLOOR_RGBA)
        return
    place(g, pose)
    if kind == "box":
        g.attrib.update(type="box", size=nums(0.5 * np.asarray(shape["size"], dtype=float)))
    elif kind == "sphere":
        g.attrib.update(type="sphere", size=num(shape["radius"]))
    elif kind == "cylinder":
        g.attrib.update(type="cylinder", size=nums([shape["radius"], 0.5 * shape["length"]]))
    elif kind == "convex":
        g.attrib.update(type="mesh", mesh=meshes.add(shape["name"], shape["points"], None))
    elif kind == "mesh":
        mesh = meshes.add(shape["name"], shape["vertices"], shape["triangles"])
        g.attrib.update(type="mesh", mesh=mesh)
    else:
        raise ModelError(f"shape '{shape['name']}': no MJCF geom for type '{kind}'")


def _joint_inertial(body: ET.Element, inertia) -> None:
    if inertia is None:
        return
    mass, com = inertia.mass, inertia.com
    i = np.asarray(inertia.rotational, dtype=float)
    full = [i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2]]
    ET.SubElement(
        body,
        "inertial",
        pos=nums(com),
        mass=num(max(mass, MIN_INERTIA)),
        fullinertia=nums(full),
    )


def _armature(robot: Robot, armature: Sequence[float] | None) -> np.ndarray:
    """The joints' armature (kg·m² or kg): as given, else the model's if the binding
    has it, else 0."""
    if armature is None:
        armature = getattr(robot, "armature", None)
    if armature is None:
        return np.zeros(robot.dof)
    a = np.asarray(armature, dtype=float)
    if a.shape != (robot.dof,) or not np.all(np.isfinite(a)) or np.any(a < 0):
        raise ModelError(f"armature must be {robot.dof} finite values ≥ 0, got {a.tolist()}")
    return a


def _drives(robot: Robot, drives: Sequence[Drive | None] | None) -> list[Drive | None]:
    """One drive (or None) per joint, of the joint's kind."""
    if drives is None:
        return [None] * robot.dof
    drives = list(drives)
    if len(drives) != robot.dof:
        raise ModelError(f"drives has {len(drives)} entries, the arm has {robot.dof} joints")
    for jname, kind, d in zip(robot.joint_names, robot.joint_types, drives, strict=True):
        want = "linear" if kind == "prismatic" else "rotary"
        if d is not None and d.kind != want:
            raise ModelError(f"joint '{jname}' is {kind}: drive '{d.name}' is {d.kind}")
    return drives


def mjcf_text(
    robot: Robot,
    scene: Scene | None = None,
    *,
    name: str = "robot",
    timestep: float = 0.001,
    gravity: float | ArrayLike | None = None,
    armature: Sequence[float] | None = None,
    drives: Sequence[Drive | None] | None = None,
    mesh_folder: Path | None = None,
    mesh_dir: str = ".",
) -> str:
    """The MJCF text (see the module); OBJ meshes go to ``mesh_folder`` (``mesh_dir``
    as the file names them)."""
    for jname, kind in zip(robot.joint_names, robot.joint_types, strict=True):
        if kind == "helical":
            raise ModelError(f"joint '{jname}' is helical: MJCF has no helical joint")
    if not (np.isfinite(timestep) and timestep > 0):
        raise ModelError(f"timestep must be a positive number of seconds, got {timestep}")
    chosen = _drives(robot, drives)
    arm = _armature(robot, armature) + [d.armature if d else 0.0 for d in chosen]
    root = ET.Element("mujoco", model=name)
    ET.SubElement(
        root,
        "compiler",
        angle="radian",
        meshdir=mesh_dir,
        inertiafromgeom="false",
        boundmass=num(MIN_INERTIA),
        boundinertia=num(MIN_INERTIA),
    )
    option = ET.SubElement(
        root,
        "option",
        timestep=num(timestep),
        gravity=nums(gravity_vector(gravity)),
        integrator="implicitfast",
    )
    ET.SubElement(option, "flag", filterparent="disable")
    # The offscreen framebuffer a rendered frame needs (MuJoCo's default is 640×480).
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "global", offwidth="1280", offheight="960")
    asset = ET.SubElement(root, "asset")
    ET.SubElement(
        asset,
        "texture",
        type="skybox",
        builtin="gradient",
        rgb1="0.55 0.65 0.8",
        rgb2="0.95 0.95 0.97",
        width="64",
        height="64",
    )
    meshes = _Meshes(mesh_folder or Path("."), asset)
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(
        world,
        "light",
        name="sun",
        pos="0 0 4",
        dir="0 0 -1",
        directional="true",
        castshadow="false",
    )
    shapes = robot.collision_shapes
    # The base is a static body of its own, not the world: nutarm's disabled pairs name
    # it, and excluding them must not exclude the scene's obstacles on the world.
    bodies = [ET.SubElement(world, "body", name="link0")]
    placements, axes = robot.joint_placements, robot.joint_axes
    inertias = robot.link_inertias
    limits, efforts = robot.limits, robot.effort_limits
    for k in range(robot.dof):
        body = ET.SubElement(bodies[-1], "body", name=f"link{k + 1}")
        place(body, placements[k])
        _joint_inertial(body, inertias[k + 1])
        j = ET.SubElement(
            body,
            "joint",
            name=robot.joint_names[k],
            type="slide" if robot.joint_types[k] == "prismatic" else "hinge",
            pos="0 0 0",
            axis=nums(axes[k]),
            armature=num(arm[k]),
            damping="0",
            frictionloss="0",
        )
        lo, hi = limits[k]
        if np.isfinite(lo) and np.isfinite(hi):
            j.attrib.update(limited="true", range=nums([lo, hi]))
        else:
            j.set("limited", "false")
        bodies.append(body)
    for s in shapes:
        _geom(bodies[s["link"]], s, meshes, s["name"], s["link"] > 0)
    for frame in robot.link_frames:
        site = ET.SubElement(bodies[frame.link], "site", name=f"frame:{frame.name}", size="0.005")
        place(site, np.asarray(frame.offset))
    if scene is not None:
        for o in scene.obstacles:
            _geom(world, o, meshes, SCENE_PREFIX + o["name"], False)
        for nut in scene.nuts:
            ET.SubElement(
                world,
                "site",
                name=f"nut:{nut.name}",
                pos=nums(nut.position),
                zaxis=nums(nut.axis),
                size="0.01",
                rgba="0.1 0.7 0.2 1",
            )
    _excludes(root, robot, shapes)
    act = ET.SubElement(root, "actuator")
    for jname, e, d in zip(robot.joint_names, efforts, chosen, strict=True):
        gear, e = (1.0, e) if d is None else (d.ratio * d.efficiency, d.peak_torque)
        m = ET.SubElement(act, "motor", name=jname, joint=jname, gear=num(gear))
        if np.isfinite(e):
            span = nums([-e, e])
            m.attrib.update(
                ctrllimited="true", ctrlrange=span, forcelimited="true", forcerange=span
            )
        else:
            m.attrib.update(ctrllimited="false", forcelimited="false")
    ET.indent(root)
    return "<!-- Written by nutarm (Robot.to_mjcf). -->\n" + ET.tostring(root, "unicode") + "\n"


def _excludes(root: ET.Element, robot: Robot, shapes: list[dict]) -> None:
    """nutarm's disabled link pairs, by the links' bodies."""
    index = {s["link_name"]: s["link"] for s in shapes}
    contact = ET.SubElement(root, "contact")
    for pair in robot.disabled_collision_pairs:
        a, b = pair.link1, pair.link2
        if a in index and b in index and index[a] != index[b]:
            ET.SubElement(contact, "exclude", body1=f"link{index[a]}", body2=f"link{index[b]}")


def to_mjcf(
    robot: Robot,
    path: str | os.PathLike[str],
    scene: Scene | None = None,
    *,
    name: str = "robot",
    timestep: float = 0.001,
    gravity: float | ArrayLike | None = None,
    armature: Sequence[float] | None = None,
    drives: Sequence[Drive | None] | None = None,
) -> str:
    """Write the robot (and ``scene``) as MJCF at ``path``, its meshes as OBJ files in
    ``<stem>_meshes/`` beside it; returns the path. ``gravity`` as nutarm's dynamics take
    it (default 9.81 m/s² along −z); ``armature`` per joint (kg·m² or kg; default the
    model's, else 0); ``drives`` a catalogue drive (or None) per joint, for its motor's
    gear and range and its rotor's armature. See ``nutarm.sim.mjcf``."""
    path = Path(path)
    folder = f"{path.stem}_meshes"
    text = mjcf_text(
        robot,
        scene,
        name=name,
        timestep=timestep,
        gravity=gravity,
        armature=armature,
        drives=drives,
        mesh_folder=path.parent / folder,
        mesh_dir=folder,
    )
    path.write_text(text)
    return str(path)
