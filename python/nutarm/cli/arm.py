"""The arm of the commands that take a scene (``task``, ``plan``, ``size``, ``view``,
``place``): the built-in arm's ``--lengths``, ``--masses``, ``--travel`` and ``--efforts``,
where it is mounted (``--base X Y Z YAW``, else the scene's ``[base]``), and the loud line
when its efforts are unlimited."""

from __future__ import annotations

import argparse

import numpy as np

import nutarm
from nutarm.cli.common import UsageError, base_pose, load_robot

SHAPE_FLAGS = ("lengths", "masses", "travel")
"""Flags that build the built-in arm (a --model has its own)."""

LIMIT_FLAGS = ("efforts", "velocities", "accelerations")


def add_arm_options(p: argparse.ArgumentParser, efforts: bool = True) -> None:
    """--lengths, --masses, --travel, and --efforts unless the command has it already."""
    p.add_argument(
        "--lengths",
        nargs=3,
        type=float,
        metavar=("L0", "L1", "L3"),
        help="built-in arm: L0 L1 L3, m (default 0.5 1.1 0.5)",
    )
    p.add_argument(
        "--masses",
        nargs=3,
        type=float,
        metavar="KG",
        help="built-in arm: point masses at the shoulder, elbow and tool, kg "
        "(default 0.05 0.1 0.05)",
    )
    p.add_argument(
        "--travel", type=float, metavar="M", help="built-in arm: slider travel, m (default 1)"
    )
    if efforts:
        p.add_argument(
            "--efforts",
            nargs="+",
            type=float,
            metavar="X",
            help="effort limits per joint, N·m (N for the slider) (default: unlimited)",
        )


def robot(args: argparse.Namespace, geometry: bool = False) -> nutarm.Robot:
    """The arm: --model, else the built-in one with any of the shape and limit flags.
    ``geometry``: the command checks collisions (a URDF must bring its meshes)."""
    given = {k: getattr(args, k, None) for k in SHAPE_FLAGS + LIMIT_FLAGS}
    given = {k: v for k, v in given.items() if v is not None}
    if not given:
        return load_robot(args, geometry=geometry)
    if args.model is not None:
        flags = ", ".join(f"--{k}" for k in given)
        raise UsageError(f"{flags} set the built-in arm; a --model has its own")
    load_robot(args)  # the usage checks of --base and --tip
    shape = {k: tuple(given.pop(k)) for k in ("lengths", "masses") if k in given}
    return nutarm.nut_arm(**shape, **given)


def mounted(arm: nutarm.Robot, scene: nutarm.Scene | None, args: argparse.Namespace):
    """The arm at --base X Y Z YAW, else at the scene's [base], else where it is."""
    pose = base_pose(args)
    if pose is None and scene is not None:
        pose = scene.base
    return arm if pose is None else arm.with_base(pose)


def unlimited_note(arm: nutarm.Robot) -> str | None:
    """A loud line when no joint has an effort limit: no margin can then say anything."""
    limits = np.asarray(arm.effort_limits, dtype=float)
    if np.isfinite(limits).any():
        return None
    return (
        "NOTE: the arm's effort limits are unlimited, so no margin is checked "
        "(give --efforts, one per joint, N·m or N)"
    )
