"""The model file's keys beyond kinematics, read in the core: unknown keys named with
the nearest known one, bodies with rotational inertia (checked against the URDF reader's
<inertial>), effort/velocity/acceleration limits in the file's units (against
nut_arm(efforts=...)), the nut arm's collision radii (against nut_arm(radii=...)), the
tool axis as a model property, and the size and encoding rules of the file."""

import pickle

import numpy as np
import pytest

import nutarm
from nutarm import models

DEG = np.pi / 180

ARM = """
[model]
kind = "poe"
[units]
length = "cm"
angle = "deg"
mass = "g"
[home]
xyz = [160, 0, 50]
[[joint]]
name = "base_yaw"
screw = [0, 0, 1, 0, 0, 0]
limits = [-180, 180]
[[joint]]
name = "shoulder_pitch"
screw = [0, -1, 0, 50, 0, 0]
limits = [-89, 90]
[[joint]]
name = "boom_extension"
screw = [0, 0, 0, 1, 0, 0]
limits = [0, 100]
[[joint]]
name = "elbow_pitch"
screw = [0, -1, 0, 50, 0, -110]
limits = [-179, 179]
[[mass]]
link = 4
mass = 50
at = [160, 0, 50]
"""

DH = """
[model]
kind = "dh"
convention = "standard"
[units]
length = "m"
angle = "deg"
mass = "kg"
[[joint]]
type = "revolute"
a = 0.5
alpha = 0
d = 0
theta = 0
[[joint]]
type = "fixed"
a = 0.1
alpha = 0
d = 0
theta = 0
"""


def parse_error(text: str) -> nutarm.ParseError:
    with pytest.raises(nutarm.ParseError) as info:
        models.from_toml(text, "arm.toml")
    return info.value


def line_of(text: str, fragment: str) -> int:
    return next(i + 1 for i, line in enumerate(text.splitlines()) if fragment in line)


def key_line(text: str, key: str) -> int:
    """The line of `key = ...` or of the header `[key]`."""
    return next(
        i + 1
        for i, line in enumerate(text.splitlines())
        if line.startswith((f"{key} ", f"{key}=")) or line == f"[{key}]"
    )


@pytest.mark.parametrize(
    ("text", "typo", "suggestion"),
    [
        (ARM.replace("limits = [0, 100]", "limit = [0, 100]"), "limit", "limits"),
        (ARM.replace("mass = 50\n", "mas = 50\n"), "mas", "mass"),
        (DH.replace("convention =", "convension ="), "convension", "convention"),
        (ARM.replace("[home]", "[hom]"), "hom", "home"),
        (ARM.replace('angle = "deg"', 'angel = "deg"'), "angel", "angle"),
    ],
)
def test_a_typo_in_a_key_is_an_error_suggesting_the_nearest_key(text, typo, suggestion):
    e = parse_error(text)
    assert f"unknown key '{typo}' (did you mean '{suggestion}'?)" in str(e), str(e)
    assert e.key == typo and e.line == key_line(text, typo), str(e)


def test_a_dh_rows_offset_is_not_a_key_and_the_known_ones_are_listed():
    text = DH.replace("theta = 0\n", "theta = 0\noffset = 90\n", 1)
    e = parse_error(text)
    assert e.line == line_of(text, "offset") and e.element == "offset in [[joint]] 0"
    assert "unknown key 'offset'; the known keys here are name, type, a, alpha" in str(e)


@pytest.mark.parametrize(
    ("old", "new", "key", "fault"),
    [
        ("theta = 0\n[[joint]]", "theta = 0\nlimits = [0, 1]\n[[joint]]", None, None),
        (
            'type = "fixed"\na = 0.1',
            'type = "fixed"\nlimits = [0, 1]\na = 0.1',
            "limits",
            "unknown",
        ),
        ('kind = "dh"', 'kind = "dh"\ntool_axis = [0, 0, 0]', "tool_axis", "zero length"),
        ('kind = "dh"', 'kind = "dh"\ntool_axis = [0, 1]', "tool_axis", "not a list of 3"),
        ("theta = 0\n[[joint]]", "theta = 0\neffort = 0\n[[joint]]", "effort", "positive"),
        ("theta = 0\n[[joint]]", "theta = 0\nvelocity = nan\n[[joint]]", "velocity", "NaN"),
    ],
)
def test_new_keys_are_checked_where_they_are_written(old, new, key, fault):
    text = DH.replace(old, new, 1)
    if key is None:  # limits on a moving DH row are fine
        assert models.from_toml(text).limits[0, 1] == pytest.approx(DEG)
        return
    e = parse_error(text)
    assert e.key == key and fault in str(e), str(e)
    assert e.line == key_line(text, key)


