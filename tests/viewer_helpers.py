"""What the viewer tests share: example-robot-data's arms, and a viewer that closes."""

from __future__ import annotations

import contextlib
from importlib.metadata import distribution
from pathlib import Path

import nutarm


def robots() -> Path:
    where = distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots"
    )
    return Path(str(where))


UR5 = ("ur_description/urdf/ur5_robot.urdf", "tool0")
PANDA = ("panda_description/urdf/panda.urdf", "panda_hand")


def urdf_arm(which: tuple[str, str]) -> nutarm.Robot:
    return nutarm.Robot.from_urdf(robots() / which[0], tip=which[1])


@contextlib.contextmanager
def viewing(robot, scene=None, **kwargs):
    v = nutarm.view(robot, scene, open_browser=False, **kwargs)
    try:
        yield v
    finally:
        v.close()
