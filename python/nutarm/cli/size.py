"""``nutarm size SCENE (--to Q... | --nut NAME)``: the motor duty of a planned, timed
motion per joint (for a nut, the holding effort is the one while tightening: gravity and
the nut's wrench), and with ``--catalogue`` the smallest drive that covers each joint."""

from __future__ import annotations

import argparse

from nutarm.cli.common import add_command, fmt, print_json, table
from nutarm.cli.motion_common import add_motion_options, make_plan
from nutarm.motion.sizing import SAFETY, duty, load_catalogue, pick


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "size", help="motor duty along a planned motion, and a drive pick")
    add_motion_options(p)
    p.add_argument("--catalogue", metavar="FILE", help="a TOML drive catalogue")
    p.add_argument(
        "--safety",
        type=float,
        default=SAFETY,
        help=f"safety factor on every rating, unitless (default {SAFETY})",
    )
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    robot, plan = make_plan(args)
    duties = duty(robot, [plan.trajectory], holding=plan.holding())
    picks = (
        pick(robot, duties, load_catalogue(args.catalogue), args.safety) if args.catalogue else None
    )
    if args.json:
        rows = [
            vars(d) | ({"drive": p.name if p else None} if picks else {})
            for d, p in zip(duties, picks or duties, strict=True)
        ]
        print_json({"duration_s": plan.trajectory.duration, "safety": args.safety, "joints": rows})
        return 0
    headers = ["joint", "peak effort", "RMS effort", "holding", "peak speed", "peak power W"]
    rows = [
        [
            d.joint,
            fmt(d.peak_effort, 4),
            fmt(d.rms_effort, 4),
            fmt(d.holding_effort, 4),
            fmt(d.peak_speed, 4),
            fmt(d.peak_power, 4),
        ]
        for d in duties
    ]
    if picks is not None:
        headers.append(f"drive (safety {args.safety})")
        for row, p in zip(rows, picks, strict=True):
            row.append(p.name if p else "none covers it")
    print(f"motion of {plan.trajectory.duration:.3f} s (efforts N·m or N, speeds rad/s or m/s)")
    print(table(headers, rows))
    return 0 if picks is None or all(picks) else 1
