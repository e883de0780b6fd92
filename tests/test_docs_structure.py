"""The python blocks of docs/structure.md and docs/catalogue.md run from the repository
root, and each console block's `$ nutarm ...` prints exactly what the page shows, but for
the planner's wall-clock time on its progress line."""

import os
import re
import shlex
from pathlib import Path

import pytest

from nutarm.cli import main

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "docs/structure.md", ROOT / "docs/catalogue.md"]


def clockless(lines: list[str]) -> list[str]:
    return [re.sub(r"iterations, [0-9.]+ s;", "iterations, … s;", line) for line in lines]


def blocks(page: Path, lang: str) -> list[str]:
    return re.findall(rf"```{lang}\n(.*?)```", page.read_text(), flags=re.S)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_python_blocks_run(page, monkeypatch):
    monkeypatch.chdir(ROOT)
    found = blocks(page, "python")
    assert found
    for code in found:
        exec(compile(code, str(page), "exec"), {})


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_console_blocks_print_what_the_page_shows(page, monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    for block in blocks(page, "console"):
        command, *expected = block.rstrip("\n").split("\n")
        assert command.startswith("$ nutarm ")
        code = main(shlex.split(os.path.expandvars(command[len("$ nutarm ") :])))
        out = capsys.readouterr()
        assert clockless((out.err + out.out).rstrip("\n").split("\n")) == clockless(expected)
        assert code in (0, 1)
