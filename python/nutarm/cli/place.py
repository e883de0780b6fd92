"""``nutarm place SCENE --region X0 X1 Y0 Y1``: where to mount the arm so that it
tightens the most of the scene's nuts. Prints the best base pose and each nut's verdict
there and at the scene's own base; ``--out DIR`` writes place.png (the coverage map, the
best pose marked), place.html and place.json. Exit code 0 when the best pose tightens
every nut, 1 otherwise."""

from __future__ import annotations

import argparse
import base64
import html
import json
import math
from pathlib import Path

import numpy as np

import nutarm
from nutarm.cli import arm
from nutarm.cli.common import (
    UsageError,
    add_command,
    add_model_option,
    add_output_options,
    positive_int,
    print_json,
    table,
)


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(sub, "place", help="where to mount the arm to tighten the most nuts")
    p.add_argument("scene", metavar="SCENE", help="a TOML scene file with [[nut]] entries")
    p.add_argument(
        "--region",
        nargs=4,
        type=float,
        required=True,
        metavar=("X0", "X1", "Y0", "Y1"),
        help="the floor region of base positions, m",
    )
    p.add_argument("--z", type=float, default=0.0, help="the base's height, m (default 0)")
    p.add_argument(
        "--yaws",
        type=positive_int,
        default=36,
        help="base yaws over the turn, a count, unitless (default 36)",
    )
    p.add_argument("--resolution", type=float, default=0.02, help="grid spacing, m (default 0.02)")
    p.add_argument("--nut", action="append", metavar="NAME", help="only these nuts (repeatable)")
    p.add_argument("--out", metavar="DIR", help="write place.png, place.html and place.json")
    add_output_options(p)
    add_model_option(p)
    arm.add_arm_options(p)
    p.set_defaults(run=run)


def pose_text(t: np.ndarray) -> str:
    yaw = math.degrees(math.atan2(t[1, 0], t[0, 0]))
    return f"x {t[0, 3]:.3f} m, y {t[1, 3]:.3f} m, z {t[2, 3]:.3f} m, yaw {yaw:.1f}°"


