"""The collision queries take the core's CollisionOptions (options= or its keywords,
defaults from the core once), the capability map its CapabilityOptions' keywords, and
what crossed the boundary as bare tuples are classes with named fields: the disabled
self-collision pairs (DisabledPair), the file formats' documented keys (FileKey; the
readers' keys a dict by table), and the chain's bodies (Body, Inertia, PointMass),
named frames (LinkFrame) and beams (Beam, BeamEnd)."""

from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm import CollisionOptions, _core

SCENES = Path(__file__).resolve().parents[1] / "scenes"


@pytest.fixture(scope="module")
def postures(arm):
    """Seeded random postures inside the limits, some folding the arm onto itself."""
    return np.random.default_rng(3).uniform(*arm.limits.T, size=(400, arm.dof))


@pytest.fixture(scope="module")
def flange():
    return nutarm.Scene.load(SCENES / "flange.toml")


def queries(arm, scene, q):
    return {
        "collides": lambda **kw: arm.collides(q, scene, **kw),
        "distance": lambda **kw: arm.distance(q, scene, **kw),
        "contacts": lambda **kw: [
            (c["shape"], c["other"], c["distance"])
            for c in arm.contacts(list(q[0]), scene, 0.05, **kw)
        ],
    }


@pytest.mark.parametrize("name", ["collides", "distance", "contacts"])
def test_each_collision_default_is_what_the_query_uses(arm, postures, flange, name):
    """Giving each field its getter's value answers as giving nothing does."""
    d = CollisionOptions()
    call = queries(arm, flange, postures)[name]
    bare = call()
    for k in ("self_collision", "check_base"):
        np.testing.assert_array_equal(call(**{k: getattr(d, k)}), bare, err_msg=k)
    np.testing.assert_array_equal(call(options=d), bare)


def test_the_collision_options_change_the_answers(arm, postures, flange):
    """Sensitive: self-collision finds folded postures in an empty scene; the base's
    shapes against the flange change distances."""
    empty = nutarm.Scene()
    assert arm.collides(postures, empty).any()
    assert not arm.collides(postures, empty, options=CollisionOptions(self_collision=False)).any()
    d = arm.distance(postures, flange)
    assert not np.array_equal(
        arm.distance(postures, flange, options=CollisionOptions(check_base=True)), d
    )


@pytest.mark.parametrize("name", ["collides", "distance", "contacts"])
@pytest.mark.parametrize(
    "kw",
    [
        {"self_collision": False},
        {"check_base": True},
        {"self_collision": False, "check_base": True},
    ],
)
def test_querying_with_options_is_querying_with_the_same_keywords(arm, postures, flange, name, kw):
    call = queries(arm, flange, postures)[name]
    np.testing.assert_array_equal(call(options=CollisionOptions(**kw)), call(**kw))
    # Keywords given beside options= replace its fields.
    flipped = {k: not v for k, v in kw.items()}
    np.testing.assert_array_equal(call(options=CollisionOptions(**flipped), **kw), call(**kw))


@pytest.mark.parametrize("name", ["collides", "distance", "contacts"])
def test_an_unknown_keyword_or_options_object_is_a_type_error(arm, postures, flange, name):
    call = queries(arm, flange, postures)[name]
    with pytest.raises(
        TypeError, match=f"{name}\\(\\) got an unexpected keyword argument 'x'"
    ) as e:
        call(x=1)
    assert sorted(e.value.known) == ["check_base", "options", "self_collision"]
    with pytest.raises(TypeError, match="'options' must be a nutarm.CollisionOptions"):
        call(options=nutarm.TaskOptions())
    with pytest.raises(TypeError, match="keyword 'check_base' must be True or False"):
        call(check_base="yes")


def test_the_collision_options_are_keywords_not_positions(arm, flange):
    q = np.zeros(arm.dof)
    with pytest.raises(TypeError):
        arm.collides(q, flange, False)
    with pytest.raises(TypeError):
        arm.contacts(list(q), flange, 0.0, False)


def test_disabled_pairs_are_named_links_and_reasons(arm):
    pairs = arm.disabled_collision_pairs
    assert pairs and all(isinstance(p, _core.DisabledPair) for p in pairs)
    links = {s["link_name"] for s in arm.collision_shapes}
    assert all({p.link1, p.link2} <= links and p.link1 != p.link2 for p in pairs)
    assert {p.reason for p in pairs} <= {"adjacent", "never", "always", "by hand"}
    # Independently: links joined by a joint are adjacent (the chain's order).
    adjacent = {frozenset((p.link1, p.link2)) for p in pairs if p.reason == "adjacent"}
    assert frozenset(("boom", "slider")) in adjacent
    by_hand = arm.with_disabled_collisions([("boom", "forearm")]).disabled_collision_pairs
    assert [p for p in by_hand if p.reason == "by hand"] == [
        p for p in by_hand if {p.link1, p.link2} == {"boom", "forearm"}
    ]
    assert "link1=" in repr(pairs[0])
    with pytest.raises(AttributeError):
        pairs[0].reason = "never"


@pytest.mark.parametrize("name", ["model", "scene"])
def test_file_keys_have_named_fields_and_reader_keys_are_by_table(name):
    from nutarm.formats import rows

    keys = _core.file_keys(name)
    assert all(isinstance(k, _core.FileKey) for k in keys)
    assert rows(name) == [(k.table, k.key, k.kind, k.units, k.default, k.meaning) for k in keys]
    accepted = _core.reader_keys(name)
    assert isinstance(accepted, dict) and all(isinstance(v, list) for v in accepted.values())
    # Every documented key is one its reader accepts, in the table it is documented in.
    for k in keys:
        assert k.key in accepted[k.table], (k.table, k.key)
    with pytest.raises(AttributeError):
        keys[0].key = "other"


