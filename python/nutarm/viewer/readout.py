"""What the viewer shows about one posture, all of it computed by the core: every link
frame, collision and clearance with the witness points, and the joint efforts (gravity,
plus the selected nut's task wrench) against the effort limits.

With a nut selected, collision is what the task check calls one (`seat_collision`): the
socket resting on that nut within its `seat` is contact, not collision."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

import nutarm


@dataclass(frozen=True)
class Readout:
    q: np.ndarray
    frames: np.ndarray
    """(dof + 2, 4, 4): the base (identity), each link frame, then the tool."""
    collides: bool | None
    """robot.collides with the scene and itself (with a nut selected, the task check's
    verdict at its seat); None for a robot without geometry."""
    collision: str | None
    """The task check's sentence for its collision (a nut selected), else None."""
    distance: float | None
    """Signed minimum distance (m), None without geometry."""
    witness: tuple[np.ndarray, np.ndarray] | None
    """The closest pair's points (base frame), None without geometry or obstacles."""
    touching: frozenset[str]
    """Names of the geometry's links in collision: in a pair at distance ≤ 0, or (a nut
    selected) the link of the part the task check names."""
    gravity: np.ndarray
    """Efforts that hold the arm against gravity, N·m or N."""
    task: np.ndarray
    """Efforts for the selected nut's wrench (Jᵀ F), zero when none is selected."""
    seconds: float
    """nutarm's time for all of the above."""

    @property
    def effort(self) -> np.ndarray:
        return self.gravity + self.task


# One `SeatProbe` per (robot, scene, nut) seen, made on the first frame of a drag and
# called on the next ones (the core then rebuilds and allocates nothing per frame); the
# objects are kept with it, so their ids stay theirs.
_PROBES: dict[tuple[int, int, int], tuple[object, object, object, nutarm.SeatProbe]] = {}


def seat_probe(robot: nutarm.Robot, scene: nutarm.Scene, nut: nutarm.Nut) -> nutarm.SeatProbe:
    """The cached `robot.seat_probe(scene, nut)`."""
    key = (id(robot), id(scene), id(nut))
    if key not in _PROBES:
        if len(_PROBES) > 16:
            _PROBES.clear()
        _PROBES[key] = (robot, scene, nut, robot.seat_probe(scene, nut))
    return _PROBES[key][3]


def evaluate(
    robot: nutarm.Robot,
    scene: nutarm.Scene,
    q: np.ndarray,
    nut: nutarm.Nut | None = None,
    geometry: bool = True,
) -> Readout:
    start = time.perf_counter()
    q = np.asarray(q, float)
    frames = robot.fk_frames(q, limits="ignore")
    collides = distance = witness = collision = None
    touching: frozenset[str] = frozenset()
    if geometry:
        distance = float(robot.distance(q, scene, limits="ignore"))
        # Every pair up to the minimum distance: the first is the closest, with its
        # witness points; those at distance ≤ 0 are the ones in contact.
        # (None when nothing is measured: no obstacles and no link pair left to check.)
        finite = np.isfinite(distance)
        pairs = robot.contacts(list(q), scene, margin=max(distance, 0.0) + 1e-9) if finite else []
        if pairs:
            witness = (np.asarray(pairs[0]["point"]), np.asarray(pairs[0]["other_point"]))
        if nut is None:
            collides = bool(robot.collides(q, scene, limits="ignore"))
            touching = frozenset(
                name
                for p in pairs
                if p["distance"] <= 0
                for name in (p["link"], p["other_link"])
                if name is not None
            )
        else:
            hit = seat_probe(robot, scene, nut)(list(q))
            collides = hit is not None
            collision = hit["reason"] if hit else None
            touching = frozenset([hit["link"]] if hit else [])
    gravity = robot.gravity_torques(q, limits="ignore")
    task = (
        np.zeros(robot.dof)
        if nut is None
        else robot.joint_torques(q, nut.wrench, frame="world", limits="ignore")
    )
    seconds = time.perf_counter() - start
    return Readout(
        q, np.concatenate([robot.base[None], frames]), collides, collision, distance, witness,
        touching, gravity, task, seconds,
    )  # fmt: skip
