"""Sweeps with `[search]` and `[objectives]`: the keys' errors (one typed line naming the
key, before any work), drive variables and their columns against the catalogue read
independently, the knee against a closed form, and Optuna studies that resume to the same
designs.csv (stopped between batches and cut mid-batch) and match on `local:2`."""

import math
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm.design import decide, explain, goals, optimise, spec, sweep
from nutarm.design.spec import SweepError

ROOT = Path(__file__).resolve().parent.parent
CATALOGUE = ROOT / "catalogues" / "example_drives.toml"

SEARCH = f"""[family]
kind = "nut_arm"
[variables]
L0 = [0.3, 0.7]
L1 = [0.8, 1.4]
base_yaw = [-30, 30]
drives = "{CATALOGUE}"
[search]
method = "nsga2"
budget = 12
seed = 1
batch = 4
[objectives]
maximize = ["coverage"]
minimize = ["drive_mass"]
constraints = ["effort_ratio <= 1"]
[tasks]
scenes = ["{ROOT}/scenes/flange.toml"]
"""


def write(tmp_path, old: str = "", new: str = "") -> Path:
    assert old in SEARCH
    p = tmp_path / "search.toml"
    p.write_text(SEARCH.replace(old, new) if old else SEARCH)
    return p


@pytest.mark.parametrize(
    ("old", "new", "key", "words"),
    [
        ("budget = 12", "budgett = 12", "search.budgett", "unknown key"),
        ('method = "nsga2"', 'method = "bayes"', "search.method", "nsga2, tpe, cmaes"),
        ("budget = 12", "budget = 0", "search.budget", "≥ 1"),
        ("batch = 4", "batch = 1.5", "search.batch", "whole number"),
        (
            'maximize = ["coverage"]',
            'maximize = ["cover"]',
            "objectives.maximize",
            "no such column",
        ),
        ('minimize = ["drive_mass"]', 'minimize = ["price"]', "objectives.minimize", "price"),
        ('["effort_ratio <= 1"]', '["effort_ratio < 1"]', "objectives.constraints", "COLUMN <="),
        ('["effort_ratio <= 1"]', '["bearing <= 1"]', "objectives.constraints", "no such column"),
        ('minimize = ["drive_mass"]', 'minimize = ["coverage"]', "objectives.minimize", "both"),
        ('method = "nsga2"', 'method = "cmaes"', "objectives", "one objective"),
        ("[objectives]", "[objective]", "objective", "unknown section"),
        ("budget = 12", "", "search.budget", "missing"),
        ("base_yaw = [-30, 30]", 'drive_7 = ["x"]', "variables.drive_7", "joints 0 to 3"),
        ("base_yaw = [-30, 30]", 'drive_0 = ["nope"]', "variables.drive_0", "no rotary drive"),
        ("base_yaw = [-30, 30]", "drive_0 = 3", "variables.drive_0", "list of drive names"),
        (f'drives = "{CATALOGUE}"', 'drives = "none.toml"', "variables.drives", "no such file"),
        ("[search]", "[sampling]\nmethod = 'sobol'\ncount = 4\n[search]", "search", "not both"),
    ],
)
def test_bad_search_and_objectives_keys_name_the_key(tmp_path, old, new, key, words):
    p = write(tmp_path, old, new)
    with pytest.raises(SweepError) as e:
        spec.load(p)
    assert e.value.key == key and words in str(e.value), str(e.value)
    assert "\n" not in str(e.value)


def test_a_drive_without_its_catalogue_is_refused(tmp_path):
    p = write(tmp_path, f'drives = "{CATALOGUE}"', 'drive_0 = ["EXAMPLE-R20 + 1:50"]')
    with pytest.raises(SweepError, match="variables.drive_0: give the catalogue"):
        spec.load(p)


