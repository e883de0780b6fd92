"""The manual cannot drift: the site builds with --strict, every Python example of
README.md and docs/ runs, every console example prints what the page says it prints
(tests/docs_examples.py states the one filter: wall-clock times), and every command line
of an sh block is one the parser accepts."""

from __future__ import annotations

import difflib
import os
import subprocess
import sys
import warnings

import pytest
from docs_examples import (
    ROOT,
    Workdir,
    blocks,
    command_lines,
    commands,
    normalise,
    pages,
    run_command,
)

from nutarm.cli import build_parser

PAGES = pages()
IDS = [str(p.relative_to(ROOT)) for p in PAGES]


def test_the_site_builds_strict(tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env=dict(os.environ, MPLBACKEND="Agg"),
    )
    assert done.returncode == 0, done.stderr[-4000:]
    assert (tmp_path / "site" / "index.html").is_file()
    # Every page of docs/ became a page of the site.
    for page in (ROOT / "docs").rglob("*.md"):
        rel = page.relative_to(ROOT / "docs").with_suffix(".html")
        if page.parent.name != "hooks":
            assert (tmp_path / "site" / rel).is_file(), rel


@pytest.mark.parametrize("page", PAGES, ids=IDS)
def test_examples_run_and_print_what_the_page_says(page, monkeypatch):
    work = Workdir()
    monkeypatch.chdir(work.path)
    namespace: dict = {"__name__": "__docs__"}
    variables: dict[str, str] = {}  # `$ NAME=...` lines hold for the rest of the page
    try:
        for block in blocks(page):
            if block.no_run is not None:
                assert block.no_run, f"{block.where}: say why the block does not run"
                continue
            if block.lang == "python":
                code = compile(block.text, block.where, "exec")
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", DeprecationWarning)
                    exec(code, namespace)
            elif block.lang == "console":
                for cmd in commands(block):
                    got = run_command(cmd.text, variables, work.path)
                    if got is None:
                        continue
                    want, have = normalise(cmd.expected), normalise(got)
                    if want != have:
                        diff = "\n".join(
                            difflib.unified_diff(want, have, "page", "tool", lineterm="")
                        )
                        pytest.fail(
                            f"{page.relative_to(ROOT)}:{cmd.line}: `{cmd.text}` printed other "
                            f"output than the page shows (./dev docs --update rewrites it):\n{diff}"
                        )
    finally:
        work.close()


@pytest.mark.parametrize("page", PAGES, ids=IDS)
def test_sh_command_lines_parse(page, capsys):
    parser = build_parser()
    for block in blocks(page):
        if block.lang != "sh" or block.no_run is not None:
            continue
        for line, argv in command_lines(block):
            try:
                parser.parse_args(argv[1:])
            except SystemExit:
                err = capsys.readouterr().err.strip().splitlines()[-1:]
                pytest.fail(f"{page.relative_to(ROOT)}:{line}: `{' '.join(argv)}`: {err}")


def test_the_examples_are_found():
    """The finder sees the kinds of block the pages hold (a broken fence regex finds none)."""
    found = [b for p in PAGES for b in blocks(p)]
    assert any(b.lang == "python" for b in found)
    assert any(b.lang == "console" for b in found)
    readme = blocks(ROOT / "README.md")
    assert [b for b in readme if b.lang == "console"], "the README shows the tool's output"


def test_a_changed_output_line_is_a_drift():
    """The comparison itself: one character changed in an output line fails it, another
    planning time does not."""
    work = Workdir()
    try:
        got = run_command("nutarm fk 0 0 0 0", {}, work.path)
    finally:
        work.close()
    assert got is not None and normalise(got)
    changed = [got[0] + "x", *got[1:]]
    assert normalise(changed) != normalise(got)
    assert normalise(["  path: 3 waypoints, 12 iterations, 0.004 s; timing..."]) == normalise(
        ["  path: 3 waypoints, 12 iterations, 1.250 s; timing..."]
    )
    assert normalise(["duration 2.8593 s (time-optimal)"]) != normalise(
        ["duration 2.8594 s (time-optimal)"]
    )


def test_the_readme_is_the_front_door():
    """At most 250 lines, with the two quick-start commands CI looks for."""
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    assert len(lines) <= 250
    assert any(line.startswith("./dev report   # builds everything into .venv") for line in lines)
    assert any(line.startswith("./dev test     # builds, then every check") for line in lines)
