"""Nut tasks as motions (robot.plan_task): the segments, the approach on the bolt's line
(forward kinematics, independent of the tracking), the trajectory within every limit at
every sample, the dwell's holding efforts against Pinocchio's statics, collision
re-checks (1 mm resampling, coal), honest failures, and the command line."""

import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import nutarm

coal_scene = pytest.importorskip("coal_scene", reason="needs coal (requirements/collision.txt)")

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "scenes"
REL = 1e-6
# Nuts the built-in arm can tighten with the limits below (checked by check_task).
TASKS = [
    ("flange.toml", "bolt2"),
    ("tasks/plinth.toml", "tilted"),
    ("tasks/open_floor.toml", "top"),
]


def arm():
    return nutarm.nut_arm(
        efforts=[60.0, 60.0, 80.0, 30.0],
        velocities=[1.0, 1.0, 0.5, 2.0],
        accelerations=[2.0, 2.0, 1.0, 4.0],
    )


@pytest.fixture(scope="module", params=TASKS, ids=[n for _, n in TASKS])
def planned(request):
    scene_file, nut = request.param
    robot = arm()
    scene = nutarm.Scene.load(SCENES / scene_file)
    plan = robot.plan_task(scene, nut, start=np.zeros(4), dwell=0.5)
    return robot, scene, scene.nut(nut), plan, plan.timed(rate=400.0)


def line_offset(robot, nut, q):
    """Distance of the tool point from the bolt's axis line, and its height along it."""
    p, a = np.asarray(nut.position), np.asarray(nut.axis) / np.linalg.norm(nut.axis)
    rel = robot.fk(q, limits="raise")[..., :3, 3] - p
    along = rel @ a
    return np.linalg.norm(rel - along[..., None] * a, axis=-1), along


def test_segments_cover_the_path_in_order(planned):
    robot, _, nut, plan, _ = planned
    names = [s.name for s in plan.segments]
    assert names == ["free", "approach", "dwell", "retract"]
    assert plan.segments[0].start == 0 and plan.segments[-1].stop == len(plan.path) - 1
    for a, b in zip(plan.segments[:-1], plan.segments[1:], strict=True):
        assert b.start in (a.stop, a.stop + 1)
    seat = plan.path[plan.segment("dwell").start]
    np.testing.assert_array_equal(seat, plan.task.q)
    np.testing.assert_array_equal(plan.path[plan.segment("dwell").stop], seat)
    app, ret = plan.segment("approach"), plan.segment("retract")
    # The retract is the approach backwards, ending at the standoff the free motion reached.
    np.testing.assert_array_equal(
        plan.path[ret.start : ret.stop + 1], plan.path[app.start : app.stop + 1][::-1]
    )
    off, along = line_offset(robot, nut, plan.path[app.start : app.stop + 1])
    assert off.max() < 1e-9
    assert along[0] == pytest.approx(nut.standoff, abs=1e-9) and abs(along[-1]) < 1e-9
    assert np.all(np.diff(along) < 0)  # straight in along the bolt


def check_phases(robot, nut, plan, tr) -> np.ndarray:
    """The segments in time order, the dwell's length, the tool on the bolt's line during
    the approach and retract (forward kinematics), the posture held during the dwell;
    gives the dwell's samples (a mask)."""
    phases = {n: (a, b) for n, a, b in tr.phases}
    assert list(phases) == ["free", "approach", "dwell", "retract"]
    assert phases["dwell"][1] - phases["dwell"][0] == pytest.approx(0.5)
    for name in ("approach", "retract"):
        a, b = phases[name]
        inside = (tr.t >= a) & (tr.t <= b)
        off, _ = line_offset(robot, nut, tr.q[inside])
        assert inside.sum() > 10 and off.max() < 1e-7  # measured ≤ 1e-9 m
    dwell = (tr.t > phases["dwell"][0]) & (tr.t < phases["dwell"][1])
    np.testing.assert_allclose(tr.q[dwell], plan.task.q[None].repeat(dwell.sum(), 0), atol=1e-12)
    return dwell


