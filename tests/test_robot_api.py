"""What Robot gives its callers so that they need not re-derive it: mass positions,
equality, pickling, a repr naming the model's source; and typed errors for bad options."""

import math
import multiprocessing
import pickle
from pathlib import Path

import numpy as np
import pytest

import nutarm


def test_mass_positions_are_the_link_frames_applied_to_the_masses(arm, random_q):
    """Independently of the core's walk: each link frame from fk_frames times the mass's
    position in that link's frame (link 0 is the base)."""
    q = random_q[:50]
    got = arm.mass_positions(q)
    assert got.shape == (50, len(arm.masses), 3)
    frames = arm.fk_frames(q)
    for k, (link, com) in enumerate((m.link, m.com) for m in arm.masses):
        pose = np.broadcast_to(np.eye(4), (50, 4, 4)) if link == 0 else frames[:, link - 1]
        want = pose[:, :3, :3] @ np.array(com) + pose[:, :3, 3]
        np.testing.assert_allclose(got[:, k], want, atol=1e-12)
    # The tool point mass sits on the tool origin; one configuration gives (masses, 3).
    np.testing.assert_allclose(arm.mass_positions(q[0])[2], arm.fk(q[0])[:3, 3], atol=1e-12)
    # The potential energy is −Σ m g·p over those positions.
    mass = np.array([m.mass for m in arm.masses])
    v = -(mass * (got @ np.array([0, 0, -9.81]))).sum(axis=1)
    np.testing.assert_allclose(v, arm.potential_energy(q), atol=1e-12)


def test_mass_positions_of_an_arm_without_masses_are_empty():
    bare = nutarm.nut_arm(masses=(0.0, 0.0, 0.0)).with_masses([])
    assert bare.mass_positions(np.zeros((3, 4))).shape == (3, 0, 3)


def test_robots_compare_by_their_chains():
    assert nutarm.nut_arm() == nutarm.nut_arm()
    assert nutarm.nut_arm() != nutarm.nut_arm((5, 11, 5))
    assert nutarm.nut_arm() != "nut arm"
    with pytest.raises(TypeError):
        hash(nutarm.nut_arm())


def _fk_in_worker(args):
    robot, q = args
    return robot.fk(q)


@pytest.mark.parametrize(
    "robot",
    [nutarm.nut_arm(), nutarm.nut_arm((5, 11, 5), (1, 2, 3))],
    ids=["nut arm", "seed lengths"],
)
def test_robots_pickle_exactly(robot, random_q):
    back = pickle.loads(pickle.dumps(robot))
    assert back == robot and repr(back) == repr(robot)
    q = random_q[:20]
    assert np.array_equal(back.fk(q), robot.fk(q))
    assert np.array_equal(back.gravity_torques(q), robot.gravity_torques(q))


def test_helical_and_urdf_robots_pickle_too(tmp_path):
    helical = nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0.01]], np.eye(4), limits=[[-1, 1]])
    assert helical.pitches == [pytest.approx(0.01)]
    assert pickle.loads(pickle.dumps(helical)) == helical
    path = tmp_path / "arm.urdf"
    path.write_text(nutarm.nut_arm().to_urdf("arm"))
    urdf = nutarm.Robot.from_urdf(str(path))
    assert pickle.loads(pickle.dumps(urdf)) == urdf


def test_a_pickled_robot_keeps_inertias_limits_frames_and_collision_geometry(random_q):
    arm = nutarm.nut_arm(efforts=[20, 30, 50, 5], velocities=[1, 1, 0.5, None])
    tool = arm.with_tool(np.diag([1.0, 1.0, 1.0, 1.0]) + np.eye(4, k=3) * 0.1)
    scene = nutarm.Scene.load(Path(__file__).parents[1] / "scenes" / "engine_bay.toml")
    for robot in (arm, tool):
        back = pickle.loads(pickle.dumps(robot))
        q = random_q[:50]
        qd = np.ones_like(q)
        np.testing.assert_array_equal(back.effort_limits, robot.effort_limits)
        np.testing.assert_array_equal(back.velocity_limits, robot.velocity_limits)
        assert back.link_names == robot.link_names
        np.testing.assert_array_equal(
            back.inverse_dynamics(q, qd, qd), robot.inverse_dynamics(q, qd, qd)
        )
        np.testing.assert_array_equal(back.fk(q), robot.fk(q))
        np.testing.assert_array_equal(back.distance(q, scene), robot.distance(q, scene))
        np.testing.assert_array_equal(back.collides(q, scene), robot.collides(q, scene))
        assert sorted((p.link1, p.link2) for p in back.disabled_collision_pairs) == sorted(
            (p.link1, p.link2) for p in robot.disabled_collision_pairs
        )


