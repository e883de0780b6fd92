"""``nutarm fk Q...``: the tool pose base_T_tool."""

from __future__ import annotations

import argparse

from nutarm.cli.common import (
    add_command,
    add_model_option,
    add_q_options,
    joint_units,
    matrix,
    print_json,
    q_in_user_units,
    robot_at_q,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "fk", help="forward kinematics: the tool pose at q")
    add_q_options(p)
    add_model_option(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    robot, q = robot_at_q(args)
    pose = robot.fk(q, limits="ignore")
    if args.json:
        print_json(
            {
                "q": q_in_user_units(robot, q, args.rad),
                "units": {"q": joint_units(robot, args.rad), "position": "m"},
                "base_T_tool": pose,
                "position_m": pose[:3, 3],
            }
        )
        return 0
    print("base_T_tool (position in m):")
    print(matrix(pose))
    x, y, z = pose[:3, 3]
    print(f"tool position: x = {x:.6f} m, y = {y:.6f} m, z = {z:.6f} m")
    return 0
