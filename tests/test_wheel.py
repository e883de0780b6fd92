"""The package as a user installs it (issue 29, item 11): a wheel built from this tree,
installed with `[all]` into a fresh virtual environment, runs one command of each kind
on the shipped examples (`nutarm examples DIR`), outside the checkout.

Slow (a release build of the extension, often only relinked, and pip resolving the
extras from its cache): marked `slow`, and it prints its time."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FAST_BUILD = {"CARGO_PROFILE_RELEASE_LTO": "off", "CARGO_PROFILE_RELEASE_CODEGEN_UNITS": "16"}
LIMITS = ["--velocities", "1", "1", "0.5", "2", "--accelerations", "2", "2", "1", "4"]


def _run(*argv, cwd: Path, env: dict | None = None) -> subprocess.CompletedProcess:
    done = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True)
    assert done.returncode in (0, 1), f"{' '.join(map(str, argv))}:\n{done.stdout}\n{done.stderr}"
    return done


@pytest.mark.slow
def test_a_wheel_installed_with_all_runs_every_kind_of_command(tmp_path):
    maturin = Path(sys.executable).parent / "maturin"
    if not maturin.exists():
        pytest.skip("maturin is not in this environment (requirements/dev.txt installs it)")
    start = time.perf_counter()
    wheels = tmp_path / "wheels"
    build_env = dict(os.environ, **FAST_BUILD)
    _run(maturin, "build", "--release", "-q", "-i", sys.executable, "-o", wheels, cwd=ROOT,
         env=build_env)  # fmt: skip
    (wheel,) = wheels.glob("nutarm-*.whl")
    venv = tmp_path / "venv"
    _run(sys.executable, "-m", "venv", venv, cwd=tmp_path)
    py = venv / "bin" / "python"
    _run(py, "-m", "pip", "install", "-q", "--disable-pip-version-check", f"{wheel}[all]",
         cwd=tmp_path)  # fmt: skip
    built = time.perf_counter() - start
    nutarm = [str(venv / "bin" / "nutarm")]
    work = tmp_path / "work"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["MPLBACKEND"] = "Agg"

    def run(*args: str) -> str:
        return _run(*nutarm, *args, cwd=work, env=env).stdout

    assert "copied" in run("examples", "ex")
    ex = work / "ex"
    run("fk", "0", "0", "0", "0")  # kinematics
    run("check", str(ex / "models" / "nut_arm.urdf"))  # the model doctor
    assert "feasible" in run("task", str(ex / "scenes" / "flange.toml"))  # the nut task
    shelf = str(ex / "scenes" / "under_shelf.toml")
    plan = ["--to", "30", "10", "0.3", "-20", *LIMITS]
    assert "duration" in run("plan", shelf, *plan, "--out", "planned")  # motion (toppra)
    cat = str(ex / "catalogues" / "example_drives.toml")
    assert "peak effort" in run("size", shelf, *plan, "--catalogue", cat)  # sizing
    run("scene", str(ex / "scenes" / "flange.toml"), "--out", "scene.png")  # a picture
    # A design sweep (scipy, the design extra) of a few designs on the shipped scenes.
    sweep = (ex / "designs" / "flange_sweep.toml").read_text().replace("count = 256", "count = 8")
    (ex / "designs" / "small.toml").write_text(sweep)
    assert "Pareto front" in run("design", str(ex / "designs" / "small.toml"), "--out", "d",
                                 "--quiet")  # fmt: skip
    # The viewer's libraries import (serving it is tests/test_cli_interrupt.py's).
    _run(py, "-c", "import viser, trimesh, collada, nutarm.viewer.app", cwd=work, env=env)
    # The installed package, not this checkout, answered.
    where = _run(py, "-c", "import nutarm; print(nutarm.__file__)", cwd=work, env=env).stdout
    assert Path(where.strip()).is_relative_to(venv)
    for out in ("planned/plan.html", "scene.png", "d/summary.html"):
        assert (work / out).stat().st_size > 0, out
    print(f"wheel built and installed in {built:.0f} s; commands run in "
          f"{time.perf_counter() - start - built:.0f} s")  # fmt: skip
