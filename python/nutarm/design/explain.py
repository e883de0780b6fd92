"""Why a design covers what it covers: per nut, the verdict, the failure that blocks an
uncovered nut and the task check's best verified suggestion (`robot.advise`); and, for a
coverage plateau (many designs at one coverage), the nuts that every design there misses
and what blocks them."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

import nutarm
from nutarm.design.evaluate import build_robot
from nutarm.design.spec import BASE_VARIABLES, Sweep

WHY = {
    "axis": "off the arm's plane: its socket cannot tilt out of the vertical plane through "
    "its base (a base move, or a wrist, reaches them)",
    "reach": "out of the arm's reach",
    "limits": "beyond a joint's limits",
    "collision": "blocked by an obstacle in every posture",
    "approach": "without a collision-free approach along the bolt",
    "effort": "beyond a joint's effort limit",
}
"""The task check's failure kinds in words."""

PLATEAU = 5
"""Designs at one coverage that make a plateau worth explaining."""
SAMPLE = 24
"""Designs of a plateau whose verdicts are checked (evenly spread over it)."""


@dataclass(frozen=True)
class NutVerdict:
    scene: str
    nut: str
    feasible: bool
    failure: str
    """The first failed check ("" where feasible)."""
    suggestion: str
    """The best verified suggestion, as `nutarm task` prints it ("" where none)."""


def robot(sweep: Sweep, row: np.ndarray, mounted: bool = True) -> nutarm.Robot:
    """The design's arm (`mounted`: at its base pose in the scenes; else at the origin)."""
    design = sweep.design(row[: len(sweep.names)])
    if not mounted:
        design |= {k: 0.0 for k in BASE_VARIABLES}
    return build_robot(design, sweep.fixed)


def model_file(sweep: Sweep, row: np.ndarray, name: str) -> str:
    """The design as a model file: the arm at the origin (a model file reads back the nut
    arm's shape only unmounted), its base pose and drives in the opening comment."""
    design = sweep.design(row[: len(sweep.names)])
    pose = ", ".join(f"{k} = {design[k]:.6g}" for k in BASE_VARIABLES)
    notes = [f"# Mount this arm at {pose} (m, base_yaw in degrees) in the sweep's scenes."]
    for key, own in sweep.choices.items():
        notes.append(f"# {key}: {sweep.drives[own[int(design[key])]].name}")
    return "\n".join(notes) + "\n" + robot(sweep, row, mounted=False).to_toml(name)


def verdicts(sweep: Sweep, row: np.ndarray, scenes, advise: bool = True) -> list[NutVerdict]:
    """Every nut of every scene for one design (with `advise`, each uncovered nut's best
    suggestion, which costs the advice's searches)."""
    from nutarm.advice import suggestion_text, unsuggested_text

    arm = robot(sweep, row)
    out = []
    for path, scene in zip(sweep.scenes, scenes, strict=True):
        for nut, r in zip(scene.nuts, arm.check_tasks(scene), strict=True):
            tip = ""
            if advise and not r.feasible:
                a = arm.advise(scene, nut)
                if a["suggestions"]:
                    tip = suggestion_text(a["suggestions"][0])
                elif a["unsuggested"]:
                    tip = unsuggested_text(a["unsuggested"][0])
                else:
                    tip = "none found"
            first = r.failures[0] if r.failures else ""
            out.append(NutVerdict(path.name, r.nut, r.feasible, first, tip))
    return out


@dataclass(frozen=True)
class Plateau:
    coverage: float
    designs: int
    blocked: list[str]
    """scene:nut of the nuts no checked design of the plateau covers."""
    why: Counter
    """Failure kind → how many of those nuts it blocks (on the plateau's first design)."""

    def text(self) -> str:
        head = f"{self.designs} designs cover {100 * self.coverage:.0f} % of the nuts"
        if not self.blocked:
            return head + ": no nut is missed by all of them."
        parts = [f"{n} {WHY.get(k, k)}" for k, n in self.why.most_common()]
        return (
            f"{head}; {len(self.blocked)} nuts are missed by every one of them: "
            + "; ".join(parts)
            + "."
        )


def plateaus(sweep: Sweep, coverage: np.ndarray, rows: np.ndarray, scenes, top: int = 3):
    """The `top` highest coverages held by at least `PLATEAU` designs, explained."""
    levels, counts = np.unique(np.round(coverage, 9), return_counts=True)
    out = []
    for level, count in sorted(zip(levels, counts, strict=True), reverse=True):
        if count < PLATEAU or len(out) == top:
            continue
        at = np.flatnonzero(np.round(coverage, 9) == level)
        pick = at[np.linspace(0, len(at) - 1, min(SAMPLE, len(at))).astype(int)]
        missed = None
        for i in pick:
            arm = robot(sweep, rows[i])
            feasible = np.concatenate([arm.task_verdicts(sc).feasible for sc in scenes])
            missed = ~feasible if missed is None else missed & ~feasible
        pairs = zip(sweep.scenes, scenes, strict=True)
        names = [f"{p.name}:{n.name}" for p, sc in pairs for n in sc.nuts]
        blocked = [n for n, m in zip(names, missed, strict=True) if m]
        first = verdicts(sweep, rows[pick[0]], scenes, advise=False)
        why = Counter(v.failure for v, m in zip(first, missed, strict=True) if m)
        out.append(Plateau(float(level), int(count), blocked, why))
    return out
