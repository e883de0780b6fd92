"""URDF arms on the command line (issue 29, item 2): ``--package-dir NAME=DIR``
(repeatable) and ``--srdf FILE`` on every command that takes ``--model``, and a command
that checks collisions says why a URDF's <collision> meshes could not be read instead of
"this robot has no collision geometry"."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest
from test_urdf_collision import write

from nutarm.cli import build_parser, main

FLANGE = str(Path(__file__).resolve().parent.parent / "scenes" / "flange.toml")


def _model_commands() -> list[str]:
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return [
        name
        for name, p in sub.choices.items()
        if any("--model" in a.option_strings for a in p._actions)
    ]


def test_every_command_with_model_takes_package_dir_and_srdf():
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    commands = _model_commands()
    assert {"task", "plan", "size", "view", "collide", "fk", "report"} <= set(commands)
    for name in commands:
        flags = {f for a in sub.choices[name]._actions for f in a.option_strings}
        assert {"--package-dir", "--srdf"} <= flags, name


def test_collide_finds_package_meshes_through_package_dir(tmp_path, capsys):
    urdf = write(tmp_path, "package://probe_description/meshes/bracket.obj")
    base = ["collide", "0", "--scene", FLANGE, "--margin", "100", "--model", str(urdf), "--json"]
    assert main([*base, "--package-dir", f"probe_description={tmp_path}"]) == 0
    pairs = json.loads(capsys.readouterr().out)["pairs"]
    assert "bracket" in {p["shape"] for p in pairs}


def test_without_package_dir_the_error_says_which_package_is_missing(tmp_path, capsys):
    urdf = write(tmp_path, "package://probe_description/meshes/bracket.obj")
    assert main(["collide", "0", "--scene", FLANGE, "--model", str(urdf)]) == 2
    err = capsys.readouterr().err
    assert "no collision geometry" not in err
    assert "add --package-dir probe_description=DIR" in err and "from_urdf" not in err
    assert len(err.strip().splitlines()) == 1


def test_kinematics_needs_no_meshes(tmp_path, capsys):
    urdf = write(tmp_path, "package://probe_description/meshes/bracket.obj")
    assert main(["fk", "0", "--model", str(urdf)]) == 0


def test_srdf_and_a_wrong_package_dir(tmp_path, capsys):
    urdf = write(tmp_path, "meshes/bracket.obj")
    srdf = tmp_path / "probe.srdf"
    srdf.write_text('<robot name="probe"><disable_collisions link1="base" link2="arm"/></robot>')
    collide = ["collide", "0", "--scene", FLANGE, "--model", str(urdf)]
    assert main([*collide, "--srdf", str(srdf)]) == 0
    capsys.readouterr()
    assert main([*collide, "--srdf", str(tmp_path / "no.srdf")]) == 2
    assert "no.srdf" in capsys.readouterr().err


@pytest.mark.parametrize("bad", ["probe", "=dir", "probe="])
def test_package_dir_needs_name_and_dir(bad, capsys):
    with pytest.raises(SystemExit) as e:
        main(["fk", "0", "--model", "x.urdf", "--package-dir", bad])
    assert e.value.code == 2
    assert "NAME=DIR" in capsys.readouterr().err


def test_package_dir_without_a_urdf_model_is_a_usage_error(capsys):
    assert main(["fk", "0", "0", "0", "0", "--package-dir", "a=b"]) == 2
    assert "--package-dir" in capsys.readouterr().err
