"""The collision queries take the core's CollisionOptions (options= or its keywords,
defaults from the core once), the capability map its CapabilityOptions' keywords, and
what crossed the boundary as bare tuples are classes
with named fields: the disabled self-collision pairs (DisabledPair) and the file
formats' documented keys (FileKey), the readers' keys a dict by table."""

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
