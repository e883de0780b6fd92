"""``nutarm check MODEL [MODEL2]``: the model doctor's command line.

One model: its joints (axes as lines in the base frame at home), limits, masses, reach
and warnings. Two models: whether they describe the same arm. The doctor
(`nutarm.doctor`) finds it; this module reads the arguments and prints.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from nutarm import Robot
from nutarm.cli.common import (
    UsageError,
    add_chain_options,
    add_command,
    fmt,
    load_model,
    positive_int,
    print_json,
    table,
)
from nutarm.doctor import compare, examine, random_q


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub,
        "check",
        help="the model doctor: joints, limits, masses, reach, warnings; or compare two models",
    )
    p.add_argument("model", nargs="?", metavar="MODEL", help="a .urdf or .toml model file")
    p.add_argument("--scene", metavar="FILE", help="validate a TOML scene file instead")
    p.add_argument("model2", nargs="?", metavar="MODEL2", help="a second description to compare")
    add_chain_options(p)
    p.add_argument(
        "--samples",
        type=positive_int,
        default=1000,
        help="how many random q to try, unitless (default 1000)",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the random q, unitless (default 0)")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if args.scene is not None:
        from nutarm.cli import scene_check

        return scene_check.run(args)
    if args.model is None:
        raise UsageError("give a MODEL file (or --scene FILE)")
    rng = np.random.default_rng(args.seed)
    a = load_model(args.model, args.base, args.tip, args.package_dirs, args.srdf)
    if args.model2 is None:
        report = examine(a, random_q(a, args.samples, rng))
        report["model"] = args.model
        report["units"] = {
            "limits": ["m" if k == "prismatic" else "rad" for k in a.joint_types],
            "point": "m",
            "mass": "kg",
            "reach": "m",
        }
        if args.json:
            print_json(report)
        else:
            print_examination(args.model, a, report)
        return 0
    b = load_model(args.model2, args.base, args.tip, args.package_dirs, args.srdf)
    result = compare(a, b, args.samples, rng)
    result["models"] = [args.model, args.model2]
    result["units"] = {"q": "rad, m", "distance": "m", "angle": "deg"}
    if args.json:
        print_json(result)
    else:
        print_comparison(args.model, args.model2, result)
    return 0 if result["agree"] else 1


# --- printing --------------------------------------------------------------------------


def print_examination(path: str, robot: Robot, r: dict) -> None:
    print(f"{path}: {robot.dof} joint{'' if robot.dof == 1 else 's'}")
    rows = []
    for j in r["joints"]:
        point = "—" if j["point"] is None else vec(j["point"])
        rows.append(
            [
                j["index"],
                j["name"],
                j["type"],
                vec(j["direction"]),
                point,
                limits_text(j),
            ]
        )
    print("Joints at home (base frame, m):")
    print(table(["#", "name", "type", "axis", "through", "limits"], rows))
    if r["masses"]:
        print("Masses (position at home, base frame, m):")
        print(
            table(
                ["link", "kg", "at"],
                [[m["link"], fmt(m["kg"], 4), vec(m["at_home"])] for m in r["masses"]],
            )
        )
    if r["reach"]["min"] is not None:
        lo, hi = fmt(r["reach"]["min"], 4), fmt(r["reach"]["max"], 4)
        print(
            f"Reach: the tool point is {lo} to {hi} m from the first joint's axis "
            f"({r['samples']} random q within the limits)"
        )
    for w in r["warnings"]:
        print(f"warning: {w}")
    if not r["warnings"]:
        print("No warnings.")


def limits_text(joint: dict) -> str:
    if joint["limits"] is None:
        return "none (continuous)"
    lo, hi = joint["limits"]
    if joint["type"] == "prismatic":
        return f"[{fmt(lo, 2)}, {fmt(hi, 2)}] m"
    return f"[{fmt(math.degrees(lo), 2)}, {fmt(math.degrees(hi), 2)}] deg"


def describe_line(line: dict) -> str:
    if line["point"] is None:
        return f"{line['kind']} along {vec(line['direction'])}"
    return f"{line['kind']} about {vec(line['direction'])} through {vec(line['point'])}"


def print_comparison(path_a: str, path_b: str, r: dict) -> None:
    print(f"A: {path_a}\nB: {path_b}")
    if "difference" in r:
        print(f"The models differ: {r['difference']}.")
        return
    f = r["first_difference"]
    if f is not None:
        where = "at home" if f["at_home"] else f"at q = {vec(f['q'])} (rad, m)"
        print(f"First difference: joint {f['joint']} ('{f['name']}') {where}:")
        print(f"  A: {describe_line(f['a'])}")
        print(f"  B: {describe_line(f['b'])}")
        kinds = "" if f["a"]["kind"] == f["b"]["kind"] else "joint kinds differ; "
        print(
            f"  {kinds}axes {fmt(f['angle_deg'], 3)}° apart, lines {fmt(f['distance'], 6)} m apart"
        )
    print(
        f"Tool poses over home and {r['samples']} random q: up to {r['tool_position_max']:.3g} m "
        f"and {r['tool_rotation_max_deg']:.3g}° apart ({r['tool_position_at_home']:.3g} m at home)"
    )
    print("The models agree." if r["agree"] else "The models DISAGREE.")


def vec(v) -> str:
    return "(" + ", ".join(fmt(x, 4) for x in v) + ")"
