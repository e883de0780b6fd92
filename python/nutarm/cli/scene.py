"""``nutarm scene FILE --out scene.png``: side and top views of a scene with the arm at home."""

from __future__ import annotations

import argparse

import numpy as np

import nutarm
from nutarm.cli.common import add_command, add_model_option, fmt, load_robot


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "scene", help="draw a scene with the arm at home (side and top views)")
    p.add_argument("file", metavar="FILE", help="a TOML scene file")
    p.add_argument("--out", default="scene.png", help="the image to write (default scene.png)")
    add_model_option(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from nutarm.drawing import scene_view

    scene = nutarm.Scene.load(args.file)
    robot = load_robot(args)
    home = np.zeros(robot.dof)
    title = f"{args.file}: {len(scene)} obstacles, {len(scene.nuts)} nuts"
    if robot.collision_shapes:
        title += f"; arm at home, minimum distance {fmt(robot.distance(home, scene), 3)} m"
    fig = scene_view.draw(scene, robot, home, title)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0
