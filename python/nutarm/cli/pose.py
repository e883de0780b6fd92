"""Target poses from the command line: roll/pitch/yaw angles and 4×4 matrix files."""

from __future__ import annotations

import json
import math
import re

import numpy as np

import nutarm

MAX_POSE_FILE_BYTES = 1 << 20
"""A pose file is 16 numbers; anything this large is the wrong file."""


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (rad), URDF's convention for <origin rpy>."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def read_pose_file(path: str) -> np.ndarray:
    """A 4×4 pose (m) from a file: 16 numbers in 4 rows (spaces or commas, '#' comments),
    or JSON — a 4×4 list, or an object with ``base_T_tool`` (``nutarm fk --json``)."""
    with open(path, encoding="utf-8-sig") as f:
        text = f.read(MAX_POSE_FILE_BYTES + 1)
    if len(text) > MAX_POSE_FILE_BYTES:
        raise nutarm.NutarmError(f"{path}: over {MAX_POSE_FILE_BYTES} bytes, not a pose file")
    if text.lstrip().startswith(("{", "[")):
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise nutarm.NutarmError(f"{path}: line {e.lineno}: malformed JSON: {e.msg}") from None
        if isinstance(data, dict):
            if "base_T_tool" not in data:
                raise nutarm.NutarmError(f"{path}: a JSON object needs a 'base_T_tool' key")
            data = data["base_T_tool"]
        try:
            values = np.array(data, dtype=float).ravel()
        except (TypeError, ValueError):
            raise nutarm.NutarmError(f"{path}: the JSON is not a 4×4 list of numbers") from None
    else:
        words = []
        for line in text.splitlines():
            words += [w for w in re.split(r"[\s,]+", line.split("#")[0]) if w]
        try:
            values = np.array([float(w) for w in words])
        except ValueError as e:
            raise nutarm.NutarmError(f"{path}: {e}") from None
    if values.size != 16:
        raise nutarm.NutarmError(f"{path}: a pose has 16 numbers (4×4), the file has {values.size}")
    pose = values.reshape(4, 4)
    if not np.all(np.isfinite(pose)):
        raise nutarm.NonFiniteError(f"{path}: the pose has a NaN or infinity")
    if not np.allclose(pose[3], [0, 0, 0, 1], atol=1e-12):
        raise nutarm.NutarmError(f"{path}: the last row of a pose must be 0 0 0 1")
    return pose
