"""MotionBenchMaker's Panda problems (7 sets × 100, as VAMP ships them): nutarm's
planner with the Panda as OBJ meshes (their convex hulls) and as VAMP's 59 spheres,
against VAMP's RRT-Connect on the same problems in the same run.

Per set and model: success within the budget (1 s) over the valid problems (start and
goal free for that model), median and 95th percentile of planning and of
simplification time (the core's own clocks, wall time), the median CPU time of the
whole call (this thread's clock: on a shared host, the honest figure), the median path
length (joint space, rad), and the collisions found when every solved path is re-checked
independently: coal (Pinocchio's collision library) on a grid of at most `--grid` rad
per joint between checks, robot shapes against the scene through coal's broad phase,
self pairs by coal (meshes) or by the spheres' closed form.

VAMP (vamp-planner 0.6.4, built from its sdist: shared notes, vamp-offline.md) runs in
its own interpreter (`--vamp-python`, default $VAMP_PYTHON) on the same problems, its
defaults (RRT-Connect, its sphere model, capsule cylinders but in `box`), one run per
problem, its own timer. Without it, its published figures are quoted.

    python benchmarks/bench_mbm.py --resources DIR [--sets cage,box] [--limit N]

DIR: VAMP's `resources/panda` (panda.urdf, panda_spherized.urdf, panda.srdf, meshes/,
problems.tar.bz2).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import mbm_problems  # noqa: E402

# PlanOptions::vamp_like (the core's), spelled out for the binding's keywords.
VAMP_LIKE = {
    "step": 1.0,
    "single_joint_samples": False,
    "dynamic_domain": 2.0,
    "keep_blocked_part": False,
}

PUBLISHED = (
    "VAMP's published figures (its resources/README.md, Ryzen 9 7950X, one core): "
    "699/699 valid problems, planning median 35 µs, simplification median 57 µs"
)


def euler_xyz(r: np.ndarray) -> list[float]:
    """[a, b, c] with R = Rz(c) Ry(b) Rx(a): VAMP's `orientation_euler_xyz`."""
    return [
        float(np.arctan2(r[2, 1], r[2, 2])),
        float(-np.arcsin(np.clip(r[2, 0], -1, 1))),
        float(np.arctan2(r[1, 0], r[0, 0])),
    ]


def vamp_problem(p: mbm_problems.Problem) -> dict:
    """The problem in the dictionary form `vamp.problem_dict_to_vamp` reads."""

    def common(o):
        pose = np.asarray(o["pose"])
        return {
            "name": o["name"],
            "position": pose[:3, 3].tolist(),
            "orientation_euler_xyz": euler_xyz(pose[:3, :3]),
        }

    return {
        "problem": p.set,
        "index": p.index,
        "start": p.start,
        "goals": [p.goal],
        "sphere": [],
        "box": [common(b) | {"half_extents": [s / 2 for s in b["size"]]} for b in p.boxes],
        "cylinder": [
            common(c) | {"radius": c["radius"], "length": c["length"]} for c in p.cylinders
        ],
    }


def vamp_worker(path: str) -> None:
    """Runs in VAMP's interpreter: plans each problem, prints one JSON line per problem."""
    import vamp

    vm, planner, plan_settings, simp_settings = vamp.configure_robot_and_planner_with_kwargs(
        "panda", "rrtc"
    )
    sampler = vm.halton()
    for d in json.loads(Path(path).read_text()):
        env = vamp.problem_dict_to_vamp(d)
        valid = vm.validate(d["start"], env) and vm.validate(d["goals"][0], env)
        row = {"set": d["problem"], "index": d["index"], "valid": bool(valid)}
        if valid:
            sampler.reset()
            r = planner(d["start"], d["goals"], env, plan_settings, sampler)
            row["solved"] = bool(r.solved)
            if r.solved:
                s = vm.simplify(r.path, env, simp_settings, sampler)
                row["plan"] = r.nanoseconds * 1e-9
                row["simplify"] = s.nanoseconds * 1e-9
        print(json.dumps(row), flush=True)


def run_vamp(python: str, problems: list[mbm_problems.Problem]) -> dict | None:
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump([vamp_problem(p) for p in problems], f)
    try:
        out = subprocess.run(
            [python, __file__, "--vamp-worker", f.name], capture_output=True, text=True, check=True
        ).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"VAMP did not run ({e}): its published figures instead", file=sys.stderr)
        return None
    finally:
        os.unlink(f.name)
    rows = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    return {(r["set"], r["index"]): r for r in rows}


