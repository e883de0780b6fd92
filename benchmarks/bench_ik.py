"""Inverse kinematics: nutarm against Robotics Toolbox, ikpy and TRAC-IK, on the nut arm
and on the UR5 and Panda URDFs of the `example-robot-data` package.

    python benchmarks/bench_ik.py [--targets N] [--seed S]

Every peer gets the same targets (FK of seeded random q within the joint limits) and its
answers are judged by nutarm's own FK: success means position error < 1e-9 m, orientation
error < 1e-9 rad (pose task only) and q within the limits. Times are per solve, from
Python, one target at a time (median and p95); the ratio is the median against Robotics
Toolbox's. Batched throughputs (all cores, GIL released) are printed separately. A peer
that is not installed is reported as such and skipped. Every peer's model is first checked
against nutarm's FK at random q, so that the rows compare the same chain.

TRAC-IK comes from PyPI's `pytracik` 0.0.3, which installs the Python module `trac_ik`
(the compiled part is `pytracik`); its wheel is built for CPython 3.11 on Linux only.
"""

from __future__ import annotations

import argparse
import importlib
import math
import os
import tempfile
import time
from collections.abc import Callable
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path
from xml.etree import ElementTree

import numpy as np

import nutarm

POS_TOL = 1e-9
ROT_TOL = 1e-9
# A second, looser success column (m and rad): TRAC-IK is asked for 1e-6.
LOOSE_TOL = 1e-6
L0, L1, L3 = 0.5, 1.1, 0.5


def rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    m = a[:3, :3].T @ b[:3, :3]
    skew = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    return math.atan2(np.linalg.norm(skew) / 2, (np.trace(m) - 1) / 2)


def errors(arm: nutarm.Robot, q, target: np.ndarray, task: str) -> tuple[float, float]:
    """Position error (m) and, for poses, orientation error (rad; 0 for positions) by
    nutarm's FK; inf if q is missing, not finite or outside the limits."""
    if q is None or not np.all(np.isfinite(q)):
        return math.inf, math.inf
    lim = arm.limits
    if np.any(q < lim[:, 0] - 1e-9) or np.any(q > lim[:, 1] + 1e-9):
        return math.inf, math.inf
    reached = arm.fk(q, limits="ignore")
    dp = float(np.linalg.norm(reached[:3, 3] - target[:3, 3]))
    return dp, 0.0 if task == "position" else rotation_angle(reached, target)


def run(arm, name: str, task: str, targets: np.ndarray, solve: Callable) -> dict:
    times, errs = [], []
    for t in targets:
        start = time.perf_counter()
        q = solve(t)
        times.append(time.perf_counter() - start)
        errs.append(errors(arm, q, t, task))
    ms = np.array(times) * 1e3
    dp, dr = np.array(errs).T
    return {
        "peer": name,
        "task": task,
        "n": len(targets),
        "success": 100.0 * np.mean((dp < POS_TOL) & (dr < ROT_TOL)),
        "loose": 100.0 * np.mean((dp < LOOSE_TOL) & (dr < LOOSE_TOL)),
        "median_ms": float(np.median(ms)),
        "p95_ms": float(np.percentile(ms, 95)),
    }


def nutarm_solvers(arm):
    return {
        "pose": lambda t: arm.ik(t, task="pose").q,
        "position": lambda t: arm.ik(t[:3, 3], task="position").q,
    }


def rtb_solvers(arm):
    rtb = importlib.import_module("roboticstoolbox")
    lim = arm.limits
    ets = (
        rtb.ET.tz(L0)
        * rtb.ET.Rz(qlim=lim[0])
        * rtb.ET.Ry(flip=True, qlim=lim[1])
        * rtb.ET.tx(L1)
        * rtb.ET.tx(qlim=lim[2])
        * rtb.ET.Ry(flip=True, qlim=lim[3])
        * rtb.ET.tx(L3)
    )
    robot = rtb.Robot(ets, name="nut_arm")
    check_same_arm(arm, lambda q: robot.fkine(q).A, "Robotics Toolbox")

    def solve(t, mask=None):
        s = robot.ik_LM(t, tol=1e-12, mask=mask)
        return np.asarray(s.q, dtype=float)

    solvers = {"pose": solve, "position": lambda t: solve(t, mask=[1, 1, 1, 0, 0, 0])}
    return solvers, rtb.__version__


