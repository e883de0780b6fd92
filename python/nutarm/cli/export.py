"""``nutarm export --format mjcf --out FILE [--scene SCENE] [--model FILE]``: the arm (and
a scene) in another engine's format. MJCF: MuJoCo's, meshes as OBJ files beside it
(``nutarm.sim.mjcf``); the built-in arm takes ``--efforts`` for its actuators' ranges."""

from __future__ import annotations

import argparse

import nutarm
from nutarm.cli.common import UsageError, add_command, add_model_option, load_robot

FORMATS = ("mjcf",)


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "export", help="write the arm (and a scene) as MuJoCo MJCF")
    p.add_argument("--format", choices=FORMATS, required=True, help="the file format")
    p.add_argument("--out", metavar="FILE", required=True, help="the file to write")
    p.add_argument("--scene", metavar="SCENE", help="a TOML scene: obstacles and nuts")
    p.add_argument(
        "--efforts",
        nargs="+",
        type=float,
        metavar="X",
        help="the built-in arm's effort limits, N·m (N for the slider) (default: unlimited)",
    )
    p.add_argument(
        "--timestep", type=float, default=0.001, help="the simulation step, s (default 0.001)"
    )
    add_model_option(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if args.efforts is not None and args.model is not None:
        raise UsageError("--efforts sets the built-in arm's limits")
    robot = load_robot(args) if args.efforts is None else nutarm.nut_arm(efforts=args.efforts)
    scene = nutarm.Scene.load(args.scene) if args.scene else None
    path = robot.to_mjcf(args.out, scene, timestep=args.timestep)
    shapes = len(robot.collision_shapes)
    what = f"{robot.dof} joints, {shapes} collision shapes"
    if scene is not None:
        what += f", {len(scene.obstacles)} obstacles, {len(scene.nuts)} nuts"
    print(f"wrote {path} ({what})")
    return 0
