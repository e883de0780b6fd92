"""Inverse kinematics from Python, checked against independent computations: the nut arm
built through its DH table (a second door into the same arm), a NumPy re-implementation
of the seed's gradient descent, and the joint values that made each target.

Tolerances: 1e-9 m and 1e-9 rad (the issue's bar) for the closed form and for LM, whose
`converged` must mean exactly that; joint limits with 1e-9 slack.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import nutarm
from nutarm.builtin import nut_arm_dh
from nutarm.cli import main

TOL = 1e-9
ARM = nutarm.nut_arm()
DH = nut_arm_dh()  # FK through the modified-DH door, independent of the PoE screws
LIMITS = ARM.limits


def within_limits(q: np.ndarray) -> bool:
    return bool(np.all(q >= LIMITS[:, 0] - 1e-9) and np.all(q <= LIMITS[:, 1] + 1e-9))


def rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    """The angle of AᵀB by atan2 of its skew and symmetric parts (arccos would lose
    half the digits near 0)."""
    m = a[:3, :3].T @ b[:3, :3]
    skew = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    return float(math.atan2(np.linalg.norm(skew) / 2, (np.trace(m) - 1) / 2))


def random_q(rng: np.random.Generator, n: int) -> np.ndarray:
    return rng.uniform(LIMITS[:, 0], LIMITS[:, 1], size=(n, 4))


def in_arc(phi: float, a: float, b: float) -> bool:
    """phi on the closed arc from a to b (b ≥ a), with 1e-9 rad of slack at both ends."""
    d = (phi - a) % (2 * math.pi)
    return d <= b - a + 1e-9 or d >= 2 * math.pi - 1e-9


q_strategy = st.tuples(*(st.floats(lo, hi) for lo, hi in LIMITS)).map(np.array)


def test_closed_form_batch_inverts_fk_on_10000_targets():
    rng = np.random.default_rng(3)
    qs = random_q(rng, 10_000)
    poses = DH.fk(qs)
    # Full pose: unique, so it must give back q itself.
    b = ARM.ik_closed_form_batch(poses)
    assert b.reachable.all()
    assert np.abs(b.q - qs).max() < 1e-7
    assert b.orientation_error.max() < TOL
    reached = DH.fk(b.q)
    assert np.linalg.norm(reached[:, :3, 3] - poses[:, :3, 3], axis=1).max() < TOL
    # Position only: the family's pick reaches the point within limits.
    b = ARM.ik_closed_form_batch(poses[:, :3, 3])
    assert b.reachable.all() and b.status == ["solved"] * len(qs)
    assert np.all(b.q >= LIMITS[:, 0] - 1e-9) and np.all(b.q <= LIMITS[:, 1] + 1e-9)
    assert np.linalg.norm(DH.fk(b.q)[:, :3, 3] - poses[:, :3, 3], axis=1).max() < TOL
    # Position + pitch (the tool axis' elevation in the target's vertical plane).
    yaw = np.arctan2(poses[:, 1, 3], poses[:, 0, 3])
    x = poses[:, :3, 0]
    pitch = np.arctan2(x[:, 2], x[:, 0] * np.cos(yaw) + x[:, 1] * np.sin(yaw))
    b = ARM.ik_closed_form_batch(poses[:, :3, 3], pitch=pitch)
    assert b.reachable.all()
    reached = DH.fk(b.q)
    assert np.linalg.norm(reached[:, :3, 3] - poses[:, :3, 3], axis=1).max() < TOL
    assert np.linalg.norm(reached[:, :3, 0] - x, axis=1).max() < TOL


@settings(derandomize=True, max_examples=200, deadline=None)
@given(q_strategy)
def test_closed_form_reports_every_branch_and_the_pitch_family(q):
    pose = DH.fk(q)
    p = pose[:3, 3]
    result = ARM.ik_closed_form(p)
    assert result.task == "position" and result.reachable
    assert np.linalg.norm(DH.fk(result.q)[:3, 3] - p) < TOL
    # q's own tool pitch lies in an allowed interval of its branch.
    yaw = math.atan2(p[1], p[0])
    x = pose[:3, 0]
    phi = math.atan2(x[2], x[0] * math.cos(yaw) + x[1] * math.sin(yaw))
    side = "front" if abs(math.remainder(q[0] - yaw, 2 * math.pi)) < 1e-6 else "back"
    arcs = result.pitch_intervals[side]
    assert any(in_arc(phi, a, b) for a, b in arcs), (phi, arcs)
    # With that pitch, q is one of the (two) branches and every branch reaches p.
    with_pitch = ARM.ik_closed_form(p, pitch=phi)
    assert [b.branch for b in with_pitch.branches] == ["front", "back"]
    assert any(b.within_limits and np.allclose(b.q, q, atol=1e-7) for b in with_pitch.branches)
    for b in with_pitch.branches:
        assert np.linalg.norm(DH.fk(b.q, limits="ignore")[:3, 3] - p) < TOL
        assert b.within_limits == within_limits(b.q)
        assert (b.blocked_by is None) == b.within_limits


@settings(derandomize=True, max_examples=150, deadline=None)
@given(q_strategy)
def test_lm_converged_means_within_tolerance(q):
    pose = DH.fk(q)
    for task, target in [("pose", pose), ("position", pose[:3, 3]), ("axis", pose)]:
        r = ARM.ik(target, task=task)
        assert r.converged, (task, r.reason)
        assert within_limits(r.q)
        reached = DH.fk(r.q)
        assert np.linalg.norm(reached[:3, 3] - pose[:3, 3]) <= TOL
        if task == "pose":
            assert rotation_angle(reached, pose) <= TOL
        if task == "axis":
            assert np.linalg.norm(reached[:3, 0] - pose[:3, 0]) <= 2 * TOL


def test_lm_batch_matches_single_solves_and_releases_every_row():
    rng = np.random.default_rng(5)
    poses = DH.fk(random_q(rng, 300))
    b = ARM.ik_batch(poses)
    assert len(b) == 300 and b.converged.all()
    single = ARM.ik(poses[7])
    assert np.allclose(b.q[7], single.q, atol=1e-12)
    pos = ARM.ik_batch(poses[:, :3, 3], task="position")
    assert pos.converged.all()
    assert np.linalg.norm(DH.fk(pos.q)[:, :3, 3] - poses[:, :3, 3], axis=1).max() <= TOL
    axis = ARM.ik_batch(poses[:, :3, 3], task="axis", axis=poses[:, :3, 0])
    assert axis.converged.all()


def test_numeric_solutions_are_all_closed_form_branches():
    rng = np.random.default_rng(11)
    for q in random_q(rng, 20):
        pose = DH.fk(q)
        r = ARM.ik(pose, task="axis", all_solutions=True, restarts=40, seed=2)
        yaw = math.atan2(pose[1, 3], pose[0, 3])
        x = pose[:3, 0]
        phi = math.atan2(x[2], x[0] * math.cos(yaw) + x[1] * math.sin(yaw))
        closed = [
            b.q for b in ARM.ik_closed_form(pose[:3, 3], pitch=phi).branches if b.within_limits
        ]
        assert r.solutions
        for s in r.solutions:
            assert any(np.allclose(s, c, atol=1e-6) for c in closed), (s, closed)


def seed_gradient_descent(
    target, lengths=(5.0, 11.0, 5.0), rate=1e-3, threshold=1e-4, max_iterations=10**6
):
    """The seed's method written out in NumPy (its Eq. 1-5, with ∂z/∂θ1 corrected)."""
    l0, l1, l3 = lengths
    goal = np.array([math.hypot(target[0], target[1]), target[2]])

    def x(t):
        a, b, c = t
        return np.array(
            [
                (l1 + b) * math.cos(a) + l3 * math.cos(a + c),
                l0 + (l1 + b) * math.sin(a) + l3 * math.sin(a + c),
            ]
        )

    def jac(t):
        a, b, c = t
        return np.array(
            [
                [
                    -(l1 + b) * math.sin(a) - l3 * math.sin(a + c),
                    math.cos(a),
                    -l3 * math.sin(a + c),
                ],
                [(l1 + b) * math.cos(a) + l3 * math.cos(a + c), math.sin(a), l3 * math.cos(a + c)],
            ]
        )

    yaw = math.atan2(target[1], target[0])
    t = np.zeros(3)
    history, iterates = [np.linalg.norm(x(t) - goal)], [np.array([yaw, *t])]
    while True:
        new = t - rate * jac(t).T @ (x(t) - goal)
        step, t = np.linalg.norm(new - t), new
        history.append(np.linalg.norm(x(t) - goal))
        iterates.append(np.array([yaw, *t]))
        if step < threshold or len(iterates) > max_iterations:
            return iterates[-1], history, np.array(iterates)


