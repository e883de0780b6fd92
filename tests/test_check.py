"""`nutarm check`, the model doctor: it must catch the seed's tables as printed, find the
corrected descriptions in agreement, and warn about degenerate arms. Expected numbers are
worked out from the arm's geometry (L0 = 0.5, L1 = 1.1, L3 = 0.5 m), not from the code."""

import json
from pathlib import Path

import pytest

from nutarm.cli import main

MODELS = Path(__file__).resolve().parent.parent / "models"


def check(capsys, *args):
    code = main(["check", *[str(a) for a in args]])
    return code, capsys.readouterr().out


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ("nut_arm.toml", "seed_dh_corrected.toml"),
        ("seed_dh_corrected.toml", "nut_arm.urdf"),
        ("nut_arm.urdf", "nut_arm.toml"),
    ],
)
def test_corrected_descriptions_agree(capsys, a, b):
    code, out = check(capsys, MODELS / a, MODELS / b)
    assert code == 0, out
    assert "The models agree." in out and "First difference" not in out


def test_catches_the_seed_poe_table_as_printed(capsys):
    code, out = check(capsys, MODELS / "seed_poe_as_printed.toml", MODELS / "nut_arm.toml")
    assert code == 1
    # Printed S2 = (1,0,0, 0,0,1) is a rotation about the x line through (0, -1, 0).
    assert "First difference: joint 2 ('joint2') at home" in out
    assert "joint kinds differ" in out
    assert "DISAGREE" in out


def test_catches_the_sign_of_v3(capsys):
    code, out = check(capsys, MODELS / "seed_poe_v3_as_printed.toml", MODELS / "nut_arm.toml")
    assert code == 1
    # v3 = (L0, 0, +L1) puts the elbow axis through (-L1, 0, L0): 2 L1 = 2.2 m away.
    assert "First difference: joint 3 ('joint3') at home" in out
    assert "through (-1.1000, 0.0000, 0.5000)" in out
    assert "lines 2.200000 m apart" in out


def test_catches_the_seed_dh_table_as_printed(capsys):
    code, out = check(capsys, MODELS / "seed_dh_as_printed.toml", MODELS / "nut_arm.toml", "--json")
    assert code == 1
    r = json.loads(out)
    assert not r["agree"]
    first = r["first_difference"]
    # Without the θ1 offset the slider points down (-z) instead of along +x: 90° apart.
    assert first["joint"] == 2 and first["at_home"]
    assert first["angle_deg"] == pytest.approx(90.0, abs=1e-9)
    # At home the printed table's boom hangs down from the shoulder, so its elbow alone
    # is L1·√2 ≈ 1.56 m from where the arm's elbow is: the tools are over 1 m apart.
    assert r["tool_position_at_home"] > 1.0


def test_one_model_report(capsys):
    code, out = check(capsys, MODELS / "nut_arm.toml")
    assert code == 0
    assert "4 joints" in out and "boom_extension" in out and "[-89.00, 90.00] deg" in out
    assert "No warnings." in out
    r = json.loads(check(capsys, MODELS / "nut_arm.toml", "--json")[1])
    # Distance from the yaw axis (z): at most L1 + 1 m + L3 = 2.6 m, reached with the
    # boom level and fully out; never negative.
    assert 0 <= r["reach"]["min"] < r["reach"]["max"] <= 2.6
    assert r["reach"]["max"] > 2.4
    assert [m["kg"] for m in r["masses"]] == pytest.approx([0.05, 0.10, 0.05])
    assert r["masses"][2]["at_home"] == pytest.approx([1.6, 0, 0.5])


DEGENERATE = """
[model]
kind = "poe"
[units]
length = "m"
angle = "deg"
mass = "kg"
[home]
xyz = [1, 0, 0]
[[joint]]
name = "yaw"
screw = [0, 0, 1, 0, 0, 0]
limits = [-400, 400]
[[joint]]
name = "yaw_again"
screw = [0, 0, 1, 0, 0, 0]
[[joint]]
name = "wrist_roll"
screw = [1, 0, 0, 0, 0, 0]
"""


def test_warnings_on_a_degenerate_arm(capsys, tmp_path):
    path = tmp_path / "degenerate.toml"
    path.write_text(DEGENERATE)
    code, out = check(capsys, path)
    assert code == 0
    assert "joints 0 and 1 ('yaw', 'yaw_again') have coincident axes at every q tried" in out
    assert "joint 0 ('yaw') limits span 800.0°, more than a full turn" in out
    # The roll axis is the x axis through the tool point (1, 0, 0): it only turns the tool.
    assert "joint 2 ('wrist_roll') never moves the tool point" in out
    assert "no masses" in out
    assert "joint 1 ('yaw_again') never moves" not in out


def test_different_joint_counts(capsys, tmp_path):
    path = tmp_path / "degenerate.toml"
    path.write_text(DEGENERATE)
    code, out = check(capsys, path, MODELS / "nut_arm.toml")
    assert code == 1 and "3 and 4 joints" in out
