"""`nutarm job` and `nutarm size --job`: the order per pass, cycle and per-pass times,
the transfer matrix, the hand-over files; infeasible nuts an answer (exit 1) unless
skipped on request; bad input a one-line usage error (exit 2)."""

import json
from pathlib import Path

import pytest

from nutarm.cli import main
from nutarm.export import read_csv

ROOT = Path(__file__).resolve().parents[1]
JOB = str(ROOT / "scenes/flange_job.toml")
LIMITS = ["--velocities", "1", "1", "0.5", "2", "--accelerations", "2", "2", "1", "4"]
LIMITS += ["--efforts", "60", "60", "80", "30", "--from", "0", "30", "0", "-30"]
FOUR = ["--nuts", "bolt0", "bolt2", "bolt4", "bolt6"]


def test_a_job_prints_its_order_times_and_matrix_and_writes_the_files(tmp_path, capsys):
    args = ["job", JOB, *FOUR, "--passes", "30", "100", "--check-pass", *LIMITS]
    assert main([*args, "--dwell", "0.5", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "star job of 4 nuts, 12 tightenings" in out
    assert "pass 1 at 30 %: bolt0 bolt4 bolt2 bolt6" in out
    assert "pass 3 at 100 % (check): bolt0 bolt2 bolt4 bolt6" in out
    assert "cycle time" in out and "transfer times, s" in out and "park" in out
    for name in ("job.html", "trajectory.csv", "job.json", "trajectory.yaml"):
        assert (tmp_path / name).stat().st_size > 0
    assert len(read_csv(tmp_path / "trajectory.csv").t) > 100
    page = (tmp_path / "job.html").read_text()
    assert page.count("data:image/png;base64,") == 3 and "<script" not in page


def test_json_has_the_numbers(capsys):
    assert (
        main(
            [
                "job",
                JOB,
                *FOUR,
                "--pattern",
                "optimize",
                "--passes",
                "100",
                "--no-check-pass",
                *LIMITS,
                "--json",
            ]
        )
        == 0
    )
    doc = json.loads(capsys.readouterr().out)
    assert doc["pattern"] == "optimize" and len(doc["order"]) == 1
    assert sum(doc["pass_s"]) <= doc["duration_s"]
    assert doc["transfer_s"]["from"][0] == "start" and doc["transfer_s"]["to"][-1] == "park"
    assert doc["transfer_s"]["times"][1][0] is None  # a seat to itself


def test_infeasible_nuts_are_an_answer_and_skipped_only_on_request(capsys):
    flange = str(ROOT / "scenes/flange.toml")
    assert main(["job", flange, "--passes", "100", *LIMITS[:-5]]) == 1
    out = capsys.readouterr().out
    assert out.startswith("6 nuts cannot be tightened") and "bolt0: the tool axis" in out
    assert main(["job", flange, "--passes", "100", "--skip-infeasible", *LIMITS[:-5]]) == 0
    out = capsys.readouterr().out
    assert "pass 1 at 100 %: bolt6 bolt2" in out and "skipped bolt0" in out


def test_size_over_the_job(capsys):
    cat = str(ROOT / "catalogues/example_drives.toml")
    args = ["size", JOB, "--job", *LIMITS, "--dwell", "0.2", "--catalogue", cat, "--json"]
    assert main(args) == 0
    doc = json.loads(capsys.readouterr().out)
    base = doc["joints"][0]
    # The base yaw holds each vertical bolt's 25 N·m at full torque.
    assert base["holding_effort"] == pytest.approx(25.0, rel=1e-9)
    assert base["rms_effort"] < base["peak_effort"]


@pytest.mark.parametrize(
    "args, words",
    [
        (["--name", "nope"], "no [[job]] named 'nope'"),
        (["--passes", "120"], "passes[0] = 1.2"),
        (["--nuts", "bolt9"], "bolt9"),
    ],
)
def test_bad_input_is_one_line(args, words, capsys):
    assert main(["job", JOB, *args, *LIMITS]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert any(words in line for line in err)
