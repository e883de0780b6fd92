"""Jobs (robot.plan_job) on the shipped top flange: every timed sample collision-free
(re-checked at 1 mm with `collides`), within every limit, at rest on the bolt through
each dwell, the dwell efforts the statics of that pass's wrench (Jᵀ F + gravity, an
independent formula); the order per pass; `optimize` never slower than `given` and equal
to exhaustive search over the planned transfer times; infeasible nuts never skipped
silently."""

import itertools
from pathlib import Path

import numpy as np
import pytest

import nutarm

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
REL = 1e-6
START = np.array([0.0, 0.5, 0.0, -0.5])


def arm():
    return nutarm.nut_arm(
        efforts=[60.0, 60.0, 80.0, 30.0],
        velocities=[1.0, 1.0, 0.5, 2.0],
        accelerations=[2.0, 2.0, 1.0, 4.0],
    )


@pytest.fixture(scope="module")
def job():
    robot, scene = arm(), nutarm.Scene.load(SCENES / "flange_job.toml")
    plan = robot.plan_job(scene, start=START, passes=(0.3, 0.6, 1.0), check_pass=True, dwell=0.5)
    return robot, scene, plan, plan.trajectory


def test_the_order_is_the_star_three_passes_then_round_the_circle(job):
    _, _, plan, _ = job
    star = [f"bolt{b - 1}" for b in (1, 5, 3, 7, 2, 6, 4, 8)]
    assert plan.order == [star, star, star, [f"bolt{k}" for k in range(8)]]
    assert plan.passes == [0.3, 0.6, 1.0, 1.0]
    assert len(plan.steps) == 32
    names = [s.name for s in plan.segments]
    assert names == ["free", "approach", "dwell", "retract"] * 32 + ["free"]
    assert plan.segments[-1].nut is None
    assert [(s.nut, s.pass_index) for s in plan.segments[2::4]] == plan.steps


def test_every_sample_within_the_limits_and_at_rest_at_both_ends(job):
    robot, _, plan, tr = job
    assert np.all(np.abs(tr.qd) <= robot.velocity_limits * (1 + REL))
    assert np.all(np.abs(tr.qdd) <= robot.acceleration_limits * (1 + REL))
    assert np.all(np.abs(tr.efforts) <= robot.effort_limits * (1 + REL))
    np.testing.assert_array_equal(tr.qd[[0, -1]], 0.0)
    np.testing.assert_allclose(tr.q[0], START, atol=1e-12)
    np.testing.assert_allclose(tr.q[-1], START, atol=1e-12)  # park defaults to start
    assert np.all(np.diff(tr.t) > 0) and tr.duration == pytest.approx(plan.duration)


def test_each_dwell_at_rest_on_its_bolt_with_that_pass_statics(job):
    robot, scene, plan, tr = job
    timeline = plan.timeline()
    dwells = [(seg, t0, t1) for seg, t0, t1 in timeline if seg.name == "dwell"]
    assert len(dwells) == 32
    for seg, t0, t1 in dwells:
        assert t1 - t0 == pytest.approx(0.5)
        nut = scene.nut(seg.nut)
        q = plan.path[seg.start]
        # The seat's tool point on the bolt (forward kinematics).
        np.testing.assert_allclose(robot.fk(q)[:3, 3], nut.position, atol=1e-9)
        inside = (tr.t >= t0) & (tr.t <= t1)
        assert inside.sum() >= 49
        np.testing.assert_allclose(tr.q[inside], np.tile(q, (inside.sum(), 1)), atol=1e-12)
        np.testing.assert_array_equal(tr.qd[inside], 0.0)
        # τ = J_worldᵀ F + g(q), F = f·(−torque·a, −push·a): statics, not the dynamics
        # the timing used.
        f = plan.passes[seg.pass_index]
        a = np.asarray(nut.axis) / np.linalg.norm(nut.axis)
        wrench = f * np.concatenate([-nut.torque * a, -nut.push * a])
        ref = robot.jacobian(q, frame="world").T @ wrench + robot.gravity_torques(q)
        np.testing.assert_allclose(tr.efforts[inside], np.tile(ref, (inside.sum(), 1)), atol=1e-9)
        np.testing.assert_allclose(plan.holdings()[seg.step], ref, atol=1e-9)


