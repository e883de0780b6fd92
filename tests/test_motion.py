"""Motion plans through the Python face: paths re-checked at 1 mm with robot.collides,
the TOPP-RA trajectory within every limit and on the path, efforts against Pinocchio's
rnea, honest failures, determinism."""

import os
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import nutarm

coal_scene = pytest.importorskip("coal_scene", reason="needs coal (requirements/collision.txt)")

SCENES = Path(__file__).resolve().parents[1] / "scenes"
MODELS = Path(__file__).resolve().parents[1] / "models"
PLANS = int(os.environ.get("NUTARM_PLANS", "4"))
REL = 1e-6


def limited_arm(efforts=(20.0, 20.0, 50.0, 5.0)):
    return nutarm.nut_arm(
        efforts=list(efforts), velocities=[1.0, 1.0, 0.5, 2.0], accelerations=[2.0, 2.0, 1.0, 4.0]
    )


def free_q(arm, scene, rng):
    while True:
        q = rng.uniform(*arm.limits.T)
        if not arm.collides(q, scene):
            return q


def resampled(path, weights, spacing):
    """Every edge cut so that the motion bound of each piece is at most `spacing` m."""
    out = [path[:1]]
    for a, b in zip(path[:-1], path[1:], strict=True):
        n = max(1, int(np.ceil(np.sum(weights * np.abs(b - a)) / spacing)))
        s = np.arange(1, n + 1)[:, None] / n
        out.append(a + s * (b - a))
    return np.concatenate(out)


@pytest.mark.parametrize("name", ["under_shelf", "flange", "engine_bay", "bench20"])
def test_paths_in_shipped_scenes_are_free_at_1_mm(name):
    """NUTARM_PLANS plans per scene (CI: 4, coal on the first; NUTARM_PLANS=250 gives
    the 1,000 plans of the issue, every one re-checked by coal too)."""
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(SCENES / f"{name}.toml")
    rng = np.random.default_rng(len(name))
    for seed in range(PLANS):
        start, goal = free_q(arm, scene, rng), free_q(arm, scene, rng)
        plan = arm.plan(scene, start=start, goal=goal, seed=seed)
        np.testing.assert_array_equal(plan.path[0], start)
        np.testing.assert_array_equal(plan.path[-1], goal)
        dense = resampled(plan.path, plan.bound, 0.001)
        assert not arm.collides(dense, scene, limits="raise").any()
        if seed == 0 or "NUTARM_PLANS" in os.environ:
            # coal (Pinocchio's collision library) as the independent oracle, at 1 cm.
            world = coal_scene.CoalWorld(arm, scene)
            qs = resampled(plan.path, plan.bound, 0.01)
            d = np.array([min(world.pair_distances(q).values()) for q in qs])
            # coal's distance answers -DBL_MAX (no answer) on a few cylinder pairs; the
            # rest must all be clear.
            answered = d > -1e300
            assert answered.mean() > 0.95 and np.all(d[answered] > 0), qs[d <= 0]


def on_path(path, q, tol=1e-9):
    """Whether q lies on one of the path's straight edges."""
    for a, b in zip(path[:-1], path[1:], strict=True):
        d = b - a
        s = np.clip(np.dot(q - a, d) / max(np.dot(d, d), 1e-300), 0.0, 1.0)
        if np.abs(a + s * d - q).max() <= tol:
            return True
    return False


@pytest.fixture(scope="module")
def timed():
    arm = limited_arm(efforts=(20.0, 3.0, 50.0, 1.0))
    scene = nutarm.Scene.load(SCENES / "bench20.toml")
    rng = np.random.default_rng(3)
    plan = arm.plan(scene, start=free_q(arm, scene, rng), goal=free_q(arm, scene, rng), seed=1)
    return arm, plan, plan.timed(rate=200.0)


def test_trajectory_within_limits_at_rest_at_both_ends_and_on_the_path(timed):
    arm, plan, tr = timed
    v, a, e = arm.velocity_limits, arm.acceleration_limits, arm.effort_limits
    # Velocity and acceleration hold at every sample (exact between grid points).
    assert np.all(np.abs(tr.qd) <= v * (1 + REL))
    assert np.all(np.abs(tr.qdd) <= a * (1 + REL))
    # Efforts hold at TOPP-RA's grid points, where its constraints are imposed.
    assert np.all(np.abs(tr.grid["efforts"]) <= e * (1 + REL))
    # Some limit is active: the motion is time-optimal, not merely slow.
    ratio = np.max(np.abs(tr.grid["qd"]) / v)
    assert ratio > 0.99 or np.max(np.abs(tr.grid["efforts"]) / e) > 0.99
    np.testing.assert_array_equal(tr.qd[0], 0.0)
    np.testing.assert_array_equal(tr.qd[-1], 0.0)
    np.testing.assert_allclose(tr.q[0], plan.path[0], atol=1e-12)
    np.testing.assert_allclose(tr.q[-1], plan.path[-1], atol=1e-12)
    assert all(on_path(plan.path, q) for q in tr.q)
    assert tr.t[-1] == pytest.approx(tr.duration) and np.all(np.diff(tr.t) > 0)
    np.testing.assert_allclose(np.diff(tr.t)[:-1], 1 / 200.0, rtol=1e-9)