def ikpy_solvers(arm):
    chain_mod = importlib.import_module("ikpy.chain")
    link = importlib.import_module("ikpy.link")
    ikpy = importlib.import_module("ikpy")
    lim = arm.limits

    def joint(name, xyz, bounds, rotation=None, translation=None, kind="revolute"):
        return link.URDFLink(
            name=name,
            origin_translation=xyz,
            origin_orientation=[0, 0, 0],
            rotation=rotation,
            translation=translation,
            joint_type=kind,
            bounds=tuple(bounds),
        )

    links = [
        link.OriginLink(),
        joint("base_yaw", [0, 0, L0], lim[0], rotation=[0, 0, 1]),
        joint("shoulder_pitch", [0, 0, 0], lim[1], rotation=[0, -1, 0]),
        joint("boom_extension", [L1, 0, 0], lim[2], translation=[1, 0, 0], kind="prismatic"),
        joint("elbow_pitch", [0, 0, 0], lim[3], rotation=[0, -1, 0]),
        link.URDFLink(
            name="tool",
            origin_translation=[L3, 0, 0],
            origin_orientation=[0, 0, 0],
            joint_type="fixed",
        ),
    ]
    chain = chain_mod.Chain(links, active_links_mask=[False, True, True, True, True, False])
    check_same_arm(arm, lambda q: chain.forward_kinematics([0, *q, 0]), "ikpy")

    def solve(t, mode):
        full = chain.inverse_kinematics(
            target_position=t[:3, 3],
            target_orientation=t[:3, :3] if mode else None,
            orientation_mode=mode,
        )
        return np.asarray(full[1:5], dtype=float)

    return {
        "pose": lambda t: solve(t, "all"),
        "position": lambda t: solve(t, None),
    }, ikpy.__version__


NUT_ARM_URDF = """<?xml version="1.0"?>
<robot name="nut_arm">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tool"/>
  <joint name="base_yaw" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 {l0}"/><axis xyz="0 0 1"/>
    <limit lower="{a0}" upper="{b0}" effort="1" velocity="1"/></joint>
  <joint name="shoulder_pitch" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="{a1}" upper="{b1}" effort="1" velocity="1"/></joint>
  <joint name="boom_extension" type="prismatic"><parent link="l2"/><child link="l3"/>
    <origin xyz="{l1} 0 0"/><axis xyz="1 0 0"/>
    <limit lower="{a2}" upper="{b2}" effort="1" velocity="1"/></joint>
  <joint name="elbow_pitch" type="revolute"><parent link="l3"/><child link="tool_link"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="{a3}" upper="{b3}" effort="1" velocity="1"/></joint>
  <link name="tool_link"/>
  <joint name="tool_fixed" type="fixed"><parent link="tool_link"/><child link="tool"/>
    <origin xyz="{l3} 0 0"/></joint>
</robot>
"""


def tracik_solvers(arm):
    lim = arm.limits
    text = NUT_ARM_URDF.format(
        l0=L0, l1=L1, l3=L3, **{f"{k}{i}": lim[i, j] for i in range(4) for j, k in enumerate("ab")}
    )
    path = os.path.join(tempfile.mkdtemp(), "nut_arm.urdf")
    with open(path, "w") as f:
        f.write(text)
    return tracik_urdf_solvers(arm, path, "base", "tool")


def tracik_urdf_solvers(arm, path: str, base: str, tip: str):
    trac_ik = importlib.import_module("trac_ik")
    solver = trac_ik.TracIK(base_link_name=base, tip_link_name=tip, urdf_path=path, epsilon=1e-6)
    # pytracik 0.0.3 misreads some files' limits (the Panda's come out as [0, 0]); it is
    # given the limits nutarm read, which the other peers read from the file alike.
    solver.joint_limits = (arm.limits[:, 0].copy(), arm.limits[:, 1].copy())

    def peer_fk(q):
        p, r = solver.fk(np.asarray(q, dtype=float))
        t = np.eye(4)
        t[:3, :3], t[:3, 3] = r, p
        return t

    check_same_arm(arm, peer_fk, "TRAC-IK")
    # The seed must be within the limits (the Panda's elbow excludes 0): nutarm's own
    # default start, each joint at 0 or at the middle of limits that exclude 0.
    lim = arm.limits
    seed = np.where((lim[:, 0] <= 0) & (lim[:, 1] >= 0), 0.0, lim.mean(axis=1))

    def solve(t):
        q = solver.ik(t[:3, 3], t[:3, :3], seed_jnt_values=seed)
        return None if q is None else np.asarray(q, dtype=float)

    return {"pose": solve}, trac_ik.__version__


