"""Handing a timed plan to a robot: CSV and JSON samples with SI units, a ROS 2
``trajectory_msgs/msg/JointTrajectory`` as YAML (for ``ros2 topic pub`` and MoveIt) and
as a rosbag2 file (the ``rosbags`` package). Each writer has a reader that gives back
the same samples (:class:`Samples`), so files round-trip.

``plan.to_csv(path)``, ``plan.to_json(path)``, ``plan.to_ros_yaml(path)`` and
``plan.to_rosbag(path)`` write the plan's ``trajectory`` (any :class:`Plan`, a job's too).
"""

from nutarm.export.files import Samples, read_csv, read_json, samples, to_csv, to_json
from nutarm.export.ros import (
    read_ros_yaml,
    read_rosbag,
    ros_message,
    to_ros_yaml,
    to_rosbag,
)

__all__ = [
    "Samples",
    "read_csv",
    "read_json",
    "read_ros_yaml",
    "read_rosbag",
    "ros_message",
    "samples",
    "to_csv",
    "to_json",
    "to_ros_yaml",
    "to_rosbag",
]
