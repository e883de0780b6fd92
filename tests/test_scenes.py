"""Scenes from Python and from files: the shipped scenes load, every bad fixture in
scenes/bad/ raises ParseError naming its file, line and key (each fixture's first line
says which), the API's checks, pickling, and the nut arm's geometry options."""

from __future__ import annotations

import pickle
import re
from pathlib import Path

import numpy as np
import pytest

import nutarm

SCENES = Path(__file__).resolve().parent.parent / "scenes"
BAD = sorted((SCENES / "bad").glob("*.toml"))
EXPECT = re.compile(r"# expect: line (\d+), key (\S+)?")


def expectation(path: Path) -> tuple[int, str]:
    m = EXPECT.match(path.read_text().splitlines()[0])
    assert m, f"{path.name}: the first line must say '# expect: line N, key K'"
    key = m.group(2) or ""
    return int(m.group(1)), "" if key.startswith("(") else key


@pytest.mark.parametrize("path", BAD, ids=lambda p: p.name)
def test_bad_scene_names_file_line_and_key(path):
    line, key = expectation(path)
    with pytest.raises(nutarm.ParseError) as err:
        nutarm.Scene.load(path)
    e = err.value
    assert e.source == str(path)
    assert (e.line, e.key) == (line, key), str(e)
    assert str(e).startswith(f"{path}: line {line}, ")


def test_bad_fixtures_cover_the_issue_list():
    names = {p.stem for p in BAD}
    for needed in [
        "unknown_key",
        "duplicate_name",
        "negative_radius",
        "zero_size",
        "nan_position",
        "zero_normal",
        "missing_mesh",
        "empty_mesh",
        "rpy_length",
    ]:
        assert needed in names


def test_unknown_key_suggests_the_nearest():
    with pytest.raises(nutarm.ParseError, match="did you mean 'radius'"):
        nutarm.Scene.load(SCENES / "bad" / "unknown_key.toml")


def test_missing_mesh_names_the_file():
    with pytest.raises(nutarm.ParseError, match="no_such_part.stl"):
        nutarm.Scene.load(SCENES / "bad" / "missing_mesh.toml")


@pytest.mark.parametrize("name", ["flange", "under_shelf", "engine_bay", "bench20", "bench500"])
def test_shipped_scenes_load(name):
    scene = nutarm.Scene.load(SCENES / f"{name}.toml")
    assert len(scene) >= 6
    if name == "engine_bay":
        assert len(scene) >= 50
        assert {o["type"] for o in scene.obstacles} >= {"mesh", "box", "plane"}
    if name == "flange":
        assert len(scene.nuts) == 8


def test_the_issue_example_reads_in_degrees_and_metres():
    text = """
units = { length = "m", angle = "deg" }
[[obstacle]]
name = "floor"
type = "plane"
point = [0, 0, 0]
normal = [0, 0, 2]
[[obstacle]]
name = "pipe"
type = "cylinder"
radius = 0.1
length = 2.0
position = [1.4, 0, 0.5]
rpy = [90, 0, 0]
[[nut]]
name = "n1"
position = [1.2, 0.3, 0.62]
axis = [0, 0, 3]
tolerance = 10
"""
    s = nutarm.Scene.from_toml(text)
    floor, pipe = s.obstacles
    assert floor["normal"] == [0, 0, 1]
    # Roll 90°: the cylinder's axis (its z) lies along −y.
    np.testing.assert_allclose(np.array(pipe["pose"])[:3, 2], [0, -1, 0], atol=1e-15)
    (n,) = s.nuts
    assert n.axis == [0, 0, 1] and n.standoff == 0.05 and n.seat == 0
    assert n.tolerance == pytest.approx(np.radians(10))


def test_millimetres_scale_lengths_only():
    s = nutarm.Scene.from_toml(
        'units = { length = "mm" }\n[[obstacle]]\nname = "b"\ntype = "sphere"\nradius = 50\n'
        "position = [1000, 0, 0]\n"
    )
    (b,) = s.obstacles
    assert b["radius"] == pytest.approx(0.05) and b["pose"][0][3] == pytest.approx(1.0)


def test_api_checks():
    s = nutarm.Scene()
    s.add_sphere("a", 0.1, [1, 0, 0])
    with pytest.raises(nutarm.ModelError, match="named 'a'"):
        s.add_box("a", [1, 1, 1])
    with pytest.raises(nutarm.ModelError, match="radius"):
        s.add_sphere("b", -1.0)
    with pytest.raises(nutarm.ModelError, match="normal"):
        s.add_plane("p", [0, 0, 0], [0, 0, 0])
    with pytest.raises(nutarm.ModelError, match="radius"):
        s.add_cylinder("c", float("nan"), 1.0)
    with pytest.raises(nutarm.ModelError, match="axis"):
        s.add_nut("n", [1, 0, 0], [0, 0, 0])
    with pytest.raises(FileNotFoundError):
        s.add_mesh("m", SCENES / "meshes" / "nope.stl")
    assert len(s) == 1


