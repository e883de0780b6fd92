"""nutarm against Pinocchio, Robotics Toolbox, Modern Robotics and ikpy on the nut arm.

Each peer gets the same arm, built here from the geometry of docs/conventions.md (not from
nutarm), and must give nutarm's tool pose and Jacobian at random configurations before
anything is timed, so that no timing is of a wrong model. Then, from Python:

- one FK call, the tool pose as a 4×4 NumPy array;
- one space Jacobian (Robotics Toolbox has only the base-axes tool-origin Jacobian,
  nutarm's "world", which costs the same);
- FK of 100,000 random configurations, each peer's fastest way: nutarm and Robotics
  Toolbox vectorised, Pinocchio in a Python loop, Modern Robotics and ikpy in a loop on
  fewer configurations scaled to 100,000 (marked "scaled").

Times are medians of `timeit` repeats. The ratio is nutarm's time over the peer's: below
1 nutarm is faster. Run with `benchmarks/run`; `--quick` shortens every timing.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
import timeit
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

import nutarm

L0, L1, L3 = 0.5, 1.1, 0.5
N_BATCH = 100_000
SEED = 20261215

# The targets, as nutarm/Pinocchio ratios and an absolute batch time.
TARGET_FK_RATIO = 0.8
TARGET_JACOBIAN_RATIO = 1.0
TARGET_BATCH_SECONDS = 5e-3


def rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# Joint frames at home in base coordinates, each joint moving along its frame's own
# x, y or z axis so that every peer can use its aligned (fastest) joint types. The two
# pitch joints turn about −y of the base: frames rotated by Rz(π), axis +y.
HOME_FRAMES = [
    ("base_yaw", "Rz", rz(0.0), (0.0, 0.0, 0.0)),
    ("shoulder_pitch", "Ry", rz(np.pi), (0.0, 0.0, L0)),
    ("boom_extension", "Px", rz(0.0), (0.0, 0.0, L0)),
    ("elbow_pitch", "Ry", rz(np.pi), (L1, 0.0, L0)),
]
TOOL_HOME = (rz(0.0), (L1 + L3, 0.0, L0))


def tool_position(q: np.ndarray) -> np.ndarray:
    """The closed form of docs/conventions.md, an independent check of nutarm itself."""

    def u(a, b):
        return np.array([np.cos(a) * np.cos(b), np.sin(a) * np.cos(b), np.sin(b)])

    return np.array([0.0, 0.0, L0]) + (L1 + q[2]) * u(q[0], q[1]) + L3 * u(q[0], q[1] + q[3])


@dataclass
class Peer:
    name: str
    fk: Callable[[np.ndarray], np.ndarray]
    """One tool pose as a 4×4 array."""
    jacobian: Callable[[np.ndarray], np.ndarray] | None
    """The Jacobian in nutarm's (ω, v) row order, in nutarm's frame `jacobian_frame`."""
    jacobian_frame: str
    fk_stmt: str
    jacobian_stmt: str | None
    batch_stmt: str
    batch_rows: int
    """Configurations the batch statement does; fewer than N_BATCH means scaled."""
    env: dict


def pinocchio_peer(q_batch: np.ndarray) -> Peer:
    import pinocchio as pin

    model = pin.Model()
    kinds = {"Rz": pin.JointModelRZ, "Ry": pin.JointModelRY, "Px": pin.JointModelPX}
    parent, prev = 0, pin.SE3.Identity()
    for name, kind, rot, pos in HOME_FRAMES:
        frame = pin.SE3(rot, np.array(pos))
        parent = model.addJoint(parent, kinds[kind](), prev.inverse() * frame, name)
        prev = frame
    tool = pin.SE3(TOOL_HOME[0], np.array(TOOL_HOME[1]))
    fid = model.addFrame(pin.Frame("tool", parent, prev.inverse() * tool, pin.FrameType.OP_FRAME))
    data = model.createData()

    def fk(q):
        pin.framesForwardKinematics(model, data, q)
        return data.oMf[fid].homogeneous.copy()

    def jacobian(q):
        j = pin.computeFrameJacobian(model, data, q, fid, pin.WORLD)
        return np.vstack([j[3:], j[:3]])  # Pinocchio's rows are (v, ω)

    env = {
        "pin": pin,
        "model": model,
        "data": data,
        "fid": fid,
        "oMf": data.oMf,
        "ffk": pin.framesForwardKinematics,
        "cfj": pin.computeFrameJacobian,
        "WORLD": pin.WORLD,
        "Q": q_batch,
        "out": np.empty((len(q_batch), 4, 4)),
    }
    return Peer(
        "Pinocchio",
        fk,
        jacobian,
        "space",
        fk_stmt="ffk(model, data, q); oMf[fid].homogeneous",
        jacobian_stmt="cfj(model, data, q, fid, WORLD)",
        batch_stmt=(
            "for i, qi in enumerate(Q):\n"
            "    ffk(model, data, qi)\n"
            "    out[i] = oMf[fid].homogeneous"
        ),
        batch_rows=len(q_batch),
        env=env,
    )


def rtb_peer(q_batch: np.ndarray) -> Peer:
    from roboticstoolbox import ET

    # Rz(q0) · tz(L0) · R_{−y}(q1) · tx(q2 + L1) · R_{−y}(q3) · tx(L3)
    ets = ET.Rz() * ET.tz(L0) * ET.Ry(flip=True) * ET.tx() * ET.tx(L1) * ET.Ry(flip=True)
    ets = ets * ET.tx(L3)

    def jacobian(q):
        j = ets.jacob0(q)
        return np.vstack([j[3:], j[:3]])  # rows (v, ω), velocity of the tool origin

    return Peer(
        "Robotics Toolbox",
        ets.eval,
        jacobian,
        "world",
        fk_stmt="ets.eval(q)",
        jacobian_stmt="ets.jacob0(q)",
        batch_stmt="ets.eval(Q)",
        batch_rows=len(q_batch),
        env={"ets": ets, "Q": q_batch},
    )


def mr_peer(q_batch: np.ndarray) -> Peer:
    import modern_robotics as mr

    # Space screws (ω, v) with v = −ω × r, r a point on the axis, as columns.
    slist = np.array(
        [
            [0, 0, 1, 0, 0, 0],
            [0, -1, 0, L0, 0, 0],
            [0, 0, 0, 1, 0, 0],
            [0, -1, 0, L0, 0, -L1],
        ],
        dtype=float,
    ).T
    home = np.eye(4)
    home[:3, 3] = TOOL_HOME[1]
    return Peer(
        "Modern Robotics",
        lambda q: mr.FKinSpace(home, slist, q),
        lambda q: mr.JacobianSpace(slist, q),
        "space",
        fk_stmt="fkin(M, S, q)",
        jacobian_stmt="jac(S, q)",
        batch_stmt="for qi in Q:\n    fkin(M, S, qi)",
        batch_rows=len(q_batch),
        env={"fkin": mr.FKinSpace, "jac": mr.JacobianSpace, "M": home, "S": slist, "Q": q_batch},
    )


def ikpy_peer(q_batch: np.ndarray) -> Peer:
    from ikpy.chain import Chain
    from ikpy.link import OriginLink, URDFLink

    zero = np.zeros(3)
    y_down = np.array([0.0, -1.0, 0.0])
    links = [
        OriginLink(),
        URDFLink("base_yaw", zero, zero, rotation=np.array([0.0, 0.0, 1.0])),
        URDFLink("shoulder_pitch", np.array([0.0, 0.0, L0]), zero, rotation=y_down),
        URDFLink(
            "boom_extension",
            zero,
            zero,
            translation=np.array([1.0, 0.0, 0.0]),
            joint_type="prismatic",
        ),
        URDFLink("elbow_pitch", np.array([L1, 0.0, 0.0]), zero, rotation=y_down),
        URDFLink("tool", np.array([L3, 0.0, 0.0]), zero, joint_type="fixed"),
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # ikpy warns about the fixed links' mask
        chain = Chain(links, active_links_mask=[False, True, True, True, True, False])
    padded = np.hstack([np.zeros((len(q_batch), 1)), q_batch, np.zeros((len(q_batch), 1))])

    def fk(q):
        return chain.forward_kinematics(np.concatenate([[0.0], q, [0.0]]))

    return Peer(
        "ikpy",
        fk,
        None,
        "",
        fk_stmt="fkin(np.concatenate([[0.0], q, [0.0]]))",
        jacobian_stmt=None,
        batch_stmt="for qi in P:\n    fkin(qi)",
        batch_rows=len(q_batch),
        env={"fkin": chain.forward_kinematics, "np": np, "P": padded},
    )


def random_configs(robot, n: int, rng: np.random.Generator) -> np.ndarray:
    lim = np.asarray(robot.limits)
    return lim[:, 0] + (lim[:, 1] - lim[:, 0]) * rng.random((n, robot.dof))


def check_peers(robot, peers: list[Peer], rng: np.random.Generator) -> None:
    """Every peer's pose and Jacobian equal nutarm's at random q (else nothing is timed)."""
    for q in random_configs(robot, 8, rng):
        t = robot.fk(q)
        assert np.allclose(t[:3, 3], tool_position(q), atol=1e-12), "nutarm vs the closed form"
        for p in peers:
            got = np.asarray(p.fk(q))
            assert np.allclose(got, t, atol=1e-10), f"{p.name} FK differs at q={q}:\n{got}\n{t}"
            if p.jacobian is not None:
                want = robot.jacobian(q, p.jacobian_frame)
                got = np.asarray(p.jacobian(q))
                assert np.allclose(got, want, atol=1e-10), f"{p.name} Jacobian differs at q={q}"


def median_seconds(
    stmt: str, env: dict, repeat: int, min_time: float, clock=time.perf_counter
) -> float:
    """Median time of one execution of `stmt` over `repeat` timeit runs."""
    timer = timeit.Timer(stmt, globals=env, timer=clock)
    number = 1
    while timer.timeit(number) < min_time:  # like Timer.autorange, to min_time
        number *= 2
    return statistics.median(timer.repeat(repeat=repeat, number=number)) / number


def fmt_time(seconds: float) -> str:
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{seconds / scale:8.3f} {unit}"
    return f"{seconds / 1e-9:8.3f} ns"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="short timings (a smoke run)")
    args = parser.parse_args()
    repeat, min_time = (3, 0.02) if args.quick else (7, 0.2)
    small = 200 if args.quick else 10_000

    rng = np.random.default_rng(SEED)
    robot = nutarm.nut_arm()
    q_batch = random_configs(robot, N_BATCH, rng)
    peers = [
        pinocchio_peer(q_batch),
        rtb_peer(q_batch),
        mr_peer(q_batch[:small]),
        ikpy_peer(q_batch[: small // 5]),
    ]
    check_peers(robot, peers, rng)
    q = random_configs(robot, 1, rng)[0]

    ours = {
        "fk": median_seconds("fk(q)", {"fk": robot.fk, "q": q}, repeat, min_time),
        "jacobian": median_seconds("jac(q)", {"jac": robot.jacobian, "q": q}, repeat, min_time),
        "batch": median_seconds("fk(Q)", {"fk": robot.fk, "Q": q_batch}, repeat, min_time),
    }
    # CPU time of all threads: what the batch costs whatever else the machine runs.
    batch_cpu = median_seconds(
        "fk(Q)", {"fk": robot.fk, "Q": q_batch}, repeat, min_time, clock=time.process_time
    )
    rows = [("nutarm", "", ours["fk"], ours["jacobian"], ours["batch"])]
    ratios: dict[str, dict[str, float]] = {}
    for p in peers:
        env = {**p.env, "q": q}
        fk = median_seconds(p.fk_stmt, env, repeat, min_time)
        jac = median_seconds(p.jacobian_stmt, env, repeat, min_time) if p.jacobian_stmt else None
        # Slow loops: fewer repeats, each at least once through the whole loop.
        batch_one = median_seconds(p.batch_stmt, env, min(repeat, 3), 0.0)
        batch = batch_one * N_BATCH / p.batch_rows
        note = "" if p.batch_rows == N_BATCH else f"batch: {p.batch_rows} rows, scaled"
        rows.append((p.name, note, fk, jac, batch))
        ratios[p.name] = {"fk": ours["fk"] / fk, "batch": ours["batch"] / batch}
        if jac is not None:
            ratios[p.name]["jacobian"] = ours["jacobian"] / jac

    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    print(f"nut arm, 4 joints; median of {repeat} timeit repeats; q within the joint limits")
    print(f"{os.cpu_count()} cores; load average {load} (1, 5, 15 min) at the end of the run")
    print(f"{'':18} {'FK (4×4)':>12} {'Jacobian':>12} {'FK ×100,000':>12}")
    for name, note, fk, jac, batch in rows:
        jac_s = fmt_time(jac) if jac is not None else "         —  "
        print(f"{name:18} {fmt_time(fk)} {jac_s} {fmt_time(batch)}  {note}")
    print()
    print("nutarm / peer (below 1: nutarm is faster)")
    print(f"{'':18} {'FK':>8} {'Jacobian':>9} {'batch':>8}")
    for name, r in ratios.items():
        jac_r = f"{r['jacobian']:9.3f}" if "jacobian" in r else f"{'—':>9}"
        print(f"{name:18} {r['fk']:8.3f} {jac_r} {r['batch']:8.3f}")
    print()
    pin_r = ratios["Pinocchio"]
    targets = [
        (f"single FK ≤ {TARGET_FK_RATIO}× Pinocchio", pin_r["fk"], pin_r["fk"] <= TARGET_FK_RATIO),
        (
            f"Jacobian ≤ {TARGET_JACOBIAN_RATIO}× Pinocchio",
            pin_r["jacobian"],
            pin_r["jacobian"] <= TARGET_JACOBIAN_RATIO,
        ),
        (
            f"100k FK ≤ {TARGET_BATCH_SECONDS * 1e3:g} ms",
            ours["batch"] * 1e3,
            ours["batch"] <= TARGET_BATCH_SECONDS,
        ),
    ]
    print("targets (issue 2, item 10)")
    for what, value, ok in targets:
        print(f"  {what:28} {value:8.3f}  {'met' if ok else 'MISSED'}")
    rtb_ratio = ratios["Robotics Toolbox"]["batch"]
    print(f"  (100k FK is {rtb_ratio:.3f}× Robotics Toolbox's vectorised FK)")
    print(
        f"  (100k FK CPU time, all threads: {fmt_time(batch_cpu).strip()}; "
        "wall time below it means the cores ran in parallel)"
    )
    blas_note()


def blas_note() -> None:
    """Which BLAS kernel NumPy runs (it matters for the peers that lean on NumPy)."""
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return
    for lib in threadpool_info():
        if lib.get("user_api") == "blas":
            print(
                f"NumPy BLAS: {lib.get('internal_api')} {lib.get('version')}, "
                f"kernel {lib.get('architecture')}, {lib.get('num_threads')} threads"
            )


if __name__ == "__main__":
    main()