def test_motion_limits_are_read_in_the_files_units():
    text = ARM
    for name, extra in [
        ("base_yaw", "effort = 20\nvelocity = 90\nacceleration = 180"),
        ("boom_extension", "effort = 50\nvelocity = 50\nacceleration = inf"),
        ("elbow_pitch", "velocity = 360"),
    ]:
        text = text.replace(f'name = "{name}"', f'name = "{name}"\n{extra}')
    robot = models.from_toml(text)
    ref = nutarm.nut_arm(
        efforts=[20, None, 50, None],
        velocities=[np.pi / 2, None, 0.5, 2 * np.pi],
        accelerations=[np.pi, None, None, None],
    )
    np.testing.assert_allclose(robot.effort_limits, ref.effort_limits, rtol=1e-15)
    np.testing.assert_allclose(robot.velocity_limits, ref.velocity_limits, rtol=1e-15)
    np.testing.assert_allclose(robot.acceleration_limits, ref.acceleration_limits, rtol=1e-15)


def test_open_limits_take_inf():
    robot = models.from_toml(ARM.replace("limits = [0, 100]", "limits = [0, inf]"))
    assert robot.limits[2, 0] == 0 and robot.limits[2, 1] == np.inf
    assert "NaN" in str(parse_error(ARM.replace("limits = [0, 100]", "limits = [nan, 1]")))


def yaw_roll_urdf(rpy_deg) -> str:
    """Yaw about z, then roll about x, both at the origin; a body on the second link."""
    roll, pitch, yaw = np.array(rpy_deg) * DEG
    return f"""<robot name="r">
  <link name="base"/><link name="l1"/>
  <link name="l2">
    <inertial>
      <origin xyz="0.6 0.1 -0.05" rpy="{roll} {pitch} {yaw}"/>
      <mass value="2"/>
      <inertia ixx="3e-4" ixy="2e-5" ixz="-1e-5" iyy="5e-4" iyz="4e-5" izz="6e-4"/>
    </inertial>
  </link>
  <joint name="j0" type="continuous">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="j1" type="continuous">
    <parent link="l1"/><child link="l2"/><axis xyz="1 0 0"/>
  </joint>
</robot>"""


def test_from_poe_takes_rotational_inertia_in_base_axes_at_home():
    ref = nutarm.Robot.from_urdf(yaw_roll_urdf([0, 0, 0]))
    inertia = [[3e-4, 2e-5, -1e-5], [2e-5, 5e-4, 4e-5], [-1e-5, 4e-5, 6e-4]]
    home = np.eye(4)
    home[0, 3] = 1.0
    robot = nutarm.Robot.from_poe(
        [[0, 0, 1, 0, 0, 0], [1, 0, 0, 0, 0, 0]],
        home,
        masses=[(2, 2.0, (0.6, 0.1, -0.05), inertia)],
    )
    q = np.random.default_rng(4).uniform(-np.pi, np.pi, size=(20, 2))
    np.testing.assert_allclose(robot.mass_matrix(q), ref.mass_matrix(q), rtol=1e-12, atol=1e-16)
    moved = robot.with_masses([(2, 2.0, (0.6, 0.1, -0.05), inertia)], frame="link")
    assert moved == robot


def test_rotational_inertia_matches_the_urdf_readers_inertial():
    """A body with its inertia's axes turned by rpy, in a file in g and cm, and the same
    body as URDF <inertial> (kg, m) on the same yaw-then-roll arm, whose link frames are
    the base's at home: the mass matrices agree at random q."""
    rpy = [30, -20, 50]
    text = ARM.split("[[joint]]")[0].replace("[160, 0, 50]", "[100, 0, 0]")
    text += "[[joint]]\nscrew = [0, 0, 1, 0, 0, 0]\n[[joint]]\nscrew = [1, 0, 0, 0, 0, 0]\n"
    text += (
        "[[mass]]\nlink = 2\nmass = 2000\nat = [60, 10, -5]\n"
        f"inertia = [3000, 200, -100, 5000, 400, 6000]\nrpy = {rpy}\n"
    )
    robot = models.from_toml(text)
    ref = nutarm.Robot.from_urdf(yaw_roll_urdf(rpy))
    q = np.random.default_rng(3).uniform(-np.pi, np.pi, size=(20, 2))
    np.testing.assert_allclose(robot.mass_matrix(q), ref.mass_matrix(q), rtol=1e-12, atol=1e-16)
    np.testing.assert_allclose(robot.gravity_torques(q), ref.gravity_torques(q), atol=1e-14)
    i = np.array(robot.inertias[0].inertia.rotational)
    np.testing.assert_allclose(i, i.T, atol=0)
    assert np.trace(i) == pytest.approx(1.4e-3, rel=1e-12)


def test_an_inertia_breaking_the_triangle_inequality_names_its_table():
    text = ARM + "[[mass]]\nlink = 1\nmass = 10\nat = [0, 0, 50]\ninertia = [9, 0, 0, 1, 0, 1]\n"
    e = parse_error(text)
    last = max(i for i, line in enumerate(text.splitlines()) if line == "[[mass]]")
    assert e.element == "[[mass]] 1" and e.line == last + 1


