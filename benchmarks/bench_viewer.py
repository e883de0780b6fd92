"""The viewer's drag update: how long nutarm's calls take per gizmo move (closed-form IK
from the current posture, then FK of every link, collision, distance with witness points,
gravity and task efforts; with the scene's first nut selected, the task check's
collision verdict at its seat), for the nut arm in the shipped scenes. The issue's target is
under 1 ms. Medians and 95th percentiles over a smooth drag path; `--n` moves per scene.
With viser installed, also the whole server-side update (nutarm + viser's messages)."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import nutarm
from nutarm.viewer.follow import Follower
from nutarm.viewer.readout import evaluate

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def drag_path(arm: nutarm.Robot, n: int) -> np.ndarray:
    """Tool poses along a loop through the workspace (the FK of a smooth joint path)."""
    s = np.linspace(0, 2 * np.pi, n)
    q = np.column_stack([0.4 * np.sin(s), 0.3 + 0.2 * np.sin(2 * s), 0.5 + 0.3 * np.cos(s),
                         -0.3 + 0.3 * np.cos(3 * s)])  # fmt: skip
    return arm.fk(q)


def bench_scene(arm, scene, targets, viewer_too: bool) -> dict[str, np.ndarray]:
    follower = Follower(arm)
    nut = scene.nuts[0] if scene.nuts else None  # selected: its seat rule and wrench
    q = np.array([0.0, 0.3, 0.8, 0.0])
    times = {"follow (IK)": [], "readout": [], "total": []}
    for t in targets:
        a = time.perf_counter()
        f = follower.solve(t, q)
        b = time.perf_counter()
        evaluate(arm, scene, f.q, nut)
        c = time.perf_counter()
        q = f.q
        times["follow (IK)"].append(b - a)
        times["readout"].append(c - b)
        times["total"].append(c - a)
    if viewer_too:
        from nutarm.viewer import view

        v = view(arm, scene, open_browser=False)
        try:
            v.q = [0.0, 0.3, 0.8, 0.0]
            times["viewer.drag_to (nutarm + viser)"] = []
            for t in targets:
                a = time.perf_counter()
                v.drag_to(t)
                times["viewer.drag_to (nutarm + viser)"].append(time.perf_counter() - a)
        finally:
            v.close()
    return {k: np.asarray(v) * 1e3 for k, v in times.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n", type=int, default=2000, help="drag moves per scene")
    args = ap.parse_args()
    try:
        import viser  # noqa: F401

        viewer_too = True
    except ImportError:
        viewer_too = False
    arm = nutarm.nut_arm()
    targets = drag_path(arm, args.n)
    scenes = [("no scene", nutarm.Scene())] + [
        (p.stem, nutarm.Scene.load(p)) for p in sorted(SCENES.glob("*.toml"))
    ]
    print(f"nut arm, {args.n} drag moves per scene; ms per move, median (95th percentile)")
    for name, scene in scenes:
        result = bench_scene(arm, scene, targets, viewer_too)
        cells = ", ".join(
            f"{k} {np.median(v):.3f} ({np.percentile(v, 95):.3f})" for k, v in result.items()
        )
        print(f"  {name} ({len(scene)} obstacles): {cells}")


if __name__ == "__main__":
    main()