def test_pickle_round_trip_gives_the_same_distances(arm):
    s = nutarm.Scene.load(SCENES / "engine_bay.toml")
    back = pickle.loads(pickle.dumps(s))
    assert back.obstacles == s.obstacles
    assert [n.name for n in back.nuts] == [n.name for n in s.nuts]
    q = np.random.default_rng(1).uniform(*arm.limits.T, size=(50, 4))
    np.testing.assert_array_equal(arm.distance(q, back), arm.distance(q, s))


def test_meshes_read_from_stl_and_obj(arm):
    s = nutarm.Scene()
    s.add_mesh("bracket", SCENES / "meshes" / "bracket.obj", [1.2, 0, 0.4])
    s.add_mesh("cover", SCENES / "meshes" / "cover.stl", [1.2, 0.5, 0.4], scale=0.001)
    bracket, cover = s.obstacles
    assert len(bracket["triangles"]) == 24 and len(cover["triangles"]) == 8
    assert max(v[2] for v in cover["vertices"]) == pytest.approx(0.09)


def test_radii_are_changeable_and_checked():
    thick = nutarm.nut_arm(radii={"forearm": 0.05, "socket": 0.03})
    shapes = {s["name"]: s for s in thick.collision_shapes}
    assert shapes["forearm"]["radius"] == 0.05 and shapes["socket"]["radius"] == 0.03
    assert shapes["sleeve"]["radius"] == 0.05  # the default
    with pytest.raises(nutarm.ModelError, match="slider"):
        nutarm.nut_arm(radii={"slider": 0.06})
    with pytest.raises(nutarm.NutarmError, match="column, sleeve"):
        nutarm.nut_arm(radii={"elbow": 0.1})


def test_socket_ends_exactly_at_the_tool_point(arm):
    """The socket is a flat cylinder whose far face is centred on the tool point."""
    q = np.array([0.4, 0.3, 0.2, -0.7])
    socket = next(s for s in arm.collision_shapes if s["name"] == "socket")
    assert socket["type"] == "cylinder"
    frame = arm.fk_frames(q)[socket["link"] - 1] @ np.array(socket["pose"])
    face = frame[:3, 3] + frame[:3, 2] * socket["length"] / 2
    np.testing.assert_allclose(face, arm.fk(q)[:3, 3], atol=1e-12)


def test_batches_keep_the_leading_shape(arm):
    s = nutarm.Scene.load(SCENES / "under_shelf.toml")
    q = np.random.default_rng(2).uniform(*arm.limits.T, size=(3, 5, 4))
    d = arm.distance(q, s)
    c = arm.collides(q, s)
    assert d.shape == (3, 5) and c.shape == (3, 5) and c.dtype == bool
    np.testing.assert_array_equal(c, d <= 0)
    assert isinstance(arm.collides(q[0, 0], s), bool)
    assert arm.distance(q[0, 0], s) == d[0, 0]
    with pytest.raises(nutarm.ShapeError):
        arm.distance(np.zeros((2, 3)), s)
    with pytest.raises(nutarm.NonFiniteError, match=r"q\[1, 2, 3\]"):
        q[1, 2, 3] = np.nan
        arm.distance(q, s)


def test_robots_without_geometry_say_so():
    robot = nutarm.Robot.from_urdf(nutarm.nut_arm().to_urdf())
    with pytest.raises(nutarm.NutarmError, match="no collision geometry"):
        robot.collides([0, 0, 0, 0], nutarm.Scene())


def test_check_base_adds_the_column(arm):
    s = nutarm.Scene()
    s.add_box("crate", [0.2, 0.2, 0.2], [0.15, 0, 0.2])
    q = [np.pi, 0, 0, 0]  # boom pointing away from the crate
    assert not arm.collides(q, s)
    assert arm.collides(q, s, check_base=True)


def test_contacts_name_both_sides(arm):
    s = nutarm.Scene()
    s.add_sphere("ball", 0.05, [1.6, 0, 0.5])
    (c,) = arm.contacts([0, 0, 0, 0], s, margin=0.0, self_collision=False)
    assert c["shape"] == "socket" and c["link"] == "forearm" and c["other"] == "ball"
    assert c["other_link"] is None and c["distance"] == pytest.approx(-0.05)
    disabled = arm.with_disabled_collisions([("boom", "forearm")]).disabled_collision_pairs
    assert ("boom", "forearm", "by hand") in [(p.link1, p.link2, p.reason) for p in disabled]


def test_pickle_keeps_the_base_pose_and_a_nuts_breakaway():
    s = nutarm.Scene.from_toml(
        "[base]\nposition = [0.4, -0.2, 0.1]\nrpy = [0, 0, 30]\n"
        '[[nut]]\nname = "seized"\nposition = [1.5, 0, 0.6]\naxis = [-1, 0, 0]\n'
        "torque = -40\nbreakaway = 1.8\n"
    )
    back = pickle.loads(pickle.dumps(s))
    np.testing.assert_array_equal(back.base, s.base)
    assert s.base[0, 3] == 0.4 and abs(s.base[1, 0] - 0.5) < 1e-15  # sin 30°
    (n,) = back.nuts
    assert (n.torque, n.breakaway) == (-40.0, 1.8)
    assert nutarm.Scene.from_toml("").base is None
    assert pickle.loads(pickle.dumps(nutarm.Scene())).base is None
