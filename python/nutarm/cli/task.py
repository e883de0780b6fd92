"""``nutarm task SCENE``: can the arm tighten each nut of a scene, and how? A table of
nuts with the verdict, the failed checks and the worst effort margin, the reasons under
it; exit code 0 when every nut is feasible, 1 otherwise. ``--out DIR`` writes a
self-contained HTML page with the pictures."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import nutarm
from nutarm.advice import advice, suggestion_text, unsuggested_text, worth_saying
from nutarm.cli import arm
from nutarm.cli.common import (
    UsageError,
    add_command,
    add_model_option,
    add_output_options,
    effort_units,
    joint_units,
    print_json,
    table,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "task", help="can the arm tighten the scene's nuts, and how")
    p.add_argument("scene", metavar="SCENE", help="a TOML scene file with [[nut]] entries")
    p.add_argument("--nut", metavar="NAME", help="only this nut")
    p.add_argument("--out", metavar="DIR", help="write DIR/task.html with the pictures")
    p.add_argument(
        "--catalogue",
        metavar="FILE",
        help="a TOML drive catalogue: effort suggestions name its smallest drive that holds it",
    )
    add_stiffness_options(p)
    add_output_options(p)
    add_model_option(p)
    arm.add_arm_options(p)
    p.set_defaults(run=run)


def add_stiffness_options(p: argparse.ArgumentParser) -> None:
    """The opt-in stiffness check and the joints' springs it uses."""
    p.add_argument(
        "--stiffness",
        action="store_true",
        help="also require the socket's deflection under the nut's wrench within its play "
        "(a 'stiffness' failure; off by default)",
    )
    p.add_argument(
        "--play",
        type=float,
        metavar="M",
        help="with --stiffness: how far the tool point may move, m (default 0.001)",
    )
    p.add_argument(
        "--tilt",
        type=float,
        metavar="DEG",
        help="with --stiffness: how far the socket may tilt beyond the nut's tolerance, "
        "degrees (default 0.5)",
    )
    p.add_argument(
        "--joint-stiffness",
        type=float,
        nargs="+",
        metavar="K",
        help="stiffness per joint, N·m/rad (N/m for a slider; inf: rigid, the default)",
    )


def stiffness_option(args: argparse.Namespace) -> dict | None:
    """The `stiffness=` argument of `check_tasks` and `advise` from the options."""
    if not args.stiffness:
        if args.play is not None or args.tilt is not None:
            raise UsageError("--play and --tilt need --stiffness")
        return None
    given = {"play": args.play, "tilt": None if args.tilt is None else math.radians(args.tilt)}
    return {k: v for k, v in given.items() if v is not None}


def _worst_margin(robot: nutarm.Robot, r) -> str:
    """The smallest (limit − |τ|) / limit and its joint: a ratio, comparable across N·m
    and N."""
    if r.margins is None:
        return "-"
    if r.worst_joint is None:
        return "no limits"
    return f"{robot.joint_names[r.worst_joint]} {r.margin_ratio:.2f}"


def _as_dict(robot: nutarm.Robot, r) -> dict:
    best = r.candidates[0] if r.candidates else None
    finite = lambda x: x if x is None or math.isfinite(x) else None  # noqa: E731
    return {
        "nut": r.nut,
        "feasible": r.feasible,
        "failures": r.failures,
        "reasons": r.reasons,
        "posture": best.label if best else None,
        "q": r.q,
        "misalignment_rad": r.misalignment,
        "clearance_m": finite(r.clearance),
        "efforts": r.efforts,
        "margins": None if r.margins is None else [finite(float(m)) for m in r.margins],
        "margin_ratio": None if r.worst_joint is None else r.margin_ratio,
        "worst_joint": None if r.worst_joint is None else robot.joint_names[r.worst_joint],
        "unheld_wrench": r.unheld_wrench,
        "deflection": r.deflection,
        "joints": robot.joint_names,
    }


def _units(robot: nutarm.Robot) -> dict:
    """The unit of every number in a nut's JSON entry (per joint where joints differ)."""
    return {
        "q": joint_units(robot, rad=True),
        "misalignment_rad": "rad",
        "clearance_m": "m",
        "efforts": effort_units(robot),
        "margins": effort_units(robot),  # limit − |τ|
        "margin_ratio": "1",
        "unheld_wrench": ["N·m"] * 3 + ["N"] * 3,
        "deflection": ["rad"] * 3 + ["m"] * 3,
    }


def run(args: argparse.Namespace) -> int:
    scene = nutarm.Scene.load(args.scene)
    robot = arm.mounted(arm.robot(args, geometry=True), scene, args)
    if args.joint_stiffness:
        robot = robot.with_joint_stiffness(args.joint_stiffness)
    stiffness = stiffness_option(args)
    nuts = [scene.nut(args.nut)] if args.nut else scene.nuts
    if not nuts:
        raise nutarm.NutarmError(f"{args.scene} has no [[nut]] entries: nothing to check")
    drives = None
    if args.catalogue:
        from nutarm.motion.sizing import load_catalogue

        drives = load_catalogue(args.catalogue)
    results = robot.check_tasks(scene, nuts, stiffness=stiffness)
    found = [advice(robot, scene, n, r, stiffness) for n, r in zip(nuts, results, strict=True)]
    if args.json:
        nuts_out = [_as_dict(robot, r) | a for r, a in zip(results, found, strict=True)]
        print_json({"units": _units(robot), "nuts": nuts_out})
    else:
        rows = []
        for r in results:
            best = r.candidates[0] if r.candidates else None
            rows.append(
                [
                    r.nut,
                    "yes" if r.feasible else "NO",
                    ", ".join(r.failures) or "-",
                    best.label if best else "-",
                    "-" if best is None else f"{math.degrees(best.misalignment):.2f}",
                    "-"
                    if best is None or not math.isfinite(best.clearance)
                    else f"{best.clearance:.3f}",
                    _worst_margin(robot, r),
                ]
            )
        headers = [
            "nut",
            "feasible",
            "failures",
            "posture",
            "misalign °",
            "clear m",
            "worst margin ratio",
        ]
        print(f"{args.scene}: {len(nuts)} nuts, {sum(r.feasible for r in results)} feasible")
        print(table(headers, rows))
        note = arm.unlimited_note(robot)
        if note:
            print(note)
        for r, a in zip(results, found, strict=True):
            for why in r.reasons:
                print(f"  {r.nut}: {why}")
            for s in a["suggestions"]:
                print(f"    try {suggestion_text(s, robot, drives)}")
            for u in worth_saying(a):
                print(f"    {unsuggested_text(u)}")
    if args.out:
        from nutarm.drawing import task_view

        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        page = out / "task.html"
        page.write_text(task_view.page(args.scene, scene, robot, nuts, results, found))
        if not args.json:
            print(f"wrote {page}")
    return 0 if all(r.feasible for r in results) else 1
