"""The robot in the browser: one scene node per link frame carrying that link's drawn
parts (its URDF visual meshes where the viewer has them, else its collision shapes), a
tool frame, and for a robot with neither a stick figure through the joint frames. Moving
the arm only moves the link nodes (the parts ride along)."""

from __future__ import annotations

import numpy as np

import nutarm
from nutarm.viewer import meshes
from nutarm.viewer.poses import place
from nutarm.viewer.readout import Readout
from nutarm.viewer.visuals import VisualMesh

LINK_COLOR = (224, 122, 31)
CONTACT_COLOR = (220, 30, 30)
STICK_COLOR = (60, 60, 60)


def collision_parts(robot: nutarm.Robot) -> list[VisualMesh]:
    """The robot's collision shapes as parts to draw, in the links' colour."""
    parts = []
    for s in robot.collision_shapes:
        v, f = meshes.shape_mesh(s)
        parts.append(
            VisualMesh(s["name"], s["link"], s["link_name"], np.asarray(s["pose"], float),
                       v, f, LINK_COLOR)
        )  # fmt: skip
    return parts


class RobotNodes:
    def __init__(self, scene_api, robot: nutarm.Robot, parts: list[VisualMesh]) -> None:
        self.parts = parts
        # /robot/link0 is the base; link k > 0 is fk_frames' k-1; the tool last.
        self.links = [
            scene_api.add_frame(f"/robot/link{k}", show_axes=False) for k in range(robot.dof + 1)
        ]
        self.meshes = []
        for k, p in enumerate(parts):
            m = scene_api.add_mesh_simple(
                f"/robot/link{p.link}/part{k}", p.vertices, p.faces, color=p.color
            )
            place(m, p.pose)
            self.meshes.append(m)
        self.base = scene_api.add_frame("/base_frame", axes_length=0.2, axes_radius=0.008)
        self.tool = scene_api.add_frame("/robot/tool", axes_length=0.12, axes_radius=0.005)
        self.stick = None
        if not parts:
            self.stick = scene_api.add_line_segments(
                "/robot/stick", np.zeros((robot.dof + 1, 2, 3), np.float32), STICK_COLOR,
                thickness=0.02,
            )  # fmt: skip

    def update(self, r: Readout) -> None:
        for node, frame in zip(self.links, r.frames[:-1], strict=True):
            place(node, frame)
        place(self.tool, r.frames[-1])
        for p, m in zip(self.parts, self.meshes, strict=True):
            m.color = CONTACT_COLOR if p.link_name in r.touching else p.color
        if self.stick is not None:
            origins = r.frames[:, :3, 3]
            self.stick.points = np.stack([origins[:-1], origins[1:]], axis=1).astype(np.float32)

    def red_links(self) -> set[int]:
        """The link indices drawn in the contact colour."""
        return {p.link for p, m in zip(self.parts, self.meshes, strict=True)
                if tuple(m.color) == CONTACT_COLOR}  # fmt: skip
