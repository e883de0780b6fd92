"""The base as a pose, honest margins and loads, and base placement (issue 22): each
number against an independent computation (the unmounted arm with the world carried the
other way, the margin ratio from the efforts and limits, the virtual-work identity of
loosening), and placement against `check_tasks` at its poses."""

import json
from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm.cli import main
from nutarm.design import spec

ROOT = Path(__file__).resolve().parents[1]
HUB = ROOT / "scenes/tasks/wheel_hub.toml"


def pose(x, y, z, yaw_deg):
    c, s = np.cos(np.radians(yaw_deg)), np.sin(np.radians(yaw_deg))
    return np.array([[c, -s, 0, x], [s, c, 0, y], [0, 0, 1, z], [0, 0, 0, 1.0]])


def test_a_mounted_arm_answers_in_the_world_frame():
    rng = np.random.default_rng(22)
    arm = nutarm.nut_arm()
    lo, hi = arm.limits[:, 0], arm.limits[:, 1]
    for _ in range(50):
        base = pose(*rng.uniform(-1, 1, 3), rng.uniform(-180, 180))
        mounted = arm.with_base(base)
        q = rng.uniform(lo, hi)
        np.testing.assert_allclose(mounted.fk(q), base @ arm.fk(q), atol=1e-12)
        jw, jh = mounted.jacobian(q, "world"), arm.jacobian(q, "world")
        r = base[:3, :3]
        np.testing.assert_allclose(jw[:3], r @ jh[:3], atol=1e-12)
        np.testing.assert_allclose(jw[3:], r @ jh[3:], atol=1e-12)
        # Gravity along world −z is the base's −z for a yawed base: the same torques.
        np.testing.assert_allclose(mounted.gravity_torques(q), arm.gravity_torques(q), atol=1e-12)
    np.testing.assert_array_equal(mounted.base, base)


def test_bad_base_poses_are_one_typed_line():
    arm = nutarm.nut_arm()
    bad = np.eye(4)
    bad[0, 3] = np.nan
    with pytest.raises(nutarm.NonFiniteError) as e:
        arm.with_base(bad)
    assert "\n" not in str(e.value) and "world_T_base" in str(e.value)
    with pytest.raises(nutarm.ShapeError):
        arm.with_base(np.eye(3))


def test_the_scene_file_carries_a_base_and_the_command_line_overrides_it(capsys):
    text = HUB.read_text().replace(
        'units = { length = "m", angle = "deg" }',
        'units = { length = "m", angle = "deg" }\n'
        "[base]\nposition = [0.85, 0.3, 0]\nrpy = [0, 0, 90]",
    )
    scene = nutarm.Scene.from_toml(text)
    np.testing.assert_allclose(scene.base, pose(0.85, 0.3, 0, 90), atol=1e-15)
    assert nutarm.Scene.load(HUB).base is None
    with pytest.raises(nutarm.ParseError, match="unknown key"):
        nutarm.Scene.from_toml("[base]\npositon = [0, 0, 0]\n")


def test_the_hub_fails_at_the_origin_for_reach_axis_and_collision():
    results = nutarm.nut_arm().check_tasks(nutarm.Scene.load(HUB))
    failures = {r.nut: r.failures for r in results}
    assert not any(r.feasible for r in results)
    assert all(failures[f"lug{k}"] == ["reach"] for k in range(1, 6))
    assert "axis" in failures["bracket"]
    assert failures["behind_post"] == ["collision"]


