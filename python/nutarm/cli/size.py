"""``nutarm size SCENE (--to Q... | --nut NAME)``: the motor duty of a planned, timed
motion per joint (for a nut, the holding effort is the one while tightening: gravity and
the nut's wrench) with the peak bearing loads, and with ``--catalogue`` the smallest drive
that covers each joint, then the motion re-timed with the chosen drives' rotor inertia
and the pick again (the second pass). ``--cycle S``: RMS over a duty cycle of S seconds,
idle (holding against gravity) after the motion."""

from __future__ import annotations

import argparse
import dataclasses
import math

import numpy as np

from nutarm.cli.common import (
    UsageError,
    add_command,
    effort_units,
    fmt,
    joint_units,
    print_json,
    table,
)
from nutarm.cli.motion_common import add_motion_options, make_plan
from nutarm.motion.sizing import SAFETY, duty, load_catalogue, required, size, with_drives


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
    p.add_argument(
        "--cycle",
        type=float,
        metavar="S",
        help="duty cycle length, s (at least the motion's): RMS with the idle time "
        "(default: the motion alone)",
    )
    p.set_defaults(run=run)


def dwell_wrenches(plan, trajectory) -> np.ndarray | None:
    """The socket's wrench at each sample: the plan's during its dwell, else zero."""
    if plan.wrench is None:
        return None
    out = np.zeros((len(trajectory.t), 6))
    for name, start, end in trajectory.phases:
        if name == "dwell":
            out[(trajectory.t >= start) & (trajectory.t <= end)] = plan.wrench
    return out


def run(args: argparse.Namespace) -> int:
    # Every argument and the catalogue are checked before the motion is planned.
    if args.cycle is not None and not args.cycle > 0:
        raise UsageError(f"--cycle {args.cycle}: give a duration in seconds above 0")
    if not math.isfinite(args.safety) or args.safety <= 0:
        raise UsageError(f"--safety {args.safety:g}: give a positive factor")
    drives = load_catalogue(args.catalogue) if args.catalogue else None
    robot, plan = make_plan(args)

    def timing(r):
        p = plan if r is robot else dataclasses.replace(plan, robot=r, _timed={})
        tr = p.trajectory
        return [tr], p.holding(), [dwell_wrenches(p, tr)]

    if drives is not None:
        passes = size(robot, timing, drives, args.safety, args.cycle)
    else:
        trajectories, holding, wrenches = timing(robot)
        duties = duty(robot, trajectories, holding, wrenches=wrenches, cycle=args.cycle)
        passes = None
    if args.json:
        body = {"units": _units(robot), "safety": args.safety, "cycle_s": args.cycle}
        if passes is None:
            body |= {"duration_s": plan.trajectory.duration, "joints": [vars(d) for d in duties]}
        else:
            # The last pass's joints at the top (what the picks rest on), every pass below.
            every = [_pass_json(s) for s in passes]
            body |= {k: every[-1][k] for k in ("duration_s", "joints")} | {"passes": every}
        print_json(body)
        return 0
    if passes is None:
        _print_table(plan.trajectory.duration, duties, None, args)
        return 0
    for k, s in enumerate(passes):
        if k:
            print(
                f"\npass {k + 1}: re-timed with the chosen drives' rotor inertia, armature "
                + " ".join(fmt(a, 4) for a in s.robot.armature)
                + " kg·m² or kg"
            )
        _print_table(s.trajectories[0].duration, s.duties, s.picks, args)
    last = passes[-1]
    for d, p in zip(last.duties, last.picks, strict=True):
        if p is None:
            need = required(d, args.safety)
            print(f"  {d.joint}: no drive covers it; it needs at the output {need}")
    if plan.wrench is not None and all(last.picks):
        geared = with_drives(robot, last.picks)
        seat = plan.path[plan.segment("dwell").start]
        d = geared.deflection(seat, plan.wrench, limits="ignore")
        print(
            f"seated, the nut's wrench on the chosen drives' stiffness (links rigid) moves the "
            f"socket {1e3 * np.linalg.norm(d[3:]):.4f} mm and turns it "
            f"{np.degrees(np.linalg.norm(d[:3])):.4f}°"
        )
    return 0 if all(last.picks) else 1


def _units(robot) -> dict:
    """The unit of every number of the JSON (per joint where joints differ)."""
    efforts = effort_units(robot)
    return {
        "duration_s": "s",
        "cycle_s": "s",
        "safety": "1",
        "peak_effort": efforts,
        "rms_effort": efforts,
        "holding_effort": efforts,
        "peak_speed": [u + "/s" for u in joint_units(robot, rad=True)],
        "peak_power": "W",
        "peak_axial": "N",
        "peak_radial": "N",
        "peak_moment": "N·m",
        "armature": ["kg·m²" if u == "rad" else "kg" for u in joint_units(robot, rad=True)],
    }


def _pass_json(s) -> dict:
    return {
        "duration_s": s.trajectories[0].duration,
        "armature": list(s.robot.armature),
        "joints": [
            vars(d) | {"drive": p.name if p else None}
            for d, p in zip(s.duties, s.picks, strict=True)
        ],
    }


def _print_table(duration, duties, picks, args) -> None:
    cycle = f", RMS over a {args.cycle:g} s cycle" if args.cycle else ""
    print(f"motion of {duration:.3f} s{cycle} (efforts N·m or N, speeds rad/s or m/s)")
    headers = ["joint", "peak effort", "RMS effort", "holding", "peak speed", "peak power W"]
    headers += ["axial N", "radial N", "moment N·m"]
    rows = [
        [
            d.joint,
            *(fmt(v, 4) for v in (d.peak_effort, d.rms_effort, d.holding_effort, d.peak_speed)),
            fmt(d.peak_power, 4),
            *(fmt(v, 2) for v in (d.peak_axial, d.peak_radial, d.peak_moment)),
        ]
        for d in duties
    ]
    if picks is not None:
        headers.append(f"drive (safety {args.safety})")
        for row, p in zip(rows, picks, strict=True):
            row.append(p.name if p else "none covers it")
    print(table(headers, rows))
