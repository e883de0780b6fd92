"""``nutarm task SCENE``: can the arm tighten each nut of a scene, and how? A table of
nuts with the verdict, the failed checks and the worst effort margin, the reasons under
it; exit code 0 when every nut is feasible, 1 otherwise. ``--out DIR`` writes a
self-contained HTML page with the pictures."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

import nutarm
from nutarm.cli.common import (
    add_command,
    add_model_option,
    add_output_options,
    effort_units,
    joint_units,
    load_robot,
    print_json,
    table,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "task", help="can the arm tighten the scene's nuts, and how")
    p.add_argument("scene", metavar="SCENE", help="a TOML scene file with [[nut]] entries")
    p.add_argument("--nut", metavar="NAME", help="only this nut")
    p.add_argument("--out", metavar="DIR", help="write DIR/task.html with the pictures")
    add_output_options(p)
    add_model_option(p)
    p.set_defaults(run=run)


def _worst_margin(robot: nutarm.Robot, r) -> str:
    if r.margins is None:
        return "-"
    margins = np.asarray(r.margins)
    if not np.isfinite(margins).any():
        return "no limits"
    k = int(np.argmin(np.where(np.isfinite(margins), margins, np.inf)))
    return f"{robot.joint_names[k]} {margins[k]:.2f}"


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
        "unheld_wrench": r.unheld_wrench,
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
        "unheld_wrench": ["N·m"] * 3 + ["N"] * 3,
    }


def run(args: argparse.Namespace) -> int:
    robot = load_robot(args, geometry=True)
    scene = nutarm.Scene.load(args.scene)
    nuts = [scene.nut(args.nut)] if args.nut else scene.nuts
    if not nuts:
        raise nutarm.NutarmError(f"{args.scene} has no [[nut]] entries: nothing to check")
    results = robot.check_tasks(scene, nuts)
    if args.json:
        print_json({"units": _units(robot), "nuts": [_as_dict(robot, r) for r in results]})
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
            "worst margin",
        ]
        print(f"{args.scene}: {len(nuts)} nuts, {sum(r.feasible for r in results)} feasible")
        print(table(headers, rows))
        for r in results:
            for why in r.reasons:
                print(f"  {r.nut}: {why}")
    if args.out:
        from nutarm import task_view

        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        page = out / "task.html"
        page.write_text(task_view.page(args.scene, scene, robot, nuts, results))
        if not args.json:
            print(f"wrote {page}")
    return 0 if all(r.feasible for r in results) else 1