def test_robots_go_to_worker_processes(random_q):
    arm = nutarm.nut_arm()
    q = random_q[:4]
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        (poses,) = pool.map(_fk_in_worker, [(arm, q)])
    assert np.array_equal(poses, arm.fk(q))


def test_repr_names_the_source(tmp_path):
    assert "source=nut_arm(lengths=(0.5, 1.1, 0.5)" in repr(nutarm.nut_arm())
    path = tmp_path / "arm.urdf"
    path.write_text(nutarm.nut_arm().to_urdf("arm"))
    assert f"from_urdf('{path}', tip='tool')" in repr(nutarm.Robot.from_urdf(str(path), tip="tool"))
    assert "from_dh(convention='modified'" in repr(
        nutarm.Robot.from_dh([[0, 0, 0, 0]], convention="modified", joint_types="R")
    )


def test_closed_form_batch_repr():
    arm = nutarm.nut_arm()
    b = arm.ik_closed_form_batch(np.array([[1.2, 0.3, 1.0], [9.0, 0.0, 0.0]]))
    assert repr(b) == "ClosedFormBatch(2 positions, 1 solved)"
    poses = arm.fk(np.zeros((3, 4)))
    assert repr(arm.ik_closed_form_batch(poses)) == "ClosedFormBatch(3 poses, 3 solved)"


@pytest.mark.parametrize("option", ["restarts", "seed", "max_iterations"])
def test_negative_counts_are_typed_errors_naming_the_option(option):
    arm = nutarm.nut_arm()
    with pytest.raises(nutarm.NutarmError, match=f"^{option} = -1: give a whole number"):
        arm.ik([1.2, 0.3, 1.0], task="position", **{option: -1})
    with pytest.raises(nutarm.NutarmError, match=f"^{option} = -1"):
        arm.ik_batch(np.array([[1.2, 0.3, 1.0]]), task="position", **{option: -1})


def test_fk_of_none_says_none():
    with pytest.raises(TypeError, match="q must be an array of real numbers; got None"):
        nutarm.nut_arm().fk(None)


def test_ik_methods_on_another_arm_speak_of_the_method_not_the_closed_form():
    planar = nutarm.Robot.from_poe(
        [[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -1, 0]],
        np.array([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]),
    )
    for method in ["gradient", "newton"]:
        with pytest.raises(nutarm.NutarmError) as e:
            planar.ik([1.0, 1.0, 0.0], task="position", method=method)
        text = str(e.value)
        assert f"method='{method}'" in text and "closed form" not in text
    with pytest.raises(nutarm.ModelError) as e:
        planar.ik_gradient([1.0, 1.0, 0.0])
    assert "Revolute" not in str(e.value) and "2 (revolute, revolute)" in str(e.value)


def test_position_ik_says_nothing_of_an_orientation():
    arm = nutarm.nut_arm()
    r = arm.ik([1.2, 0.3, 1.0], task="position")
    assert r.converged and "orientation" not in r.reason
    pose = arm.ik(arm.fk([0.1, 0.2, 0.3, 0.4]), task="pose")
    assert "orientation error" in pose.reason


def test_many_solutions_of_a_redundant_task_are_called_a_family():
    arm = nutarm.nut_arm()
    r = arm.ik([1.2, 0.3, 1.0], task="position", all_solutions=True, restarts=10)
    assert "continuous family" in r.solutions_summary
    assert "1 degree of freedom free" in r.solutions_summary and "11 starts" in r.solutions_summary
    exact = arm.ik(arm.fk([0.1, 0.2, 0.3, 0.4]), task="pose", all_solutions=True, restarts=5)
    assert exact.solutions_summary.endswith("distinct solution found over 6 starts") or (
        "distinct solutions found over 6 starts" in exact.solutions_summary
    )
    assert math.isfinite(exact.position_error)