def test_trajectory_within_limits_at_every_sample_at_rest_and_on_the_path(planned):
    robot, _, nut, plan, tr = planned
    assert np.all(np.abs(tr.qd) <= robot.velocity_limits * (1 + REL))
    assert np.all(np.abs(tr.qdd) <= robot.acceleration_limits * (1 + REL))
    assert np.all(np.abs(tr.efforts) <= robot.effort_limits * (1 + REL))
    np.testing.assert_array_equal(tr.qd[0], 0.0)  # at rest at both ends
    np.testing.assert_array_equal(tr.qd[-1], 0.0)
    np.testing.assert_allclose(tr.q[0], plan.path[0], atol=1e-12)
    np.testing.assert_allclose(tr.q[-1], plan.path[-1], atol=1e-12)
    check_phases(robot, nut, plan, tr)


def test_the_velocities_are_the_derivative_of_the_positions(planned):
    _, _, _, _, tr = planned
    dt = np.diff(tr.t)
    mid = (tr.q[2:] - tr.q[:-2]) / (dt[1:] + dt[:-1])[:, None]
    err = np.abs(mid - tr.qd[1:-1])[:-1]
    assert np.median(err) < 1e-6


def test_holding_efforts_are_pinocchio_statics_with_the_nut_wrench(planned):
    robot, _, nut, plan, tr = planned
    model = pin.buildModelFromUrdf(str(ROOT / "models/nut_arm.urdf"))
    data = model.createData()
    q = plan.task.q
    z = np.zeros(4)
    tool = model.getFrameId(model.frames[-1].name)
    jac = pin.computeFrameJacobian(model, data, q, tool, pin.LOCAL_WORLD_ALIGNED)
    # Pinocchio orders twists (v, ω); nutarm's wrench is (m, f): F = (−torque·a, −push·a).
    a = np.asarray(nut.axis) / np.linalg.norm(nut.axis)
    force, moment = -nut.push * a, -nut.torque * a
    ref = pin.rnea(model, data, q, z, z) + jac.T @ np.concatenate([force, moment])
    np.testing.assert_allclose(plan.holding(), ref, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(plan.task.efforts, ref, rtol=1e-9, atol=1e-9)
    a0, b0 = next((a, b) for n, a, b in tr.phases if n == "dwell")
    dwell = (tr.t > a0) & (tr.t < b0)
    np.testing.assert_allclose(tr.efforts[dwell], np.tile(ref, (dwell.sum(), 1)), atol=1e-9)


def resampled(path, weights, spacing):
    out = [path[:1]]
    for a, b in zip(path[:-1], path[1:], strict=True):
        n = max(1, int(np.ceil(np.sum(weights * np.abs(b - a)) / spacing)))
        out.append(a + (np.arange(1, n + 1)[:, None] / n) * (b - a))
    return np.concatenate(out)


def test_no_collision_along_the_motion(planned):
    robot, scene, nut, plan, tr = planned
    free = plan.segment("free")
    dense = resampled(plan.path[: free.stop + 1], plan.bound, 0.001)
    assert not robot.collides(dense, scene, limits="raise").any()
    # The whole timed motion: only the seated socket may touch (the nut's seat is 0 here).
    d = robot.distance(tr.q, scene, limits="raise")
    assert d.min() >= -1e-6
    touching = tr.q[d < 1e-6]
    for q in touching:
        assert {c["shape"] for c in robot.contacts(list(q), scene)} <= {"socket"}
    # coal as the independent oracle on the free motion at 1 cm.
    world = coal_scene.CoalWorld(robot, scene)
    d = np.array(
        [min(world.pair_distances(q).values()) for q in resampled(dense, plan.bound, 0.01)]
    )
    answered = d > -1e300  # coal answers -DBL_MAX on a few cylinder pairs
    assert answered.mean() > 0.95 and np.all(d[answered] > 0)


def test_an_infeasible_nut_gives_the_tasks_reasons_and_no_path():
    robot = arm()
    scene = nutarm.Scene.load(SCENES / "tasks/plinth.toml")
    expected = robot.check_task(scene, "far")
    assert not expected.feasible
    with pytest.raises(nutarm.PlanningError) as info:
        robot.plan_task(scene, "far", start=np.zeros(4))
    assert info.value.reason == "task"
    assert info.value.failures == expected.failures == ["reach"]
    assert info.value.reasons == expected.reasons
    assert "far" in str(info.value)


def test_start_failures_are_typed():
    robot = arm()
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    with pytest.raises(nutarm.PlanningError) as info:
        robot.plan_task(scene, "bolt2", start=[0.0, 0.0, 0.9, 0.0])  # into the flange
    assert info.value.reason == "start_collision"
    with pytest.raises(nutarm.PlanningError) as info:
        robot.plan_task(scene, "bolt2", start=[0.0, 0.0, 2.0, 0.0])
    assert info.value.reason == "limits"
    with pytest.raises(nutarm.NutarmError, match="no nut named"):
        robot.plan_task(scene, "bolt99", start=np.zeros(4))


def test_jerk_limited_task_motion_within_every_limit_and_on_the_bolt(planned):
    """Velocities and accelerations at every sample, jerk by finite differences of q̈
    (continuous and piecewise linear under ruckig, so a difference quotient is an
    average jerk), the tool on the bolt's line during the approach and retract
    (forward kinematics), the dwell held, and at rest at both ends."""
    robot, _, nut, plan, topp = planned
    jerk = np.array([20.0, 20.0, 10.0, 40.0])
    tr = plan.timed(rate=1000.0, jerk=jerk)
    assert np.all(np.abs(tr.qd) <= robot.velocity_limits * (1 + REL))
    assert np.all(np.abs(tr.qdd) <= robot.acceleration_limits * (1 + REL))
    quotient = np.abs(np.diff(tr.qdd, axis=0)) / np.diff(tr.t)[:, None]
    assert np.all(quotient[:-1] <= jerk * (1 + 1e-3))
    np.testing.assert_array_equal(tr.qd[0], 0.0)
    np.testing.assert_array_equal(tr.qd[-1], 0.0)
    np.testing.assert_allclose(tr.q[0], plan.path[0], atol=1e-12)
    np.testing.assert_allclose(tr.q[-1], plan.path[-1], atol=1e-12)
    dwell = check_phases(robot, nut, plan, tr)
    # The dwell's efforts hold the arm against the nut's wrench (as without jerk limits).
    np.testing.assert_allclose(tr.efforts[dwell], plan.holding()[None].repeat(dwell.sum(), 0))
    # Time-optimal without jerk limits is never slower.
    assert tr.duration >= topp.duration


def test_bad_jerk_limits_and_rates_are_refused(planned):
    *_, plan, _ = planned
    for bad in (-1.0, [1.0, 2.0, np.nan, 4.0], [1.0, 2.0]):
        with pytest.raises(nutarm.NutarmError, match="jerk"):
            plan.timed(jerk=bad)
    for rate in (0.0, -5.0, np.inf):
        with pytest.raises(nutarm.NutarmError, match="sampling rate"):
            plan.timed(rate=rate, jerk=10.0)
        with pytest.raises(nutarm.NutarmError, match="sampling rate"):
            plan.timed(rate=rate)


def test_path_limits_keep_each_joint_within_its_own():
    """The spline's derivative bounds against dense sampling, and the joint motion of
    a bang-bang s(t) at the derived limits against the joint limits."""
    from toppra.interpolator import SplineInterpolator

    from nutarm.motion.jerk import _derivative_bounds, path_limits

    rng = np.random.default_rng(4)
    s = np.cumsum(rng.uniform(0.01, 0.05, 12))
    spline = SplineInterpolator(s, rng.normal(size=(12, 4)))
    dense = np.union1d(np.linspace(s[0], s[-1], 200_001), s)  # knots included
    bounds = _derivative_bounds(spline.cspl)
    for k, bound in enumerate(bounds, start=1):
        seen = np.abs(spline.cspl(dense, k)).max(axis=0)
        assert np.all(seen <= bound * (1 + 1e-12)) and np.all(seen >= bound * (1 - 1e-6))
    v, acc, jerk = np.full(4, 1.0), np.full(4, 2.0), np.full(4, 10.0)
    sd, sdd, sddd = path_limits(spline, v, acc, jerk)
    d1, d2, d3 = (np.abs(spline.cspl(dense, k)) for k in (1, 2, 3))
    assert np.all(d1 * sd <= v * (1 + 1e-12))
    assert np.all(d1 * sdd + d2 * sd**2 <= acc * (1 + 1e-12))
    assert np.all(d1 * sddd + 3 * d2 * sd * sdd + d3 * sd**3 <= jerk * (1 + 1e-12))


def test_cli_plan_nut_writes_csv_json_html_and_gif(tmp_path, capsys):
    from nutarm.cli import main

    limits = ["--velocities", "1", "1", "0.5", "2", "--accelerations", "2", "2", "1", "4"]
    limits += ["--efforts", "60", "60", "80", "30"]
    scene = str(SCENES / "flange.toml")
    assert main(["plan", scene, "--nut", "bolt2", *limits, "--out", str(tmp_path)]) == 0
    out = capsys.readouterr()
    assert "approach" in out.out and "planning to nut 'bolt2'" in out.err
    html = (tmp_path / "plan.html").read_text()
    assert html.count("data:image/png") == 2 and html.count("data:image/gif") == 1
    assert (tmp_path / "plan.gif").read_bytes()[:6] == b"GIF89a"
    doc = json.loads((tmp_path / "plan.json").read_text())
    assert [s["name"] for s in doc["segments"]] == ["free", "approach", "dwell", "retract"]
    assert doc["nut"] == "bolt2" and len(doc["holding_efforts"]) == 4
    rows = np.loadtxt(tmp_path / "trajectory.csv", delimiter=",", skiprows=1)
    assert rows.shape[1] == 17
    # Every CSV column names its unit (issue 29, item 6).
    header = (tmp_path / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert header[0] == "t [s]" and all(h.endswith("]") for h in header)
    assert header[3] == "q_boom_extension [m]" and header[-1] == "effort_elbow_pitch [N*m]"
    # --jerk: the same path, timed jerk-limited, never faster than time-optimal.
    assert main(["plan", scene, "--nut", "bolt2", *limits, "--jerk", "20", "--json"]) == 0
    jerked = json.loads(capsys.readouterr().out)
    assert jerked["jerk_limits"] == [20.0] * 4 and doc["jerk_limits"] is None
    assert jerked["path"] == doc["path"] and jerked["duration_s"] > doc["duration_s"]
    assert main(["plan", scene, "--nut", "bolt0", *limits, "--json"]) == 1
    assert json.loads(capsys.readouterr().out)["feasible"] is False
    cat = str(ROOT / "catalogues/example_drives.toml")
    main(["size", scene, "--nut", "bolt2", *limits, "--catalogue", cat, "--json"])
    sized = json.loads(capsys.readouterr().out)
    joints = sized["joints"]
    assert sized["units"]["peak_effort"] == ["N·m", "N·m", "N", "N·m"]
    assert set(sized["units"]) >= set(joints[0]) - {"joint", "drive"}
    robot = arm()
    plan = robot.plan_task(nutarm.Scene.load(scene), "bolt2", start=np.zeros(4))
    np.testing.assert_allclose([j["holding_effort"] for j in joints], np.abs(plan.holding()))
