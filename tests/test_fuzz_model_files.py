"""A bounded mutation fuzzer for the TOML model-file reader (which is Python, so
cargo-fuzz cannot reach it): random edits of the shipped model files must give a robot
or a NutarmError, never another exception, and a ParseError must name the source and a
line. Seeded (hypothesis derandomized), 400 mutants per run."""

import re
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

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
]


@st.composite
def mutants(draw):
    lines = TEXTS[draw(st.integers(0, len(TEXTS) - 1))].splitlines()
    for _ in range(draw(st.integers(1, 4))):
        if not lines:
            break
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["delete", "duplicate", "value", "key", "truncate", "bytes"]))
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "value" and "=" in lines[i]:
            key = lines[i].split("=", 1)[0]
            lines[i] = f"{key}= {draw(st.sampled_from(VALUES))}"
        elif op == "key":
            lines.insert(
                i,
                f"{draw(st.sampled_from(KEYS))} = {draw(st.sampled_from(VALUES))}"
                if draw(st.booleans())
                else draw(st.sampled_from(KEYS)),
            )
        elif op == "truncate":
            lines[i] = lines[i][: draw(st.integers(0, max(len(lines[i]) - 1, 0)))]
            del lines[i + 1 :]
        else:
            lines[i] += draw(st.text(max_size=8))
    return "\n".join(lines)


@settings(max_examples=400)
@given(mutants())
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
ANY = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=7), st.dictionaries(st.sampled_from(KEYS[:18]), inner, max_size=3)
    ),
    max_leaves=8,
)


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return (
            "nan"
            if v != v
            else ("inf" if v == float("inf") else "-inf" if v == -float("inf") else repr(v))
        )
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return "{" + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + "}"


def to_toml(doc: dict) -> str:
    """Every table inline, so any mix of types stays valid TOML."""
    return "\n".join(f"{k} = {toml_value(v)}" for k, v in doc.items()) + "\n"


@st.composite
def structured_mutants(draw):
    import tomllib

    doc = tomllib.loads(TEXTS[draw(st.integers(0, 4))])
    for _ in range(draw(st.integers(1, 3))):
        node, path = doc, []
        while isinstance(node, dict | list) and node and draw(st.booleans()):
            key = draw(
                st.sampled_from(sorted(node) if isinstance(node, dict) else range(len(node)))
            )
            path.append((node, key))
            node = node[key]
        if not path:
            continue
        parent, key = path[-1]
        if isinstance(parent, dict) and draw(st.integers(0, 4)) == 0:
            del parent[key]
        else:
            parent[key] = draw(ANY)
    return to_toml(doc)


@settings(max_examples=400)
@given(structured_mutants())
def test_any_value_of_any_type_fails_cleanly(text):
    test_mutated_model_files_fail_cleanly.hypothesis.inner_test(text)
