"""Motion planning: nutarm's RRT-Connect against OMPL's RRTConnect (ompl 2.0.1 wheel)
with a state validity checker calling nutarm's `collides`, on the shipped scenes, start
at home (engine bay: home is in collision, so (0, 17°, 0.3 m, 0)), and the Panda in the
engine bay from its ready posture. Success within the budget (1 s for the nut arm, 5 s
for the Panda) and median planning time over the same seeded goals.

OMPL checks edges on a joint-space grid: its resolution is set so that one step moves no
robot point more than 2 mm by nutarm's motion bound (step ≤ 2 mm / |w|₂), nutarm's
default. nutarm's time includes its shortcutting; OMPL's is `solve` alone.

    python benchmarks/bench_motion.py [--goals N]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

import nutarm

SCENES = Path(__file__).resolve().parents[1] / "scenes"
NAMES = ["under_shelf", "flange", "engine_bay", "bench20"]


def goals(arm, scene, n, seed):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        q = rng.uniform(*arm.limits.T)
        if not arm.collides(q, scene):
            out.append(q)
    return out


def run_nutarm(arm, scene, start, goal, budget):
    t = time.perf_counter()
    try:
        arm._plan_path(scene, list(start), list(goal), max_time=budget)
        ok = True
    except nutarm.PlanningError:
        ok = False
    return ok, time.perf_counter() - t


def panda():
    """The Panda of example-robot-data with its collision meshes and SRDF."""
    from importlib.metadata import distribution

    robots = Path(str(distribution("example-robot-data").locate_file("cmeel.prefix")))
    robots = robots / "share/example-robot-data/robots"
    desc = robots / "panda_description"
    return nutarm.Robot.from_urdf(
        desc / "urdf/panda.urdf",
        tip="panda_hand",
        package_dirs={"example-robot-data": robots.parent},
        srdf=desc / "srdf/panda.srdf",
    )


def ompl_setup(arm, scene, bound):
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_WARN)
    space = ob.RealVectorStateSpace(arm.dof)
    b = ob.RealVectorBounds(arm.dof)
    for i, (lo, hi) in enumerate(arm.limits):
        b.setLow(i, lo)
        b.setHigh(i, hi)
    space.setBounds(b)
    ss = og.SimpleSetup(space)
    n = arm.dof

    def valid(state):
        return not arm.collides([state[i] for i in range(n)], scene, limits="ignore")

    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(0.002 / np.linalg.norm(bound) / space.getMaximumExtent())
    return ss, space, og, si


def run_ompl(setup, start, goal, budget):
    ss, space, og, si = setup
    ss.clear()
    s, g = space.allocState(), space.allocState()
    for i in range(len(start)):
        s[i], g[i] = float(start[i]), float(goal[i])
    ss.setStartAndGoalStates(s, g)
    ss.setPlanner(og.RRTConnect(si))
    t = time.perf_counter()
    status = ss.solve(budget)
    elapsed = time.perf_counter() - t
    return bool(status) and ss.haveExactSolutionPath(), elapsed


def cases():
    """(label, robot, scene, start, time budget s, goal seed): the nut arm from home on every
    shipped scene (engine bay: home is in collision), the Panda in the engine bay from
    its ready posture."""
    arm = nutarm.nut_arm()
    for name in NAMES:
        scene = nutarm.Scene.load(SCENES / f"{name}.toml")
        start = np.zeros(4)
        if arm.collides(start, scene):
            start = np.array([0.0, np.radians(17), 0.3, 0.0])
        yield f"nut arm, {name}", arm, scene, start, 1.0, len(name)
    ready = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
    yield "Panda, engine_bay", panda(), nutarm.Scene.load(SCENES / "engine_bay.toml"), ready, 5.0, 7


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--goals", type=int, default=20)
    args = p.parse_args()
    try:
        import ompl  # noqa: F401

        have_ompl = True
    except ImportError:
        have_ompl = False
        print("ompl is not installed: nutarm's rows alone")
    head = ["case", "nutarm success", "nutarm median", "OMPL success", "OMPL median"]
    print("success: within the budget (nut arm 1 s, Panda 5 s)")
    print("| " + " | ".join([*head, "ratio"]) + " |")
    print("|---|---|---|---|---|---|")
    for label, arm, scene, start, budget, seed in cases():
        gs = goals(arm, scene, args.goals, seed=seed)
        ours = [run_nutarm(arm, scene, start, g, budget) for g in gs]
        ok = [t for s, t in ours if s and t <= budget]
        med = statistics.median(t for _, t in ours)
        row = f"| {label} | {100 * len(ok) / len(gs):.0f} % | {1e3 * med:.2f} ms"
        if have_ompl:
            bound = arm._plan_path(scene, list(start), list(start)).bound
            setup = ompl_setup(arm, scene, bound)
            theirs = [run_ompl(setup, start, g, budget) for g in gs]
            tok = [t for s, t in theirs if s and t <= budget]
            tmed = statistics.median(t for _, t in theirs)
            row += f" | {100 * len(tok) / len(gs):.0f} % | {1e3 * tmed:.2f} ms | {med / tmed:.3f} |"
        else:
            row += " | – | – | – |"
        print(row, flush=True)


if __name__ == "__main__":
    main()
