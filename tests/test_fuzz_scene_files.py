"""A bounded mutation fuzzer for the TOML scene reader (in the core, through
`Scene.from_toml`): random line edits and structured value swaps of the shipped scenes
and the bad fixtures must give a scene or a NutarmError, never another exception, a
panic or a hang; a ParseError names a line. Seeded (hypothesis derandomized)."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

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
            lines[i] = f"{lines[i].split('=', 1)[0]}= {draw(st.sampled_from(VALUES))}"
        elif op == "key":
            key = draw(st.sampled_from(KEYS))
            lines.insert(i, f"{key} = {draw(st.sampled_from(VALUES))}" if "[" not in key else key)
        elif op == "truncate":
            lines[i] = lines[i][: draw(st.integers(0, max(len(lines[i]) - 1, 0)))]
            del lines[i + 1 :]
        else:
            lines[i] += draw(st.text(max_size=8))
    return "\n".join(lines)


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
@given(mutants())
def test_mutated_scene_files_fail_cleanly(text):
    reads_cleanly(text)


SCALARS = st.one_of(
    st.integers(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["m", "cm", "deg", "rad", "box", "sphere", "plane", "mesh", "x.stl", ""]),
    st.booleans(),
)
ANY = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=5), st.dictionaries(st.sampled_from(KEYS[:19]), inner, max_size=3)
    ),
    max_leaves=8,
)


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return (
            "nan" if v != v else ("inf" if v > 0 else "-inf") if abs(v) == float("inf") else repr(v)
        )
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return "{" + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + "}"


@st.composite
def structured_mutants(draw):
    doc = tomllib.loads(TEXTS[draw(st.integers(0, 2))])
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
    return "\n".join(f"{k} = {toml_value(v)}" for k, v in doc.items()) + "\n"


@settings(max_examples=400)
@given(structured_mutants())
def test_any_value_of_any_type_fails_cleanly(text):
    reads_cleanly(text)