def test_the_seeds_gradient_descent_on_its_own_target():
    seed_arm = nutarm.nut_arm(lengths=(5, 11, 5))
    r = seed_arm.ik_gradient([16, 0, 6])
    q, history, _ = seed_gradient_descent([16, 0, 6])
    assert r.method == "gradient" and r.stop == "threshold"
    assert r.iterations == len(history) - 1
    assert np.allclose(r.q, q, atol=1e-12)
    assert np.allclose(r.history, history, atol=1e-12)
    # The seed's rule bounds the step, not the error: it stops ~3 cm off, not converged.
    assert not r.converged
    assert r.position_error == pytest.approx(np.linalg.norm(seed_arm.fk(r.q)[:3, 3] - [16, 0, 6]))
    assert 1e-3 < r.position_error < 0.1
    # LM and the closed form reach the same target exactly.
    lm = seed_arm.ik([16, 0, 6], task="position")
    assert lm.converged and lm.position_error <= TOL
    cf = seed_arm.ik_closed_form([16, 0, 6])
    assert np.linalg.norm(seed_arm.fk(cf.q)[:3, 3] - [16, 0, 6]) < 1e-9 * 16
    # Stopping on the error instead runs until the error is below the threshold.
    e = seed_arm.ik_gradient([16, 0, 6], gradient_stop="error")
    assert e.history[-1] < 1e-4 < e.history[-2]