def coverage_figure(p, scene: nutarm.Scene, nuts) -> bytes:
    """The most nuts over the yaws at each base position, the nuts and the best pose."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    counts = np.asarray(p.count_map).max(axis=0)
    x, y = np.asarray(p.x), np.asarray(p.y)
    fig, ax = plt.subplots(figsize=(7, 6))
    step = x[1] - x[0] if len(x) > 1 else 1.0
    extent = (x[0] - step / 2, x[-1] + step / 2, y[0] - step / 2, y[-1] + step / 2)
    im = ax.imshow(
        counts, origin="lower", extent=extent, cmap="viridis", vmin=0, vmax=len(nuts),
        interpolation="nearest", aspect="equal",
    )  # fmt: skip
    fig.colorbar(im, ax=ax, label="nuts feasible (best yaw)")
    groups: list[tuple[np.ndarray, list[str]]] = []  # nuts within 10 cm share a label
    for n in nuts:
        at = np.asarray(n.position[:2])
        ax.plot(at[0], at[1], "^", color="#ff7f0e", ms=7)
        near = next((g for g in groups if np.linalg.norm(g[0] - at) < 0.1), None)
        if near is None:
            groups.append((at, [n.name]))
        else:
            near[1].append(n.name)
    for at, names in groups:
        side = "right" if at[0] > x[-1] else "left"
        ax.annotate(", ".join(names), (at[0], at[1]), fontsize=8, xytext=(4, 4),
                    textcoords="offset points", ha=side)  # fmt: skip
    b = np.asarray(p.best)
    ax.plot(b[0, 3], b[1, 3], "*", color="#d62728", ms=16, mec="w", label="best base")
    r = 0.15 * max(extent[1] - extent[0], extent[3] - extent[2], 0.5)
    ax.arrow(b[0, 3], b[1, 3], r * b[0, 0], r * b[1, 0], color="#d62728", width=r / 25)
    ax.plot(0, 0, "+", color="k", ms=12, mew=2, label="scene origin")
    ax.set_xlabel("base x (m)")
    ax.set_ylabel("base y (m)")
    ax.set_title(f"coverage: best {round(p.coverage * len(nuts))} of {len(nuts)} nuts")
    ax.legend(loc="upper left", fontsize=8, framealpha=0.8)
    lo = [
        min(extent[0], *(n.position[0] for n in nuts)),
        min(extent[2], *(n.position[1] for n in nuts)),
    ]
    hi = [
        max(extent[1], *(n.position[0] for n in nuts)),
        max(extent[3], *(n.position[1] for n in nuts)),
    ]
    ax.set_xlim(lo[0] - 0.1, hi[0] + 0.1)
    ax.set_ylim(lo[1] - 0.1, hi[1] + 0.1)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return buf.getvalue()


def run(args: argparse.Namespace) -> int:
    if not all(math.isfinite(v) for v in args.region):
        raise UsageError(f"--region {' '.join(map(str, args.region))}: give finite numbers")
    scene = nutarm.Scene.load(args.scene)
    robot = arm.robot(args)
    nuts = [scene.nut(n) for n in args.nut] if args.nut else scene.nuts
    if not nuts:
        raise nutarm.NutarmError(f"{args.scene} has no [[nut]] entries: nothing to place for")
    p = nutarm.place(
        robot, scene, region=args.region, yaws=args.yaws, resolution=args.resolution,
        z=args.z, nuts=nuts,
    )  # fmt: skip
    here = robot.with_base(p.best).check_tasks(scene, nuts)
    at_start = arm.mounted(robot, scene, args).check_tasks(scene, nuts)
    best = np.asarray(p.best)
    summary = {
        "scene": args.scene,
        "best_world_T_base": best.tolist(),
        "feasible": sum(p.feasible),
        "nuts": len(nuts),
        "coverage": p.coverage,
        "worst_margin_ratio": p.worst_margin_ratio
        if p.feasible.count(True) and arm.unlimited_note(robot) is None
        else None,
        "clearance_m": p.clearance if p.feasible.count(True) else None,
        "positions": len(p.x) * len(p.y),
        "yaws": len(p.yaws),
        "task_checks": p.task_checks,
        "brute_force": p.brute_force,
        "per_nut": [
            {"nut": n.name, "feasible": r.feasible, "failures": r.failures, "at_start": s.feasible}
            for n, r, s in zip(nuts, here, at_start, strict=True)
        ],  # fmt: skip
    }
    if args.json:
        print_json(summary)
    else:
        print(f"{args.scene}: best base at {pose_text(best)}")
        limited = arm.unlimited_note(robot) is None and math.isfinite(p.worst_margin_ratio)
        ratio = f"{p.worst_margin_ratio:.2f}" if limited else "- (no limits)"
        print(
            f"  {sum(p.feasible)} of {len(nuts)} nuts feasible there (worst margin ratio "
            f"{ratio}); {sum(s.feasible for s in at_start)} at the scene's base"
        )
        print(
            f"  searched {len(p.x)} × {len(p.y)} positions × {len(p.yaws)} yaws: "
            f"{p.task_checks} task checks ({p.brute_force} by brute force)"
        )
        rows = [
            [n.name, "yes" if r.feasible else "NO", ", ".join(r.failures) or "-",
             "yes" if s.feasible else "NO", ", ".join(s.failures) or "-"]
            for n, r, s in zip(nuts, here, at_start, strict=True)
        ]  # fmt: skip
        print(table(["nut", "at best", "failures", "at scene base", "failures"], rows))
        note = arm.unlimited_note(robot)
        if note:
            print(note)
    if args.out:
        write(Path(args.out), args.scene, p, scene, nuts, here, summary)
        if not args.json:
            print(f"wrote {args.out}/place.png, place.html, place.json")
    return 0 if all(p.feasible) else 1


def write(out: Path, scene_file: str, p, scene, nuts, here, summary: dict) -> None:
    out.mkdir(parents=True, exist_ok=True)
    png = coverage_figure(p, scene, nuts)
    (out / "place.png").write_bytes(png)
    (out / "place.json").write_text(json.dumps(summary, indent=1))
    rows = "".join(
        f"<tr><td>{html.escape(n.name)}</td><td>{'yes' if r.feasible else 'NO'}</td>"
        f"<td>{html.escape('; '.join(r.reasons) or '-')}</td></tr>"
        for n, r in zip(nuts, here, strict=True)
    )
    best = np.asarray(p.best)
    (out / "place.html").write_text(
        "<!doctype html><meta charset=utf-8><title>nutarm place</title>"
        "<style>body{font-family:sans-serif;max-width:1000px;margin:auto}"
        "td,th{padding:2px 8px;text-align:left}</style>"
        f"<h1>Base placement: {html.escape(scene_file)}</h1>"
        f"<p>Best base: {html.escape(pose_text(best))}: {sum(p.feasible)} of {len(nuts)} nuts; "
        f"{p.task_checks} task checks for {p.brute_force} (pose, nut) pairs.</p>"
        f"<p><img src='data:image/png;base64,{base64.b64encode(png).decode()}'></p>"
        f"<table><tr><th>nut</th><th>feasible</th><th>reasons</th></tr>{rows}</table>"
    )
