"""Methods that take their options as keywords build the core's option structs in one
place (`crates/nutarm-py/src/options`): an unknown keyword is a TypeError naming the
ones the method takes, and the defaults are the core's."""

import numpy as np
import pytest

import nutarm

UNEXPECTED = "\\(\\) got an unexpected keyword argument"


def calls(arm):
    q = np.zeros(arm.dof)
    pose = arm.fk(q)
    return {
        "ik": (lambda **kw: arm.ik(pose, **kw), "restarts"),
        "ik_batch": (lambda **kw: arm.ik_batch(pose[None], **kw), "restarts"),
        "ik_gradient": (lambda **kw: arm.ik_gradient(pose[:3, 3], **kw), "rate"),
        "inverse_dynamics": (lambda **kw: arm.inverse_dynamics(q, q, q, **kw), "wrench"),
        "joint_wrenches": (lambda **kw: arm.joint_wrenches(q, q, q, **kw), "wrench_frame"),
        "bearing_loads": (lambda **kw: arm.bearing_loads(q, q, q, **kw), "limits"),
    }


@pytest.mark.parametrize(
    "method",
    ["ik", "ik_batch", "ik_gradient", "inverse_dynamics", "joint_wrenches", "bearing_loads"],
)
def test_an_unknown_keyword_is_a_type_error_naming_the_known(arm, method):
    call, known = calls(arm)[method]
    with pytest.raises(TypeError, match=f"{method}{UNEXPECTED} 'tolerance'") as e:
        call(tolerance=1e-3)
    assert e.value.name == "tolerance" and known in e.value.known


def test_ik_batch_does_not_take_all_solutions(arm):
    with pytest.raises(TypeError, match=f"ik_batch{UNEXPECTED} 'all_solutions'"):
        arm.ik_batch(arm.fk(np.zeros(arm.dof))[None], all_solutions=True)


def test_a_negative_count_is_named(arm):
    with pytest.raises(nutarm.NutarmError, match="restarts"):
        arm.ik(arm.fk(np.zeros(arm.dof)), restarts=-1)


def test_defaults_given_explicitly_change_nothing(arm):
    """Every default `option_defaults` reports, given by hand, gives the same result."""
    defaults = nutarm._core.option_defaults()
    q = np.array([0.1, 0.2, 0.3, -0.4])
    for method in ("inverse_dynamics", "joint_wrenches", "bearing_loads"):
        f = getattr(arm, method)
        np.testing.assert_array_equal(f(q, q, q, **defaults[method]), f(q, q, q))
    pose = arm.fk(q)
    a, b = arm.ik(pose, **defaults["ik"]), arm.ik(pose)
    np.testing.assert_array_equal(a.q, b.q)
    a, b = arm.ik_gradient(pose[:3, 3], **defaults["ik_gradient"]), arm.ik_gradient(pose[:3, 3])
    np.testing.assert_array_equal(a.q, b.q)


def test_the_builders_name_an_unknown_keyword(arm):
    steel = {"youngs_modulus": 210e9, "shear_modulus": 81e9}
    cases = [
        ("nut_arm", lambda **kw: nutarm.nut_arm(**kw), "travel"),
        (
            "from_dh",
            lambda **kw: nutarm.Robot.from_dh(
                [[0.5, 0.0, 0.0, 0.0]], convention="standard", joint_types="R", **kw
            ),
            "degrees",
        ),
        (
            "with_beam",
            lambda **kw: arm.with_beam(
                "b", (0, [0.0] * 3), (1, [0.0] * 3), outer_diameter=0.05, **steel, **kw
            ),
            "inner_diameter",
        ),
        ("with_tubes", lambda **kw: arm.with_tubes(0.05, **kw), "shear_modulus"),
    ]
    for method, call, known in cases:
        with pytest.raises(TypeError, match=f"{method}{UNEXPECTED} 'tolerance'") as e:
            call(tolerance=1e-3)
        assert known in e.value.known, method


def test_a_beam_without_its_section_is_a_type_error_naming_it(arm):
    with pytest.raises(TypeError, match="with_beam\\(\\) keyword 'outer_diameter' must be given"):
        arm.with_beam("b", (0, [0.0] * 3), (1, [0.0] * 3), youngs_modulus=1.0, shear_modulus=1.0)


def test_a_nut_takes_its_fields_by_position_or_by_keyword_once():
    by_position, by_keyword = nutarm.Scene(), nutarm.Scene()
    by_position.add_nut("n", [1.0, 0, 0.5], [1.0, 0, 0], 12.0, 30.0, 0.1, 0.04, 0.01, breakaway=2.0)
    by_keyword.add_nut(
        "n",
        [1.0, 0, 0.5],
        [1.0, 0, 0],
        torque=12.0,
        push=30.0,
        tolerance=0.1,
        standoff=0.04,
        seat=0.01,
        breakaway=2.0,
    )
    a, b = by_position.nut("n"), by_keyword.nut("n")
    for field in ("torque", "push", "tolerance", "standoff", "seat", "breakaway"):
        assert getattr(a, field) == getattr(b, field), field
    with pytest.raises(TypeError, match="argument 'torque'"):
        nutarm.Scene().add_nut("n", [1.0, 0, 0.5], [1.0, 0, 0], 12.0, torque=3.0)
    with pytest.raises(TypeError, match="positional arguments"):
        nutarm.Scene().add_nut("n", [1.0, 0, 0.5], [1.0, 0, 0], *([0.0] * 6))
    with pytest.raises(TypeError, match=f"add_nut{UNEXPECTED} 'torq'"):
        nutarm.Scene().add_nut("n", [1.0, 0, 0.5], [1.0, 0, 0], torq=3.0)


def test_placement_and_advice_name_an_unknown_keyword(arm):
    scene = nutarm.Scene()
    scene.add_nut("n", [1.2, 0.0, 0.6], [1.0, 0.0, 0.0])
    with pytest.raises(TypeError, match=f"advise{UNEXPECTED} 'radius'") as e:
        arm.advise(scene, "n", radius=1.0)
    assert "base_radius" in e.value.known
    with pytest.raises(TypeError, match=f"_place{UNEXPECTED} 'step'") as e:
        arm._place(scene, ["n"], step=0.1)
    assert "resolution" in e.value.known