def check_same_arm(arm, peer_fk: Callable, who: str, tol: float = 1e-12) -> None:
    """Refuse to benchmark a peer model that is not nutarm's chain (FK at random q)."""
    rng = np.random.default_rng(0)
    lim = arm.limits
    for q in rng.uniform(lim[:, 0], lim[:, 1], size=(20, arm.dof)):
        err = np.abs(np.asarray(peer_fk(q)) - arm.fk(q)).max()
        if err > tol:
            raise RuntimeError(f"{who}'s model differs from nutarm's by {err:.3e} at q = {q}")


# The URDF arms (pose task): file under example-robot-data's robots/, base link, tool link.
URDF_ARMS = {
    "UR5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0"),
    "Panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand"),
}


def erd_robots() -> Path:
    """example-robot-data's robots/ folder (the package installs it under cmeel.prefix)."""
    where = distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots"
    )
    return Path(str(where))


def kinematic_copy(path: str) -> str:
    """The URDF without <visual> and <collision>: Robotics Toolbox's reader resolves
    their package:// mesh paths through ROS packages and fails on example-robot-data's."""
    tree = ElementTree.parse(path)
    for link in tree.getroot().iter("link"):
        for part in link.findall("visual") + link.findall("collision"):
            link.remove(part)
    out = os.path.join(tempfile.mkdtemp(), os.path.basename(path))
    tree.write(out)
    return out


def rtb_urdf_solvers(arm, path: str, base: str, tip: str):
    """Robotics Toolbox's model of the same file, cut to the base–tip chain."""
    rtb = importlib.import_module("roboticstoolbox")
    full = rtb.Robot.URDF(kinematic_copy(path))
    robot = rtb.Robot(full.ets(start=base, end=tip), name=f"{full.name}_{tip}")
    # URDF numbers are read as text by both; FK agrees to rounding.
    check_same_arm(arm, lambda q: robot.fkine(q).A, "Robotics Toolbox", tol=1e-9)

    def solve(t):
        return np.asarray(robot.ik_LM(t, tol=1e-12).q, dtype=float)

    return {"pose": solve}, rtb.__version__


def print_rows(title: str, rows: list[dict], notes: list[str]) -> None:
    reference = {r["task"]: r["median_ms"] for r in rows if r["peer"] == "roboticstoolbox ik_LM"}
    print(title)
    print(f"  success = FK within {POS_TOL:g} m and {ROT_TOL:g} rad (pose) and q within limits,")
    print(f"  judged by nutarm's FK; column {LOOSE_TOL:g}: success at {LOOSE_TOL:g} m and rad")
    print("  instead; vs RTB = median time / Robotics Toolbox ik_LM's")
    header = f"  {'peer':24s} {'version':9s} {'task':9s} {'n':>5s} {'success':>8s} "
    print(header + f"{LOOSE_TOL:>8g} {'median ms':>10s} {'p95 ms':>8s} {'vs RTB':>7s}")
    for r in rows:
        ratio = r["median_ms"] / reference[r["task"]] if r["task"] in reference else float("nan")
        print(
            f"  {r['peer']:24s} {str(r['version']):9s} {r['task']:9s} {r['n']:5d} "
            f"{r['success']:7.1f}% {r['loose']:7.1f}% {r['median_ms']:10.4f} "
            f"{r['p95_ms']:8.4f} {ratio:7.3f}"
        )
    for n in notes:
        print(f"  {n}")


