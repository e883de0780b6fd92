"""The model's doors out: names, types, limits, home, masses, screws."""

import numpy as np
import pytest

import nutarm


def test_nut_arm_description(arm):
    assert arm.dof == 4
    assert arm.joint_names == ["base_yaw", "shoulder_pitch", "boom_extension", "elbow_pitch"]
    assert arm.joint_types == ["revolute", "revolute", "prismatic", "revolute"]
    assert np.allclose(np.degrees(arm.limits[[0, 1, 3]]), [[-180, 180], [-89, 90], [-179, 179]])
    assert np.array_equal(arm.limits[2], [0.0, 1.0])
    home = np.eye(4)
    home[:3, 3] = [1.6, 0, 0.5]
    assert np.abs(arm.home - home).max() < 1e-15
    l0, l1 = 0.5, 1.1
    expected = np.array(
        [[0, 0, 1, 0, 0, 0], [0, -1, 0, l0, 0, 0], [0, 0, 0, 1, 0, 0], [0, -1, 0, l0, 0, -l1]]
    )
    assert np.abs(arm.screws("space") - expected).max() < 1e-15
    assert [(m.link, m.mass) for m in arm.masses] == [(1, 0.05), (3, 0.10), (4, 0.05)]
    assert "base_yaw (revolute)" in repr(arm)


def test_with_masses_replaces_them(arm):
    heavy = arm.with_masses([(4, 2.0, (1.6, 0, 0.5))])
    tau = heavy.gravity_torques([0, 0, 0, 0])
    assert np.abs(tau - [0, 2.0 * 9.81 * 1.6, 0, 2.0 * 9.81 * 0.5]).max() < 1e-13
    assert len(arm.masses) == 3
    # Round trip: the link-frame positions `masses` reports rebuild the same arm.
    same = arm.with_masses(arm.masses, frame="link")
    q = [0.3, 0.4, 0.5, -0.6]
    assert np.array_equal(same.gravity_torques(q), arm.gravity_torques(q))
    with pytest.raises(nutarm.NutarmError, match="frame='tool'"):
        arm.with_masses([], frame="tool")


def test_robots_are_shareable_across_threads(arm, random_q):
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(arm.fk, np.array_split(random_q, 8)))
    assert np.array_equal(np.concatenate(results), arm.fk(random_q))
    assert isinstance(arm, nutarm.Robot)