def test_place_finds_a_base_for_every_nut_and_agrees_with_the_task_check():
    arm, scene = nutarm.nut_arm(), nutarm.Scene.load(HUB)
    p = nutarm.place(arm, scene, region=(0.0, 1.6, -0.6, 0.8), yaws=8, resolution=0.05)
    assert p.coverage == 1.0 and all(p.feasible)
    there = arm.with_base(p.best).check_tasks(scene)
    assert [r.feasible for r in there] == p.feasible
    assert p.task_checks < p.brute_force / 50
    # Seeded poses of the whole map (every yaw), each against the task check there.
    rng = np.random.default_rng(7)
    fmap = np.asarray(p.feasible_map)
    for _ in range(25):
        k, j, i = (rng.integers(n) for n in fmap.shape[:3])
        base = pose(p.x[i], p.y[j], 0.0, np.degrees(p.yaws[k]))
        got = [r.feasible for r in arm.with_base(base).check_tasks(scene)]
        assert got == list(fmap[k, j, i].astype(bool)), (p.x[i], p.y[j], p.yaws[k])


@pytest.mark.parametrize("region", [(0, 0, 0, 1), (0, 1, 1, -1)])
def test_a_region_of_no_size_is_one_typed_line(region):
    arm, scene = nutarm.nut_arm(), nutarm.Scene.load(HUB)
    with pytest.raises(nutarm.NutarmError) as e:
        nutarm.place(arm, scene, region=region)
    assert "region of positive size" in str(e.value) and "\n" not in str(e.value)


def test_an_unknown_sweep_variable_is_one_typed_line(tmp_path):
    f = tmp_path / "sweep.toml"
    text = spec.text({"L1": (1.0, 1.2)}, [str(HUB)])
    f.write_text(text.replace("[variables]", "[variables]\nbase_w = [0, 1]"))
    with pytest.raises(spec.SweepError) as e:
        spec.load(f)
    assert "variables.base_w" in str(e.value) and "base_yaw" in str(e.value)
    assert "\n" not in str(e.value)


def test_base_variables_of_a_sweep_mount_the_arm(tmp_path):
    from nutarm.design.evaluate import build_robot

    f = tmp_path / "sweep.toml"
    f.write_text(spec.text({"base_x": (-0.5, 0.5), "base_yaw": (-90, 90)}, [str(HUB)]))
    s = spec.load(f)
    robot = build_robot(s.design([0.25, 30.0]), s.fixed)
    np.testing.assert_allclose(robot.base, pose(0.25, 0, 0, 30), atol=1e-15)


def test_margin_ratios_name_the_tightest_joint():
    efforts = [300.0, 250.0, 400.0, 150.0]
    arm = nutarm.nut_arm(efforts=efforts)
    scene = nutarm.Scene.load(ROOT / "scenes/tasks/plinth.toml")
    for r in arm.check_tasks(scene):
        if r.efforts is None:
            continue
        ratios = (np.asarray(efforts) - np.abs(r.efforts)) / np.asarray(efforts)
        assert r.worst_joint == int(np.argmin(ratios))
        assert r.margin_ratio == pytest.approx(ratios.min(), abs=1e-12)
    assert nutarm.nut_arm().check_tasks(scene)[0].worst_joint is None


def test_loosening_reverses_the_socket_s_share_and_breakaway_scales_it():
    """τ = Jᵀ F + g: with the torque negated the socket's part changes sign and gravity's
    does not, so τ(T) + τ(−T) = 2 g(q) at the same posture."""
    arm = nutarm.nut_arm()
    s = nutarm.Scene()
    s.add_nut("tight", [1.2, 0.3, 0.4], [0, 0, 1], torque=40.0)
    s.add_nut("loose", [1.2, 0.3, 0.4], [0, 0, 1], torque=-40.0)
    s.add_nut("seized", [1.2, 0.3, 0.4], [0, 0, 1], torque=-40.0, breakaway=2.5)
    tight, loose, seized = arm.check_tasks(s)
    np.testing.assert_allclose(tight.q, loose.q, atol=1e-12)
    g = arm.gravity_torques(tight.q)
    np.testing.assert_allclose(tight.efforts + loose.efforts, 2 * g, atol=1e-9)
    np.testing.assert_allclose(seized.efforts - g, 2.5 * (loose.efforts - g), atol=1e-9)
    with pytest.raises(nutarm.NutarmError, match="breakaway"):
        s.add_nut("bad", [1, 0, 0.4], [0, 0, 1], breakaway=0.5)