def test_the_gradient_method_records_every_iterate_on_request():
    seed_arm = nutarm.nut_arm(lengths=(5, 11, 5))
    plain = seed_arm.ik_gradient([16, 0, 6])
    assert plain.q_history is None
    r = seed_arm.ik_gradient([16, 0, 6], record_q_history=True)
    _, _, iterates = seed_gradient_descent([16, 0, 6])
    assert r.q_history.shape == (r.iterations + 1, 4) == iterates.shape
    np.testing.assert_allclose(r.q_history, iterates, atol=1e-12)
    np.testing.assert_array_equal(r.q_history[-1], r.q)
    # threshold=0 runs the whole budget: the seed's θ̂ region, iteration 1218.
    long = seed_arm.ik_gradient(
        [16, 0, 6],
        threshold=0,
        max_iterations=1300,
        record_q_history=True,
    )
    assert long.stop == "iteration limit" and long.q_history.shape == (1301, 4)
    _, _, iterates = seed_gradient_descent([16, 0, 6], threshold=0, max_iterations=1300)
    np.testing.assert_allclose(long.q_history, iterates, atol=1e-12)
    # The history is the forward kinematics' distance at each recorded q (target at yaw 0).
    reached = seed_arm.fk(long.q_history, limits="ignore")[:, :3, 3]
    np.testing.assert_allclose(
        np.linalg.norm(reached - [16, 0, 6], axis=1), long.history, atol=1e-12
    )
    # Levenberg–Marquardt keeps no per-iteration history: ik has no such option.
    with pytest.raises(TypeError, match="record_q_history"):
        seed_arm.ik([16, 0, 6], task="position", record_q_history=True)
    with pytest.raises(nutarm.NutarmError, match="threshold"):
        seed_arm.ik_gradient([16, 0, 6], threshold=-1)


def test_unreachable_targets_give_reasons_with_numbers():
    far = ARM.ik_closed_form([3.0, 0.0, 0.5])
    assert not far.reachable and far.q is None
    assert (
        "beyond the outer reach" in far.reason
        and "3.000000000" in far.reason
        and "2.600000000" in far.reason
    )
    near = ARM.ik_closed_form([0.2, 0.0, 0.5])
    assert "inside the inner reach" in near.reason and "0.600000000" in near.reason
    blocked = ARM.ik_closed_form([1.2, 0.3, 0.9], pitch=math.radians(-20))
    assert not blocked.reachable and "boom_extension" in blocked.reason
    assert [b.blocked_by for b in blocked.branches] == ["boom_extension", "shoulder_pitch"]
    lm = ARM.ik([3.0, 0.0, 0.5], task="position", restarts=2)
    assert not lm.converged and lm.stop != "converged"
    assert "not converged" in lm.reason
    assert lm.q[2] == pytest.approx(1.0)  # slider at its limit, not wrapped
    # A rolled tool orientation is not reachable by 4 joints: nearest one, and how far.
    pose = DH.fk([0.2, 0.3, 0.4, 0.5])
    roll = np.eye(4)
    roll[1:3, 1:3] = [[math.cos(0.3), -math.sin(0.3)], [math.sin(0.3), math.cos(0.3)]]
    cf = ARM.ik_closed_form(pose @ roll)
    assert cf.reachable and cf.orientation_error == pytest.approx(0.3, abs=1e-9)
    assert np.linalg.norm(DH.fk(cf.q)[:3, 3] - pose[:3, 3]) < TOL