class Recheck:
    """A robot's shapes and a scene in coal: `collides(q)` for (N, dof) configurations."""

    def __init__(self, robot, scene):
        import coal

        sys.path.insert(0, str(HERE.parent / "tests"))
        import coal_scene

        self.coal = coal
        self.robot = robot
        self.shapes = robot.collision_shapes
        self.scene_mgr = coal.DynamicAABBTreeCollisionManager()
        self.obstacles = []
        for o in scene.obstacles:
            geom, tf = coal_scene.coal_placed(o, np.asarray(o["pose"], float))
            obj = coal.CollisionObject(geom, tf)
            obj.computeAABB()
            self.obstacles.append(obj)
            self.scene_mgr.registerObject(obj)
        self.scene_mgr.setup()
        self.geoms = [robot_geom(s) for s in self.shapes]
        self.local = [coal_scene_local(s) for s in self.shapes]
        self.objects = [coal.CollisionObject(g) for g in self.geoms]
        self.robot_mgr = coal.DynamicAABBTreeCollisionManager()
        for i, obj in enumerate(self.objects):
            if self.shapes[i]["link"] != 0:
                self.robot_mgr.registerObject(obj)
        self.robot_mgr.setup()
        disabled = {frozenset((p.link1, p.link2)) for p in robot.disabled_collision_pairs}
        n = len(self.shapes)
        self.pairs = [
            (i, j)
            for i in range(n)
            for j in range(i + 1, n)
            if self.shapes[i]["link"] != self.shapes[j]["link"]
            and frozenset((self.shapes[i]["link_name"], self.shapes[j]["link_name"]))
            not in disabled
        ]
        self.spheres = all(s["type"] == "sphere" for s in self.shapes)

    def poses(self, q: np.ndarray) -> np.ndarray:
        """(N, shapes, 4, 4) world poses of each shape (capsules in coal's frame)."""
        frames = self.robot.fk_frames(q, limits="ignore")
        base = np.broadcast_to(np.eye(4), (len(q), 1, 4, 4))
        links = np.concatenate([base, frames[:, :-1]], axis=1)
        idx = [s["link"] for s in self.shapes]
        return links[:, idx] @ np.stack(self.local)

    def collides(self, q: np.ndarray) -> np.ndarray:
        coal = self.coal
        poses = self.poses(q)
        hit = np.zeros(len(q), bool)
        if self.spheres and self.pairs:
            i, j = np.array(self.pairs).T
            r = np.array([s["radius"] for s in self.shapes])
            c = poses[:, :, :3, 3]
            gap = np.linalg.norm(c[:, i] - c[:, j], axis=-1) - r[i] - r[j]
            hit |= (gap <= 0).any(axis=1)
        for k, pk in enumerate(poses):
            if hit[k]:
                continue
            for obj, p in zip(self.objects, pk, strict=True):
                obj.setTransform(coal.Transform3s(p[:3, :3].copy(), p[:3, 3].copy()))
                obj.computeAABB()  # the broad phase reads the boxes, not the poses
            self.robot_mgr.update()
            cb = coal.CollisionCallBackDefault()
            self.scene_mgr.collide(self.robot_mgr, cb)
            if cb.data.result.isCollision():
                hit[k] = True
                continue
            if not self.spheres:
                req, res = coal.CollisionRequest(), coal.CollisionResult()
                for i, j in self.pairs:
                    res.clear()
                    if coal.collide(self.objects[i], self.objects[j], req, res):
                        hit[k] = True
                        break
        return hit


def robot_geom(s: dict):
    """A robot shape in coal; a convex hull (a link's mesh) from its points by qhull."""
    import coal
    import coal_scene

    if s["type"] != "convex":
        return coal_scene.coal_placed(s, np.eye(4))[0]
    pts = coal.StdVec_Vec3s()
    for p in np.asarray(s["points"], float):
        pts.append(p)
    return coal.Convex.convexHull(pts, False, "")


def coal_scene_local(s: dict) -> np.ndarray:
    """A shape's placement on its link, in coal's frame for it (capsules: z along a→b)."""
    import coal_scene

    if s["type"] == "convex":
        return np.asarray(s["pose"], float)
    _, tf = coal_scene.coal_placed(s, np.asarray(s["pose"], float))
    out = np.eye(4)
    out[:3, :3] = tf.getRotation()
    out[:3, 3] = tf.getTranslation()
    return out


def grid(path: np.ndarray, spacing: float) -> np.ndarray:
    """Every waypoint and points between them at most `spacing` rad apart per joint."""
    pts = [path[:1]]
    for a, b in zip(path[:-1], path[1:], strict=True):
        n = max(1, int(np.ceil(np.abs(b - a).max() / spacing)))
        s = np.arange(1, n + 1)[:, None] / n
        pts.append(a + s * (b - a))
    return np.concatenate(pts)


def pct(xs, p):
    return float(np.percentile(xs, p)) if xs else float("nan")