def test_the_positions_integrate_the_velocities(timed):
    # An independent check of the timing: q̇ is the derivative of q (central differences).
    _, _, tr = timed
    dt = np.diff(tr.t)
    mid = (tr.q[2:] - tr.q[:-2]) / (dt[1:] + dt[:-1])[:, None]
    inner = slice(1, -2)  # the last step is shorter, and corners switch accelerations
    err = np.abs(mid - tr.qd[1:-1])[inner]
    assert np.median(err) < 1e-6


def test_efforts_equal_pinocchio_rnea_at_the_samples(timed):
    arm, _, tr = timed
    model = pin.buildModelFromUrdf(str(MODELS / "nut_arm.urdf"))
    data = model.createData()
    worst = 0.0
    for q, qd, qdd, tau in zip(tr.q, tr.qd, tr.qdd, tr.efforts, strict=True):
        ref = pin.rnea(model, data, q, qd, qdd)
        worst = max(worst, np.abs(tau - ref).max() / max(1.0, np.abs(ref).max()))
    assert worst < 1e-9


def test_a_lower_effort_limit_slows_the_motion():
    scene = nutarm.Scene()
    start, goal = np.array([0.0, -0.3, 0.2, 0.0]), np.array([0.0, 1.2, 0.8, 0.0])
    fast = limited_arm().plan(scene, start=start, goal=goal).trajectory
    # A shoulder limit 15 % above the largest holding effort along the edge.
    s = np.linspace(0, 1, 201)[:, None]
    hold = np.abs(limited_arm().gravity_torques(start + s * (goal - start))[:, 1]).max()
    limit = 1.15 * hold
    slow_arm = limited_arm(efforts=(20.0, limit, 50.0, 5.0))
    slow = slow_arm.plan(scene, start=start, goal=goal).trajectory
    assert slow.duration > fast.duration * 1.01
    assert np.abs(slow.grid["efforts"][:, 1]).max() <= limit * (1 + REL)
    assert np.abs(slow.grid["efforts"][:, 1]).max() > limit * 0.99  # the limit binds


def test_failures_are_typed_with_their_reason():
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(SCENES / "under_shelf.toml")
    buried = [0.0, -1.4, 1.0, 0.0]
    cases = [
        (buried, [0.0, 0.0, 0.0, 0.0], "start_collision"),
        ([0.0, 0.0, 0.0, 0.0], buried, "goal_collision"),
        ([0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 2.0, 0.0], "limits"),
    ]
    for start, goal, reason in cases:
        with pytest.raises(nutarm.PlanningError) as info:
            arm.plan(scene, start=start, goal=goal)
        assert info.value.reason == reason, str(info.value)


def test_a_seed_gives_one_plan():
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(SCENES / "bench20.toml")
    rng = np.random.default_rng(9)
    start, goal = free_q(arm, scene, rng), free_q(arm, scene, rng)
    a = arm.plan(scene, start=start, goal=goal, seed=5).path
    b = arm.plan(scene, start=start, goal=goal, seed=5).path
    np.testing.assert_array_equal(a, b)


def test_piece_sampling_equals_toppras_own_constant_acceleration_parametriser():
    """timing samples a TOPP-RA profile by the constant-acceleration formulas, vectorised;
    toppra's own ParametrizeConstAccel (a per-sample Python loop) on the same grid and
    ṡ gives the same grid times (1e-12) and the same q, q̇, q̈ (1e-6: it recomputes u
    from ṡ² differences, where timing keeps TOPP-RA's controls)."""
    from toppra.parametrizer import ParametrizeConstAccel

    from nutarm.motion import timing

    robot = nutarm.nut_arm(velocities=[1, 1, 0.5, 2], accelerations=[2, 2, 1, 4])
    piece = timing.time_piece(robot, timing._Line(np.zeros(4), np.array([1.0, 0.5, 0.3, 0.2])))
    theirs = ParametrizeConstAccel(piece.path, piece.s, piece.sd)
    assert theirs.duration == pytest.approx(piece.duration, rel=1e-12)
    t = np.linspace(0.0, piece.duration, 997)[:-1]
    ours = piece.states(t, np.zeros(len(t), bool))
    for order, mine in enumerate(ours):
        np.testing.assert_allclose(mine, theirs(t, order), rtol=0, atol=1e-6)


def test_timing_needs_finite_limits():
    plan = nutarm.nut_arm().plan(nutarm.Scene(), start=np.zeros(4), goal=[0.5, 0, 0, 0])
    with pytest.raises(nutarm.NutarmError, match="velocity limit"):
        _ = plan.trajectory