def test_an_unknown_format_is_named():
    with pytest.raises(nutarm.NutarmError, match="format"):
        _core.file_keys("sweep")
    with pytest.raises(nutarm.NutarmError, match="format"):
        _core.reader_keys("catalogue")


def test_the_capability_maps_keywords_are_the_cores_options(arm):
    """Its defaults (option_defaults, from CapabilityOptions) given by hand build the map
    that giving nothing builds; an unknown keyword names the known; no positions."""
    d = _core.option_defaults()["capability_map"]
    assert set(d) == {"resolution", "directions", "tolerance"}
    coarse = dict(resolution=0.1)
    a = arm.capability_map(**coarse)
    b = arm.capability_map(**coarse, directions=d["directions"], tolerance=d["tolerance"])
    np.testing.assert_array_equal(a.index, b.index)
    np.testing.assert_array_equal(a.capable, b.capable)
    assert (a.resolution, a.tolerance, len(a.directions)) == (0.1, d["tolerance"], d["directions"])
    # Sensitive: a tolerance makes more of the grid capable.
    assert arm.capability_map(**coarse, tolerance=0.2).index.sum() > a.index.sum()
    with pytest.raises(TypeError, match="capability_map\\(\\) got an unexpected keyword") as e:
        arm.capability_map(step=0.1)
    assert sorted(e.value.known) == ["directions", "resolution", "tolerance"]
    with pytest.raises(TypeError):
        arm.capability_map(0.1)
    with pytest.raises(TypeError, match="keyword 'directions' must be a whole number"):
        arm.capability_map(directions=-5)


def test_the_bodies_are_the_point_masses_with_their_inertia(arm):
    """inertias' Body objects carry what masses lists (link, kg, position), and each
    link's merged Inertia has the total mass and the mass-weighted centre."""
    bodies = arm.inertias
    assert all(isinstance(b, _core.Body) and isinstance(b.inertia, _core.Inertia) for b in bodies)
    assert [(b.link, b.inertia.mass, tuple(b.inertia.com)) for b in bodies] == [
        (m.link, m.mass, tuple(m.com)) for m in arm.masses
    ]
    for link, merged in enumerate(arm.link_inertias):
        on = [b.inertia for b in bodies if b.link == link]
        if not on:
            assert merged is None
            continue
        total = sum(i.mass for i in on)
        assert merged.mass == pytest.approx(total, rel=1e-15)
        centre = sum(i.mass * np.array(i.com) for i in on) / total
        np.testing.assert_allclose(merged.com, centre, rtol=0, atol=1e-15)
    with pytest.raises(AttributeError):
        bodies[0].link = 2


def test_a_link_frame_is_its_links_pose_times_its_offset(arm):
    """fk(q, link=name) is the link's frame (fk_frames, link 0 the base) composed with
    the frame's offset, at seeded postures."""
    q = np.random.default_rng(5).uniform(*arm.limits.T, size=(6, arm.dof))
    links = np.concatenate([np.broadcast_to(np.eye(4), (6, 1, 4, 4)), arm.fk_frames(q)], axis=1)
    frames = arm.link_frames
    assert frames and all(isinstance(f, _core.LinkFrame) for f in frames)
    for f in frames:
        want = links[:, f.link] @ np.asarray(f.offset)
        np.testing.assert_allclose(arm.fk(q, link=f.name), want, rtol=0, atol=1e-12)
    with pytest.raises(AttributeError):
        frames[0].name = "other"


def test_a_beam_has_named_ends(arm):
    tubes = arm.with_tubes(0.06, 0.05)
    beams = tubes.beams
    assert [b.name for b in beams] == ["column", "sleeve", "slider", "forearm"]
    assert all(isinstance(b.root, _core.BeamEnd) and len(b.tip.point) == 3 for b in beams)
    assert all(0 <= b.root.link <= b.tip.link <= arm.dof for b in beams)
    steel = dict(outer_diameter=0.05, youngs_modulus=210e9, shear_modulus=81e9)
    one = arm.with_beam("b", (1, [0.0, 0.0, 0.1]), (3, [0.2, 0.0, 0.0]), **steel).beams
    assert [(b.root.link, b.root.point, b.tip.link, b.tip.point) for b in one] == [
        (1, [0.0, 0.0, 0.1], 3, [0.2, 0.0, 0.0])
    ]
    with pytest.raises(AttributeError):
        beams[0].root = beams[0].tip


def test_the_reported_masses_and_bodies_rebuild_the_arm(arm):
    """masses (PointMass) and inertias (Body), given back to with_masses in the link
    frame they are reported in, rebuild an arm with the same gravity torques, bit for
    bit; as tuples they give the same arm."""
    q = [0.3, 0.4, 0.5, -0.6]
    masses = arm.masses
    assert all(isinstance(m, _core.PointMass) for m in masses)
    as_tuples = [(m.link, m.mass, tuple(m.com)) for m in masses]
    want = arm.gravity_torques(q)
    for given in (masses, arm.inertias, as_tuples):
        again = arm.with_masses(given, frame="link")
        np.testing.assert_array_equal(again.gravity_torques(q), want)
    with pytest.raises(AttributeError):
        masses[0].mass = 1.0
