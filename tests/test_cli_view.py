"""`nutarm view` starts and serves its page for the nut arm in every shipped scene and for
URDF arms (UR5, Panda); bad flags are usage errors."""

from __future__ import annotations

import contextlib
import io
import threading
import urllib.request
from pathlib import Path

import pytest
from viewer_helpers import PANDA, UR5, robots

from nutarm.cli import build_parser, main

ROOT = Path(__file__).resolve().parent.parent / "scenes"
SCENES = sorted(p for p in ROOT.rglob("*.toml") if "bad" not in p.relative_to(ROOT).parts)


def serve_once(argv: list[str], url_prefix: str = "http://127.0.0.1:", printed=None) -> str:
    """Runs `nutarm view ARGV --no-browser`, fetches its page, stops it; the page's text
    (and what the command printed, appended to the list `printed`)."""
    from nutarm.cli import view

    args = build_parser().parse_args(["view", "--no-browser", *argv])
    stop = threading.Event()
    out = io.StringIO()
    result: dict = {}

    def serve() -> None:
        with contextlib.redirect_stdout(out):
            result["code"] = view.run(args, stop)

    t = threading.Thread(target=serve)
    t.start()
    try:
        for _ in range(1200):  # up to 60 s: a 500-obstacle scene on a loaded host
            if "serving http" in out.getvalue():
                break
            t.join(0.05)
        line = next(x for x in out.getvalue().splitlines() if x.startswith("nutarm view: serving"))
        url = line.split("serving ")[1].split()[0]
        assert url.startswith(url_prefix)
        if printed is not None:
            printed.append(out.getvalue())
        with urllib.request.urlopen(url, timeout=10) as page:
            return page.read().decode()
    finally:
        stop.set()
        t.join(10)
        assert result.get("code") == 0


@pytest.mark.parametrize("scene", SCENES, ids=[str(s.relative_to(ROOT)) for s in SCENES])
def test_view_serves_the_nut_arm_in_each_scene(scene):
    printed = []
    assert "<html" in serve_once(["--scene", str(scene)], printed=printed).lower()
    assert "drawing the arm with its collision geometry" in printed[0]


@pytest.mark.parametrize("which", [UR5, PANDA], ids=["ur5", "panda"])
def test_view_serves_a_urdf_arm(which):
    path, tip = which
    printed = []
    page = serve_once(["--model", str(robots() / path), "--tip", tip], printed=printed)
    assert "<html" in page.lower()
    assert "drawing the arm with its URDF visual meshes" in printed[0]


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--port", "70000"], "between 0 and 65535"),
        (["--tip", "tool0"], "--base LINK and --tip"),
    ],
)
def test_bad_flags_are_usage_errors(argv, message, capsys):
    assert main(["view", "--no-browser", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and "usage: nutarm view" in err


def test_another_host_is_bound_when_asked_and_warned_about(capsys):
    # 127.0.0.2 is still this machine (all of 127/8 is), so the test exposes nothing.
    page = serve_once(["--host", "127.0.0.2"], url_prefix="http://127.0.0.2:")
    assert "<html" in page.lower()
    assert "not only this machine" in capsys.readouterr().err


def test_every_command_reports_usage_errors_with_its_own_usage():
    """Each subcommand is made by `add_command`, which keeps its parser for `UsageError`s
    (a command made otherwise would print a traceback instead)."""
    import argparse

    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    for name, p in sub.choices.items():
        assert p.get_default("parser") is p, name
