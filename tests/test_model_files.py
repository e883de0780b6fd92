"""TOML model files: the shipped ones are the nut arm (or the seed's tables as printed),
in whatever units they state. References: the closed form (conftest) and frames worked
out by hand from the DH rule."""

from pathlib import Path

import numpy as np
import pytest

import nutarm
from conftest import closed_form_pose
from nutarm import models

MODELS = Path(__file__).resolve().parent.parent / "models"


@pytest.mark.parametrize("name", ["nut_arm.toml", "seed_dh_corrected.toml", "nut_arm.urdf"])
def test_corrected_models_are_the_nut_arm(name, random_q):
    robot = models.load(MODELS / name)
    np.testing.assert_allclose(robot.fk(random_q), closed_form_pose(random_q), atol=1e-12)
    np.testing.assert_allclose(robot.limits, nutarm.nut_arm().limits, atol=1e-15)


def test_nut_arm_toml_masses_in_grams_and_centimetres(random_q):
    robot = models.load(MODELS / "nut_arm.toml")
    np.testing.assert_allclose(
        robot.gravity_torques(random_q), nutarm.nut_arm().gravity_torques(random_q), atol=1e-12
    )


def test_dh_as_printed_points_the_boom_at_the_floor():
    # By hand (modified DH): frame 2 = Rx(90°) Rz(θ1 = 0) has z = (0, -1, 0); row 3's
    # Rx(90°) then turns the slider's z to -y₂ = (0, 0, -1). With θ1 = 90° it is +x.
    s = models.load(MODELS / "seed_dh_as_printed.toml").screws()
    np.testing.assert_allclose(s[2], [0, 0, 0, 0, 0, -1], atol=1e-15)
    s = models.load(MODELS / "seed_dh_corrected.toml").screws()
    np.testing.assert_allclose(s[2], [0, 0, 0, 1, 0, 0], atol=1e-15)


def test_poe_as_printed_reads_the_printed_screws_literally():
    s = models.load(MODELS / "seed_poe_as_printed.toml").screws()
    np.testing.assert_allclose(s[2], [1, 0, 0, 0, 0, 1], atol=0)
    np.testing.assert_allclose(s[3], [0, -1, 0, 0.5, 0, 1.1], atol=0)


MM_RAD = """
[model]
kind = "poe"
[units]
length = "mm"
angle = "rad"
mass = "kg"
[home]
xyz = [1600, 0, 500]
[[joint]]
screw = [0, 0, 1, 0, 0, 0]
limits = [-3.141592653589793, 3.141592653589793]
[[joint]]
screw = [0, -1, 0, 500, 0, 0]
[[joint]]
screw = [0, 0, 0, 1, 0, 0]
limits = [0, 1000]
[[joint]]
screw = [0, -1, 0, 500, 0, -1100]
[[mass]]
link = 4
mass = 0.05
at = [1600, 0, 500]
"""


def test_units_scale_lengths_but_not_slider_directions(random_q):
    robot = models.from_toml(MM_RAD)
    np.testing.assert_allclose(robot.fk(random_q), closed_form_pose(random_q), atol=1e-12)
    np.testing.assert_allclose(robot.limits[2], [0, 1], atol=1e-15)
    # 50 g at the tool: at home it is L1 + L3 = 1.6 m from the shoulder axis.
    assert robot.gravity_torques(np.zeros(4))[1] == pytest.approx(0.05 * 9.81 * 1.6, abs=1e-12)


@pytest.mark.parametrize(
    ("old", "new", "fault", "line"),
    [
        (
            "screw = [0, 0, 0, 1, 0, 0]",
            'type = "revolute"\nscrew = [0, 0, 0, 1, 0, 0]',
            "is prismatic",
            16,
        ),
        ("[home]\nxyz = [1600, 0, 500]\n", "", "needs its home pose", 1),
        ('mass = "kg"', 'mass = "lb"', "unknown mass unit 'lb'", 7),
        ('kind = "poe"', 'kind = "urdf"', "unknown model kind 'urdf'", 3),
        ("limits = [0, 1000]", "limits = [1000, 0]", "lower exceeds upper", 17),
        ("at = [1600, 0, 500]", "at = [1600, 0]", "not a list of 3 numbers", 23),
        ("[0, 0, 1, 0, 0, 0]", "[0, 0, 2, 0, 0, 0]", "‖ω‖ = 2, not 1", 11),
        ("[0, 0, 0, 1, 0, 0]", "[0, 0, 0, 0, 0, 0]", r"‖v \(ω = 0\)‖ = 0, not 1", 16),
    ],
)
def test_toml_errors_name_line_and_table(old, new, fault, line):
    with pytest.raises(nutarm.ParseError, match=fault) as info:
        models.from_toml(MM_RAD.replace(old, new), "arm.toml")
    assert str(info.value).startswith(f"arm.toml: line {line}, ")