def fmt_t(x: float) -> str:
    if not np.isfinite(x):
        return "–"
    return f"{x * 1e6:.0f} µs" if x < 1e-3 else f"{x * 1e3:.2f} ms"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--resources",
        type=Path,
        default=os.environ.get("MBM_RESOURCES"),
        help="VAMP's resources/panda (default: $MBM_RESOURCES)",
    )
    ap.add_argument("--sets", help="comma-separated set names (default: all)")
    ap.add_argument("--limit", type=int, help="the first N problems of each set")
    ap.add_argument("--budget", type=float, default=1.0, help="seconds per problem")
    ap.add_argument("--models", default="meshes,spheres")
    ap.add_argument("--grid", type=float, default=0.005, help="re-check spacing, rad per joint")
    ap.add_argument("--vamp-python", default=os.environ.get("VAMP_PYTHON"))
    ap.add_argument("--vamp-worker", help=argparse.SUPPRESS)
    ap.add_argument("--json", type=Path, help="write every row here too")
    args = ap.parse_args()
    if args.vamp_worker:
        vamp_worker(args.vamp_worker)
        return
    if args.resources is None:
        # benchmarks/run calls every bench without options: no problems to plan.
        print("no --resources (VAMP's resources/panda) nor $MBM_RESOURCES: skipped")
        return

    sets = args.sets.split(",") if args.sets else None
    problems = mbm_problems.load(args.resources / "problems.tar.bz2", sets)
    flat = [p for ps in problems.values() for p in ps[: args.limit]]
    print(f"{len(flat)} problems; {platform.processor() or platform.machine()}, {cpu_name()}")
    robots = {m: mbm_problems.panda(args.resources, m == "spheres") for m in args.models.split(",")}
    # Set by set, VAMP then nutarm on the same problems: on a shared host the load
    # drifts over a run, and each set's ratio should see the same.
    vamp: dict | None = {} if args.vamp_python else None
    rows = []
    for ps in problems.values():
        ps = ps[: args.limit]
        if vamp is not None:
            got = run_vamp(args.vamp_python, ps)
            vamp = None if got is None else vamp | got
        for model, robot in robots.items():
            rows += plan_all(robot, model, ps, args)
    if vamp is None:
        print(PUBLISHED)
    if args.json:
        args.json.write_text(json.dumps(rows))
    report(rows, vamp, [s for s in problems])


def plan_all(robot, model: str, problems: list, args) -> list[dict]:
    """nutarm's rows for `problems` with `robot` (the model named `model`)."""
    import nutarm

    rows = []
    for p in problems:
        scene = mbm_problems.scene(p)
        row = {"model": model, "set": p.set, "index": p.index}
        row["valid"] = not (robot.collides(p.start, scene) or robot.collides(p.goal, scene))
        if row["valid"]:
            try:
                cpu = time.thread_time()
                raw = robot._plan_path(
                    scene, p.start, p.goal, seed=0, max_time=args.budget, **VAMP_LIKE
                )
                path, plan_s, simp_s = raw.path, raw.search_seconds, raw.shortcut_seconds
                cpu = time.thread_time() - cpu
                row |= {"solved": plan_s <= args.budget, "plan": plan_s, "simplify": simp_s}
                row["cpu"] = cpu
                row["length"] = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
                row["collisions"] = int(Recheck(robot, scene).collides(grid(path, args.grid)).sum())
            except nutarm.PlanningError as e:
                row |= {"solved": False, "reason": e.reason}
        rows.append(row)
    return rows


def cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def report(rows: list[dict], vamp: dict | None, sets: list[str]) -> None:
    head = (
        "| set | model | invalid | solved ≤ 1 s | plan median | plan p95 | simplify median"
        " | simplify p95 | CPU median | length | re-check hits |"
    )
    if vamp is not None:
        head += (
            " VAMP solved | VAMP plan median | VAMP simplify median | plan ratio | simplify ratio |"
        )
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    models = sorted({r["model"] for r in rows})
    for s in [*sets, "all"]:
        for m in models:
            rs = [r for r in rows if r["model"] == m and (s == "all" or r["set"] == s)]
            valid = [r for r in rs if r["valid"]]
            ok = [r for r in valid if r.get("solved")]
            plan = [r["plan"] for r in ok]
            simp = [r["simplify"] for r in ok]
            hits = sum(r.get("collisions", 0) for r in ok)
            cells = [
                s,
                m,
                str(len(rs) - len(valid)),
                f"{len(ok)}/{len(valid)}",
                *(fmt_t(pct(xs, k)) for xs in (plan, simp) for k in (50, 95)),
                fmt_t(pct([r["cpu"] for r in ok], 50)),
                f"{pct([r['length'] for r in ok], 50):.2f}" if ok else "–",
                str(hits),
            ]
            line = "| " + " | ".join(cells) + " |"
            if vamp is not None:
                vs = [v for (vs_, _), v in vamp.items() if s == "all" or vs_ == s]
                vv = [v for v in vs if v["valid"]]
                vok = [v for v in vv if v.get("solved")]
                vp = pct([v["plan"] for v in vok], 50)
                vsimp = pct([v["simplify"] for v in vok], 50)
                line += (
                    f" {len(vok)}/{len(vv)} | {fmt_t(vp)} | {fmt_t(vsimp)}"
                    f" | {pct(plan, 50) / vp:.1f} | {pct(simp, 50) / vsimp:.1f} |"
                )
            print(line, flush=True)


if __name__ == "__main__":
    main()