def test_radii_give_the_nut_arms_collision_geometry_in_the_files_units():
    text = ARM + "[radii]\ncolumn = 10\nsocket = 1.5\n"
    robot = models.from_toml(text)
    ref = nutarm.nut_arm(radii={"column": 0.1, "socket": 0.015})
    assert len(robot.collision_shapes) == len(ref.collision_shapes) == 5
    for a, b in zip(robot.collision_shapes, ref.collision_shapes, strict=True):
        assert a["name"] == b["name"] and a["link"] == b["link"]
        assert a["radius"] == pytest.approx(b["radius"], rel=1e-15)
        np.testing.assert_allclose(a["pose"], b["pose"], atol=1e-12)
    assert models.from_toml(ARM).collision_shapes == []


def test_radii_on_another_chain_or_out_of_order_are_errors():
    e = parse_error(DH + "[radii]\ncolumn = 0.1\n")
    assert e.element == "[radii]" and "not of its shape" in str(e)
    e = parse_error(ARM + "[radii]\nslider = 6\n")
    assert e.element == "[radii]" and "runs inside the sleeve" in str(e)


def test_the_tool_axis_is_a_model_property():
    arm = models.from_toml(ARM)
    np.testing.assert_array_equal(arm.tool_axis, [1, 0, 0])  # the nut arm's family
    np.testing.assert_array_equal(models.from_toml(DH).tool_axis, [0, 0, 1])
    tilted = models.from_toml(ARM.replace('kind = "poe"', 'kind = "poe"\ntool_axis = [0, 3, 4]'))
    np.testing.assert_allclose(tilted.tool_axis, [0, 0.6, 0.8], rtol=1e-15)
    assert tilted != arm
    for derived in [
        pickle.loads(pickle.dumps(tilted)),
        tilted.with_tool(np.eye(4)),
        tilted.with_masses([]),
    ]:
        np.testing.assert_array_equal(derived.tool_axis, tilted.tool_axis)
    assert pickle.loads(pickle.dumps(tilted)) == tilted
    urdf = nutarm.nut_arm().to_urdf()
    np.testing.assert_array_equal(nutarm.Robot.from_urdf(urdf).tool_axis, [1, 0, 0])
    np.testing.assert_array_equal(
        nutarm.Robot.from_urdf(urdf, tool_axis=[0, 0, 2]).tool_axis, [0, 0, 1]
    )
    with pytest.raises(nutarm.ModelError, match="zero length"):
        arm.with_tool_axis([0, 0, 0])


def test_task_checks_and_axis_ik_default_to_the_robots_tool_axis():
    scene = nutarm.Scene()
    scene.add_plane("floor", [0, 0, 0], [0, 0, 1])
    scene.add_nut("n", [1.2, 0.0, 0.4], [0, 0, 1])
    arm = nutarm.nut_arm()
    sideways = arm.with_tool_axis([0, 1, 0])  # across the arm's plane: always horizontal
    given = arm.check_task(scene, "n", tool_axis=[0, 1, 0])
    default = sideways.check_task(scene, "n")
    assert default.misalignment == pytest.approx(given.misalignment, abs=1e-12)
    assert arm.check_task(scene, "n").misalignment == pytest.approx(0, abs=1e-9)
    assert default.misalignment == pytest.approx(np.pi / 2, abs=1e-9)
    t = arm.fk([0.3, 0.2, 0.4, -0.5])
    point, across = t[:3, 3], t[:3, 1]  # the tool's y axis there
    a = sideways.ik(point, task="axis", axis=across, seed=1)
    b = arm.ik(point, task="axis", axis=across, tool_axis=[0, 1, 0], seed=1)
    assert a.converged and not arm.ik(point, task="axis", axis=across, seed=1).converged
    np.testing.assert_array_equal(a.q, b.q)


def test_the_file_bound_and_encoding_are_the_cores(tmp_path):
    path = tmp_path / "big.toml"
    path.write_text(ARM + "#" * (10 * 1024 * 1024) + "\n")
    with pytest.raises(nutarm.ParseError, match="over the bound") as info:
        models.load(path)
    assert str(info.value).startswith(f"{path}: line 1, the document")
    latin = tmp_path / "latin1.toml"
    latin.write_bytes(ARM.replace('name = "base_yaw"', 'name = "caf\xe9"').encode("latin-1"))
    with pytest.raises(nutarm.ParseError, match="not UTF-8") as info:
        models.load(latin)
    assert info.value.line == line_of(ARM, "base_yaw")
    bom = tmp_path / "bom.toml"
    bom.write_bytes(b"\xef\xbb\xbf" + ARM.encode())
    assert models.load(bom) == models.from_toml(ARM)