@pytest.mark.parametrize(
    "q",
    [
        [0.4, math.pi / 2, 0.5, -0.7],  # boom straight up
        [1.0, 0.3, 0.0, 0.4],  # slider at 0
        [-0.6, 0.2, 1.0, 0.0],  # fully stretched
        [0.7, math.pi / 2, 0.3, 0.0],  # tool on the base axis
        [math.pi, 0.1, 0.2, 0.3],  # yaw exactly π
    ],
)
def test_singular_targets_never_give_nan(q):
    pose = DH.fk(q)
    for result in [ARM.ik_closed_form(pose[:3, 3]), ARM.ik_closed_form(pose)]:
        assert result.reachable
        assert np.isfinite(result.q).all()
        assert np.linalg.norm(DH.fk(result.q)[:3, 3] - pose[:3, 3]) < TOL
    for task in ["pose", "position"]:
        r = ARM.ik(pose if task == "pose" else pose[:3, 3], task=task)
        assert np.isfinite(r.q).all() and np.isfinite(r.position_error)


def test_on_the_base_axis_the_yaw_is_free_and_said_so():
    p = DH.fk([0.0, math.pi / 2, 0.3, 0.0])[:3, 3]
    r = ARM.ik_closed_form(p, q_near=[1.2, 1.5, 0.3, 0.0])
    assert r.yaw_free and r.q[0] == pytest.approx(1.2)


def test_bad_input_raises_typed_errors():
    with pytest.raises(nutarm.ShapeError, match="target has shape"):
        ARM.ik([1.0, 2.0])
    with pytest.raises(nutarm.NonFiniteError, match=r"target\[1\] = (?i:nan)"):
        ARM.ik([1.0, float("nan"), 0.5], task="position")
    with pytest.raises(nutarm.NutarmError, match="task='orbit'"):
        ARM.ik([1.0, 0.0, 0.5], task="orbit")
    with pytest.raises(nutarm.NutarmError, match="needs the approach direction"):
        ARM.ik([1.0, 0.0, 0.5], task="axis")
    with pytest.raises(nutarm.NutarmError, match="method='gradient'"):
        ARM.ik(np.eye(4), task="pose", method="gradient")
    with pytest.raises(nutarm.ShapeError, match="q0 has 3 values"):
        ARM.ik([1.0, 0.0, 0.5], task="position", q0=[0, 0, 0])
    squashed = np.diag([1.0, 2.0, 1.0, 1.0])
    for solve in [ARM.ik, ARM.ik_closed_form]:
        with pytest.raises(nutarm.NutarmError, match="not a rotation"):
            solve(squashed)
    planar = nutarm.Robot.from_poe(
        [[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -1, 0]],
        np.array([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]),
    )
    with pytest.raises(nutarm.ModelError, match="nut-arm-shaped"):
        planar.ik_closed_form([1.0, 1.0, 0.0])
    # LM works for that arm all the same.
    r = planar.ik([1.0, 1.0, 0.0], task="position")
    assert r.converged and np.linalg.norm(planar.fk(r.q)[:3, 3] - [1, 1, 0]) <= TOL


def test_cli_prints_every_branch_and_json(capsys):
    assert main(["ik", "1.2", "0.3", "0.9", "--pitch", "100", "--all"]) == 0
    out = capsys.readouterr().out
    assert "front" in out and "back" in out and "shoulder_pitch" in out
    assert main(["ik", "1.2", "0.3", "0.9", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    q = np.array(record["q"])
    q[[0, 1, 3]] = np.radians(q[[0, 1, 3]])
    assert np.linalg.norm(DH.fk(q)[:3, 3] - [1.2, 0.3, 0.9]) < TOL
    assert set(record["pitch_intervals"]) == {"front", "back"}
    assert main(["ik", "3", "0", "0.5"]) == 1
    assert "beyond the outer reach" in capsys.readouterr().out
    assert main(["ik", "1.2", "0.3", "0.9", "--numeric", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["converged"] is True
