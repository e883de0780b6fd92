"""A before/after record of the collision queries, to the bit: `collides`, `distance`,
`contacts` (within a margin) and `seat_collision` of the nut arm at seeded postures in
every shipped scene (self-collision on and off, base shapes in and out), and a few
seeded plans. Floats are written as `float.hex`, so a change of one bit shows.

    python benchmarks/collision_record.py --write before.json   # on the old build
    python benchmarks/collision_record.py --check before.json   # on the new one

`--check` prints the first differing entries and exits 1 when any differ. Both print
the record's SHA-256, to compare runs without keeping the file.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

import numpy as np

import nutarm

SCENES = Path(__file__).resolve().parents[1] / "scenes"
NAMES = ["bench20", "bench500", "under_shelf", "flange", "engine_bay"]
SEED = 20261221
POSTURES = 200
MARGIN = 0.05
OPTIONS = [(True, False), (False, False), (True, True)]


def hexes(values) -> list[str]:
    return [float(v).hex() for v in np.ravel(values)]


def contact_key(c: dict) -> list:
    return [
        c["shape"],
        c["other"],
        float(c["distance"]).hex(),
        *hexes(c["point"]),
        *hexes(c["other_point"]),
    ]


def seat_key(hit: dict | None) -> list | None:
    if hit is None:
        return None
    return [hit["part"], hit["link"], hit["other"], float(hit["depth"]).hex(), hit["reason"]]


def record() -> dict[str, object]:
    arm = nutarm.nut_arm()
    rng = np.random.default_rng(SEED)
    out: dict[str, object] = {}
    for name in NAMES:
        scene = nutarm.Scene.load(SCENES / f"{name}.toml")
        qs = rng.uniform(*arm.limits.T, size=(POSTURES, arm.dof))
        for self_collision, check_base in OPTIONS:
            opts = {"self_collision": self_collision, "check_base": check_base}
            tag = f"{name} self={self_collision} base={check_base}"
            out[f"{tag} collides"] = [bool(x) for x in arm.collides(qs, scene, **opts)]
            out[f"{tag} distance"] = hexes(arm.distance(qs, scene, **opts))
            out[f"{tag} contacts"] = [
                [contact_key(c) for c in arm.contacts(list(q), scene, MARGIN, **opts)] for q in qs
            ]
        seats = {}
        for nut in scene.nuts:
            seated = arm.check_task(scene, nut.name)
            best = seated.candidates[0].q if seated.candidates else None
            probes = ([list(best)] if best is not None else []) + [list(q) for q in qs[:40]]
            seats[nut.name] = [seat_key(arm.seat_collision(q, scene, nut.name)) for q in probes]
        out[f"{name} seat_collision"] = seats
        start = np.zeros(arm.dof)
        if arm.collides(start, scene):
            start = np.array([0.0, np.radians(17), 0.3, 0.0])
        free = [q for q in qs if not arm.collides(q, scene)][:3]
        plans = []
        for k, goal in enumerate(free):
            try:
                path = arm._plan_path(scene, list(start), list(goal), seed=k, max_time=60.0)
                plans.append(hexes(path[0]))
            except nutarm.PlanningError as e:
                plans.append(str(e))
        out[f"{name} plans"] = plans
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    group = ap.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", type=Path)
    group.add_argument("--check", type=Path)
    args = ap.parse_args()
    got = record()
    text = json.dumps(got)
    print(f"sha256 {hashlib.sha256(text.encode()).hexdigest()}")
    if args.write:
        args.write.write_text(text)
        print(f"{len(got)} entries written to {args.write}")
        return
    want = json.loads(args.check.read_text())
    bad = [k for k in want if want[k] != json.loads(json.dumps(got.get(k)))]
    bad += [k for k in got if k not in want]
    for k in bad[:10]:
        print(f"differs: {k}")
    print(f"{len(want) - len(bad)} of {len(want)} entries identical")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
