"""nutarm.sim.run and ``nutarm simulate``/``nutarm export``: the README's flange plan run
in MuJoCo (tracked, within its limits, seated through the dwell, touching nothing but
the nut), an effort limit halved below what the plan needs (saturation, a larger error,
the socket pushed off its seat), a contact the plan did not know of, the CLI."""

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest

import nutarm
from nutarm.cli import main
from nutarm.sim import run

SCENES = Path(__file__).resolve().parent.parent / "scenes"
LIMITS = {"velocities": [1, 1, 0.5, 2], "accelerations": [2, 2, 1, 4], "efforts": [60, 60, 80, 30]}
README = ["--nut", "bolt2", *sum(([f"--{k}", *map(str, v)] for k, v in LIMITS.items()), [])]


@pytest.fixture(scope="module")
def flange():
    robot = nutarm.nut_arm(**LIMITS)
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    return robot, scene, robot.plan_task(scene, "bolt2", start=np.zeros(4))


def test_flange_plan_runs_as_planned(flange):
    robot, scene, plan = flange
    result = run(robot, scene, plan)
    s = result.summary()
    assert s["rate_hz"] == 1000 and s["steps"] == len(plan.timed(1000.0).t)
    # Tracked to a tenth of a millimetre (0.046 mm measured), the torques far inside the
    # limits, nothing touched but the nut, the socket on its seat through the dwell.
    assert s["peak_tool_error_m"] < 1e-4
    assert s["within_limits"] and not result.saturated.any()
    assert s["unexpected_contacts"] == []
    assert s["seat"]["seated"] and s["seat"]["peak_position_error_m"] < 1e-4
    # During the dwell the applied efforts are the planned holding efforts (gravity and
    # the nut's push, which MuJoCo receives as the reaction at the socket) within the
    # PD's small correction.
    tr = result.trajectory
    (a, b), *_ = [(a, b) for n, a, b in tr.phases if n == "dwell"]
    mid = (result.t > a + 0.2) & (result.t < b - 0.2)
    np.testing.assert_allclose(result.torques[mid].mean(axis=0), plan.holding(), rtol=0, atol=0.02)


def test_halved_effort_limit_saturates_and_loses_the_seat(flange):
    robot, scene, plan = flange
    peak = np.abs(plan.timed(1000.0).efforts).max(axis=0)
    # The README's limits are 8x what the plan needs or more: halving them all is safe.
    halved_readme = run(
        robot.with_motion_limits(efforts=list(robot.effort_limits / 2)), scene, plan
    )
    assert not halved_readme.saturated.any() and halved_readme.summary()["seat"]["seated"]
    j = int(np.argmax(peak))  # the boom's extension, pushing 10 N on the nut
    limits = robot.effort_limits.copy()
    limits[j] = 1.5 * peak[j]
    enough = run(robot.with_motion_limits(efforts=list(limits)), scene, plan)
    limits[j] /= 2
    halved = run(robot.with_motion_limits(efforts=list(limits)), scene, plan)
    assert not enough.saturated.any() and enough.summary()["seat"]["seated"]
    assert halved.time_saturated()[j] > 0.1
    assert (np.abs(halved.torques) <= limits).all()
    assert halved.tool_error.max() > 10 * enough.tool_error.max()
    assert not halved.summary()["seat"]["seated"]


def test_a_contact_the_plan_did_not_know_is_reported():
    robot = nutarm.nut_arm(**LIMITS)
    empty = nutarm.Scene()
    goal = np.radians([90.0, 0.0, 0.0, 0.0])
    plan = robot.plan(empty, np.zeros(4), goal)
    # A post in the tool's way at 45° of yaw, which the planner never saw.
    scene = nutarm.Scene()
    scene.add_cylinder(
        "post", 0.05, 2.0, np.array([[1, 0, 0, 1.1], [0, 1, 0, 1.1], [0, 0, 1, 1.0], [0, 0, 0, 1]])
    )
    result = run(robot, scene, plan)
    hits = result.summary()["unexpected_contacts"]
    assert hits and {c["other"] for c in hits} == {"scene:post"}
    assert {c["robot"] for c in hits} <= {s["name"] for s in robot.collision_shapes}
    # The same plan in the empty scene touches nothing.
    assert run(robot, empty, plan).contacts == []


def test_bad_options_are_refused(flange):
    robot, scene, plan = flange
    with pytest.raises(nutarm.NutarmError, match="rate must be a positive number"):
        run(robot, scene, plan, rate=0)
    with pytest.raises(nutarm.NutarmError, match="bandwidth"):
        run(robot, scene, plan, bandwidth=float("nan"))


def test_cli_simulate_and_export(tmp_path, capsys):
    scene = str(SCENES / "flange.toml")
    # What nutarm plan prints with --json is what it writes to plan.json (less the samples).
    assert main(["plan", scene, *README, "--json"]) == 0
    (tmp_path / "plan.json").write_text(capsys.readouterr().out)
    assert main(["simulate", scene, *README, "--json"]) == 0
    direct = json.loads(capsys.readouterr().out)
    limits = README[2:]
    from_file = ["--plan", str(tmp_path / "plan.json"), *limits, "--nut", "bolt2"]
    # --plan and --nut are alternatives; the plan names its nut.
    with pytest.raises(SystemExit):
        main(["simulate", scene, *from_file])
    capsys.readouterr()
    assert main(["simulate", scene, *from_file[:-2], "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["seat"]["nut"] == "bolt2" and again["seat"]["seated"]
    assert again["peak_tool_error_m"] == pytest.approx(direct["peak_tool_error_m"], rel=1e-6)
    out = tmp_path / "arm.xml"
    assert main(["export", "--format", "mjcf", "--out", str(out), "--scene", scene]) == 0
    assert "wrote" in capsys.readouterr().out
    model = mujoco.MjModel.from_xml_path(str(out))
    assert model.nu == 4 and model.site("nut:bolt2").id >= 0
    assert main(["export", "--format", "mjcf", "--out", str(out), "--efforts", "1", "2"]) == 2
    assert "4 joints" in capsys.readouterr().err
    assert main(["simulate", scene, *README, "--sim-rate", "0"]) == 2
    assert "--sim-rate 0.0: give a positive rate" in capsys.readouterr().err
    (tmp_path / "bad.json").write_text('{"path": [[0, 0]]}')
    assert main(["simulate", scene, "--plan", str(tmp_path / "bad.json"), *limits]) == 2
    assert "not a plan written by nutarm plan" in capsys.readouterr().err


def test_a_tilted_socket_is_pushed_back_within_its_seat():
    """nutarm seats bolt1 of the wobble flange with the socket 5.3° off the bolt, its rim
    up to 3 mm (the nut's seat) over the nut, which the seat allowance excuses. MuJoCo's
    socket and nut are solid: the nut pushes the socket back along the bolt, by less than
    the seat, and that contact is the socket's on its nut, not an unexpected one."""
    robot = nutarm.nut_arm(**LIMITS)
    scene = nutarm.Scene.load(SCENES / "tasks" / "flange_wobble.toml")
    plan = robot.plan_task(scene, "bolt1", start=np.zeros(4))
    assert np.degrees(plan.task.misalignment) > 5
    result = run(robot, scene, plan)
    seat = result.summary()["seat"]
    assert result.socket_contacts and result.contacts == []
    assert {c.other for c in result.socket_contacts} == {"scene:nut1"}
    assert 0.5e-3 < seat["peak_error_along_axis_m"] < scene.nut("bolt1").seat
    assert seat["peak_error_across_axis_m"] < 1e-3 and seat["seated"]
