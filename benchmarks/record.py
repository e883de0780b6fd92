"""A bit-for-bit record of the numbers users see, to show that a refactoring changed none.

    python benchmarks/record.py --write before.json      # on the old tree
    python benchmarks/record.py --compare before.json    # on the new one

It records, every float as its exact hex (`float.hex`), so "equal" means the same bits:
- `check_tasks` on every nut of every shipped scene (feasible, the posture, misalignment,
  clearance, efforts, margins, every candidate's posture and failures);
- `plan` and `plan_task` for fixed seeds (path, iterations, nodes, motion bounds);
- a 32-design sobol sweep of `designs/flange_sweep.toml`: its `designs.csv` text;
- the collision queries at 200 seeded postures in each shipped scene, with self-collision
  on and off and the base shapes in and out: `collides`, `distance`, `contacts` within
  5 cm, and `seat_collision` at each nut's seated posture and 40 of those postures.
`--compare` prints the first keys that differ and exits 1 if any does.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

import nutarm
from nutarm import design
from nutarm.design import spec

ROOT = Path(__file__).resolve().parent.parent
SCENES = ["flange.toml", "under_shelf.toml", "engine_bay.toml", "flange_job.toml"]
TASK_SCENES = ["plinth.toml", "wheel_hub.toml", "open_floor.toml", "flange_wobble.toml"]


def bits(x) -> object:
    """Floats as exact hex, arrays as nested lists of them; other values as they are."""
    if x is None or isinstance(x, bool | int | str):
        return x
    if isinstance(x, float | np.floating):
        return float(x).hex()
    if isinstance(x, np.ndarray | list | tuple):
        return [bits(v) for v in (x.tolist() if isinstance(x, np.ndarray) else x)]
    raise TypeError(f"cannot record {type(x).__name__}")


def task_record(r) -> dict:
    fields = ("feasible", "failures", "q", "misalignment", "clearance", "efforts", "margins")
    out = {f: bits(getattr(r, f)) for f in fields}
    out["candidates"] = [{"q": bits(c.q), "failures": bits(list(c.failures))} for c in r.candidates]
    return out


def record() -> dict:
    robot = nutarm.nut_arm()
    doc: dict = {}
    for name in SCENES + [f"tasks/{t}" for t in TASK_SCENES]:
        scene = nutarm.Scene.load(ROOT / "scenes" / name)
        doc[f"check_tasks {name}"] = [task_record(r) for r in robot.check_tasks(scene)]
    scene = nutarm.Scene.load(ROOT / "scenes/flange.toml")
    start, goal = np.array([-1.0, 0.4, 0.3, -0.5]), np.array([2.0, 0.3, 0.5, 0.2])
    for seed in (0, 1, 2):
        p = robot.plan(scene, start=start, goal=goal, seed=seed)
        doc[f"plan flange seed {seed}"] = {
            "path": bits(p.path),
            "iterations": p.iterations,
            "nodes": p.nodes,
            "bound": bits(p.bound),
        }
    nut = next(r.nut for r in robot.check_tasks(scene) if r.feasible)
    p = robot.plan_task(scene, nut, start=start, seed=0)
    doc[f"plan_task flange {nut}"] = {"path": bits(p.path), "iterations": p.iterations}
    sweep = dataclasses.replace(spec.load(ROOT / "designs/flange_sweep.toml"), count=32)
    with tempfile.TemporaryDirectory() as out:
        design.sweep(sweep, out=out)
        doc["sweep flange_sweep 32 designs.csv"] = (Path(out) / "designs.csv").read_text()
    return doc


COLLISION_SCENES = ["bench20", "bench500", "under_shelf", "flange", "engine_bay"]
COLLISION_OPTIONS = [(True, False), (False, False), (True, True)]


def contact_record(c: dict) -> list:
    return [c["shape"], c["other"], bits(c["distance"]), bits(c["point"]), bits(c["other_point"])]


def seat_record(hit: dict | None) -> list | None:
    if hit is None:
        return None
    return [hit["part"], hit["link"], hit["other"], bits(hit["depth"]), hit["reason"]]


def collision_record() -> dict:
    arm = nutarm.nut_arm()
    rng = np.random.default_rng(20261221)
    doc: dict = {}
    for name in COLLISION_SCENES:
        scene = nutarm.Scene.load(ROOT / "scenes" / f"{name}.toml")
        qs = rng.uniform(*arm.limits.T, size=(200, arm.dof))
        for self_collision, check_base in COLLISION_OPTIONS:
            opts = {"self_collision": self_collision, "check_base": check_base}
            tag = f"{name} self={self_collision} base={check_base}"
            doc[f"{tag} collides"] = [bool(x) for x in arm.collides(qs, scene, **opts)]
            doc[f"{tag} distance"] = bits(arm.distance(qs, scene, **opts))
            doc[f"{tag} contacts"] = [
                [contact_record(c) for c in arm.contacts(list(q), scene, 0.05, **opts)] for q in qs
            ]
        seats = {}
        for nut in scene.nuts:
            seated = arm.check_task(scene, nut.name)
            probes = [list(c.q) for c in seated.candidates[:1]] + [list(q) for q in qs[:40]]
            seats[nut.name] = [seat_record(arm.seat_collision(q, scene, nut.name)) for q in probes]
        doc[f"{name} seat_collision"] = seats
    return doc


def compare(old: dict, new: dict) -> list[str]:
    return [k for k in sorted(old.keys() | new.keys()) if old.get(k) != new.get(k)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    group = ap.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", type=Path, help="write the record to this JSON file")
    group.add_argument("--compare", type=Path, help="compare with a record written before")
    args = ap.parse_args()
    doc = record() | collision_record()
    if args.write:
        args.write.write_text(json.dumps(doc, indent=0, sort_keys=True))
        print(f"recorded {len(doc)} entries in {args.write}")
        return 0
    differ = compare(json.loads(args.compare.read_text()), doc)
    for k in differ[:20]:
        print(f"differs: {k}")
    print(f"{len(doc)} entries, {len(differ)} differ from {args.compare}")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
