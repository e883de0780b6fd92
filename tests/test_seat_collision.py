"""`robot.seat_collision`: the task check's collision verdict at one posture, and the
viewer colouring by it. A socket seated on its nut touches it (robot.collides says so)
without colliding (check_task finds no collision there); past the nut's `seat` it does.

The depth is checked against a closed form: the socket's flat end (radius 0.02 m) over
the flat face of a nut cylinder of radius r = 0.015 m, tilted by the misalignment θ
about the seat point, sinks the face's rim r·sin θ into the socket."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from viewer_helpers import viewing

import nutarm

SCENES = Path(__file__).resolve().parent.parent / "scenes"
NUT_RADIUS = 0.015  # the nut cylinders of scenes/flange.toml and its wobble variant


@pytest.fixture(scope="module")
def arm():
    return nutarm.nut_arm(efforts=[20, 20, 50, 5])


@pytest.fixture(scope="module")
def wobble():
    return nutarm.Scene.load(SCENES / "tasks" / "flange_wobble.toml")


def test_a_seated_socket_touches_its_nut_without_colliding(arm, wobble):
    for name in ("bolt1", "bolt3"):  # 5.3° off the arm's plane; 3 mm of seat
        r = arm.check_task(wobble, name)
        assert r.feasible and "collision" not in r.failures
        depth = NUT_RADIUS * math.sin(r.misalignment)
        assert float(arm.distance(r.q, wobble)) == pytest.approx(-depth, abs=1e-7)
        assert arm.collides(r.q, wobble)  # contact, as robot.collides sees it
        assert arm.seat_collision(list(r.q), wobble, name) is None


def test_past_the_seat_it_is_a_collision_with_its_depth(arm, wobble):
    r = arm.check_task(wobble, "bolt1")
    nut = wobble.nut("bolt1")
    depth = NUT_RADIUS * math.sin(r.misalignment)  # 1.39 mm
    tight = nutarm.Scene.load(SCENES / "tasks" / "flange_wobble.toml")
    tight.add_nut("tight", nut.position, nut.axis, seat=0.001)  # less seat than the depth
    hit = arm.seat_collision(list(r.q), tight, "tight")
    assert hit is not None
    assert (hit["part"], hit["link"], hit["other"]) == ("socket", "forearm", "'nut1'")
    assert hit["depth"] == pytest.approx(depth, abs=1e-7)
    assert hit["reason"] == "socket hits 'nut1' (0.001 m deep)"
    # check_task on that nut calls the same posture a collision, with the same part.
    want = arm.check_task(tight, "tight")
    assert "collision" in want.candidates[0].failures or not want.candidates[0].feasible


def test_the_body_is_never_excused(arm, wobble):
    """The slider through the flange is a collision whatever the seat."""
    q = [0.0, 0.1, 0.9, 0.0]
    names = {p["shape"] for p in arm.contacts(q, wobble)}
    assert "slider" in names
    hit = arm.seat_collision(q, wobble, "bolt1")
    assert hit is not None and hit["part"] in names - {"socket"} and hit["depth"] > 0.1


def test_bad_arguments_are_named(arm, wobble):
    with pytest.raises(nutarm.NutarmError, match="no nut named 'nope'"):
        arm.seat_collision([0, 0, 0, 0], wobble, "nope")
    with pytest.raises(nutarm.NutarmError, match="4"):
        arm.seat_collision([0, 0, 0], wobble, "bolt1")
    with pytest.raises(nutarm.NutarmError, match="(?i)nan|finite"):
        arm.seat_collision([0, math.nan, 0, 0], wobble, "bolt1")


def test_the_viewer_colours_only_what_the_task_check_calls_a_collision(arm, wobble):
    with viewing(arm, wobble) as v:
        v.task.pick.value = "bolt1"
        r = v.task.check_task()
        assert r.feasible
        assert v.robot_nodes.red_links() == set()
        assert v.readout.collides is False and v.readout.distance < 0  # contact only
        assert "clear (touching only where the socket seats)" in v.status.clearance.content
        # Slid 5 mm further along the boom the socket digs into the nut past its seat.
        v.q = r.q + np.array([0, 0, 0.005, 0])
        assert v.readout.collides and "socket hits 'nut1'" in v.status.clearance.content
        assert v.robot_nodes.red_links() == {arm.dof}  # the socket's link
        # With no nut picked, every contact is drawn, the seat's too (robot.collides).
        v.select_nut(None)
        v.q = r.q
        assert v.readout.collides and v.robot_nodes.red_links() == {arm.dof}
        assert "seats" not in v.status.clearance.content


def test_a_probe_answers_as_seat_collision_along_a_drag():
    # The viewer's drag path: one SeatProbe per (robot, scene, nut), called per frame,
    # against seat_collision (which makes everything afresh) at every frame of a drag
    # from the seated posture out through the scene.
    arm = nutarm.nut_arm()
    scene = nutarm.Scene.load(Path(__file__).resolve().parents[1] / "scenes" / "under_shelf.toml")
    nut = scene.nuts[0].name
    seated = np.asarray(arm.check_task(scene, nut).candidates[0].q)
    far = np.array([1.0, 0.4, 0.2, -1.0])
    probe = arm.seat_probe(scene, nut)
    answers = []
    for s in np.linspace(0.0, 1.0, 25):
        q = list(seated + s * (far - seated))
        answers.append(probe(q))
        assert answers[-1] == arm.seat_collision(q, scene, nut)
    assert any(a is None for a in answers) and any(a is not None for a in answers)
