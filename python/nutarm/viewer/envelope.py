"""The reach envelope on demand: tool points of postures drawn uniformly within the joint
limits (the sliders' ranges where a joint has none), by the core's batched FK."""

from __future__ import annotations

import numpy as np

import nutarm
from nutarm.viewer.controls import joint_scale, slider_range

SAMPLES = 10_000
ENVELOPE_COLOR = (90, 140, 220)


def reach_points(robot: nutarm.Robot, n: int = SAMPLES, seed: int = 0) -> np.ndarray:
    """(n, 3) tool positions, seeded so every viewer shows the same cloud."""
    ranges = np.array(
        [np.array(slider_range(robot, i)) / joint_scale(k) for i, k in enumerate(robot.joint_types)]
    )
    q = np.random.default_rng(seed).uniform(ranges[:, 0], ranges[:, 1], size=(n, robot.dof))
    return robot.fk(q, limits="ignore")[:, :3, 3]


class Envelope:
    """A checkbox that shows the cloud, computed the first time it is asked for."""

    def __init__(self, gui, scene_api, robot: nutarm.Robot) -> None:
        self._scene, self._robot, self.cloud = scene_api, robot, None
        self.toggle = gui.add_checkbox("reach envelope", False)
        self.toggle.on_update(lambda _e: self.show(self.toggle.value))

    def show(self, visible: bool) -> None:
        if visible and self.cloud is None:
            points = reach_points(self._robot).astype(np.float32)
            self.cloud = self._scene.add_point_cloud(
                "/envelope",
                points,
                ENVELOPE_COLOR,
                point_size=0.006,
                point_shape="circle",
                precision="float32",
            )
        if self.cloud is not None:
            self.cloud.visible = visible
