"""Design sweeps: the sweep file's errors, sampling, the Pareto front by brute force, the
seed's design against check_tasks, and nutarm.nut_arm(limits=...)."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import nutarm
from nutarm.design import pareto, report, sampling, spec, sweep
from nutarm.design.spec import SweepError

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"

SWEEP = """[family]
kind = "nut_arm"
[variables]
L0 = [0.3, 0.7]
L1 = [0.8, 1.4]
travel = [0.4, 1.2]
L3 = [0.3, 0.6]
[fixed]
masses = [0.05, 0.10, 0.05]
[sampling]
method = "sobol"
count = 8
seed = 0
[tasks]
scenes = ["{scenes}/flange.toml"]
"""


def write(tmp_path) -> Path:
    p = tmp_path / "sweep.toml"
    p.write_text(SWEEP.format(scenes=SCENES))
    return p


def edit(tmp_path, old: str, new: str) -> Path:
    p = tmp_path / "sweep.toml"
    text = SWEEP.format(scenes=SCENES)
    assert old in text
    p.write_text(text.replace(old, new))
    return p


def test_the_shipped_sweep_reads():
    s = spec.load(ROOT / "designs" / "flange_sweep.toml")
    assert s.names == ("L0", "L1", "L3", "travel")
    assert s.variables["travel"] == (0.4, 1.2)
    assert all(p.is_file() for p in s.scenes)


@pytest.mark.parametrize(
    ("old", "new", "key", "line", "words"),
    [
        ("L0 = [0.3, 0.7]", "L9 = [0.3, 0.7]", "variables.L9", 4, "unknown key"),
        ("L0 = [0.3, 0.7]", "L0 = [0.7, 0.3]", "variables.L0", 4, "low is above high"),
        ("L0 = [0.3, 0.7]", "L0 = [0.3]", "variables.L0", 4, "[low, high]"),
        ("L0 = [0.3, 0.7]", "L0 = [-1, 0.7]", "variables.L0", 4, "≥ 0"),
        ('method = "sobol"', 'method = "lhs"', "sampling.method", 11, "sobol, grid, random"),
        ("count = 8", "count = 0", "sampling.count", 12, "≥ 1"),
        ('kind = "nut_arm"', 'kind = "ur5"', "family.kind", 2, "nut_arm"),
        ("[fixed]", "[fixd]", "fixd", 8, "unknown section"),
        # The key nut_arm refuses is named, and the values it wants (item 5 of issue 29).
        (
            "masses = [0.05, 0.10, 0.05]",
            "masses = [0.05, 0.10]",
            "fixed.masses",
            9,
            "[0.05, 0.1]: ",
        ),
        ("masses = [0.05, 0.10, 0.05]", "L0 = 0.4", "fixed.L0", 9, "also a variable"),
        ("flange.toml", "nowhere.toml", "tasks.scenes", 15, "no such file"),
        ("count = 8\n", "", "sampling.count", None, "missing"),
    ],
)
def test_bad_sweeps_name_the_file_line_and_key(tmp_path, old, new, key, line, words):
    p = edit(tmp_path, old, new)
    with pytest.raises(SweepError) as e:
        spec.load(p)
    assert (e.value.key, e.value.line) == (key, line)
    assert words in str(e.value) and str(p) in str(e.value)
    assert isinstance(e.value, nutarm.ParseError)


def test_bad_toml_gives_its_line(tmp_path):
    p = edit(tmp_path, "count = 8", "count = = 8")
    with pytest.raises(SweepError, match="line 12"):
        spec.load(p)


@pytest.mark.parametrize("method", ["sobol", "random", "grid"])
def test_sampling_is_seeded_and_inside_the_ranges(tmp_path, method):
    s = spec.load(edit(tmp_path, '"sobol"', f'"{method}"'))
    a, b = sampling.sample(s), sampling.sample(s)
    np.testing.assert_array_equal(a, b)
    lo = np.array([s.variables[n][0] for n in s.names])
    hi = np.array([s.variables[n][1] for n in s.names])
    assert np.all((a >= lo) & (a <= hi))
    # A grid of ⌈8^(1/4)⌉ = 2 levels per variable: every corner once.
    assert len(a) == (16 if method == "grid" else 8)
    assert len(np.unique(a, axis=0)) == len(a)


def test_nut_arm_limits_set_the_slider_travel():
    arm = nutarm.nut_arm(limits=[[-3, 3], [-1.5, 1.5], [0, 0.4], [-3, 3]])
    assert arm.limits[2].tolist() == [0, 0.4]
    # Nothing else changes: the same poses as the default arm.
    q = np.array([0.3, 0.2, 0.1, -0.4])
    np.testing.assert_array_equal(arm.fk(q), nutarm.nut_arm().fk(q))
    with pytest.raises(nutarm.NutarmError, match="lower limit must not exceed"):
        nutarm.nut_arm(limits=[[-3, 3], [-1.5, 1.5], [0.5, 0.4], [-3, 3]])
    with pytest.raises(nutarm.ShapeError, match="limits has 3 values"):
        nutarm.nut_arm(limits=[[-3, 3], [-1.5, 1.5], [0, 0.4]])


def brute_front(values: np.ndarray) -> set[int]:
    n = len(values)
    return {
        i for i in range(n) if not any(pareto.dominates(values[j], values[i]) for j in range(n))
    }


objective_rows = st.lists(
    st.lists(
        st.one_of(st.sampled_from([0.0, 1.0, 2.0, np.nan]), st.floats(0, 3)),
        min_size=4,
        max_size=4,
    ),
    min_size=1,
    max_size=25,
)


@given(objective_rows)
def test_front_is_the_brute_force_front(rows):
    rows = np.array(rows)
    values = pareto.objectives(rows[:, 0], rows[:, 1], rows[:, 2:])
    assert set(pareto.front(values).tolist()) == brute_front(values)


def test_empty_effort_is_worse_than_any_number():
    # Same coverage and length; the second has no feasible nut's effort for joint 0.
    values = pareto.objectives(
        np.array([0.5, 0.5]), np.array([2.0, 2.0]), np.array([[1e9], [np.nan]])
    )
    assert pareto.front(values).tolist() == [0]


def fixed_design_sweep(tmp_path, scenes: list[str]) -> Path:
    seed_arm = {k: (v, v) for k, v in spec.SEED_DESIGN.items()}
    p = tmp_path / "seed.toml"
    p.write_text(spec.text(seed_arm, [SCENES / s for s in scenes], method="random", count=1))
    return p


def test_a_written_sweep_reads_back(tmp_path):
    ranges = {"L0": (0.3, 0.7), "travel": (0.4, 1.2)}
    scene = SCENES / "flange.toml"
    p = tmp_path / "written.toml"
    p.write_text(spec.text(ranges, [scene], method="grid", count=9, seed=3))
    s = spec.load(p)
    assert (s.variables, s.method, s.count, s.seed) == (ranges, "grid", 9, 3)
    assert s.scenes == (scene,)


def test_the_seeds_design_alone_reproduces_check_tasks(tmp_path):
    names = ["flange.toml", "under_shelf.toml", "engine_bay.toml"]
    result = sweep(fixed_design_sweep(tmp_path, names), out=tmp_path / "out")
    arm = nutarm.nut_arm()
    tasks = [r for s in names for r in arm.check_tasks(nutarm.Scene.load(SCENES / s))]
    feasible = np.array([r.feasible for r in tasks])
    assert 0 < feasible.sum() < len(tasks)  # partly reachable: the test can tell
    row = result.rows[0]
    assert result.column("coverage")[0] == feasible.sum() / len(tasks)
    efforts = np.abs(np.array([r.efforts for r in tasks if r.feasible])).max(axis=0)
    cols = [result.columns.index(f"effort_{j}") for j in arm.joint_names]
    np.testing.assert_array_equal(row[cols], efforts)  # exactly, bit for bit
    assert result.column("length")[0] == 0.5 + 1.1 + 1.0 + 0.5
    # The seed's row in the summary is the same design.
    np.testing.assert_array_equal(result.seed, row)
    assert "The seed&#x27;s arm tightens" in (tmp_path / "out" / "summary.html").read_text()


def test_pareto_csv_by_brute_force(tmp_path):
    result = sweep(write(tmp_path), out=tmp_path / "out")
    v = len(result.columns) - 6
    values = pareto.objectives(result.rows[:, v], result.rows[:, -1], result.rows[:, v + 1 : -1])
    lines = (tmp_path / "out" / "pareto.csv").read_text().splitlines()[1:]
    assert {int(line.split(",")[0]) for line in lines} == brute_front(values)
    designs = (tmp_path / "out" / "designs.csv").read_text().splitlines()
    # Each header names its unit (issue 29, item 6).
    assert designs[0].split(",") == [
        "design",
        *(f"{n} [m]" for n in ("L0", "L1", "L3", "travel")),
        "coverage [1]",
        "effort_base_yaw [N·m]",
        "effort_shoulder_pitch [N·m]",
        "effort_boom_extension [N]",
        "effort_elbow_pitch [N·m]",
        "length [m]",
    ]
    assert len(designs) == 9
    summary = (tmp_path / "out" / "summary.html").read_text()
    assert "<th>effort_boom_extension [N]</th>" in summary


def test_the_summary_names_every_objective_it_ranks_on(tmp_path):
    """Coverage, every joint's effort (the base yaw's too, which the seed's arm does not
    need on a vertical bolt plane) and length (issue 29, item 9)."""
    result = sweep(write(tmp_path), out=tmp_path / "out")
    text = report.comparison(result)
    for joint in ("base yaw", "shoulder pitch", "boom extension", "elbow pitch"):
        assert f"{joint} effort" in text, text
    assert "shorter" in text or "longer" in text
    assert "% of these nuts" in text


def test_cli_writes_the_table_plot_and_summary(tmp_path, capsys):
    from nutarm.cli import main

    out = tmp_path / "out"
    assert main(["design", str(write(tmp_path)), "--out", str(out)]) == 0
    printed = capsys.readouterr()
    assert "The seed's arm tightens" in printed.out and "chunk" in printed.err
    for name in ("designs.csv", "pareto.csv", "pareto.png", "summary.html"):
        assert (out / name).stat().st_size > 0
    assert (out / "pareto.png").read_bytes()[:4] == b"\x89PNG"


def test_cli_bad_sweep_and_bad_dask_exit_2(tmp_path, capsys):
    from nutarm.cli import main

    bad = edit(tmp_path, "count = 8", "count = -1")
    assert main(["design", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "line 12, sampling.count" in capsys.readouterr().err
    good = write(tmp_path)
    assert main(["design", str(good), "--dask", "local:0", "--out", str(tmp_path / "o")]) == 2
    assert "at least one worker" in capsys.readouterr().err
