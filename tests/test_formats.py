"""`nutarm help FORMAT` lists exactly the keys each reader accepts: the model and scene
readers' lists come from the Rust core (`_core.reader_keys`, the lists the readers check
files against), the sweep and catalogue readers' from their Python modules."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

import nutarm
from nutarm import _core, formats
from nutarm.design import spec
from nutarm.motion import catalogue

ROOT = Path(__file__).resolve().parent.parent


def help_text(name: str) -> str:
    done = subprocess.run(
        [sys.executable, "-m", "nutarm", "help", name], capture_output=True, text=True, check=True
    )
    return done.stdout


def keys_by_table(text: str) -> dict[str, list[str]]:
    """The `## table` headings and the first cell of each table row under them."""
    out: dict[str, list[str]] = {}
    table = None
    for line in text.splitlines():
        if line.startswith("## "):
            table = line[3:]
            out[table] = []
        elif table and (m := re.match(r"^\| `([^`]+)` \|", line)):
            out[table].append(m.group(1))
    return out


@pytest.mark.parametrize("name", ["scene", "model"])
def test_help_lists_every_key_the_core_reader_accepts(name):
    listed = keys_by_table(help_text(name))
    accepted = {table: sorted(keys) for table, keys in _core.reader_keys(name).items()}
    assert {t: sorted(k) for t, k in listed.items()} == accepted


def test_help_scene_names_the_obstacle_types_the_reader_knows():
    listed = keys_by_table(help_text("scene"))
    types = sorted(t.split('"')[1] for t in listed if t.startswith("type = "))
    assert types == ["box", "capsule", "cylinder", "mesh", "plane", "sphere"]
    # ... and the reader refuses a type the help does not list.
    with pytest.raises(nutarm.ParseError, match="give one of plane, box, sphere"):
        nutarm.Scene.from_toml('[[obstacle]]\nname = "x"\ntype = "cone"\n')


def test_help_sweep_lists_the_sweep_readers_keys():
    listed = keys_by_table(help_text("sweep"))
    listed["[variables]"].remove("drive_N")  # a pattern, spec.DRIVE
    assert {t.strip("[]"): sorted(k) for t, k in listed.items()} == {
        s: sorted(k) for s, k in spec.SECTIONS.items()
    }
    rows = formats.rows("sweep")
    required = {(t.strip("[]"), k) for t, k, *_, d, _m in rows if d == "required"}
    assert required == {
        (s, k) for table in (spec.REQUIRED, spec.ONE_OF) for s, keys in table.items() for k in keys
    }


def test_help_catalogue_lists_the_catalogue_readers_keys():
    listed = keys_by_table(help_text("catalogue"))
    assert sorted(listed["[[drive]]"]) == sorted(catalogue.KEYS)
    required = {k for t, k, *_, d, _m in formats.CATALOGUE if t == "[[drive]]" and d == "required"}
    assert required == set(catalogue.REQUIRED)


@pytest.mark.parametrize("name", formats.FORMATS)
def test_every_key_states_type_and_default_and_the_page_shows_the_help(name):
    for table, key, kind, _units, default, _meaning in formats.rows(name):
        assert kind and default, (table, key)
    page = (ROOT / "docs" / "formats" / f"{name}.md").read_text(encoding="utf-8")
    assert f"<!-- nutarm help {name} -->" in page


def test_help_refuses_an_unknown_format():
    done = subprocess.run(
        [sys.executable, "-m", "nutarm", "help", "bolts"], capture_output=True, text=True
    )
    assert done.returncode == 2
    assert "invalid choice: 'bolts'" in done.stderr
