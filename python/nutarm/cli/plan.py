"""``nutarm plan SCENE (--to Q... | --nut NAME) [--from Q...] [--jerk X...] [--json]
[--out DIR]``: a collision-free motion timed within the limits (time-optimal, or
jerk-limited with ``--jerk``); with ``--nut``, the motion that tightens that nut (free,
approach, dwell, retract). ``--out`` writes trajectory.csv, plan.json,
plan.gif (the arm moving) and plan.html (plots of positions, speeds and efforts against
their limits, the path in side and top views, the animation)."""

from __future__ import annotations

import argparse
import base64
import json
from pathlib import Path

import numpy as np

import nutarm
from nutarm.cli.common import add_command, fmt, print_json
from nutarm.cli.motion_common import add_motion_options, make_plan
from nutarm.drawing.motion_figures import timeline, views
from nutarm.motion.animation import gif


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "plan", help="a collision-free motion, timed within the limits")
    add_motion_options(p)
    p.add_argument("--out", metavar="DIR", help="write CSV, JSON, a GIF and an HTML page here")
    p.set_defaults(run=run)


def summary(plan) -> dict:
    tr = plan.trajectory
    out = {
        "units": {"q": "rad or m", "t": "s", "efforts": "N·m or N"},
        "path": plan.path,
        "segments": [vars(s) for s in plan.segments],
        "phases": [{"segment": n, "start_s": a, "stop_s": b} for n, a, b in tr.phases],
        "iterations": plan.iterations,
        "duration_s": tr.duration,
        "rate_hz": tr.rate,
        "jerk_limits": None if plan.jerk is None else plan.jerk.tolist(),
    }
    if plan.task is not None:
        out["nut"] = plan.task.nut
        out["holding_efforts"] = plan.holding()
        out["dwell_s"] = plan.dwell
        out["wrench"] = plan.wrench
    return out


def run(args: argparse.Namespace) -> int:
    try:
        robot, plan = make_plan(args)
    except nutarm.PlanningError as e:
        if e.reason != "task":
            raise
        # An infeasible nut is an answer, as `nutarm task` gives it: exit status 1.
        if args.json:
            print_json(
                {"nut": args.nut, "feasible": False, "failures": e.failures, "reasons": e.reasons}
            )
        else:
            print(f"nut '{args.nut}' is infeasible: no motion planned")
            for r in e.reasons:
                print(f"  {r}")
        return 1
    tr = plan.trajectory
    if args.out:
        write(Path(args.out), robot, args.scene, plan)
    if args.json:
        print_json(summary(plan))
        return 0
    found = f"{len(plan.path)} waypoints, {plan.iterations} iterations"
    timing = "time-optimal" if plan.jerk is None else "jerk-limited"
    print(f"{found}; duration {fmt(tr.duration, 4)} s ({timing})")
    for name, t0, t1 in tr.phases:
        print(f"  {name}: {fmt(t0, 3)} to {fmt(t1, 3)} s")
    peak = np.abs(tr.efforts).max(axis=0)
    for name, e, v in zip(robot.joint_names, peak, np.abs(tr.qd).max(axis=0), strict=True):
        print(f"  {name}: peak effort {fmt(e, 4)}, peak speed {fmt(v, 4)}")
    if args.out:
        print(f"wrote {args.out}/plan.html, plan.gif, plan.json, trajectory.csv")
    return 0


def csv_units(robot) -> dict[str, list[str]]:
    """Each joint's unit per quantity, in ASCII (the CSV is read by any tool)."""
    prismatic = [k == "prismatic" for k in robot.joint_types]
    per = lambda m, r: [m if p else r for p in prismatic]  # noqa: E731
    return {
        "q": per("m", "rad"),
        "qd": per("m/s", "rad/s"),
        "qdd": per("m/s^2", "rad/s^2"),
        "effort": per("N", "N*m"),
    }


def write(out: Path, robot, scene_path: str, plan) -> None:
    out.mkdir(parents=True, exist_ok=True)
    tr = plan.trajectory
    names = robot.joint_names
    header = ["t [s]"]
    for k, units in csv_units(robot).items():
        header += [f"{k}_{n} [{u}]" for n, u in zip(names, units, strict=True)]
    data = np.column_stack([tr.t, tr.q, tr.qd, tr.qdd, tr.efforts])
    np.savetxt(out / "trajectory.csv", data, delimiter=",", header=",".join(header), comments="")
    text = json.dumps(
        summary(plan) | {"trajectory": {"t": tr.t, "q": tr.q}}, default=np.ndarray.tolist
    )
    (out / "plan.json").write_text(text)
    scene = nutarm.Scene.load(scene_path)
    figures = [timeline(robot, plan), views(robot, scene, plan)]
    movie = gif(robot, scene, plan)
    (out / "plan.gif").write_bytes(movie)
    imgs = "".join(
        f'<p><img src="data:image/png;base64,{base64.b64encode(f).decode()}"></p>' for f in figures
    )
    anim = f'<p><img src="data:image/gif;base64,{base64.b64encode(movie).decode()}"></p>'
    what = f"nut '{plan.task.nut}'" if plan.task is not None else "the goal"
    phases = ", ".join(f"{n} {b - a:.3f} s" for n, a, b in tr.phases)
    timing = "time-optimal (TOPP-RA)" if plan.jerk is None else "jerk-limited (ruckig)"
    (out / "plan.html").write_text(
        f"<!doctype html><meta charset=utf-8><title>nutarm plan</title>"
        f"<h1>Plan to {what} in {scene_path}</h1><p>{len(plan.path)} waypoints, duration "
        f"{tr.duration:.3f} s ({phases}), {timing}, sampled at {tr.rate:g} Hz.</p>{imgs}"
        f"<h2>The arm moving</h2>{anim}"
    )
