"""Numeric IK on the 6- and 7-joint arms of example-robot-data (UR5, Panda), the arms of
benchmarks/bench_ik.py: on 200 seeded reachable poses each (FK of random q within the
limits), every solve converges with the default options, and every answer, checked
here by FK, is within 1e-9 m and 1e-9 rad of its target and within the joint limits.

example-robot-data is a test dependency (requirements/test-peers.txt); a missing
install fails rather than skips.
"""

from importlib.metadata import distribution
from pathlib import Path

import numpy as np
import pytest

import nutarm

TOL = 1e-9
N = 200

# (URDF under example-robot-data's robots/, base link, tool link)
ARMS = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0"),
    "panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand"),
}


def robots() -> Path:
    where = distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots"
    )
    return Path(str(where))


def rotation_angle(a: np.ndarray, b: np.ndarray) -> float:
    m = a[:3, :3].T @ b[:3, :3]
    skew = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    return float(np.arctan2(np.linalg.norm(skew) / 2, (np.trace(m) - 1) / 2))


@pytest.mark.parametrize("name", sorted(ARMS))
def test_pose_ik_converges_on_every_reachable_target(name):
    file, base, tip = ARMS[name]
    arm = nutarm.Robot.from_urdf(str(robots() / file), base=base, tip=tip)
    lim = arm.limits
    rng = np.random.default_rng(11)
    targets = arm.fk(rng.uniform(lim[:, 0], lim[:, 1], size=(N, arm.dof)))
    for k, t in enumerate(targets):
        r = arm.ik(t, task="pose")
        assert r.converged, (name, k, r.reason)
        q = r.q
        assert np.all(q >= lim[:, 0] - 1e-9) and np.all(q <= lim[:, 1] + 1e-9), (name, k, q)
        reached = arm.fk(q)
        assert np.linalg.norm(reached[:3, 3] - t[:3, 3]) < TOL, (name, k)
        assert rotation_angle(reached, t) < TOL, (name, k)
        # The result's own errors are FK's, not the solver's estimate.
        assert abs(r.position_error - np.linalg.norm(reached[:3, 3] - t[:3, 3])) < 1e-12
