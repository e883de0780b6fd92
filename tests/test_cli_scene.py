"""The scene commands, run in-process: collide, check --scene, scene (the drawing)."""

import json
from pathlib import Path

import numpy as np
import pytest

from nutarm.cli import main

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_collide_table_and_json(capsys):
    # Boom level, slider out 0.1 m, forearm straight: the socket's face (radius 2 cm,
    # at x = 1.7 m, z = 0.5 m) is nearest to the lowest nut (x from 1.82 m, radius 1.5 cm
    # about z = 0.46 m): rim to rim, 0.12 m along x and 5 mm in z.
    code, out, _ = run(capsys, "collide", "--scene", SCENES / "flange.toml", 0, 0, 0.1, 0)
    assert code == 0 and "clear" in out
    code, out, _ = run(
        capsys, "collide", "--scene", SCENES / "flange.toml", 0, 0, 0.1, 0, "--json", "--no-self"
    )
    data = json.loads(out)
    assert data["collides"] is False
    assert data["distance_m"] == pytest.approx(np.hypot(0.12, 0.005), abs=1e-9)
    assert data["pairs"][0]["shape"] == "socket" and data["pairs"][0]["other"] == "nut6"


def test_collide_reports_a_collision(capsys):
    code, out, _ = run(capsys, "collide", "--scene", SCENES / "flange.toml", 0, 0, 0.4, 0)
    assert code == 0 and "COLLIDING" in out and "flange" in out


def test_collide_with_a_model_without_geometry_fails_cleanly(capsys, tmp_path):
    import nutarm

    urdf = tmp_path / "arm.urdf"
    urdf.write_text(nutarm.nut_arm().to_urdf())
    code, _, err = run(
        capsys, "collide", "--scene", SCENES / "flange.toml", "--model", urdf, 0, 0, 0, 0
    )
    assert code == 2 and "no collision geometry" in err


def test_check_scene(capsys):
    code, out, _ = run(capsys, "check", "--scene", SCENES / "engine_bay.toml")
    assert code == 0 and "61 obstacles" in out and "a valid scene" in out
    code, out, _ = run(capsys, "check", "--scene", SCENES / "under_shelf.toml", "--json")
    assert json.loads(out)["nuts"] == ["n1"]


def test_check_bad_scene_names_line_and_key(capsys):
    code, _, err = run(capsys, "check", "--scene", SCENES / "bad" / "zero_normal.toml")
    assert code == 2 and "zero_normal.toml: line 6, normal in" in err
    assert "Traceback" not in err


def test_scene_drawing(capsys, tmp_path):
    out_png = tmp_path / "flange.png"
    code, out, _ = run(capsys, "scene", SCENES / "flange.toml", "--out", out_png)
    assert code == 0 and out_png.stat().st_size > 10_000
    assert out_png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