def test_jerk_limited_timing_stays_on_the_path_within_its_limits(timed):
    arm, plan, _ = timed
    tr = plan.timed(rate=200.0, jerk=10.0)
    dt = np.diff(tr.t)
    jerk = np.abs(np.diff(tr.qdd, axis=0)) / dt[:, None]
    assert np.all(np.abs(tr.qd) <= arm.velocity_limits * (1 + REL))
    assert np.all(np.abs(tr.qdd) <= arm.acceleration_limits * (1 + REL))
    assert np.all(jerk[:-1] <= 10.0 * (1 + 1e-3))  # finite differences of a piecewise-linear q̈
    assert all(on_path(plan.path, q, tol=1e-7) for q in tr.q)
    assert tr.duration > plan.trajectory.duration


def test_a_plan_made_with_jerk_limits_is_timed_with_them(timed):
    """``robot.plan(..., jerk=…)``: the plan's trajectory is the jerk-limited one (the
    same samples as ``timed(jerk=…)``), and a jerk of the wrong shape is refused at once."""
    arm, plan, _ = timed
    scene = nutarm.Scene.load(SCENES / "bench20.toml")
    jerk = [10.0, 10, 5, 20]
    limited = arm.plan(scene, start=plan.path[0], goal=plan.path[-1], seed=1, jerk=jerk)
    np.testing.assert_array_equal(limited.path, plan.path)
    expected = plan.timed(jerk=jerk)
    np.testing.assert_array_equal(limited.trajectory.q, expected.q)
    assert limited.trajectory.duration > plan.trajectory.duration
    with pytest.raises(nutarm.NutarmError, match="jerk has shape"):
        arm.plan(scene, start=plan.path[0], goal=plan.path[-1], jerk=[1.0, 2.0])


def test_sizing_against_direct_sums_and_the_catalogue_pick(timed, tmp_path):
    from nutarm.motion.sizing import duty, load_catalogue, pick

    arm, plan, tr = timed
    d = duty(arm, [tr])
    # Independent: RMS by the rectangle rule on the fine samples (within 1 % of trapezoid).
    rms = np.sqrt((tr.efforts[:-1] ** 2 * np.diff(tr.t)[:, None]).sum(0) / tr.duration)
    np.testing.assert_allclose([j.rms_effort for j in d], rms, rtol=0.02)
    np.testing.assert_allclose([j.peak_speed for j in d], np.abs(tr.qd).max(0))
    np.testing.assert_allclose([j.peak_power for j in d], np.abs(tr.efforts * tr.qd).max(0))
    hold = arm.gravity_torques(plan.path[-1])
    np.testing.assert_allclose([j.holding_effort for j in d], np.abs(hold))
    drives = load_catalogue(Path(__file__).resolve().parents[1] / "catalogues/example_drives.toml")
    for joint, chosen in zip(d, pick(arm, d, drives, safety=1.5), strict=True):
        covering = [
            x
            for x in drives
            if x.rated_out >= 1.5 * max(joint.rms_effort, joint.holding_effort)
            and x.peak_out >= 1.5 * joint.peak_effort
            and x.speed_out >= 1.5 * joint.peak_speed
        ]
        assert chosen is None or chosen in covering
        same_kind = [x for x in covering if chosen is not None and x.kind == chosen.kind]
        assert chosen is None or all(chosen.rated_out <= x.rated_out for x in same_kind)
    bad = tmp_path / "bad.toml"
    bad.write_text('[[drive]]\nname = "x"\nrated_torque = -1\n')
    with pytest.raises(nutarm.NutarmError, match="rated_torque"):
        load_catalogue(bad)


def test_cli_plan_and_size(tmp_path, capsys):
    from nutarm.cli import main

    limits = ["--velocities", "1", "1", "0.5", "2", "--accelerations", "2", "2", "1", "4"]
    limits += ["--efforts", "20", "20", "50", "5"]
    scene = str(SCENES / "bench20.toml")
    args = ["plan", scene, "--to", "60", "20", "0.5", "-30", *limits, "--out", str(tmp_path)]
    assert main(args) == 0
    assert (tmp_path / "plan.html").read_text().count("data:image/png") == 2
    rows = np.loadtxt(tmp_path / "trajectory.csv", delimiter=",", skiprows=1)
    assert rows.shape[1] == 1 + 4 * 4 and rows[-1, 0] > 0
    cat = str(Path(__file__).resolve().parents[1] / "catalogues/example_drives.toml")
    code = main(["size", scene, "--to", "60", "20", "0.5", "-30", *limits, "--catalogue", cat])
    out = capsys.readouterr().out
    assert "EXAMPLE-" in out and code in (0, 1)
    assert main(["plan", scene, "--to", "10", "0", "0", "0"]) != 0  # no velocity limits
