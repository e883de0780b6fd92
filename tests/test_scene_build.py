"""Building a scene part by part from Python costs amortised O(1) per part (the core
builds its broad phase once, on the first query after a change), and a query after
more parts sees them."""

from __future__ import annotations

import time

import numpy as np

import nutarm


def _build_seconds(n: int, kind: str) -> float:
    scene = nutarm.Scene()
    t = time.process_time()
    if kind == "box":
        for i in range(n):
            scene.add_box(f"b{i}", [0.1, 0.1, 0.1], [0.2 * i, 5.0, 0.0])
    else:
        for i in range(n):
            scene.add_nut(f"n{i}", [0.2 * i, 5.0, 0.0], [0.0, 0.0, 1.0])
    return time.process_time() - t


def _growth(kind: str, n: int) -> float:
    """CPU time of 2n additions over that of n, each the fastest of seven runs taken in
    turn (so that the other processes of a shared host slow both alike). Linear
    building gives about 2 (a little more as the tables outgrow the caches);
    rebuilding per part, as before, gave 5–8 per doubling from 1,000 parts."""
    small, large = [], []
    for _ in range(7):
        small.append(_build_seconds(n, kind))
        large.append(_build_seconds(2 * n, kind))
    return min(large) / min(small)


def test_adding_boxes_grows_linearly_per_doubling() -> None:
    ratio = _growth("box", 4000)
    assert ratio < 3.0, f"2n boxes took {ratio:.2f}x the time of n"


def test_adding_nuts_grows_linearly_per_doubling() -> None:
    ratio = _growth("nut", 8000)
    assert ratio < 3.0, f"2n nuts took {ratio:.2f}x the time of n"


def test_a_part_added_after_a_query_is_seen_by_the_next_query() -> None:
    arm = nutarm.nut_arm()
    q = np.zeros(4)
    tool = arm.fk(q)[:3, 3]
    scene = nutarm.Scene()
    for i in range(200):
        scene.add_box(f"far{i}", [0.1, 0.1, 0.1], [0.3 * i, 10.0, 0.0])
    assert not arm.collides(q, scene, self_collision=False)
    far = arm.distance(q, scene, self_collision=False)
    scene.add_box("at_the_tool", [0.05, 0.05, 0.05], tool)
    assert arm.collides(q, scene, self_collision=False)
    assert arm.distance(q, scene, self_collision=False) < 0.0 < far
    names = {c["other"] for c in arm.contacts(list(q), scene, self_collision=False)}
    assert names == {"at_the_tool"}


def test_a_refused_part_leaves_the_scene_as_it_was() -> None:
    scene = nutarm.Scene()
    scene.add_box("a", [0.1, 0.1, 0.1])
    for bad in (
        lambda: scene.add_box("a", [0.1, 0.1, 0.1]),
        lambda: scene.add_box("b", [-1, 1, 1]),
    ):
        try:
            bad()
        except nutarm.NutarmError:
            pass
        else:
            raise AssertionError("accepted")
    assert len(scene) == 1
    scene.add_box("b", [0.1, 0.1, 0.1])
    assert [o["name"] for o in scene.obstacles] == ["a", "b"]
