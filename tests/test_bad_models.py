"""Every file in models/bad/ fails with a typed error naming the file, the line and the
element, and none hangs, crashes or returns a model.

The expected line is not copied from the reader: each fixture marks the offending line
itself (``<!-- ← -->`` in URDF, ``# ←`` in TOML). A fixture whose fault is its end (a
truncated or empty file) expects the last line. Several marks mean any of them (a cycle
has no first joint).
"""

import subprocess
import sys
from pathlib import Path

import pytest

import nutarm
from nutarm import models

BAD = Path(__file__).resolve().parent.parent / "models" / "bad"
MARKS = ("<!-- ← -->", "# ←")

# What each fixture's error must say besides file and line: the element, and the fault.
EXPECTED = {
    "malformed.urdf": ("the XML", "malformed XML"),
    "truncated.urdf": ("the XML", "malformed XML"),
    "empty.urdf": ("the XML", "malformed XML"),
    "dtd.urdf": ("the XML", "DTD"),
    "entity_bomb.urdf": ("the XML", "DTD"),
    "external_entity.urdf": ("the XML", "DTD"),
    "nan_xyz.urdf": ('<origin> in <joint name="j0">', "must be finite"),
    "inf_xyz.urdf": ('<origin> in <joint name="j0">', "must be finite"),
    "nan_rpy.urdf": ('<origin> in <joint name="j0">', "must be finite"),
    "inf_rpy.urdf": ('<origin> in <joint name="j0">', "must be finite"),
    "nan_axis.urdf": ('<axis> in <joint name="j0">', "must be finite"),
    "inf_axis.urdf": ('<axis> in <joint name="j0">', "must be finite"),
    "nan_mass.urdf": ('<mass> in <link name="arm">', "must be finite"),
    "inf_mass.urdf": ('<mass> in <link name="arm">', "must be finite"),
    "arity_two.urdf": ('<origin> in <joint name="j0">', "has 2 values, it needs 3"),
    "arity_four.urdf": ('<origin> in <joint name="j0">', "has 4 values, it needs 3"),
    "arity_word.urdf": ('<origin> in <joint name="j0">', "'foo' is not a number"),
    "zero_axis_revolute.urdf": ('<axis> in <joint name="j0">', "zero length"),
    "zero_axis_prismatic.urdf": ('<axis> in <joint name="j1">', "zero length"),
    "missing_parent_link.urdf": ('<joint name="j1">', "parent link 'forearm'"),
    "missing_child_link.urdf": ('<joint name="j1">', "child link 'gripper'"),
    "two_parents.urdf": ('<joint name="j1">', "two parents"),
    "cycle.urdf": ("<joint name=", "cycle"),
    "no_root.urdf": ("<joint name=", "no root link"),
    "two_roots.urdf": ('<link name="stray">', "2 root links (base, stray)"),
    "duplicate_link.urdf": ('<link name="arm">', "already used on line 4"),
    "duplicate_joint.urdf": ('<joint name="j0">', "already used on line 11"),
    "revolute_without_limits.urdf": ('<joint name="j0">', "needs <limit"),
    "lower_above_upper.urdf": ('<limit> in <joint name="j0">', "exceeds upper"),
    "mimic_missing.urdf": ('<joint name="j1">', "joint 'j9'"),
    "unknown_unit.toml": ("length in [units]", "unknown length unit 'inch'"),
    "missing_dh_column.toml": ("[[joint]] 2", "DH column 'alpha' is missing"),
    "no_convention.toml": ("[model]", "DH convention is required"),
    "nan_limit.toml": ("limits in [[joint]] 1", "must be finite"),
    "malformed.toml": ("the TOML", "malformed TOML"),
    "unknown_key.toml": ("limit in [[joint]] 2", "did you mean 'limits'?"),
}


def expected_lines(path: Path) -> set[int]:
    lines = path.read_text().splitlines()
    marked = {i + 1 for i, line in enumerate(lines) if line.rstrip().endswith(MARKS)}
    return marked or {max(len(lines), 1)}


def test_every_fixture_is_listed():
    assert {p.name for p in BAD.iterdir()} == set(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_file_gives_a_parse_error_naming_file_line_and_element(name):
    path = BAD / name
    element, fault = EXPECTED[name]
    with pytest.raises(nutarm.ParseError) as info:
        models.load(path)
    e = info.value
    msg = str(e)
    assert isinstance(e, nutarm.ModelError) and isinstance(e, ValueError)
    assert msg.startswith(f"{path}: line "), msg
    assert e.line in expected_lines(path), msg
    assert f"line {e.line}, " in msg
    assert element in e.element, msg
    assert fault in msg, msg


@pytest.mark.parametrize("name", ["nan_xyz.urdf", "cycle.urdf", "entity_bomb.urdf"])
def test_text_input_names_the_string(name):
    with pytest.raises(nutarm.ParseError, match=r"^<string>: line \d+, "):
        nutarm.Robot.from_urdf((BAD / name).read_text())


def test_zero_axis_is_allowed_on_a_fixed_joint():
    text = (BAD / "zero_axis_revolute.urdf").read_text().replace('type="revolute"', 'type="fixed"')
    robot = nutarm.Robot.from_urdf(text)
    assert robot.dof == 1 and robot.joint_types == ["prismatic"]


def test_a_file_over_the_size_bound_is_refused_unread(tmp_path):
    base = (BAD.parent / "nut_arm.urdf").read_text()
    path = tmp_path / "huge.urdf"
    # Valid XML all the way (a comment pads it), so only the bound can refuse it.
    with open(path, "w") as f:
        f.write(base.replace("</robot>", "<!--"))
        f.write(" " * (10 * 1024 * 1024))
        f.write("--></robot>\n")
    with pytest.raises(nutarm.ParseError, match="over the bound") as info:
        nutarm.Robot.from_urdf(path)
    assert str(info.value).startswith(f"{path}: line 1, the document")
    with pytest.raises(nutarm.ParseError, match="over the bound"):
        nutarm.Robot.from_urdf(path.read_text())


def test_a_file_that_is_not_utf8_names_its_line(tmp_path):
    path = tmp_path / "latin1.urdf"
    path.write_bytes(b'<?xml version="1.0"?>\n<robot name="caf\xe9">\n</robot>\n')
    with pytest.raises(nutarm.ParseError, match="not UTF-8") as info:
        nutarm.Robot.from_urdf(path)
    assert info.value.line == 2


def test_unknown_extension_and_missing_file(tmp_path):
    sdf = tmp_path / "arm.sdf"
    sdf.write_text("just some text\n")
    with pytest.raises(nutarm.ModelError, match="unknown model file type"):
        models.load(sdf)
    with pytest.raises(FileNotFoundError):
        models.load(BAD / "no_such_file.urdf")


@pytest.mark.parametrize("name", ["entity_bomb.urdf", "cycle.urdf", "no_root.urdf"])
def test_the_cli_reports_bad_files_without_hanging(name):
    out = subprocess.run(
        [sys.executable, "-m", "nutarm", "check", str(BAD / name)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2
    assert f"{BAD / name}: line " in out.stderr


def test_deep_nesting_does_not_overflow_the_stack():
    depth = 900_000  # under the node bound, far over any recursion limit
    text = '<robot name="r"><link name="a"/>' + "<x>" * depth + "</x>" * depth + "</robot>"
    assert nutarm.Robot.from_urdf(text).dof == 0
    with pytest.raises(nutarm.ParseError, match="more than 1000000 XML nodes"):
        nutarm.Robot.from_urdf(text.replace("<x>" * depth, "<x>" * (depth + 200_000), 1))
