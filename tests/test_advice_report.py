"""Advice as the Python face reports it (issue 22): length suggestions, re-checked here
on the arm `nut_arm(lengths=...)` builds; a typed reason for each failure a kind gave no
suggestion for; the posture where a blocked approach stops; the job's infeasible-nut
report carrying the suggestions (issue 24)."""

import json
from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm.cli import main

ROOT = Path(__file__).resolve().parents[1]
HUB = str(ROOT / "scenes/tasks/wheel_hub.toml")
PLINTH = str(ROOT / "scenes/tasks/plinth.toml")
# The job's motion limits (tests/test_job_cli.py's, without its start posture).
LIMITS = ["--velocities", "1", "1", "0.5", "2", "--accelerations", "2", "2", "1", "4"]
LIMITS += ["--efforts", "60", "60", "80", "30"]
REASONS = {
    "no_base_in_radius",
    "tolerance_over_right_angle",
    "failure_stays",
    "inner_reach",
    "not_nut_arm",
    "plane_fixed",
    "no_length_in_range",
}


def test_length_suggestions_remove_the_reach_failure_on_the_rebuilt_arm():
    scene = nutarm.Scene.load(HUB)
    arm = nutarm.nut_arm()
    lengths = {"L0": 0, "L1": 1, "L3": 2}
    seen = 0
    for nut in ["lug1", "lug3", "lug5"]:
        a = arm.advise(scene, nut)
        got = [s for s in a["suggestions"] if s["kind"] == "length"]
        assert got, a
        for s in got:
            new = [0.5, 1.1, 0.5]
            new[lengths[s["length"]]] = s["value"]
            assert s["value"] - s["by"] == pytest.approx([0.5, 1.1, 0.5][lengths[s["length"]]])
            r = nutarm.nut_arm(lengths=tuple(new)).check_task(scene, nut)
            assert s["fixes"] not in r.failures, (nut, s, r.reasons)
            seen += 1
    assert seen >= 3


def test_every_failure_without_a_suggestion_of_a_kind_says_why(capsys):
    assert main(["task", HUB, "--json"]) == 1
    rows = json.loads(capsys.readouterr().out)["nuts"]
    for row in rows:
        assert set(row) >= {"suggestions", "unsuggested"}
        for u in row["unsuggested"]:
            assert u["reason"] in REASONS and u["why"] and u["fixes"] in [*row["failures"], "all"]
    bracket = next(r for r in rows if r["nut"] == "bracket")
    # Its axis failure is the vertical plane's: no length moves that plane.
    assert {"kind": "length", "fixes": "axis", "reason": "plane_fixed"}.items() <= next(
        u for u in bracket["unsuggested"] if u["kind"] == "length" and u["fixes"] == "axis"
    ).items()
    # Printed, the reasons stand only where a failure got no change at all: a base pose
    # that removes every failure answers the bracket's.
    assert main(["task", HUB, "--nut", "bracket"]) == 1
    out = capsys.readouterr().out
    assert "try base" in out and "no length suggestion" not in out
    assert main(["task", PLINTH, "--nut", "long_approach"]) == 1
    out = capsys.readouterr().out
    assert "try " not in out and "no base suggestion for all: no base pose within" in out


def test_the_approach_stops_on_the_bolt_line_where_it_is_blocked():
    scene = nutarm.Scene.load(PLINTH)
    arm = nutarm.nut_arm()
    nut = scene.nut("long_approach")
    r = arm.check_task(scene, nut)
    assert r.failures == ["approach"]
    q = arm.approach_stop(scene, nut)
    tool = arm.fk(q)
    p, a = np.asarray(nut.position), np.asarray(nut.axis)
    out = tool[:3, 3] - p
    # On the bolt line (to the IK's tolerance), between the seat and the standoff.
    assert np.linalg.norm(out - (out @ a) * a) < 1e-6
    assert 0.0 < out @ a <= nut.standoff
    # The reason names the distance: the stop is there, to the 1 mm resolution.
    said = float(r.reasons[0].split("blocked ")[1].split(" m")[0])
    assert out @ a == pytest.approx(said, abs=1.5e-3)
    hit = arm.seat_collision(q, scene, nut)
    assert hit is not None and hit["other"] == "'lamp'"
    # A free approach, or a nut that fails at its seat, has no stop.
    assert arm.approach_stop(scene, "top") is None
    assert arm.approach_stop(scene, "far") is None


def test_the_job_s_infeasible_nuts_carry_their_suggestions(capsys):
    flange = str(ROOT / "scenes/flange.toml")
    assert main(["job", flange, "--passes", "100", "--json", *LIMITS]) == 1
    doc = json.loads(capsys.readouterr().out)
    assert doc["feasible"] is False and doc["infeasible"]
    for row in doc["infeasible"]:
        assert row["suggestions"] or row["unsuggested"], row
        for s in row["suggestions"]:
            assert s["kind"] in {"base", "tolerance", "effort", "limits", "travel", "length"}
    assert main(["job", flange, "--passes", "100", *LIMITS]) == 1
    out = capsys.readouterr().out
    assert "    try " in out or "    no " in out


def test_the_page_draws_a_blocked_nut_at_its_stop_with_the_contact_red(tmp_path):
    from nutarm.drawing import task_view

    scene = nutarm.Scene.load(PLINTH)
    arm = nutarm.nut_arm()
    nut = scene.nut("long_approach")
    r = arm.check_task(scene, nut)
    q, hit = task_view.failing_posture(arm, scene, nut, r)
    assert np.allclose(q, arm.approach_stop(scene, nut)) and not np.allclose(q, r.q)
    red = {d["name"] for d, _ in task_view._red(arm, scene, q, hit)}
    assert red == {hit["part"], "lamp"}
    # A nut that fails at its seat is drawn there; one out of reach has no posture.
    side = scene.nut("side")
    q, hit = task_view.failing_posture(arm, scene, side, arm.check_task(scene, side))
    assert np.allclose(q, arm.check_task(scene, side).q) and hit["other"] == "'bracket'"
    assert task_view.failing_posture(
        arm, scene, scene.nut("far"), arm.check_task(scene, "far")
    ) == (
        None,
        None,
    )
