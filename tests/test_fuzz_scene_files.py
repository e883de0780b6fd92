"""A bounded mutation fuzzer for the TOML scene reader (in the core, through
`Scene.from_toml`): random line edits and structured value swaps of the shipped scenes
and the bad fixtures must give a scene or a NutarmError, never another exception, a
panic or a hang; a ParseError names a line. Seeded (hypothesis derandomized)."""

from __future__ import annotations

import re
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
from toml_mutants import any_value, line_mutants, structured_mutants

import nutarm

SCENES = Path(__file__).resolve().parent.parent / "scenes"
SEEDS = [SCENES / f"{n}.toml" for n in ("flange", "under_shelf", "bench20")] + sorted(
    (SCENES / "bad").glob("*.toml")
)
TEXTS = [p.read_text() for p in SEEDS]
VALUES = [
    "nan",
    "inf",
    "-inf",
    "0",
    "-1",
    "1e308",
    "1e-320",
    '"x"',
    "[]",
    "[1, 2]",
    "[nan, 0, 0]",
    "[0, 0, 0]",
    "{}",
    "true",
    '"mm"',
    '"rad"',
    '"mesh"',
    '"plane"',
    "99999999999999999999",
    "0x1F",
    "1_000",
    "+1.5e3",
]
KEYS = [
    "name",
    "type",
    "size",
    "radius",
    "length",
    "position",
    "rpy",
    "point",
    "normal",
    "a",
    "b",
    "file",
    "scale",
    "axis",
    "torque",
    "push",
    "tolerance",
    "standoff",
    "seat",
    "units",
    "[[obstacle]]",
    "[[nut]]",
    "[units]",
]


def reads_cleanly(text: str) -> None:
    try:
        scene = nutarm.Scene.from_toml(text)
    except nutarm.ParseError as e:
        assert re.match(r"<string>: line \d+, ", str(e)), str(e)
        assert e.line >= 1
        return
    except nutarm.NutarmError:
        return
    assert isinstance(scene, nutarm.Scene)


@settings(max_examples=400)
@given(line_mutants(TEXTS, VALUES, KEYS))
def test_mutated_scene_files_fail_cleanly(text):
    reads_cleanly(text)


SCALARS = st.one_of(
    st.integers(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["m", "cm", "deg", "rad", "box", "sphere", "plane", "mesh", "x.stl", ""]),
    st.booleans(),
)
ANY = any_value(SCALARS, KEYS[:19])


@settings(max_examples=400)
@given(structured_mutants(TEXTS[:3], ANY))
def test_any_value_of_any_type_fails_cleanly(text):
    reads_cleanly(text)
