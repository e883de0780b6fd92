"""A 4×4 pose as viser places a node: position and a (w, x, y, z) quaternion."""

from __future__ import annotations

import numpy as np

from nutarm import lie


def wxyz(rotation: np.ndarray) -> np.ndarray:
    x, y, z, w = lie.rotation_to_quaternion(np.asarray(rotation, float))
    return np.array([w, x, y, z])


def place(node, pose: np.ndarray) -> None:
    node.position = np.asarray(pose[:3, 3], float)
    node.wxyz = wxyz(pose[:3, :3])


def pose_of(node) -> np.ndarray:
    """The inverse of `place`: a node's 4×4 pose in its parent."""
    w, x, y, z = node.wxyz
    t = np.eye(4)
    t[:3, :3] = lie.quaternion_to_rotation([x, y, z, w])
    t[:3, 3] = node.position
    return t
