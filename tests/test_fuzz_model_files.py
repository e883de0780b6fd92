"""A bounded mutation fuzzer for the TOML model-file reader (in the core, through
`models.from_toml`; fuzz/ has its cargo-fuzz target): random edits of the shipped model
files must give a robot or a NutarmError, never another exception, and a ParseError must
name the source and a line. Seeded (hypothesis derandomized), 400 mutants per run."""

import re
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
from toml_mutants import any_value, line_mutants, structured_mutants

import nutarm
from nutarm import models

MODELS = Path(__file__).resolve().parent.parent / "models"
SEEDS = sorted(MODELS.glob("*.toml")) + sorted((MODELS / "bad").glob("*.toml"))
TEXTS = [p.read_text() for p in SEEDS]
VALUES = [
    "nan",
    "inf",
    "-inf",
    "0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    '"x"',
    "[]",
    "[1, 2]",
    "[nan, 0, 0]",
    "{}",
    "true",
    '"m"',
    '"deg"',
    '"fixed"',
    '"standard"',
    "99999999999999999999",
]
KEYS = [
    "kind",
    "convention",
    "length",
    "angle",
    "mass",
    "screw",
    "limits",
    "xyz",
    "rpy",
    "type",
    "a",
    "alpha",
    "d",
    "theta",
    "link",
    "at",
    "name",
    "[[joint]]",
    "[[mass]]",
    "[home]",
    "[tool]",
    "[units]",
    "[model]",
    "tool_axis",
    "effort",
    "velocity",
    "acceleration",
    "inertia",
    "column",
    "socket_length",
    "[radii]",
]


@settings(max_examples=400)
@given(line_mutants(TEXTS, VALUES, KEYS))
def test_mutated_model_files_fail_cleanly(text):
    try:
        robot = models.from_toml(text, "mutant.toml")
    except nutarm.ParseError as e:
        assert re.match(r"mutant\.toml: line \d+, ", str(e)), str(e)
        return
    except nutarm.NutarmError:
        return
    assert isinstance(robot, nutarm.Robot)


# --- structured mutants: any value of the parsed file replaced by any other ---------------

SCALARS = st.one_of(
    st.integers(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(
        [
            "m",
            "cm",
            "deg",
            "rad",
            "kg",
            "g",
            "poe",
            "dh",
            "standard",
            "modified",
            "revolute",
            "prismatic",
            "fixed",
            "helical",
            "x",
        ]
    ),
    st.booleans(),
)
ANY = any_value(SCALARS, KEYS[:18])


@settings(max_examples=400)
@given(structured_mutants(TEXTS[:5], ANY))
def test_any_value_of_any_type_fails_cleanly(text):
    test_mutated_model_files_fail_cleanly.hypothesis.inner_test(text)
