"""The nut task from Python: the known answers of the core's tests, each feasible answer
re-verified with other parts of nutarm (FK, collides / distance resampled every 1 mm
along the approach, statics by finite differences of FK), and the bindings' faces."""

import numpy as np
import pytest

import nutarm

DEG = np.pi / 180
NUT_AT = [1.2, 0.0, 0.4]


def pose(x, y, z):
    t = np.eye(4)
    t[:3, 3] = (x, y, z)
    return t


def plinth_scene():
    s = nutarm.Scene()
    s.add_plane("floor", [0, 0, 0], [0, 0, 1])
    s.add_box("plinth", [0.3, 0.3, 0.4], pose(1.2, 0, 0.2))
    return s


def statics_by_differences(arm, q, wrench):
    """J by central differences of FK (ω from the rotation's log, ṗ), then Jᵀ F + gravity."""
    h = 1e-6
    tau = np.array(arm.gravity_torques(q), dtype=float)
    for i in range(arm.dof):
        dq = np.zeros(arm.dof)
        dq[i] = h
        tp, tm = arm.fk(q + dq), arm.fk(q - dq)
        v = (tp[:3, 3] - tm[:3, 3]) / (2 * h)
        skew = (tp[:3, :3] @ tm[:3, :3].T - tm[:3, :3] @ tp[:3, :3].T) / 2
        w = np.array([skew[2, 1], skew[0, 2], skew[1, 0]]) / (2 * h)
        tau[i] += w @ wrench[:3] + v @ wrench[3:]
    return tau


def verify(arm, scene, nut, result):
    """The answer re-checked without the task code."""
    q = result.q
    t = arm.fk(q)
    axis = np.asarray(nut.axis) / np.linalg.norm(nut.axis)
    assert np.linalg.norm(t[:3, 3] - nut.position) <= 1e-9
    angle = np.arccos(np.clip(t[:3, 0] @ -axis, -1, 1))
    assert angle <= nut.tolerance + 1e-7
    assert arm.distance(q, scene) >= -1e-9
    pitch = np.arctan2(t[2, 0], np.hypot(t[0, 0], t[1, 0]))
    label = result.candidates[0].label
    near = q
    for k in range(1, int(round(nut.standoff / 1e-3)) + 1):
        p = np.asarray(nut.position) + k * 1e-3 * axis
        sol = arm.ik_closed_form(p, pitch=pitch, q_near=near)
        branch = next(b for b in sol.branches if b.branch == label)
        assert branch.within_limits
        assert not arm.collides(branch.q, scene), f"{k} mm before the seat"
        near = branch.q
    wrench = np.concatenate([-nut.torque * axis, -nut.push * axis])
    np.testing.assert_allclose(result.efforts, statics_by_differences(arm, q, wrench), atol=1e-6)


def test_a_nut_on_a_plinth_is_feasible_and_the_yaw_holds_the_torque():
    arm, s = nutarm.nut_arm(), plinth_scene()
    s.add_nut("n", NUT_AT, [0, 0, 1], torque=4.0, push=20.0)
    r = arm.check_task(s, "n")
    assert r.feasible and r.failures == [] and r.reasons == []
    assert [c.label for c in r.candidates] == ["front", "back"]
    assert r.candidates[1].failures == ["limits"]
    assert r.efforts[0] == pytest.approx(-4.0, abs=1e-9)
    assert 0 < r.clearance < 0.15
    assert r.misalignment == pytest.approx(0, abs=1e-12)
    verify(arm, s, s.nut("n"), r)


def test_a_bolt_across_the_arms_plane_is_90_degrees_off():
    s = nutarm.Scene()
    s.add_plane("floor", [0, 0, 0], [0, 0, 1])
    s.add_nut("n", [1.2, 0, 0.9], [0, 1, 0])
    r = nutarm.nut_arm().check_task(s, s.nut("n"))
    assert r.failures[0] == "axis"
    assert r.misalignment == pytest.approx(90 * DEG, abs=1e-9)
    assert "90.0°" in r.reasons[0] and "vertical plane" in r.reasons[0]


def test_tolerance_turns_a_tilted_bolt_feasible():
    arm, s = nutarm.nut_arm(), plinth_scene()
    tilt = 10 * DEG
    s.add_nut("tight", NUT_AT, [0, np.sin(tilt), np.cos(tilt)])
    s.add_nut("wobbly", NUT_AT, [0, np.sin(tilt), np.cos(tilt)], tolerance=12 * DEG)
    tight, wobbly = arm.check_tasks(s)
    assert tight.failures == ["axis"] and tight.misalignment == pytest.approx(tilt, abs=1e-9)
    assert wobbly.feasible
    verify(arm, s, s.nut("wobbly"), wobbly)


