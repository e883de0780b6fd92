"""Ctrl-C (SIGINT) ends every command with one line on stderr and exit status 130; a
design sweep keeps its finished chunks and a re-run resumes from them (that a resumed
run's tables are byte for byte those of one run: tests/test_design_dask.py) (issue 29,
item 3)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

SWEEP = """[family]
kind = "nut_arm"
[variables]
L0 = [0.3, 0.7]
L1 = [0.8, 1.4]
travel = [0.4, 1.2]
L3 = [0.3, 0.6]
[sampling]
method = "random"
count = 11250
seed = 3
[tasks]
scenes = ["{scene}"]
"""


def _start(*args: str, cwd: Path) -> subprocess.Popen:
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    return subprocess.Popen(
        [sys.executable, "-m", "nutarm", *args],
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


def _interrupt_after(proc: subprocess.Popen, stream, marker: str) -> list[str]:
    """Reads `stream` until a line holds `marker`, sends SIGINT, returns what was read."""
    seen = []
    for line in stream:
        seen.append(line)
        if marker in line:
            proc.send_signal(signal.SIGINT)
            return seen
    raise AssertionError(f"the command ended before '{marker}': {''.join(seen)}")


def test_design_interrupted_keeps_its_chunks_and_resumes(tmp_path):
    # The flange's 8 nuts make chunks of 3,750 designs: three chunks. SIGINT after the
    # first lands when the running chunk returns to Python, so one is left to resume.
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(SWEEP.format(scene=ROOT / "scenes" / "flange.toml"))
    out = tmp_path / "out"
    proc = _start("design", str(sweep), "--out", str(out), cwd=tmp_path)
    _interrupt_after(proc, proc.stderr, "chunk 1/")
    rest_out, rest_err = proc.communicate(timeout=120)
    assert proc.returncode == 130, rest_err
    assert "Traceback" not in rest_err and "KeyboardInterrupt" not in rest_err
    lines = [x for x in rest_err.splitlines() if not x.startswith("chunk ")]
    assert lines == [f"nutarm design: interrupted; finished chunks kept in {out / 'chunks'}"]
    kept = sorted((out / "chunks").glob("*.npy"))
    assert kept, "no finished chunk was kept"
    resumed = subprocess.run(
        [sys.executable, "-m", "nutarm", "design", str(sweep), "--out", str(out)],
        capture_output=True, text=True, check=True, cwd=tmp_path,
    )  # fmt: skip
    # The kept chunks are not computed again: the first progress line counts past them.
    first = next(x for x in resumed.stderr.splitlines() if x.startswith("chunk "))
    assert int(first.split()[1].split("/")[0]) == len(kept) + 1
    assert len((out / "designs.csv").read_text().splitlines()) == 1 + 11250


def test_view_interrupted_says_one_line_and_exits_130(tmp_path):
    proc = _start("view", "--no-browser", "--port", "0", cwd=tmp_path)
    _interrupt_after(proc, proc.stdout, "serving")
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert err.strip().splitlines()[-1] == "nutarm view: interrupted"
    assert "Traceback" not in err


def test_a_command_interrupted_in_its_run_says_one_line(monkeypatch, capsys):
    """Every command passes through the same handler: Ctrl-C inside fk's work."""
    from nutarm import cli
    from nutarm.cli import fk

    def stopped(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(fk, "robot_at_q", stopped)
    assert cli.main(["fk", "0", "0", "0", "0"]) == 130
    assert capsys.readouterr().err == "nutarm fk: interrupted\n"
