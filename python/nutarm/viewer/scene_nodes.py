"""The scene in the browser: obstacles as the core describes them, each nut as a hexagon
seated at its position with its bolt axis drawn through it, and the clearance witness."""

from __future__ import annotations

import numpy as np

import nutarm
from nutarm.viewer import meshes
from nutarm.viewer.poses import place

OBSTACLE_COLOR = (150, 160, 175)
PLANE_COLOR = (215, 220, 226)
NUT_COLOR = (200, 170, 40)
SELECTED_NUT_COLOR = (40, 170, 90)
AXIS_COLOR = (192, 57, 43)
WITNESS_COLOR = (30, 110, 220)

NUT_RADIUS = 0.02
"""Drawn hexagon's circumradius (m): the scene gives a nut's seat, not its size."""
NUT_THICKNESS = 0.015
BOLT_OUT = 0.12
"""How far (m) the bolt axis is drawn out of the nut toward the tool, and half as far in."""


def bolt_frame(nut: nutarm.Nut) -> np.ndarray:
    """A frame at the nut's seat point with z along its bolt axis."""
    t = np.eye(4)
    t[:3, :3] = meshes.z_to(np.asarray(nut.axis, float))
    t[:3, 3] = nut.position
    return t


class SceneNodes:
    def __init__(self, scene_api, scene: nutarm.Scene) -> None:
        self.obstacles = []
        for o in scene.obstacles:
            v, f = meshes.shape_mesh(o)
            plane = o["type"] == "plane"
            m = scene_api.add_mesh_simple(
                f"/scene/{o['name']}", v, f, color=PLANE_COLOR if plane else OBSTACLE_COLOR,
                opacity=0.6 if plane else 0.85, side="double" if plane else "front",
            )  # fmt: skip
            place(m, np.asarray(o["pose"]))
            self.obstacles.append(m)
        self.nuts = {}
        hv, hf = meshes.prism(NUT_RADIUS, -NUT_THICKNESS, 0.0, 6)
        for n in scene.nuts:
            frame = scene_api.add_frame(f"/nuts/{n.name}", show_axes=False)
            place(frame, bolt_frame(n))
            hexagon = scene_api.add_mesh_simple(
                f"/nuts/{n.name}/hexagon", hv, hf, color=NUT_COLOR, flat_shading=True
            )
            axis = np.array([[[0, 0, -BOLT_OUT / 2], [0, 0, BOLT_OUT]]], np.float32)
            scene_api.add_line_segments(f"/nuts/{n.name}/axis", axis, AXIS_COLOR, thickness=0.004)
            label = scene_api.add_label(
                f"/nuts/{n.name}/label", n.name, position=(0, 0, BOLT_OUT), visible=False
            )
            self.nuts[n.name] = (hexagon, label)
        self.witness = scene_api.add_line_segments(
            "/witness", np.zeros((1, 2, 3), np.float32), WITNESS_COLOR, thickness=0.012,
            visible=False,
        )  # fmt: skip

    def select(self, name: str | None) -> None:
        for n, (hexagon, label) in self.nuts.items():
            hexagon.color = SELECTED_NUT_COLOR if n == name else NUT_COLOR
            label.visible = n == name

    def show_witness(self, pair: tuple[np.ndarray, np.ndarray] | None) -> None:
        if pair is None:
            self.witness.visible = False
            return
        self.witness.points = np.array([pair], np.float32)
        self.witness.visible = True
