"""``nutarm jacobian Q... [--frame F]``: the geometric Jacobian, rows (ω, v)."""

from __future__ import annotations

import argparse

import numpy as np

from nutarm.cli.common import (
    add_command,
    add_model_option,
    add_q_options,
    fmt,
    joint_units,
    print_json,
    q_in_user_units,
    robot_at_q,
    table,
)

ROWS = ["ωx", "ωy", "ωz", "vx", "vy", "vz"]


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "jacobian", help="the Jacobian at q, rows (ω, v)")
    add_q_options(p)
    p.add_argument(
        "--frame",
        choices=["space", "body", "world"],
        default="space",
        help="space: spatial twist in the base frame (default); body: tool frame; "
        "world: tool-origin velocity in base axes",
    )
    add_model_option(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    robot, q = robot_at_q(args)
    j = robot.jacobian(q, args.frame, limits="ignore")
    rank = int(np.linalg.matrix_rank(j, tol=1e-10))
    if args.json:
        print_json(
            {
                "q": q_in_user_units(robot, q, args.rad),
                "units": {
                    "q": joint_units(robot, args.rad),
                    "jacobian": "ω rows rad/s, v rows m/s, per rad/s or m/s of each joint",
                },
                "frame": args.frame,
                "jacobian": j,
                "rank": rank,
            }
        )
        return 0
    print(f"{args.frame} Jacobian (columns: joints; ω rows in rad/s, v rows in m/s per unit q̇):")
    rows = [[name] + [fmt(v) for v in j[i]] for i, name in enumerate(ROWS)]
    print(table([""] + robot.joint_names, rows))
    print(f"rank {rank} of {robot.dof}")
    return 0