def resampled(q, weights, spacing):
    """The polyline through `q` with points no more than `spacing` (m of the motion
    bound) apart."""
    out = [q[:1]]
    for a, b in itertools.pairwise(q):
        n = max(1, int(np.ceil(np.sum(weights * np.abs(b - a)) / spacing)))
        out.append(a + (np.arange(1, n + 1)[:, None] / n) * (b - a))
    return np.concatenate(out)


def test_every_timed_sample_is_collision_free_at_1_mm(job):
    robot, scene, plan, tr = job
    seated = np.zeros(len(tr.t), bool)  # approach, dwell, retract: the socket meets its nut
    for seg, t0, t1 in plan.timeline():
        if seg.name != "free":
            seated |= (tr.t >= t0) & (tr.t <= t1)
    runs = np.flatnonzero(np.diff(seated.astype(int)))
    free_samples = tr.q[~seated]
    dense = resampled(free_samples, plan.bound, 0.001)
    assert len(dense) > len(free_samples)
    assert not robot.collides(dense, scene, limits="raise").any()
    # Near the nuts only the socket may touch, and only its own nut.
    d = robot.distance(tr.q[seated], scene, limits="raise")
    assert d.min() >= -1e-6
    for q in tr.q[seated][d < 1e-6]:
        contacts = robot.contacts(list(q), scene)
        assert {c["shape"] for c in contacts} <= {"socket"}
    assert len(runs) > 0


def test_optimize_is_never_slower_than_given_and_is_exhaustive_on_7():
    robot = arm()
    scene = nutarm.Scene.load(SCENES / "flange_job.toml")
    nuts = [f"bolt{k}" for k in (0, 3, 6, 1, 4, 7, 2)]  # 7 of them, in a poor order
    kw = dict(start=START, passes=(1.0,), dwell=0.2)
    best = robot.plan_job(scene, nuts, pattern="optimize", **kw)
    given = robot.plan_job(scene, nuts, pattern="given", **kw)
    assert best.duration <= given.duration + 1e-9
    m = best.transfer_matrix()  # rows: start, seats; columns: seats, park
    assert best.nuts == nuts

    def cost(p):
        inner = sum(m[1 + a, b] for a, b in itertools.pairwise(p))
        return m[0, p[0]] + inner + m[1 + p[-1], -1]

    brute = min(itertools.permutations(range(7)), key=cost)
    chosen = [nuts.index(n) for n in best.order[0]]
    assert cost(chosen) == pytest.approx(cost(brute), abs=1e-9)
    # The job's transfers are the matrix's paths: durations differ by the transfers only.
    same = best.duration - cost(chosen)
    assert given.duration - cost(list(range(7))) == pytest.approx(same, abs=1e-6)


def test_infeasible_nuts_are_reported_and_skipped_only_when_asked():
    robot, scene = arm(), nutarm.Scene.load(SCENES / "flange.toml")
    with pytest.raises(nutarm.PlanningError) as info:
        robot.plan_job(scene, start=np.zeros(4))
    bad = info.value.infeasible
    assert info.value.reason == "task" and sorted(bad) == [f"bolt{k}" for k in (0, 1, 3, 4, 5, 7)]
    assert bad["bolt0"].reasons == robot.check_task(scene, "bolt0").reasons
    assert "skip_infeasible=True" in str(info.value) and "bolt0" in str(info.value)
    plan = robot.plan_job(scene, start=np.zeros(4), passes=(1.0,), skip_infeasible=True)
    # The 8-bolt star 1-5-3-7-2-6-4-8 less the six the arm cannot reach: bolt 1 is bolt0
    # and the numbering runs counter-clockwise about the axis (−x), so bolt 3 is bolt6
    # and bolt 7 is bolt2 (the file lays them out counter-clockwise about +x).
    assert plan.order == [["bolt6", "bolt2"]] and sorted(plan.skipped) == sorted(bad)


def test_bad_arguments_are_named():
    robot, scene = arm(), nutarm.Scene.load(SCENES / "flange_job.toml")
    with pytest.raises(nutarm.NutarmError, match="pattern = 'spiral'"):
        robot.plan_job(scene, start=START, pattern="spiral")
    with pytest.raises(nutarm.NutarmError, match=r"passes\[1\] = 1.5"):
        robot.plan_job(scene, start=START, passes=(0.5, 1.5))
    with pytest.raises(nutarm.NutarmError, match="more than once"):
        robot.plan_job(scene, ["bolt1", "bolt1"], start=START)
    with pytest.raises(nutarm.NutarmError, match="bolt99"):
        robot.plan_job(scene, ["bolt99"], start=START)
