"""Hand-over files (nutarm.export): CSV with SI units in the header, JSON, the ROS 2
JointTrajectory as YAML (parsed back by a YAML reader into the message's fields, times
increasing, sec/nanosec) and as a rosbag2 file; each read back gives the same samples."""

from pathlib import Path

import numpy as np
import pytest
import yaml

import nutarm
from nutarm.export import read_csv, read_json, read_ros_yaml, read_rosbag
from nutarm.export.ros import duration

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def plan():
    robot = nutarm.nut_arm(
        efforts=[60.0, 60.0, 80.0, 30.0],
        velocities=[1.0, 1.0, 0.5, 2.0],
        accelerations=[2.0, 2.0, 1.0, 4.0],
    )
    scene = nutarm.Scene.load(ROOT / "scenes/flange_job.toml")
    nuts = ["bolt0", "bolt4", "bolt2"]
    return robot.plan_job(
        scene,
        nuts,
        pattern="given",
        start=np.radians([0, 30, 0, -30]),
        passes=(0.5, 1.0),
        dwell=0.3,
    )


def same(samples, plan, atol=0.0):
    tr = plan.trajectory
    assert samples.joint_names == plan.robot.joint_names
    np.testing.assert_allclose(samples.t, tr.t, rtol=0, atol=max(atol, 0.0))
    for f in ("q", "qd", "qdd", "efforts"):
        np.testing.assert_allclose(getattr(samples, f), getattr(tr, f), rtol=0, atol=atol)


def test_csv_names_joints_and_units_and_round_trips(plan, tmp_path):
    path = plan.to_csv(tmp_path / "t.csv")
    head = path.read_text().splitlines()[0].split(",")
    assert head[:3] == ["t [s]", "q.base_yaw [rad]", "q.shoulder_pitch [rad]"]
    assert "q.boom_extension [m]" in head and "efforts.boom_extension [N]" in head
    assert "qdd.elbow_pitch [rad/s^2]" in head and "efforts.base_yaw [N*m]" in head
    same(read_csv(path), plan)  # repr of floats: exact


def test_json_round_trips_and_holds_the_job(plan, tmp_path):
    import json

    path = plan.to_json(tmp_path / "j.json")
    same(read_json(path), plan)
    doc = json.loads(path.read_text())
    assert doc["job"]["order"] == plan.order and doc["units"]["q"][2] == "m"
    assert [s[0] for s in doc["job"]["segments"]][:4] == ["free", "approach", "dwell", "retract"]


def test_ros_yaml_parses_into_the_message_fields(plan, tmp_path):
    path = plan.to_ros_yaml(tmp_path / "traj.yaml")
    msg = yaml.load(path.read_text(), Loader=yaml.CSafeLoader)  # as yaml.safe_load, in C
    assert set(msg) == {"header", "joint_names", "points"}
    assert msg["joint_names"] == plan.robot.joint_names
    assert set(msg["header"]) == {"stamp", "frame_id"}
    fields = {"positions", "velocities", "accelerations", "effort", "time_from_start"}
    assert all(set(p) == fields for p in msg["points"])
    times = [p["time_from_start"] for p in msg["points"]]
    assert all(isinstance(d["sec"], int) and 0 <= d["nanosec"] < 10**9 for d in times)
    ns = np.array([d["sec"] * 10**9 + d["nanosec"] for d in times])
    assert ns[0] == 0 and np.all(np.diff(ns) > 0)
    assert all(len(p["positions"]) == 4 for p in msg["points"])
    same(read_ros_yaml(path), plan, atol=5e-10)  # times rounded to the nanosecond


def test_durations_carry_into_seconds():
    assert duration(1.9999999999) == {"sec": 2, "nanosec": 0}
    assert duration(2.5) == {"sec": 2, "nanosec": 500_000_000}
    assert duration(0.0) == {"sec": 0, "nanosec": 0}


def test_rosbag_round_trips(plan, tmp_path):
    pytest.importorskip("rosbags", reason="needs rosbags (requirements/job.txt)")
    path = plan.to_rosbag(tmp_path / "bag")
    assert (path / "metadata.yaml").exists()
    same(read_rosbag(path), plan, atol=5e-10)


def test_a_task_plan_exports_too(tmp_path):
    robot = nutarm.nut_arm(velocities=[1, 1, 0.5, 2], accelerations=[2, 2, 1, 4])
    scene = nutarm.Scene.load(ROOT / "scenes/flange.toml")
    plan = robot.plan_task(scene, "bolt2", start=np.zeros(4))
    same(read_csv(plan.to_csv(tmp_path / "p.csv")), plan)


def test_a_file_that_is_not_ours_is_named(tmp_path):
    bad = tmp_path / "x.csv"
    bad.write_text("a,b\n1,2\n")
    with pytest.raises(nutarm.NutarmError, match="not a nutarm trajectory CSV"):
        read_csv(bad)
