"""A browser viewer of a robot in a scene, on viser: drag the tool, watch the arm follow
by IK, the clearance and the efforts. `view(robot, scene)` starts one."""

from nutarm.viewer.app import Viewer, view

__all__ = ["Viewer", "view"]
