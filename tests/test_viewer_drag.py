"""The viewer's gizmo drag, server side (no browser): a reachable drag lands on its
target by the closed form or numeric IK without jumping, an unreachable one keeps the
posture and says why, an orientation the arm cannot take is reached as near as a pitch
scan finds, and the release snaps the gizmo to the tool."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from viewer_helpers import UR5, urdf_arm, viewing

import nutarm
from nutarm.viewer.poses import pose_of

SCENES = Path(__file__).resolve().parent.parent / "scenes"
TOL = 1e-6  # m and rotation-matrix entries: viser keeps poses as float64 arrays


def test_a_reachable_drag_lands_on_the_target_without_jumping():
    arm = nutarm.nut_arm()
    with viewing(arm) as v:
        v.q = [0.3, 0.4, 0.5, -0.5]
        path = [np.array([0.3, 0.4, 0.5, -0.5]) + s * np.array([0.4, -0.3, 0.3, 0.6])
                for s in np.linspace(0, 1, 25)]  # fmt: skip
        previous = v.q
        for q_path in path:
            target = arm.fk(q_path)
            assert v.drag_to(target)
            tool = arm.fk(v.q)
            assert np.linalg.norm(tool[:3, 3] - target[:3, 3]) < 1e-9
            # The 4-DOF arm keeps the target's tool axis (its x axis).
            assert np.linalg.norm(tool[:3, 0] - target[:3, 0]) < 1e-9
            assert arm.posture_gap(v.q, previous) < 0.2  # a step, not a branch jump
            previous = v.q
            assert np.all(v.q >= arm.limits[:, 0] - 1e-9) and np.all(v.q <= arm.limits[:, 1] + 1e-9)


def test_a_drag_by_numeric_ik_lands_on_the_target():
    ur5 = urdf_arm(UR5)
    with viewing(ur5) as v:
        q0 = np.array([0.2, -1.0, 1.2, -0.5, 0.8, 0.3])
        v.q = q0
        target = ur5.fk(q0 + 0.05)
        assert v.drag_to(target)
        np.testing.assert_allclose(ur5.fk(v.q), target, atol=1e-8)
        assert ur5.posture_gap(v.q, q0 + 0.05) < 1e-6  # the branch it started on


def test_an_unreachable_drag_keeps_the_posture_and_says_why():
    arm = nutarm.nut_arm()
    with viewing(arm) as v:
        v.q = [0.3, 0.4, 0.5, -0.5]
        before = v.q
        far = arm.fk(before)
        far[:3, 3] *= 3
        assert not v.drag_to(far)
        np.testing.assert_array_equal(v.q, before)
        assert "beyond the outer reach" in v.status.follow.content
        np.testing.assert_allclose(pose_of(v.robot_nodes.tool), arm.fk(before), atol=TOL)
        # The next reachable drag follows again and clears the message.
        assert v.drag_to(arm.fk(before))
        assert "not reached" not in v.status.follow.content


def test_an_unreachable_numeric_drag_keeps_the_posture():
    ur5 = urdf_arm(UR5)
    with viewing(ur5) as v:
        v.q = np.array([0.2, -1.0, 1.2, -0.5, 0.8, 0.3])
        before = v.q
        far = ur5.fk(before)
        far[:3, 3] = [3.0, 0.0, 0.5]  # the UR5 reaches under a metre
        assert not v.drag_to(far)
        np.testing.assert_array_equal(v.q, before)
        assert "not reached" in v.status.follow.content


def test_a_gizmo_drag_follows_and_the_release_snaps_the_gizmo_to_the_tool():
    from types import SimpleNamespace

    from nutarm.viewer.poses import place

    arm = nutarm.nut_arm()
    with viewing(arm) as v:
        v.q = [0.3, 0.4, 0.5, -0.5]
        target = arm.fk([0.35, 0.45, 0.55, -0.45])
        place(v.gizmo, target)  # the browser moved it
        v._dragged(SimpleNamespace(phase="update"))
        np.testing.assert_allclose(arm.fk(v.q)[:3, 3], target[:3, 3], atol=1e-9)
        far = target.copy()
        far[:3, 3] = [4.0, 0, 0]
        place(v.gizmo, far)
        v._dragged(SimpleNamespace(phase="update"))
        v._dragged(SimpleNamespace(phase="end"))
        np.testing.assert_allclose(pose_of(v.gizmo), arm.fk(v.q), atol=TOL)


def test_a_drag_to_an_orientation_the_arm_cannot_take_reaches_the_point_nearest_it():
    # The 4-DOF arm takes a 2-parameter family of orientations at a point; a gizmo turned
    # out of it is reached at the point with the nearest one, here checked by a scan of
    # the family's pitch (independent of the core's closed-form optimum).
    from scipy.spatial.transform import Rotation

    arm = nutarm.nut_arm()
    with viewing(arm) as v:
        v.q = [0.3, 0.4, 0.5, -0.5]
        target = arm.fk([0.32, 0.42, 0.52, -0.48])
        target[:3, :3] = Rotation.from_rotvec([0.2, 0.1, 0.0]).as_matrix() @ target[:3, :3]
        assert v.drag_to(target)
        tool = arm.fk(v.q)
        assert np.linalg.norm(tool[:3, 3] - target[:3, 3]) < 1e-9

        def off(rotation) -> float:
            return Rotation.from_matrix(rotation.T @ target[:3, :3]).magnitude()

        scanned = [
            off(arm.fk(b.q)[:3, :3])
            for pitch in np.linspace(-math.pi, math.pi, 721)
            for b in arm.ik_closed_form(target[:3, 3], pitch=float(pitch)).branches
            if b.within_limits
        ]
        assert off(tool[:3, :3]) <= min(scanned) + 1e-9
