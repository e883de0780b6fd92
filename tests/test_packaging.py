"""What the installed package offers without a checkout (issue 29, item 11): the shipped
examples (`nutarm.examples`, `nutarm examples DIR`), and a command whose optional
dependencies are missing names, in one line, the extra that installs them."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import nutarm
from nutarm.cli import EXTRAS, main

ROOT = Path(__file__).resolve().parent.parent


def test_the_examples_are_the_repository_folders():
    for folder in ("scenes", "designs", "catalogues", "models"):
        assert (nutarm.examples / folder).resolve() == (ROOT / folder).resolve()
    assert (nutarm.examples / "designs" / "flange_sweep.toml").is_file()


def test_examples_copies_them_out_and_they_run(tmp_path, capsys):
    out = tmp_path / "ex"
    assert main(["examples", str(out)]) == 0
    assert "copied" in capsys.readouterr().out
    assert (out / "scenes" / "flange.toml").is_file()
    assert not (out / "scenes" / "bad").exists()
    # The sweep names its scenes relative to itself: the copy reads as shipped.
    from nutarm.design import spec

    assert spec.load(out / "designs" / "flange_sweep.toml").scenes[0].is_file()
    assert main(["task", str(out / "scenes" / "flange.toml")]) in (0, 1)
    capsys.readouterr()
    assert main(["examples", str(out)]) == 2
    assert "already holds" in capsys.readouterr().err


def test_the_extras_are_declared_as_the_requirements_pin_them():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = meta["optional-dependencies"]
    pins = {}
    for f in (ROOT / "requirements").glob("*.txt"):
        for line in f.read_text().splitlines():
            if "==" in line and not line.startswith("#"):
                name, version = line.split("==")
                pins[name.strip()] = version.strip()
    for extra in ("motion", "design", "viewer", "report", "sim", "job"):
        for req in extras[extra]:
            name, version = req.split("==")
            assert pins[name] == version, req
    assert extras["all"] == ["nutarm[motion,design,viewer,report,sim,job]"]
    # Every module the CLI maps to an extra is installed by that extra.
    installs = {"collada": "pycollada", "dask": "dask[distributed]"}
    for extra, modules in EXTRAS.items():
        names = {r.split("==")[0] for r in extras[extra]}
        assert all(installs.get(m, m) in names for m in modules), extra


@pytest.mark.parametrize(
    ("argv", "module", "extra"),
    [
        (["plan", "SCENE", "--to", "10", "0", "0", "0"], "toppra", "motion"),
        (["design", str(ROOT / "designs" / "flange_sweep.toml")], "scipy", "design"),
        (["view", "--no-browser"], "viser", "viewer"),
    ],
)
def test_a_missing_extra_is_named_in_one_line(tmp_path, argv, module, extra):
    """In a fresh process whose `module` cannot be imported (as without the extra)."""
    argv = [str(ROOT / "scenes" / "under_shelf.toml") if a == "SCENE" else a for a in argv]
    if argv[0] == "plan":
        argv += ["--velocities", "1", "1", "1", "1", "--accelerations", "1", "1", "1", "1"]
    if argv[0] == "design":
        argv += ["--out", str(tmp_path / "d"), "--quiet"]
    code = (
        f"import sys; sys.modules[{module!r}] = None\n"
        f"from nutarm.cli import main; sys.exit(main({argv!r}))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr == (
        f"nutarm {argv[0]}: error: this command needs {module}, which is not installed: "
        f"pip install 'nutarm[{extra}]'\n"
    )
