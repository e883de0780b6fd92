"""``nutarm statics Q... [--wrench M F] [--frame F] [--g G]``: joint efforts holding the arm."""

from __future__ import annotations

import argparse

import numpy as np

from nutarm.cli.common import (
    add_command,
    add_model_option,
    add_q_options,
    effort_units,
    fmt,
    joint_units,
    print_json,
    q_in_user_units,
    robot_at_q,
    table,
)

FRAME_HELP = (
    "the frame the wrench is expressed in: world (default) = applied at the tool point, "
    "base axes (what 'press 10 N down at the tool' means); space = moment about the base "
    "origin; body = tool frame"
)


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub, "statics", help="joint efforts against gravity and a tool wrench (τ = Jᵀ F)"
    )
    add_q_options(p)
    p.add_argument(
        "--wrench",
        nargs=6,
        type=float,
        metavar=("MX", "MY", "MZ", "FX", "FY", "FZ"),
        help="the wrench (mx my mz in N·m, fx fy fz in N) the tool applies to its environment "
        "(default: none, gravity alone)",
    )
    p.add_argument("--frame", choices=["space", "body", "world"], default="world", help=FRAME_HELP)
    p.add_argument("--g", type=float, default=9.81, help="gravity along −z in m/s² (default 9.81)")
    add_model_option(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    robot, q = robot_at_q(args)
    gravity = robot.gravity_torques(q, args.g, limits="ignore")
    wrench = np.zeros(6) if args.wrench is None else np.array(args.wrench)
    tool = robot.joint_torques(q, wrench, args.frame, limits="ignore")
    total = gravity + tool
    if args.json:
        print_json(
            {
                "q": q_in_user_units(robot, q, args.rad),
                "units": {
                    "q": joint_units(robot, args.rad),
                    "g": "m/s²",
                    "wrench": ["N·m"] * 3 + ["N"] * 3,
                    "torques": effort_units(robot),
                },
                "g": args.g,
                "wrench": wrench,
                "frame": args.frame,
                "gravity_torques": gravity,
                "wrench_torques": tool,
                "total": total,
            }
        )
        return 0
    w = ", ".join(f"{v:g}" for v in wrench)
    print(f"joint efforts (g = {args.g} m/s² along −z; wrench ({w}) in the {args.frame} frame):")
    rows = [
        [name, unit, fmt(g), fmt(t), fmt(s)]
        for name, unit, g, t, s in zip(
            robot.joint_names, effort_units(robot), gravity, tool, total, strict=True
        )
    ]
    print(table(["joint", "unit", "gravity", "wrench", "total"], rows))
    return 0
