"""ROS 2 ``trajectory_msgs/msg/JointTrajectory``: as the YAML ``ros2 topic pub`` takes
(``ros2 topic pub --once /arm_controller/joint_trajectory
trajectory_msgs/msg/JointTrajectory "$(cat trajectory.yaml)"``; MoveIt's
``moveit_msgs/msg/RobotTrajectory`` holds the same message as its ``joint_trajectory``),
and as a rosbag2 file with that message on one topic (``rosbags``: no ROS install needed).

Joint names are the model's; ``time_from_start`` is ``{sec, nanosec}`` (whole seconds and
the rest in nanoseconds, as ``builtin_interfaces/msg/Duration``); positions in rad or m,
velocities, accelerations and ``effort`` in SI units.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nutarm.export.files import Plan, Samples, samples

TOPIC = "/joint_trajectory"
TYPE = "trajectory_msgs/msg/JointTrajectory"


def duration(t: float) -> dict[str, int]:
    """``builtin_interfaces/msg/Duration`` of ``t`` seconds, rounded to the nanosecond."""
    ns = round(t * 1e9)
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def seconds(d: dict) -> float:
    return d["sec"] + d["nanosec"] * 1e-9


def ros_message(plan: Plan, frame_id: str = "") -> dict:
    """The plan's trajectory as the fields of a JointTrajectory message (plain dicts)."""
    s = samples(plan)
    return {
        "header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": frame_id},
        "joint_names": s.joint_names,
        "points": [
            {
                "positions": s.q[k].tolist(),
                "velocities": s.qd[k].tolist(),
                "accelerations": s.qdd[k].tolist(),
                "effort": s.efforts[k].tolist(),
                "time_from_start": duration(float(s.t[k])),
            }
            for k in range(len(s.t))
        ],
    }


def to_ros_yaml(plan: Plan, path: str | Path, frame_id: str = "") -> Path:
    import yaml

    path = Path(path)
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml's when there
    text = yaml.dump(
        ros_message(plan, frame_id), Dumper=dumper, default_flow_style=None, sort_keys=False
    )
    path.write_text(text)
    return path


def _from_message(names, points) -> Samples:
    def field(get):
        return np.array([get(p) for p in points], dtype=float).reshape(len(points), len(names))

    return Samples(
        list(names),
        np.array([seconds(p["time_from_start"]) for p in points]),
        field(lambda p: p["positions"]),
        field(lambda p: p["velocities"]),
        field(lambda p: p["accelerations"]),
        field(lambda p: p["effort"]),
    )


def read_ros_yaml(path: str | Path) -> Samples:
    import yaml

    msg = yaml.load(Path(path).read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    return _from_message(msg["joint_names"], msg["points"])


def _typestore():
    from rosbags.typesys import Stores, get_typestore

    return get_typestore(Stores.ROS2_HUMBLE)


def to_rosbag(plan: Plan, path: str | Path, topic: str = TOPIC) -> Path:
    """A rosbag2 directory (sqlite3 storage) with the trajectory as one message."""
    from rosbags.rosbag2 import Writer

    store = _typestore()
    T = store.types
    m = ros_message(plan)

    def dur(d):
        return T["builtin_interfaces/msg/Duration"](sec=d["sec"], nanosec=d["nanosec"])

    points = [
        T["trajectory_msgs/msg/JointTrajectoryPoint"](
            positions=np.asarray(p["positions"]),
            velocities=np.asarray(p["velocities"]),
            accelerations=np.asarray(p["accelerations"]),
            effort=np.asarray(p["effort"]),
            time_from_start=dur(p["time_from_start"]),
        )
        for p in m["points"]
    ]
    header = T["std_msgs/msg/Header"](
        stamp=T["builtin_interfaces/msg/Time"](sec=0, nanosec=0), frame_id=""
    )
    msg = T[TYPE](header=header, joint_names=m["joint_names"], points=points)
    path = Path(path)
    with Writer(path, version=8) as w:
        conn = w.add_connection(topic, TYPE, typestore=store)
        w.write(conn, 0, store.serialize_cdr(msg, TYPE))
    return path


def read_rosbag(path: str | Path, topic: str = TOPIC) -> Samples:
    from rosbags.rosbag2 import Reader

    store = _typestore()
    with Reader(Path(path)) as r:
        conns = [c for c in r.connections if c.topic == topic]
        for conn, _, raw in r.messages(connections=conns):
            msg = store.deserialize_cdr(raw, conn.msgtype)
            points = [
                {
                    "positions": p.positions,
                    "velocities": p.velocities,
                    "accelerations": p.accelerations,
                    "effort": p.effort,
                    "time_from_start": {
                        "sec": p.time_from_start.sec,
                        "nanosec": p.time_from_start.nanosec,
                    },
                }
                for p in msg.points
            ]
            return _from_message(msg.joint_names, points)
    raise FileNotFoundError(f"{path}: no message on {topic}")
