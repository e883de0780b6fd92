"""`nutarm ik` with a full pose, the pitch it picks, and its base-axis note (issue item 7).
References: forward kinematics of the answer, and the nut arm's tool orientation
R = Rz(q0) R_{−y}(q1 + q3), i.e. roll 0, pitch −(q1 + q3), yaw q0."""

import json
import math

import numpy as np
import pytest

import nutarm
from nutarm.cli import main
from nutarm.cli.pose import rpy_matrix

ARM = nutarm.nut_arm()
Q = np.array([0.6, 0.5, 0.4, -1.2])  # rad, rad, m, rad; within the limits


def run(capsys, *argv):
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


def degrees_q(q):
    return [math.degrees(q[0]), math.degrees(q[1]), q[2], math.degrees(q[3])]


def test_rpy_is_urdfs_convention():
    # The nut arm's tool at Q: Rz(q0) R_{−y}(q1 + q3) = rpy (0, −(q1 + q3), q0).
    np.testing.assert_allclose(rpy_matrix(0, -(Q[1] + Q[3]), Q[0]), ARM.fk(Q)[:3, :3], atol=1e-15)
    # A quarter turn of roll takes y to z.
    np.testing.assert_allclose(rpy_matrix(np.pi / 2, 0, 0) @ [0, 1, 0], [0, 0, 1], atol=1e-15)


def test_ik_takes_position_and_roll_pitch_yaw(capsys):
    p = ARM.fk(Q)[:3, 3]
    rpy = [0, math.degrees(-(Q[1] + Q[3])), math.degrees(Q[0])]
    code, out, _ = run(capsys, "ik", *p, "--rpy", *rpy, "--json")
    data = json.loads(out)
    assert code == 0 and data["task"] == "pose" and data["orientation_error"] < 1e-9
    np.testing.assert_allclose(data["q"], degrees_q(Q), atol=1e-9)


@pytest.mark.parametrize("form", ["text", "json", "fk-json"])
def test_ik_takes_a_4x4_pose_from_a_file(capsys, tmp_path, form):
    pose = ARM.fk(Q)
    path = tmp_path / "pose.txt"
    if form == "text":
        rows = [" ".join(repr(float(v)) for v in r) for r in pose]
        path.write_text("# base_T_tool\n" + "\n".join(rows))
    elif form == "json":
        path.write_text(json.dumps(pose.tolist()))
    else:
        run(capsys, "fk", *degrees_q(Q))  # clear
        _, out, _ = run(capsys, "fk", *degrees_q(Q), "--json")
        path.write_text(out)
    code, out, _ = run(capsys, "ik", "--pose", path, "--json")
    data = json.loads(out)
    assert code == 0, out
    np.testing.assert_allclose(data["q"], degrees_q(Q), atol=1e-9)
    # The numeric solver takes the same pose and lands on it.
    code, out, _ = run(capsys, "ik", "--pose", path, "--numeric", "--json")
    data = json.loads(out)
    assert code == 0 and data["converged"]
    q = np.array(data["q"])
    q[[0, 1, 3]] = np.radians(q[[0, 1, 3]])
    np.testing.assert_allclose(ARM.fk(q), pose, atol=1e-8)


def test_bad_pose_files_are_named(capsys, tmp_path):
    short = tmp_path / "short.txt"
    short.write_text("1 0 0 0\n0 1 0 0\n")
    code, _, err = run(capsys, "ik", "--pose", short)
    assert code == 2 and f"{short}: a pose has 16 numbers (4×4), the file has 8" in err
    row = tmp_path / "row.txt"
    row.write_text("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n")
    code, _, err = run(capsys, "ik", "--pose", row)
    assert code == 2 and "last row" in err
    code, _, err = run(capsys, "ik", "--pose", tmp_path / "none.txt")
    assert code == 2 and "none.txt: No such file or directory" in err


def test_ik_says_which_pitch_it_picked(capsys):
    target = [1.2, 0.3, 1.0]
    code, out, _ = run(capsys, "ik", *target, "--json")
    data = json.loads(out)
    assert code == 0 and data["pitch_given"] is False
    # The printed pitch reproduces the answer when given back.
    again = ARM.ik_closed_form(target, pitch=math.radians(data["pitch"]))
    np.testing.assert_allclose(degrees_q(again.q), data["q"], atol=1e-9)
    # and it is the tool axis' elevation: the front branch's q1 + q3.
    assert abs(data["pitch"] - (data["q"][1] + data["q"][3])) < 1e-9
    _, out, _ = run(capsys, "ik", *target)
    assert f"tool pitch {data['pitch']:.6g} deg: --pitch was not given" in out
    _, out, _ = run(capsys, "ik", *target, "--pitch", "-90")
    assert "--pitch was not given" not in out


def test_the_base_axis_note_agrees_with_the_printed_yaw(capsys):
    # Here the front branch is out of the shoulder's limits: the base turns half a turn.
    code, out, _ = run(capsys, "ik", "0", "0", "2.0", "--pitch", "0")
    assert code == 0
    yaw = next(line.split()[1] for line in out.splitlines() if line.strip().startswith("base_yaw"))
    assert float(yaw) == pytest.approx(180)
    assert f"base_yaw = {yaw} deg" in out and "set to 0" not in out
    code, out, _ = run(capsys, "ik", "0", "0", "2.0", "--pitch", "0", "--json")
    data = json.loads(out)
    assert data["yaw_free"] and data["q"][0] == pytest.approx(180)
    # Any yaw does reach the point: FK at the printed q with the yaw changed.
    q = np.radians(data["q"])
    q[2] = data["q"][2]
    for yaw in (0.0, 1.0, -2.5):
        q[0] = yaw
        np.testing.assert_allclose(ARM.fk(q)[:3, 3], [0, 0, 2.0], atol=1e-12)


def test_an_orientation_the_arm_cannot_take_is_approximated_and_said(capsys):
    # The nut arm's tool y axis stays horizontal: a roll of 20° cannot be reached.
    p = ARM.fk(Q)[:3, 3]
    yaw = math.degrees(Q[0])
    code, out, _ = run(capsys, "ik", *p, "--rpy", 20, math.degrees(-(Q[1] + Q[3])), yaw)
    assert code == 0 and "orientation error 20 deg" in out and "the nearest" in out
    code, out, _ = run(capsys, "ik", *p, "--rpy", 0, math.degrees(-(Q[1] + Q[3])), yaw)
    assert "the nearest" not in out
