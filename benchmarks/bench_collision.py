"""nutarm's collision queries against Pinocchio's GeometryModel with coal on the nut
arm: the same robot shapes (from nutarm's collision geometry, attached to the joints of
Pinocchio's model of nutarm's URDF) and the same obstacles (scenes/bench20.toml and
bench500.toml, rebuilt in coal by tests/coal_scene.py), the same pairs tested.

Before timing, both must agree on the verdict and the minimum distance (1e-6 m) at
random configurations. Rows (medians of timeit repeats; the ratio is nutarm over
Pinocchio, below 1 nutarm is faster):

- one `collides` call vs `pin.computeCollisions(..., stop_at_first_collision=True)`;
- one `distance` call vs `pin.computeDistances` (+ the minimum over the pairs);
- batch `collides` throughput of 1,000,000 random configurations on all cores (nutarm)
  and Pinocchio's loop (scaled from fewer), in both scenes; the issue asks at least
  1 M/s in the 20-obstacle scene and at most 3× slower with 500 obstacles.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import timeit
from pathlib import Path

import numpy as np
import pinocchio as pin

import nutarm

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
import coal_scene  # noqa: E402

SEED = 20261215


class PinWorld:
    """Pinocchio model + GeometryModel of the arm and a scene."""

    def __init__(self, arm: nutarm.Robot, scene: nutarm.Scene):
        self.model = pin.buildModelFromXML(arm.to_urdf("nut_arm"))
        self.data = self.model.createData()
        self.geom = pin.GeometryModel()
        world = coal_scene.CoalWorld(arm, scene)
        q0 = np.zeros(arm.dof)
        pin.forwardKinematics(self.model, self.data, q0)
        robot_ids = []
        for s, (shape, tf) in zip(world.shapes, world.placed_robot(q0), strict=True):
            # The link k of nutarm is moved by Pinocchio's joint k (joint 0 = universe).
            joint = s["link"]
            placement = self.data.oMi[joint].inverse() * pin.SE3(
                tf.getRotation(), tf.getTranslation()
            )
            robot_ids.append(
                self.geom.addGeometryObject(pin.GeometryObject(s["name"], joint, placement, shape))
            )
        obstacle_ids = []
        for name, (shape, tf) in zip(world.names, world.obstacles, strict=True):
            pose = pin.SE3(tf.getRotation(), tf.getTranslation())
            obstacle_ids.append(
                self.geom.addGeometryObject(pin.GeometryObject(name, 0, pose, shape))
            )
        for i in world.scene_shapes:
            for k in obstacle_ids:
                self.geom.addCollisionPair(pin.CollisionPair(robot_ids[i], k))
        for i, j in world.self_pairs:
            self.geom.addCollisionPair(pin.CollisionPair(robot_ids[i], robot_ids[j]))
        self.gdata = pin.GeometryData(self.geom)
        self.pairs = len(self.geom.collisionPairs)

    def collides(self, q: np.ndarray) -> bool:
        return pin.computeCollisions(self.model, self.data, self.geom, self.gdata, q, True)

    def distance(self, q: np.ndarray) -> float:
        pin.computeDistances(self.model, self.data, self.geom, self.gdata, q)
        return min(r.min_distance for r in self.gdata.distanceResults)


def median_time(stmt, number: int, repeat: int) -> float:
    return statistics.median(timeit.repeat(stmt, number=number, repeat=repeat)) / number


def check_agreement(arm, scene, pw: PinWorld, qs: np.ndarray) -> None:
    for q in qs:
        d_n, d_p = arm.distance(q, scene), pw.distance(q)
        if abs(d_p) > 1e-9:
            assert (d_n < 0) == (d_p < 0) == pw.collides(q) == arm.collides(q, scene), (q, d_n, d_p)
        if d_p > 1e-9:
            assert abs(d_n - d_p) <= 1e-6, (q, d_n, d_p)


def bench_scene(arm, name: str, rng, number: int, repeat: int, batch: int):
    """The rows of one scene, and nutarm's batch rate (configurations per second)."""
    scene = nutarm.Scene.load(ROOT / "scenes" / f"{name}.toml")
    pw = PinWorld(arm, scene)
    check_agreement(arm, scene, pw, rng.uniform(*arm.limits.T, size=(300, 4)))
    q = rng.uniform(*arm.limits.T, size=4)
    t = {
        "nutarm collides": median_time(lambda: arm.collides(q, scene), number, repeat),
        "pin computeCollisions": median_time(lambda: pw.collides(q), number, repeat),
        "nutarm distance": median_time(lambda: arm.distance(q, scene), number, repeat),
        "pin computeDistances": median_time(lambda: pw.distance(q), number // 4, repeat),
    }
    Q = rng.uniform(*arm.limits.T, size=(batch, 4))
    arm.collides(Q[:1000], scene)
    t_batch = statistics.median(timeit.repeat(lambda: arm.collides(Q, scene), number=1, repeat=3))
    few = Q[:2000]
    t_pin = statistics.median(
        timeit.repeat(lambda: [pw.collides(x) for x in few], number=1, repeat=3)
    )
    print(f"{name}: {pw.pairs} pairs in Pinocchio's GeometryModel; verdicts and distances agree")
    rows = [
        (name, "one collides", t["nutarm collides"], t["pin computeCollisions"]),
        (name, "one distance", t["nutarm distance"], t["pin computeDistances"]),
        (name, f"collides × {batch:,} (per config)", t_batch / batch, t_pin / len(few)),
    ]
    return rows, batch / t_batch


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    number, repeat = (200, 5) if args.quick else (2000, 9)
    batch = 100_000 if args.quick else 1_000_000
    arm = nutarm.nut_arm()
    rng = np.random.default_rng(SEED)
    print(f"nutarm {nutarm.__name__}, Pinocchio {pin.__version__}; {os.cpu_count()} cores")
    rows = []
    rates = {}
    for name in ("bench20", "bench500"):
        scene_rows, rates[name] = bench_scene(arm, name, rng, number, repeat, batch)
        rows += scene_rows
    print(f"{'scene':9} {'row':32} {'nutarm':>10} {'Pinocchio':>10} {'ratio':>7}")
    for scene, row, a, b in rows:
        print(f"{scene:9} {row:32} {a * 1e6:8.3f}µs {b * 1e6:8.3f}µs {a / b:7.3f}")
    r20, r500 = rates["bench20"], rates["bench500"]
    print(
        f"batch collides: {r20 / 1e6:.2f} M configs/s (20 obstacles), {r500 / 1e6:.2f} M/s (500): "
        f"500 is {r20 / r500:.2f}× slower (targets: ≥ 1 M/s, ≤ 3×)"
    )


if __name__ == "__main__":
    main()
