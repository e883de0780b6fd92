"""The command line as a new user meets it: usage errors, flags, units, files, pipes.

Each test names the rough edge it covers (issue items 1–6, 8 and 13)."""

import errno
import importlib.metadata
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm.cli import main

MODELS = Path(__file__).resolve().parent.parent / "models"
NUT_URDF = MODELS / "nut_arm.urdf"

# Two leaves below a shoulder, so the tool must be named: 'hand' (2 joints) or 'finger'.
FORK = """<robot name="fork">
  <link name="root"/>
  <link name="upper"><inertial><origin xyz="0.2 0 0"/><mass value="1"/></inertial></link>
  <link name="hand"/>
  <link name="finger"/>
  <joint name="shoulder" type="revolute"><parent link="root"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1"/></joint>
  <joint name="wrist" type="continuous"><parent link="upper"/><child link="hand"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="grip" type="prismatic"><parent link="upper"/><child link="finger"/>
    <origin xyz="0.3 0 0"/><limit lower="0" upper="0.1"/></joint>
</robot>
"""


def run(capsys, *argv):
    """(exit status, stdout, stderr) of one in-process run; argparse's exits count too."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture()
def fork(tmp_path) -> Path:
    path = tmp_path / "fork.urdf"
    path.write_text(FORK)
    return path


# --- item 1: no traceback for a usage error -------------------------------------------

USAGE_ERRORS = {
    "fk": [[], ["0"], ["-1e308"], ["-1e308", "0", "1"]],
    "jacobian": [[], ["0"], ["-1e308"], ["-1e308", "0", "1"]],
    "statics": [[], ["0"], ["-1e308"], ["-1e308", "0", "1"]],
    "ik": [[], ["1"], ["-1e308"], ["-1e308", "0"]],
    "check": [[], ["--samples"], ["-1e308", "x", "y"]],
    "report": [["--q"], ["--q", "-1e308"], ["--wrench", "-1e308", "0"]],
}


@pytest.mark.parametrize("command", sorted(USAGE_ERRORS))
def test_every_subcommand_answers_usage_errors_with_usage_and_status_2(capsys, command):
    code, out, _ = run(capsys, command, "--help")
    assert code == 0 and out.startswith("usage: nutarm")
    for argv in USAGE_ERRORS[command]:
        code, _, err = run(capsys, command, *argv)
        assert code == 2, (argv, err)
        assert "usage: nutarm" in err and "error:" in err, (argv, err)


def test_no_command_and_version(capsys):
    code, _, err = run(capsys)
    assert code == 2 and "usage: nutarm" in err
    code, out, _ = run(capsys, "--version")
    assert code == 0 and out.strip() == f"nutarm {importlib.metadata.version('nutarm')}"


@pytest.mark.parametrize("first", ["-1e1", "-10", "-.1e2", "-1E+1"])
def test_a_negative_first_number_is_a_number(capsys, first):
    code, out, _ = run(capsys, "fk", first, "0", "0", "0", "--json")
    assert code == 0 and json.loads(out)["q"] == [-10.0, 0.0, 0.0, 0.0]


def test_ik_with_a_huge_negative_target_answers_without_a_traceback(capsys):
    code, out, err = run(capsys, "ik", "-1e308", "0", "1")
    assert code == 1 and out.startswith("unreachable") and "Traceback" not in err


def test_usage_errors_found_after_parsing_exit_2(capsys):
    code, _, err = run(capsys, "check", str(MODELS / "nut_arm.toml"), "--samples", "0")
    assert code == 2 and "--samples" in err and "at least 1" in err
    code, _, err = run(capsys, "fk", "0", "0", "0")
    assert code == 2 and "usage:" in err and "q has 3 values, the arm has 4 joints" in err
    code, _, err = run(capsys, "ik", "1", "2", "3", "--pose", "x.txt")
    assert code == 2 and "not both" in err
    code, _, err = run(capsys, "fk", "0", "0", "0", "0", "--tip", "tool")
    assert code == 2 and "--model" in err


def test_no_traceback_from_the_installed_script(tmp_path):
    # The console entry point, as a user runs it (argparse once crashed on ik --help).
    for argv in (["ik", "--help"], ["ik"], ["ik", "-1e308", "0", "1"], ["fk", "-1e308"]):
        p = subprocess.run(
            [sys.executable, "-m", "nutarm", *argv], capture_output=True, text=True, cwd=tmp_path
        )
        assert "Traceback" not in p.stderr and p.returncode in (0, 1, 2), (argv, p.stderr)


# --- item 2: --base and --tip everywhere; the tip error names the flag ----------------

MODEL_COMMANDS = {
    "fk": ["0", "0"],
    "jacobian": ["0", "0"],
    "statics": ["0", "0"],
    "ik": ["0.5", "0", "0", "--numeric"],
}


@pytest.mark.parametrize("command", sorted(MODEL_COMMANDS) + ["report", "check"])
def test_every_command_with_a_model_takes_base_and_tip(capsys, command):
    _, out, _ = run(capsys, command, "--help")
    assert "--base LINK" in out and "--tip LINK" in out


@pytest.mark.parametrize("command", sorted(MODEL_COMMANDS))
def test_tip_picks_the_chain_and_its_absence_names_the_flag(capsys, fork, command):
    args = MODEL_COMMANDS[command]
    code, out, err = run(capsys, command, *args, "--model", fork, "--tip", "hand")
    assert code == 0, err
    code, _, err = run(capsys, command, *args, "--model", fork)
    assert code == 2 and "with --tip LINK" in err and "tip=" not in err
    if command != "ik":  # the base takes the shoulder out of the chain
        code, _, err = run(
            capsys, command, *args, "--model", fork, "--base", "upper", "--tip", "hand"
        )
        assert code == 2 and "q has 2 values, the arm has 1 joints" in err


def test_python_names_the_keyword(fork):
    with pytest.raises(nutarm.ParseError, match=r"with tip=$"):
        nutarm.Robot.from_urdf(fork)


def test_fk_of_the_fork_through_base_and_tip(capsys, fork):
    code, out, _ = run(
        capsys, "fk", "0", "--rad", "--model", fork, "--base", "upper", "--tip", "hand", "--json"
    )
    assert code == 0
    np.testing.assert_allclose(json.loads(out)["position_m"], [0.5, 0, 0], atol=1e-15)


# --- item 3: joint-limit warnings, one line each, in the user's units -------------------


def test_limit_warnings_are_one_line_each_in_the_users_units(capsys):
    code, _, err = run(capsys, "fk", "200", "0", "5", "0")
    lines = err.splitlines()
    assert code == 0 and len(lines) == 2
    assert "joint 0 'base_yaw' = 200 deg is outside its limits [-180, 180] deg" in lines[0]
    assert "joint 2 'boom_extension' = 5 m is outside its limits [0, 1] m" in lines[1]
    for line in lines:
        assert "--limits raise" in line and "limits='raise'" not in line and ".py" not in line
    code, _, err = run(capsys, "jacobian", "4", "0", "0", "0", "--rad")
    assert "= 4 rad is outside its limits [-3.14159, 3.14159] rad" in err
    code, _, err = run(capsys, "statics", "200", "0", "0", "0", "--limits", "raise")
    assert code == 2 and "200 deg" in err and "warning" not in err
    code, _, err = run(capsys, "statics", "200", "0", "0", "0", "--limits", "ignore")
    assert code == 0 and err == ""


def test_ik_all_says_what_blocks_a_branch_in_degrees_in_a_narrow_table(capsys):
    code, out, _ = run(capsys, "ik", "1.2", "0.3", "1.0", "--pitch", "-90", "--all")
    assert code == 0
    assert "shoulder_pitch would need 141.046 deg, its limits are [-89, 90] deg" in out
    assert max(len(line) for line in out.splitlines()) <= 100
    assert "2.46" not in out  # the radians of the core's message


# --- item 4: files ------------------------------------------------------------------------


def test_a_missing_file_or_a_folder_is_named(capsys, tmp_path):
    missing = tmp_path / "no_such.urdf"
    code, _, err = run(capsys, "fk", "0", "0", "0", "0", "--model", missing)
    assert code == 2 and f"{missing}: No such file or directory" in err
    code, _, err = run(capsys, "check", tmp_path)
    assert code == 2 and str(tmp_path) in err
    with pytest.raises(FileNotFoundError) as info:
        nutarm.Robot.from_urdf(missing)
    assert info.value.filename == str(missing) and info.value.errno == errno.ENOENT
    folder = tmp_path / "folder.urdf"
    folder.mkdir()
    with pytest.raises(IsADirectoryError) as info:
        nutarm.Robot.from_urdf(folder)
    assert info.value.filename == str(folder) and info.value.errno == errno.EISDIR


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads every file")
def test_an_unreadable_file_is_named(tmp_path):
    path = tmp_path / "locked.urdf"
    shutil.copy(NUT_URDF, path)
    path.chmod(0)
    with pytest.raises(PermissionError) as info:
        nutarm.Robot.from_urdf(path)
    assert info.value.filename == str(path)


def test_an_empty_model_name_is_an_error(capsys):
    code, _, err = run(capsys, "fk", "0", "0", "0", "0", "--model", "")
    assert code == 2 and "--model needs a file name" in err
    with pytest.raises(nutarm.ModelError, match="empty"):
        nutarm.models.load("")


def test_a_urdf_by_another_name_is_read_by_its_content(capsys, tmp_path):
    xml = tmp_path / "arm.xml"
    shutil.copy(NUT_URDF, xml)
    code, out, _ = run(capsys, "fk", "0", "45", "1", "-45", "--model", xml, "--json")
    expected = nutarm.nut_arm().fk(np.radians([0, 45, 0, -45]) + [0, 0, 1, 0])
    assert code == 0 and np.allclose(json.loads(out)["base_T_tool"], expected, atol=1e-12)
    toml = tmp_path / "arm.model"
    shutil.copy(MODELS / "nut_arm.toml", toml)
    assert nutarm.models.load(toml).dof == 4


def test_text_with_a_byte_order_mark_is_read(tmp_path):
    text = NUT_URDF.read_text()
    assert nutarm.Robot.from_urdf("\ufeff" + text).dof == 4
    path = tmp_path / "bom.urdf"
    path.write_bytes(b"\xef\xbb\xbf" + text.encode())
    assert nutarm.Robot.from_urdf(path).dof == 4
    toml = tmp_path / "bom.toml"
    toml.write_bytes(b"\xef\xbb\xbf" + (MODELS / "nut_arm.toml").read_bytes())
    assert nutarm.models.load(toml).dof == 4


# --- item 5: pipes ------------------------------------------------------------------------


def test_a_closed_pipe_ends_quietly():
    p = subprocess.Popen(
        [sys.executable, "-m", "nutarm", "check", str(MODELS / "nut_arm.toml")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    p.stdout.close()  # the reader goes away before the first line
    _, err = p.communicate(timeout=60)
    assert err == b"" and p.returncode == 141


# --- item 6: JSON carries its units, q in the user's units everywhere ----------------------

JSON_RUNS = [
    ["fk", "0", "45", "1", "-45"],
    ["jacobian", "0", "45", "1", "-45"],
    ["statics", "0", "45", "1", "-45"],
    ["ik", "1.2", "0.3", "1.0"],
    ["ik", "1.2", "0.3", "1.0", "--numeric"],
]


@pytest.mark.parametrize("argv", JSON_RUNS, ids=" ".join)
def test_json_has_units_and_q_in_degrees(capsys, argv):
    code, out, _ = run(capsys, *argv, "--json")
    data = json.loads(out)
    assert code == 0 and data["units"]["q"] == ["deg", "deg", "m", "deg"]
    if argv[0] != "ik":
        assert data["q"] == [0, 45, 1, -45]
    else:  # the answer, in the same units: back through fk
        code, out, _ = run(capsys, "fk", *map(str, data["q"]), "--json")
        np.testing.assert_allclose(json.loads(out)["position_m"], [1.2, 0.3, 1.0], atol=1e-8)
    code, out, _ = run(capsys, *argv, "--json", "--rad")
    assert json.loads(out)["units"]["q"] == ["rad", "rad", "m", "rad"]


def test_check_json_has_units(capsys):
    code, out, _ = run(capsys, "check", MODELS / "nut_arm.toml", "--json", "--samples", "10")
    assert code == 0 and json.loads(out)["units"]["limits"] == ["rad", "rad", "m", "rad"]


# --- item 8: one default frame for a tool wrench: world ------------------------------------


def test_joint_torques_default_to_the_world_frame_in_python_and_on_the_command_line(capsys):
    arm = nutarm.nut_arm()
    q = np.radians([30, 45, 0, -45]) + [0, 0, 0.7, 0]
    press = [0, 0, 0, 0, 0, -10]
    default = arm.joint_torques(q, press)
    np.testing.assert_array_equal(default, arm.joint_torques(q, press, "world"))
    # The same numbers in the space frame mean another wrench (a moment about the base).
    assert np.abs(default - arm.joint_torques(q, press, "space")).max() > 1
    # Virtual work, independently: τ_i = f · ∂p/∂q_i by central differences.
    h = 1e-6
    dp = [(arm.fk(q + h * e)[:3, 3] - arm.fk(q - h * e)[:3, 3]) / (2 * h) for e in np.eye(4)]
    np.testing.assert_allclose(default, [d @ press[3:] for d in dp], atol=1e-7)
    code, out, _ = run(
        capsys, "statics", "30", "45", "0.7", "-45", "--wrench", *map(str, press), "--json"
    )
    np.testing.assert_allclose(json.loads(out)["wrench_torques"], default, atol=1e-12)
    _, out, _ = run(capsys, "statics", "--help")
    assert "world (default)" in out


# --- item 13: check's wording ---------------------------------------------------------------


def test_check_names_continuous_joints_counts_in_english_and_flags_frozen_ranges(
    capsys, tmp_path, fork
):
    code, out, _ = run(capsys, "check", fork, "--tip", "hand", "--samples", "10")
    assert code == 0 and "2 joints" in out
    row = next(line for line in out.splitlines() if "wrist" in line)
    assert "continuous" in row and "none (continuous)" in row and "revolute" not in row
    one = tmp_path / "one.urdf"
    one.write_text(FORK.replace('lower="-1" upper="1"', ""))
    code, out, _ = run(capsys, "check", one, "--tip", "upper", "--samples", "10")
    assert "one.urdf: 1 joint\n" in out
    assert "joint 0 ('shoulder') has the limits [0, 0] °: it cannot move" in out
    code, out, _ = run(capsys, "check", fork, "--tip", "hand", "--samples", "10", "--json")
    joints = json.loads(out)["joints"]
    assert joints[1]["type"] == "continuous" and joints[1]["limits"] is None


def test_the_top_help_names_what_nutarm_does_now(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "Kinematics and statics of" not in out
    for word in ("collision", "nut task", "placement", "motion planning", "jobs", "sizing"):
        assert word in out, word
