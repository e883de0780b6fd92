"""A 3 s task plan simulated at 1 kHz in MuJoCo: ``nutarm.sim.run`` against MuJoCo alone.

The README's flange plan (bolt2, its velocity, acceleration and effort limits) with a
1.2 s dwell, 3.06 s long, re-timed at 1 kHz once before timing (TOPP-RA's work, not the
simulation's). Then, as medians of repeated runs:

- ``nutarm.sim.run``: the MJCF written and compiled, the feed-forward and gains in one
  batch each, 3,061 steps of PD + feed-forward with the nut's reaction in the dwell,
  contacts sorted, the tracking error by nutarm's FK;
- MuJoCo alone: the same compiled model stepped 3,061 times (``mj_step``) with the
  planned efforts as controls, the least any controller in Python can cost.

The issue's target: the whole run under 1 s of wall time. ``--quick`` shortens it.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np
from timing import median_seconds

import nutarm
from nutarm.sim import run

ROOT = Path(__file__).resolve().parent.parent
TARGET_SECONDS = 1.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    args = parser.parse_args()
    repeat = 2 if args.quick else 7
    robot = nutarm.nut_arm(
        velocities=[1, 1, 0.5, 2], accelerations=[2, 2, 1, 4], efforts=[60, 60, 80, 30]
    )
    scene = nutarm.Scene.load(ROOT / "scenes" / "flange.toml")
    plan = robot.plan_task(scene, "bolt2", start=np.zeros(4), dwell=1.2)
    tr = plan.timed(1000.0)
    result = run(robot, scene, plan)
    assert result.summary()["seat"]["seated"], "the plan must run as planned before timing"

    model = mujoco.MjModel.from_xml_path(robot.to_mjcf(Path("/tmp") / "bench_sim.xml", scene))
    data = mujoco.MjData(model)

    def bare() -> None:
        mujoco.mj_resetData(model, data)
        data.qpos[:] = tr.q[0]
        for tau in tr.efforts:
            data.ctrl[:] = tau
            mujoco.mj_step(model, data)

    ours = median_seconds(lambda: run(robot, scene, plan), repeat)
    alone = median_seconds(bare, repeat)
    steps = len(tr.t)
    print(f"plan: {tr.duration:.3f} s, {steps} steps at 1 kHz (MuJoCo {mujoco.__version__})")
    print(f"  nutarm.sim.run  {ours:8.3f} s  ({tr.duration / ours:5.1f}x real time)")
    print(f"  MuJoCo alone    {alone:8.3f} s  ({tr.duration / alone:5.1f}x real time)")
    print(f"  ratio run / MuJoCo alone: {ours / alone:.2f}")
    verdict = "met" if ours < TARGET_SECONDS else "MISSED"
    print(f"  target: the run under {TARGET_SECONDS:g} s of wall time: {verdict}")


if __name__ == "__main__":
    main()
