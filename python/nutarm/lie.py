"""SO(3) and SE(3) helpers, computed by nutarm's Rust core (the same code the kinematics
uses). Twists are (ω, v) as in Lynch & Park; poses are 4×4 homogeneous matrices;
roll-pitch-yaw follow URDF (R = Rz(yaw) Ry(pitch) Rx(roll)); quaternions are (x, y, z, w),
scalar last, as in ROS, Eigen's coeffs() and SciPy.

>>> import numpy as np, nutarm.lie as lie
>>> T = lie.exp([0, 0, np.pi / 2, 1, 0, 0])     # a screw motion about z
>>> lie.log(T)                                  # back to (ω, v)
>>> lie.rotation_to_quaternion(T[:3, :3])       # (0, 0, sin 45°, cos 45°)
"""

from nutarm._core import adjoint as adjoint
from nutarm._core import quaternion_to_rotation as quaternion_to_rotation
from nutarm._core import rotation_to_quaternion as rotation_to_quaternion
from nutarm._core import rotation_to_rpy as rotation_to_rpy
from nutarm._core import rpy_to_rotation as rpy_to_rotation
from nutarm._core import se3_exp as exp
from nutarm._core import se3_log as log
from nutarm._core import so3_exp as exp3
from nutarm._core import so3_log as log3

__all__ = [
    "adjoint",
    "exp",
    "exp3",
    "log",
    "log3",
    "quaternion_to_rotation",
    "rotation_to_quaternion",
    "rotation_to_rpy",
    "rpy_to_rotation",
]