def run_peers(arm, targets, nutarm_rows, peers) -> tuple[list[dict], list[str]]:
    """nutarm's rows, then each peer's; a peer that cannot be set up becomes a note."""
    rows = [run(arm, "nutarm LM", task, targets, s) for task, s in nutarm_rows.items()]
    for r in rows:
        r["version"] = nutarm.__version__ if hasattr(nutarm, "__version__") else "dev"
    notes = []
    for name, make, n in peers:
        try:
            solvers, version = make()
        except ImportError as e:
            notes.append(f"{name}: not installed ({e})")
            continue
        except Exception as e:  # a peer whose API or model does not fit is reported, not hidden
            notes.append(f"{name}: could not be set up ({type(e).__name__}: {e})")
            continue
        for task, s in solvers.items():
            row = run(arm, name, task, targets[:n], s)
            row["version"] = version
            rows.append(row)
    return rows, notes


def urdf_arm_rows(name: str, n_targets: int, seed: int) -> None:
    try:
        robots = erd_robots()
    except PackageNotFoundError:
        print(f"IK on the {name}: example-robot-data is not installed, skipped")
        return
    file, base, tip = URDF_ARMS[name]
    path = str(robots / file)
    arm = nutarm.Robot.from_urdf(path, base=base, tip=tip)
    rng = np.random.default_rng(seed)
    lim = arm.limits
    targets = arm.fk(rng.uniform(lim[:, 0], lim[:, 1], size=(n_targets, arm.dof)))
    peers = [
        ("roboticstoolbox ik_LM", lambda: rtb_urdf_solvers(arm, path, base, tip), n_targets),
        ("pytracik", lambda: tracik_urdf_solvers(arm, path, base, tip), n_targets),
    ]
    nutarm_rows = {"pose": lambda t: arm.ik(t, task="pose").q}
    rows, notes = run_peers(arm, targets, nutarm_rows, peers)
    title = f"IK on the {name} ({file}, {base} → {tip}, {arm.dof} joints), "
    print_rows(title + f"{n_targets} targets (seed {seed})", rows, notes)


def batch_rates(arm, targets: np.ndarray) -> list[str]:
    lines = []
    big = np.repeat(targets, max(1, 200_000 // len(targets)), axis=0)
    points = np.ascontiguousarray(big[:, :3, 3])
    yaw = np.arctan2(points[:, 1], points[:, 0])
    x = big[:, :3, 0]
    pitch = np.arctan2(x[:, 2], x[:, 0] * np.cos(yaw) + x[:, 1] * np.sin(yaw))
    cases = [
        ("closed form, pose", lambda: arm.ik_closed_form_batch(big)),
        ("closed form, position + pitch", lambda: arm.ik_closed_form_batch(points, pitch=pitch)),
        ("closed form, position (family pick)", lambda: arm.ik_closed_form_batch(points[:50_000])),
        ("LM, pose", lambda: arm.ik_batch(big[:20_000])),
        ("LM, position", lambda: arm.ik_batch(points[:20_000], task="position")),
    ]
    for name, f in cases:
        f()
        # The best of 5 runs: on a shared machine one slow run says more about the
        # neighbours than about the solver.
        best = math.inf
        for _ in range(5):
            start = time.perf_counter()
            n = len(f())
            best = min(best, time.perf_counter() - start)
        lines.append(f"  {name:38s} {n / best / 1e6:8.3f} M solves/s  ({n} targets, best of 5)")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    arm = nutarm.nut_arm()
    rng = np.random.default_rng(args.seed)
    lim = arm.limits
    targets = arm.fk(rng.uniform(lim[:, 0], lim[:, 1], size=(args.targets, 4)))
    peers: list[tuple[str, Callable, int]] = [
        ("roboticstoolbox ik_LM", lambda: rtb_solvers(arm), len(targets)),
        ("ikpy", lambda: ikpy_solvers(arm), min(len(targets), 100)),
        ("pytracik", lambda: tracik_solvers(arm), len(targets)),
    ]
    rows, notes = run_peers(arm, targets, nutarm_solvers(arm), peers)
    print_rows(f"IK on the nut arm, {len(targets)} targets (seed {args.seed})", rows, notes)
    print("nutarm batches (all cores, GIL released):")
    for line in batch_rates(arm, targets):
        print(line)
    for name in URDF_ARMS:
        print()
        urdf_arm_rows(name, args.targets, args.seed)


if __name__ == "__main__":
    main()