def test_travel_sets_the_slider():
    np.testing.assert_array_equal(nutarm.nut_arm(travel=0.6).limits[2], [0.0, 0.6])
    with pytest.raises(nutarm.NutarmError, match="travel"):
        nutarm.nut_arm(travel=0.0)


def test_the_task_command_says_when_efforts_are_unlimited(capsys):
    scene = str(ROOT / "scenes/tasks/plinth.toml")
    main(["task", scene])
    assert "NOTE: the arm's effort limits are unlimited" in capsys.readouterr().out
    main(["task", scene, "--efforts", "300", "250", "400", "150", "--json"])
    rows = json.loads(capsys.readouterr().out)["nuts"]
    assert {r["worst_joint"] for r in rows if r["efforts"]} <= {
        "base_yaw", "shoulder_pitch", "boom_extension", "elbow_pitch"
    }  # fmt: skip


def test_the_task_command_mounts_the_arm(capsys):
    assert main(["task", str(HUB), "--base", "0.85", "0.3", "0", "0"]) == 0
    assert "7 nuts, 7 feasible" in capsys.readouterr().out
    assert main(["task", str(HUB), "--base", "1", "2"]) == 2
    assert "--base takes a URDF link or four numbers" in capsys.readouterr().err


def test_the_place_command_writes_its_map(tmp_path, capsys):
    code = main(
        ["place", str(HUB), "--region", "0", "1.6", "-0.6", "0.8", "--resolution", "0.1",
         "--yaws", "4", "--out", str(tmp_path)]
    )  # fmt: skip
    out = capsys.readouterr().out
    assert code == 0 and "7 of 7 nuts feasible there" in out
    for f in ("place.png", "place.html", "place.json"):
        assert (tmp_path / f).stat().st_size > 0
    summary = json.loads((tmp_path / "place.json").read_text())
    assert summary["feasible"] == 7 and summary["task_checks"] < summary["brute_force"]
    assert main(["place", str(HUB), "--region", "1", "0", "0", "1"]) == 2
    err = capsys.readouterr().err
    assert "region of positive size" in err and err.count("\n") == 1


def test_nan_in_a_base_is_one_typed_line_everywhere(capsys):
    with pytest.raises(nutarm.ParseError) as e:
        nutarm.Scene.from_toml("[base]\nposition = [nan, 0, 0]\n")
    assert "line 2, position in [base]" in str(e.value) and "\n" not in str(e.value)
    assert main(["task", str(HUB), "--base", "nan", "0", "0", "0"]) == 2
    err = capsys.readouterr().err
    # A usage error: the usage, then one line naming the problem (exit 2).
    assert err.splitlines()[-1] == "nutarm task: error: --base nan 0 0 0: X Y Z YAW must be finite"


def test_effort_advice_names_the_smallest_drive_that_holds_it(capsys):
    from nutarm.motion.sizing import load_catalogue

    cat = ROOT / "catalogues/example_drives.toml"
    scene = ROOT / "scenes/tasks/plinth.toml"
    args = ["task", str(scene), "--efforts", "5", "5", "50", "2", "--catalogue", str(cat)]
    main(args)
    lines = [ln for ln in capsys.readouterr().out.splitlines() if "try effort" in ln]
    assert lines
    drives = load_catalogue(cat)
    for ln in lines:
        joint, rest = ln.split("try effort: ")[1].split(" rated for ")
        effort = float(rest.split()[0])
        kind = "linear" if joint == "boom_extension" else "rotary"
        held = [d for d in drives if d.kind == kind and d.rated_out >= effort]
        want = min(held, key=lambda d: d.rated_out).name if held else "none in the catalogue"
        assert f"(drive: {want})" in ln
