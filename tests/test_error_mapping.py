"""One error mapping: the bindings build Python exceptions in errors.rs only, from the
core's error enum, so every exception carries the core's fields as attributes; file
errors are OSError subclasses with errno and the path, for models, scenes and meshes."""

import errno
import re
from pathlib import Path

import pytest

import nutarm

BINDINGS = Path(__file__).resolve().parents[1] / "crates" / "nutarm-py" / "src"
BUILT = re.compile(r"\b\w*(?:Error|Exception|Warning)::new_err\b")


def hand_built(src: str) -> list[str]:
    """The lines of `src` that build an exception (`XxxError::new_err`)."""
    code = re.sub(r"//[^\n]*", "", src)
    return [line.strip() for line in code.splitlines() if BUILT.search(line)]


def test_the_grep_finds_a_hand_built_exception():
    assert hand_built('return Err(ShapeError::new_err(format!("{what} has")));') != []
    assert hand_built('Err(pyo3::exceptions::PyTypeError::new_err("x"))') != []
    assert hand_built("// ShapeError::new_err in a comment\nOk(())") == []


# Not yet moved into the core's enum (issue 21 continues): convert.rs's array readers
# (the TypeError of a non-numeric value, the last-axis ShapeError), the IK targets'
# shape checks, the pickled state's pose counts, the joint-limit error built with the
# warning's text, and `Robot.__hash__`'s TypeError. Equality, not "at most": a file
# cleaned up must leave this list too, so it only shrinks.
STILL_HAND_BUILT = {
    "convert.rs": 4,
    "ik/closed_form.rs": 1,
    "ik/mod.rs": 1,
    "ik/targets.rs": 3,
    "robot.rs": 1,
    "robot_compare.rs": 1,
    "robot_state.rs": 2,
}


def test_only_errors_rs_builds_exceptions_but_the_listed_rest():
    found = {
        str(p.relative_to(BINDINGS)): len(lines)
        for p in sorted(BINDINGS.rglob("*.rs"))
        if p.name != "errors.rs" and (lines := hand_built(p.read_text()))
    }
    assert found == STILL_HAND_BUILT, f"exceptions built outside errors.rs: {found}"


@pytest.mark.parametrize(
    "load",
    [nutarm.Robot.load_toml, nutarm.Scene.load],
    ids=["model file", "scene"],
)
def test_a_missing_file_is_file_not_found_with_errno_and_path(tmp_path, load):
    missing = tmp_path / "no_such_file.toml"
    with pytest.raises(FileNotFoundError) as info:
        load(missing)
    assert info.value.errno == errno.ENOENT
    assert info.value.filename == str(missing)


@pytest.mark.parametrize(
    "load",
    [nutarm.Robot.load_toml, nutarm.Scene.load],
    ids=["model file", "scene"],
)
def test_a_directory_is_is_a_directory_error(tmp_path, load):
    with pytest.raises(IsADirectoryError) as info:
        load(tmp_path)
    assert info.value.errno == errno.EISDIR
    assert info.value.filename == str(tmp_path)


def test_a_scene_over_the_bound_is_an_oserror_not_a_missing_file(tmp_path):
    big = tmp_path / "big.toml"
    with big.open("wb") as f:
        f.truncate(64 * 1024 * 1024 + 1)  # sparse: no 64 MiB written
    with pytest.raises(OSError) as info:
        nutarm.Scene.load(big)
    assert not isinstance(info.value, FileNotFoundError)
    assert info.value.errno == errno.EFBIG
    assert info.value.filename == str(big)
    assert "67108864 bytes" in str(info.value)


def test_a_zero_tool_axis_is_the_same_exception_on_every_path(arm, tmp_path):
    caught = []
    with pytest.raises(nutarm.ModelError) as info:
        arm.with_tool_axis([0, 0, 0])
    caught.append(info.value)
    with pytest.raises(nutarm.NutarmError) as info:
        arm.ik([1.5, 0.0, 0.8], task="axis", axis=[1, 0, 0], tool_axis=[0, 0, 0])
    caught.append(info.value)
    assert [type(e) for e in caught] == [nutarm.ModelError] * 2
    assert all(e.value == [0.0, 0.0, 0.0] for e in caught)
