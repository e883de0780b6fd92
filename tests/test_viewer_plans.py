"""Plan playback is generic over what a plan holds: the motion planner's `Plan` (path,
segments, trajectory), a task plan's named segments (free, approach, dwell, retract)
on the same fields, a bare path, or a (t, q) pair. Segment times are where the
trajectory passes the segment's waypoints."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from viewer_helpers import viewing

import nutarm
from nutarm.viewer.plan import plan_samples, posture_at, waypoint_times

SCENES = Path(__file__).resolve().parent.parent / "scenes"


@dataclass(frozen=True)
class Segment:  # the fields a plan's segments have (nutarm.motion.plan.Segment's)
    name: str
    start: int
    stop: int


def task_like_plan() -> SimpleNamespace:
    """Free to a, approach to b, dwell 1 s at b, retract to c; linear, 10 samples/s."""
    home, a = np.zeros(4), np.array([0, 0.3, 0.2, 0])
    b, c = np.array([0.1, 0.3, 0.3, -0.1]), np.array([0.1, 0.3, 0.2, -0.1])
    path = np.array([home, a, b, b, c])
    t = np.round(np.arange(0, 4.0001, 0.1), 10)
    legs = [(0, 1, home, a), (1, 2, a, b), (2, 3, b, b), (3, 4, b, c)]
    q = np.array(
        [next(p + (r - p) * (x - t0) for t0, t1, p, r in legs if t0 <= x <= t1) for x in t]
    )
    segments = [Segment("free", 0, 1), Segment("approach", 1, 2), Segment("dwell", 2, 3),
                Segment("retract", 3, 4)]  # fmt: skip
    return SimpleNamespace(path=path, segments=segments, trajectory=SimpleNamespace(t=t, q=q))


def test_task_plan_segments_land_on_their_times():
    p = plan_samples(task_like_plan())
    assert [name for name, *_ in p.segments] == ["free", "approach", "dwell", "retract"]
    np.testing.assert_allclose([(a, b) for _, a, b in p.segments],
                               [(0, 1), (1, 2), (2, 3), (3, 4)], atol=1e-12)  # fmt: skip
    assert p.segment_at(0.5) == "free" and p.segment_at(2.5) == "dwell"
    assert p.segment_at(3.7) == "retract"


def test_the_motion_planners_plan_plays_with_its_free_segment():
    arm = nutarm.nut_arm(efforts=[20, 20, 50, 5], velocities=[1, 1, 0.5, 2],
                         accelerations=[2, 2, 1, 4])  # fmt: skip
    scene = nutarm.Scene.load(SCENES / "bench20.toml")
    plan = arm.plan(scene, start=np.zeros(4), goal=[1.0, 0.3, 0.5, -0.5], seed=0)
    tr = plan.trajectory
    # Every waypoint is passed, in order, at a sample that equals it (rest to rest).
    times = waypoint_times(tr.t, tr.q, plan.path)
    assert np.all(np.diff(times) > 0) and times[0] == tr.t[0]
    for w, when in zip(plan.path, times, strict=True):
        np.testing.assert_allclose(posture_at(tr.t, tr.q, when), w, atol=1e-6)
    with viewing(arm, scene) as v:
        v.show_plan(plan)
        np.testing.assert_allclose(v.q, tr.q[0])
        v.plan_slider.value = float(tr.t[len(tr.t) // 2])  # what the browser's slider does
        np.testing.assert_allclose(v.q, tr.q[len(tr.t) // 2], atol=1e-12)
        assert "**free**" in v.plan_where.content


def test_a_bare_path_plays_one_waypoint_per_second():
    path = np.array([[0, 0, 0.1, 0], [0.5, 0.2, 0.3, 0.1], [1.0, 0.4, 0.5, 0.2]])
    p = plan_samples(SimpleNamespace(path=path, segments=[Segment("free", 0, 2)]))
    np.testing.assert_array_equal(p.t, [0, 1, 2])
    assert p.segments == [("free", 0.0, 2.0)]


def test_bad_segments_are_named():
    plan = task_like_plan()
    plan.segments = [Segment("approach", 1, 9)]
    with pytest.raises(nutarm.ShapeError, match="segment 'approach' spans waypoints 1..9"):
        plan_samples(plan)
    plan = task_like_plan()
    plan.path = plan.path + 0.5  # waypoints the trajectory never visits
    with pytest.raises(nutarm.ShapeError, match="does not pass waypoint 0"):
        plan_samples(plan)
