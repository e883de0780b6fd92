"""``nutarm check --scene FILE``: reads a scene (every error names its file, line and key)
and summarises it: obstacles by type, nuts, and the arm's clearance at home."""

from __future__ import annotations

import argparse
from collections import Counter

import numpy as np

import nutarm
from nutarm.cli.common import fmt, load_robot, print_json


def run(args: argparse.Namespace) -> int:
    scene = nutarm.Scene.load(args.scene)
    robot = load_robot(args, geometry=True)
    kinds = Counter(o["type"] for o in scene.obstacles)
    home = np.zeros(robot.dof)
    report: dict[str, object] = {
        "scene": args.scene,
        "obstacles": len(scene),
        "types": dict(kinds),
        "nuts": [n.name for n in scene.nuts],
    }
    if robot.collision_shapes:
        report["home_distance_m"] = robot.distance(home, scene, limits="ignore")
    if args.json:
        print_json(report)
        return 0
    print(f"{args.scene}: a valid scene")
    types = ", ".join(f"{n} {k}" for k, n in sorted(kinds.items()))
    print(f"  {len(scene)} obstacles ({types})")
    print(f"  {len(scene.nuts)} nuts" + (f": {', '.join(report['nuts'])}" if scene.nuts else ""))
    if "home_distance_m" in report:
        d = report["home_distance_m"]
        state = "colliding" if d <= 0 else "clear"
        print(f"  the arm at home: minimum distance {fmt(d)} m ({state})")
    return 0