def test_a_far_nut_is_out_of_reach_by_the_distance():
    s = nutarm.Scene()
    s.add_nut("far", [3.5, 0, 0.5], [0, 0, 1])
    r = nutarm.nut_arm().check_task(s, "far")
    assert r.failures == ["reach"] and r.q is None and r.candidates == []
    assert r.reasons[0].startswith("0.900 m beyond the outer reach")


def test_a_nut_behind_a_wall_collides():
    s = plinth_scene()
    s.add_box("wall", [0.05, 2.0, 2.0], pose(0.7, 0, 1.0))
    s.add_nut("n", NUT_AT, [0, 0, 1])
    r = nutarm.nut_arm().check_task(s, "n")
    assert "collision" in r.failures and "limits" not in r.failures
    assert any("'wall'" in why and "m deep" in why for why in r.reasons)


def test_an_obstacle_up_the_bolt_blocks_only_a_long_approach():
    arm, s = nutarm.nut_arm(), plinth_scene()
    s.add_box("lamp", [0.1, 0.1, 0.1], pose(1.2, 0, 1.25))
    s.add_nut("short", NUT_AT, [0, 0, 1])
    s.add_nut("long", NUT_AT, [0, 0, 1], standoff=0.5)
    short, long = arm.check_tasks(s)
    assert short.feasible
    verify(arm, s, s.nut("short"), short)
    assert long.failures == ["approach"]
    assert "before the seat by 'lamp'" in long.reasons[0]


def test_a_torque_above_the_yaw_limit_is_an_effort_failure():
    arm = nutarm.nut_arm(efforts=[10.0, None, None, None])
    s = plinth_scene()
    s.add_nut("hard", NUT_AT, [0, 0, 1], torque=12.0)
    s.add_nut("easy", NUT_AT, [0, 0, 1], torque=8.0)
    hard, easy = arm.check_tasks(s, ["hard", "easy"])
    assert hard.failures == ["effort"]
    assert hard.reasons == ["base_yaw needs 12.0 N·m, its limit is 10.0 N·m"]
    assert hard.margins[0] == pytest.approx(-2.0, abs=1e-9)
    assert easy.feasible and easy.margins[0] == pytest.approx(2.0, abs=1e-9)


def test_arrays_of_nuts_match_one_by_one():
    arm, s = nutarm.nut_arm(), plinth_scene()
    rng = np.random.default_rng(3)
    positions = rng.uniform([-1.5, -1.5, 0.3], [1.5, 1.5, 1.5], size=(30, 3))
    axes = rng.normal(size=(30, 3))
    batch = arm.check_tasks(s, positions=positions, axes=axes, tolerance=0.2)
    for k, r in enumerate(batch):
        s1 = plinth_scene()
        s1.add_nut("one", positions[k], axes[k], tolerance=0.2)
        one = arm.check_task(s1, "one")
        assert (r.feasible, r.failures, r.reasons) == (one.feasible, one.failures, one.reasons)


def test_the_numeric_search_agrees_with_the_closed_form():
    arm = nutarm.nut_arm()
    s = plinth_scene()
    s.add_nut("n", NUT_AT, [0, 0, 1], torque=1.0)
    numeric = arm.check_task(s, "n", method="numeric")
    closed = arm.check_task(s, "n")
    assert numeric.feasible == closed.feasible
    assert numeric.misalignment == pytest.approx(closed.misalignment, abs=1e-6)
    np.testing.assert_allclose(numeric.efforts, closed.efforts, atol=1e-6)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda arm, s: arm.check_task(s, "nope"), "no nut named 'nope'"),
        (lambda arm, s: arm.check_task(s, "n", method="guess"), "method='guess'"),
        (lambda arm, s: arm.check_task(s, "n", tool_axis=[0, 0, 0]), "tool_axis"),
        (lambda arm, s: arm.check_task(s, "n", resolution=0.0), "resolution"),
        (
            lambda arm, s: arm.check_tasks(s, positions=[[1, 0, 1]], axes=[[0, 0, 0]]),
            "axis",
        ),
        (lambda arm, s: arm.check_tasks(s, positions=[[1, 0, 1]]), "positions and axes"),
    ],
)
def test_bad_input_is_a_named_error(call, message):
    s = plinth_scene()
    s.add_nut("n", NUT_AT, [0, 0, 1])
    with pytest.raises(nutarm.NutarmError, match=message):
        call(nutarm.nut_arm(), s)


def test_a_robot_without_geometry_says_so():
    arm = nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0]], np.eye(4))
    s = plinth_scene()
    s.add_nut("n", NUT_AT, [0, 0, 1])
    with pytest.raises(nutarm.NutarmError, match="no collision geometry"):
        arm.check_task(s, "n")
