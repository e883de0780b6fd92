"""``nutarm collide --scene FILE Q...``: the minimum signed distance between the arm at
q and a scene (and itself), and the closest or colliding pairs."""

from __future__ import annotations

import argparse
import math

import nutarm
from nutarm.cli.common import (
    add_command,
    add_model_option,
    add_q_options,
    fmt,
    load_robot,
    print_json,
    q_in_si,
    table,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "collide", help="distance and collisions between the arm at q and a scene")
    p.add_argument("--scene", required=True, metavar="FILE", help="a TOML scene file")
    p.add_argument(
        "--margin",
        type=float,
        default=0.05,
        help="list the pairs closer than this, in m (default 0.05)",
    )
    p.add_argument("--no-self", action="store_true", help="leave out self-collision")
    p.add_argument(
        "--check-base", action="store_true", help="test the base link against the scene too"
    )
    add_q_options(p)
    add_model_option(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    robot = load_robot(args, geometry=True)
    scene = nutarm.Scene.load(args.scene)
    q = q_in_si(robot, args.q, args.rad)
    options = nutarm.CollisionOptions(self_collision=not args.no_self, check_base=args.check_base)
    d = robot.distance(q, scene, limits=args.limits, options=options)
    pairs = robot.contacts(q, scene, margin=max(args.margin, 0.0), options=options)
    if not pairs and math.isfinite(d):
        # Nothing within the margin: show the closest pair.
        pairs = robot.contacts(q, scene, margin=d, options=options)[:1]
    if args.json:
        print_json(
            {"scene": args.scene, "q": q, "distance_m": d, "collides": d <= 0, "pairs": pairs}
        )
        return 0
    state = "COLLIDING (penetration depth)" if d <= 0 else "clear"
    print(f"scene {args.scene}: {len(scene)} obstacles")
    print(f"minimum distance: {fmt(d)} m, {state}")
    if pairs:
        rows = [
            [c["shape"], c["link"], c["other"], c["other_link"] or "(scene)", fmt(c["distance"])]
            for c in pairs
        ]
        print(table(["shape", "link", "other", "other link", "distance m"], rows))
    return 0
