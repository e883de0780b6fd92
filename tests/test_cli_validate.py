"""Arguments and files are checked before the first computation, in the command line's
words (issue 29, item 4), and a start or goal in collision names the parts and depth
(item 7)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm.cli import main

ROOT = Path(__file__).resolve().parent.parent
SHELF = str(ROOT / "scenes" / "under_shelf.toml")
LIMITS = ["--velocities", "1", "1", "0.5", "2", "--accelerations", "2", "2", "1", "4"]


def _error(capsys, *argv: str) -> str:
    assert main(list(argv)) == 2
    captured = capsys.readouterr()
    # Nothing was planned: the progress line is printed when planning starts.
    assert "planning to" not in captured.err
    assert captured.err.count("error:") == 1
    return captured.err


def test_plan_without_velocity_limits_asks_for_the_flag_before_planning(capsys):
    err = _error(capsys, "plan", SHELF, "--to", "10", "0", "0", "0")
    assert "--velocities" in err and "nut_arm(" not in err
    assert "joint 0 'base_yaw' has no velocity limit" in err


def test_a_missing_catalogue_is_found_before_planning(capsys):
    err = _error(
        capsys, "size", SHELF, "--to", "10", "0", "0", "0", *LIMITS, "--catalogue", "nowhere.toml"
    )
    assert "nowhere.toml" in err


@pytest.mark.parametrize(
    ("flags", "words"),
    [
        (["--to", "10", "0", "0"], "--to has 3 values, the arm has 4 joints"),
        (["--to", "0", "0", "0", "0", "--from", "1"], "--from has 1 values, the arm has 4 joints"),
        (["--nut", "nope"], "nope"),
        (["--to", "0", "0", "0", "0", "--rate", "0"], "--rate 0"),
        (["--nut", "n1", "--dwell", "-1"], "--dwell -1"),
        (["--to", "0", "0", "0", "0", "--jerk", "1", "2"], "--jerk has 2 values"),
        (["--to", "0", "0", "0", "0", "--jerk", "-1"], "--jerk -1"),
    ],
)
def test_plan_arguments_are_checked_first_and_named_as_flags(capsys, flags, words):
    assert words in _error(capsys, "plan", SHELF, *flags, *LIMITS)


def test_size_safety_is_checked_first(capsys):
    err = _error(capsys, "size", SHELF, "--to", "0", "0", "0", "0", *LIMITS, "--safety", "0")
    assert "--safety 0" in err


def test_a_start_in_collision_names_the_parts_and_depth(capsys):
    # The boom pitched 80° down puts the tool through the floor.
    start = ["--from", "0", "-80", "1", "0"]
    assert main(["plan", SHELF, "--to", "0", "0", "0", "0", *start, *LIMITS]) == 2
    err = capsys.readouterr().err
    assert "the start is in collision: " in err and "hits 'floor'" in err and " deep)" in err
    with pytest.raises(nutarm.PlanningError) as e:
        nutarm.nut_arm().plan(
            nutarm.Scene.load(SHELF),
            start=np.zeros(4),
            goal=np.radians([0, -80, 0, 0]) + [0, 0, 1, 0],
        )
    assert e.value.reason == "goal_collision" and "hits 'floor'" in str(e.value)