def test_unknown_columns_are_refused_before_any_work(tmp_path, capsys):
    from nutarm.cli import main

    p = write(tmp_path, 'minimize = ["drive_mass"]', 'minimize = ["cycle_time"]')
    out = tmp_path / "out"
    assert main(["design", str(p), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "objectives.minimize: 'cycle_time': no such column" in err[0]
    assert not out.exists()  # refused before the study (or anything) was written


def test_drive_columns_from_the_catalogue(tmp_path):
    s = spec.load(write(tmp_path))
    result = sweep(s)
    entries = tomllib.loads(CATALOGUE.read_text())["drive"]
    rotary = [e for e in entries if e["kind"] == "rotary"]
    linear = [e for e in entries if e["kind"] == "linear"]
    arm = nutarm.nut_arm()
    for row in result.rows:
        mass, ratio = 0.0, 0.0
        for j, jt in enumerate(arm.joint_types):
            own = linear if jt == "prismatic" else rotary
            e = own[int(row[result.columns.index(f"drive_{j}")])]
            mass += e["mass"]
            effort = row[result.columns.index(f"effort_{arm.joint_names[j]}")]
            # Rated output: motor torque × ratio × efficiency (docs/catalogue.md).
            if not math.isnan(effort):
                ratio = max(ratio, effort / (e["rated_torque"] * e["ratio"] * e["efficiency"]))
        assert row[result.columns.index("drive_mass")] == pytest.approx(mass, rel=1e-12)
        got = row[result.columns.index("effort_ratio")]
        assert got == pytest.approx(ratio, rel=1e-12) or (
            math.isnan(got) and result.column("coverage")[0] >= 0
        )
    # The bearing ratio at one design with feasible nuts, from the loads at each posture.
    i = int(np.flatnonzero(result.column("coverage") > 0)[0])
    arm = explain.robot(s, result.rows[i])
    worst = 0.0
    scene = nutarm.Scene.load(s.scenes[0])
    for nut, r in zip(scene.nuts, arm.check_tasks(scene), strict=True):
        if not r.feasible:
            continue
        a = np.array(nut.axis)
        wrench = np.r_[-nut.torque * nut.breakaway * a, -nut.push * a]
        z = np.zeros(4)
        loads = arm.bearing_loads(r.q, z, z, wrench=wrench, frame="world", limits="ignore")
        for j, jt in enumerate(arm.joint_types):
            own = linear if jt == "prismatic" else rotary
            e = own[int(result.rows[i][result.columns.index(f"drive_{j}")])]
            for k, key in enumerate(("bearing_axial", "bearing_radial", "bearing_moment")):
                worst = max(worst, abs(loads[j, k + 1]) / e[key])
    assert result.column("bearing_ratio")[i] == pytest.approx(worst, rel=1e-12)
    # The front holds only designs that meet the constraint, and none dominated.
    assert np.all(result.column("effort_ratio")[result.pareto] <= 1)


def test_designs_stay_in_their_ranges_and_choices(tmp_path):
    s = spec.load(write(tmp_path, 'method = "nsga2"', 'method = "tpe"'))
    result = sweep(s)
    assert len(result.rows) == 12
    for n, (lo, hi) in s.variables.items():
        assert np.all((result.column(n) >= lo) & (result.column(n) <= hi))
    for n, own in s.choices.items():
        assert set(result.column(n)) <= set(range(len(own)))


def test_sobol_in_search_is_the_sampling_sweep(tmp_path):
    searched = sweep(spec.load(write(tmp_path, 'method = "nsga2"', 'method = "sobol"')))
    text = write(tmp_path, 'method = "nsga2"', 'method = "sobol"').read_text()
    text = text.replace("[search]", "[sampling]").replace("budget", "count")
    text = text.replace("batch = 4\n", "")
    (tmp_path / "sampled.toml").write_text(text)
    sampled = sweep(spec.load(tmp_path / "sampled.toml"))
    np.testing.assert_array_equal(searched.rows, sampled.rows)


def test_knee_of_a_quarter_circle_is_its_middle():
    # Front on x² + y² = 1 (both minimised), scaled to [0, 1] already: the point nearest
    # the ideal (0, 0) is at 45°, (√½, √½), by symmetry and the closed form.
    t = np.linspace(0, np.pi / 2, 91)
    values = np.column_stack([1 - np.cos(t), 1 - np.sin(t)])
    k = decide.knee(values, np.arange(len(t)))
    assert t[k] == pytest.approx(np.pi / 4)


def test_the_chosen_design_is_the_knee_among_the_best_in_the_first_objective():
    # Coverage (negated), then two efforts: the knee of the whole front covers half the
    # nuts (row 4); the chosen design covers every nut, the knee among those.
    values = np.array(
        [
            [-0.25, 0.0, 0.0],  # a quarter of the nuts, nothing moves
            [-1.0, 4.0, 4.0],
            [-1.0, 3.0, 3.5],  # the knee among full coverage: nearest (3, 3.5) after scaling
            [-1.0, 3.0, 5.0],
            [-0.5, 1.0, 1.0],
        ]
    )
    front = np.arange(len(values))
    assert values[decide.knee(values, front), 0] > -1.0  # the whole front's knee: partial
    assert decide.chosen(values, front) == 2
    # No finite first objective: the knee of all.
    inf = values.copy()
    inf[:, 0] = np.inf
    assert decide.chosen(inf, front) == decide.knee(inf, front)


def test_best_under_each_constraint_set(tmp_path):
    s = spec.load(write(tmp_path))
    cols = goals.columns(list(s.names), nutarm.nut_arm().joint_names, True)
    rows = np.full((3, len(cols)), 0.5)
    c, r, m = (cols.index(x) for x in ("coverage", "effort_ratio", "drive_mass"))
    rows[:, c] = [1.0, 0.5, 0.5]
    rows[:, r] = [2.0, 0.5, 0.9]  # the best coverage breaks the drive's rating
    rows[:, m] = [1.0, 3.0, 2.0]
    got = dict(decide.decisions(s.objectives, cols, rows))
    assert got == {"no constraint": 0, "effort_ratio <= 1": 2}


def _stop_after(batches: int):
    seen = []

    def progress(p):
        seen.append(p)
        if len(seen) == batches:
            raise KeyboardInterrupt

    return progress


@pytest.fixture(scope="module")
def whole(tmp_path_factory) -> bytes:
    folder = tmp_path_factory.mktemp("whole")
    sweep(write(folder), out=folder / "out")
    return (folder / "out" / "designs.csv").read_bytes()


def test_a_study_stopped_between_batches_resumes_to_the_same_designs(tmp_path, whole):
    p = write(tmp_path)
    with pytest.raises(KeyboardInterrupt):
        sweep(p, out=tmp_path / "out", progress=_stop_after(1))
    assert len(optimise.open_study(spec.load(p), tmp_path / "out").trials) == 4
    sweep(p, out=tmp_path / "out")
    assert (tmp_path / "out" / "designs.csv").read_bytes() == whole


def test_a_study_cut_mid_batch_resumes_to_the_same_designs(tmp_path, whole, monkeypatch):
    p = write(tmp_path)
    real = optimise.execute.run
    calls = []

    def dies_on_the_second_batch(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(optimise.execute, "run", dies_on_the_second_batch)
    with pytest.raises(KeyboardInterrupt):
        sweep(p, out=tmp_path / "out")
    monkeypatch.setattr(optimise.execute, "run", real)
    states = [t.state.name for t in optimise.open_study(spec.load(p), tmp_path / "out").trials]
    assert states == ["COMPLETE"] * 4 + ["RUNNING"] * 4  # asked, never told
    sweep(p, out=tmp_path / "out")
    assert (tmp_path / "out" / "designs.csv").read_bytes() == whole


def test_another_sweeps_study_is_refused(tmp_path):
    sweep(write(tmp_path), out=tmp_path / "out")
    other = write(tmp_path, "seed = 1", "seed = 2")
    with pytest.raises(optimise.StudyError, match="study of another sweep"):
        sweep(other, out=tmp_path / "out")


def test_local_2_gives_the_same_study(tmp_path, whole):
    sweep(write(tmp_path), out=tmp_path / "out", dask="local:2")
    assert (tmp_path / "out" / "designs.csv").read_bytes() == whole


def test_the_summary_names_the_knee_and_writes_its_model(tmp_path):
    from nutarm.design import explain, summary

    s = spec.load(write(tmp_path))
    result = sweep(s, out=tmp_path / "out")
    page = (tmp_path / "out" / "summary.html").read_text()
    assert "best in coverage (chosen)" in page
    assert "best with effort_ratio &lt;= 1" in page
    assert "nut by nut" in page and "not covered" in page
    assert "# Mount this arm at base_x = 0" in (tmp_path / "out" / "chosen.toml").read_text()
    chosen = nutarm.models.from_toml((tmp_path / "out" / "chosen.toml").read_text())
    knee = summary.knee(result, s)
    q = np.array([0.3, -0.2, 0.4, 0.5])
    np.testing.assert_allclose(
        chosen.fk(q), explain.robot(s, result.rows[knee], mounted=False).fk(q), atol=1e-12
    )


def test_cli_runs_a_search_and_writes_the_chosen_model(tmp_path, capsys):
    from nutarm.cli import main

    out = tmp_path / "out"
    assert main(["design", str(write(tmp_path)), "--out", str(out)]) == 0
    printed = capsys.readouterr()
    assert f"wrote {out}/chosen.toml" in printed.out and "chunk 3/3: 12/12 designs" in printed.err
    assert (out / "study.journal").stat().st_size > 0


def test_bearing_loads_hold_the_task_checks_efforts():
    # The loads come from the joint wrenches (Newton–Euler) under the nut's wrench; their
    # effort column is the task check's τ = Jᵀ F + g(q), another formalism: equal to 1e-9.
    arm = nutarm.nut_arm()
    for name in ("flange.toml", "engine_bay.toml"):
        scene = nutarm.Scene.load(ROOT / "scenes" / name)
        for nut, r in zip(scene.nuts, arm.check_tasks(scene), strict=True):
            if r.feasible:
                z = np.zeros(4)
                b = arm.bearing_loads(r.q, z, z, wrench=nut.wrench, frame="world", limits="ignore")
                np.testing.assert_allclose(b[:, 0], r.efforts, atol=1e-9)


def test_a_run_killed_while_asking_a_batch_resumes_to_the_same_designs(tmp_path, whole):
    # The kill the real one below lands on only sometimes, made certain: after batch 1,
    # the next batch's first trial asked with one parameter of seven (as a kill mid-ask
    # leaves the journal). The resume cuts the journal back to before that trial.
    p = write(tmp_path)
    with pytest.raises(KeyboardInterrupt):
        sweep(p, out=tmp_path / "out", progress=_stop_after(1))
    study = optimise.open_study(spec.load(p), tmp_path / "out")
    study.ask().suggest_float("L0", 0.3, 0.7)
    assert [len(t.params) for t in study.trials] == [7, 7, 7, 7, 1]
    sweep(p, out=tmp_path / "out")
    assert (tmp_path / "out" / "designs.csv").read_bytes() == whole


def test_a_killed_run_resumes_to_the_same_designs(tmp_path, whole):
    # A real kill (SIGKILL, no cleanup) once the journal holds told trials, then a re-run.
    import signal
    import subprocess
    import sys
    import time

    p, out = write(tmp_path), tmp_path / "out"
    cmd = [sys.executable, "-m", "nutarm", "design", str(p), "--out", str(out), "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    journal = out / optimise.STUDY
    end = time.monotonic() + 120
    while time.monotonic() < end and proc.poll() is None:
        if journal.exists() and journal.read_text().count('"row"') >= 4:
            break
        time.sleep(0.05)
    killed = proc.poll() is None
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert killed, "the run finished before it could be killed"
    told = [t for t in optimise.open_study(spec.load(p), out).trials if t.state.name == "COMPLETE"]
    assert 4 <= len(told) < 12
    sweep(p, out=out)
    assert (out / "designs.csv").read_bytes() == whole


def test_the_shipped_search_reads():
    s = spec.load(ROOT / "designs" / "flange_search.toml")
    assert s.optimises and (s.method, s.count, s.batch) == ("nsga2", 128, 16)
    assert s.names[-4:] == ("drive_0", "drive_1", "drive_2", "drive_3")
    assert {c for c, _, _ in s.objectives.constraints} == {"effort_ratio", "bearing_ratio"}
    assert all(s.drives[i].kind == "linear" for i in s.choices["drive_2"])  # the slider


@pytest.mark.parametrize("asked", [1, 3])
def test_a_run_cut_while_asking_a_batch_resumes_to_the_same_designs(tmp_path, whole, asked):
    # What a kill during the second batch's asking leaves: the first batch told, `asked`
    # of the second's four trials asked (with all their values) by that batch's sampler.
    p, out = write(tmp_path), tmp_path / "out"
    with pytest.raises(KeyboardInterrupt):
        sweep(p, out=out, progress=_stop_after(1))
    s = spec.load(p)
    study = optimise.open_study(s, out)
    seed = int(np.random.SeedSequence([s.seed, 1]).generate_state(1)[0])
    study.sampler = optimise.sampler(s.method, seed, s.batch)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for _ in range(asked):
            study.ask(optimise.distributions(s))
    sweep(p, out=out)
    assert (out / "designs.csv").read_bytes() == whole
