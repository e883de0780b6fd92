"""nutarm's robot geometry and scenes rebuilt in coal (the collision library Pinocchio
uses), as an independent oracle for the collision tests and benchmarks: shapes from
their parameters, poses from forward kinematics, every pair tested one by one."""

from __future__ import annotations

import coal
import numpy as np

import nutarm


def coal_shape(d: dict) -> object:
    kind = d["type"]
    if kind == "box":
        return coal.Box(*d["size"])
    if kind == "sphere":
        return coal.Sphere(d["radius"])
    if kind == "cylinder":
        return coal.Cylinder(d["radius"], d["length"])
    if kind == "plane":
        return coal.Halfspace(np.asarray(d["normal"], float), 0.0)
    if kind == "mesh":
        v = np.asarray(d["vertices"], float)
        t = np.asarray(d["triangles"], dtype=np.int64)
        m = coal.BVHModelOBBRSS()
        m.beginModel(len(t), len(v))
        m.addVertices(v)
        m.addTriangles(t)
        m.endModel()
        return m
    raise ValueError(kind)


def coal_placed(d: dict, pose: np.ndarray) -> tuple[object, coal.Transform3s]:
    """A shape and its transform; capsules (a segment) become coal's z-axis capsule."""
    if d["type"] == "capsule":
        a, b = np.asarray(d["a"], float), np.asarray(d["b"], float)
        axis = b - a
        length = np.linalg.norm(axis)
        z = axis / length if length > 0 else np.array([0.0, 0.0, 1.0])
        # Any rotation taking z to the segment's direction.
        helper = np.array([1.0, 0, 0]) if abs(z[0]) < 0.9 else np.array([0, 1.0, 0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        local = np.eye(4)
        local[:3, :3] = np.column_stack([x, np.cross(z, x), z])
        local[:3, 3] = (a + b) / 2
        pose = pose @ local
        shape = coal.Capsule(d["radius"], length)
    else:
        shape = coal_shape(d)
    return shape, coal.Transform3s(pose[:3, :3].copy(), pose[:3, 3].copy())


class CoalWorld:
    """A robot's shapes and a scene's obstacles in coal."""

    def __init__(self, robot: nutarm.Robot, scene: nutarm.Scene, check_base: bool = False):
        self.robot = robot
        self.shapes = robot.collision_shapes
        self.obstacles = [coal_placed(o, np.asarray(o["pose"], float)) for o in scene.obstacles]
        self.names = [o["name"] for o in scene.obstacles]
        disabled = {frozenset((p.link1, p.link2)) for p in robot.disabled_collision_pairs}
        n = len(self.shapes)
        self.self_pairs = [
            (i, j)
            for i in range(n)
            for j in range(i + 1, n)
            if self.shapes[i]["link"] != self.shapes[j]["link"]
            and frozenset((self.shapes[i]["link_name"], self.shapes[j]["link_name"]))
            not in disabled
        ]
        self.scene_shapes = [i for i, s in enumerate(self.shapes) if check_base or s["link"] != 0]
        # coal's GJK stops at 1e-6 by default, the size of the tolerance checked:
        # tighter, so that its own error does not decide the comparison. Not 1e-12:
        # there coal 3.0.3 sometimes returns points off the shapes (a column–slider
        # pair at 0.037 m where both it at 1e-9 and nutarm find 0.387 m).
        self.request = coal.DistanceRequest()
        self.request.gjk_tolerance = 1e-9
        self.request.epa_tolerance = 1e-9

    def placed_robot(self, q: np.ndarray) -> list[tuple[object, coal.Transform3s]]:
        frames = self.robot.fk_frames(q, limits="ignore")
        out = []
        for s in self.shapes:
            link = np.eye(4) if s["link"] == 0 else frames[s["link"] - 1]
            out.append(coal_placed(s, link @ np.asarray(s["pose"], float)))
        return out

    def pair_distances(self, q: np.ndarray, self_collision: bool = True) -> dict:
        """{(robot shape name, other name): signed distance} for every tested pair."""
        robot = self.placed_robot(q)
        out = {}
        for i in self.scene_shapes:
            for name, (shape, tf) in zip(self.names, self.obstacles, strict=True):
                out[(self.shapes[i]["name"], name)] = self._distance(*robot[i], shape, tf)
        if self_collision:
            for i, j in self.self_pairs:
                key = (self.shapes[i]["name"], self.shapes[j]["name"])
                out[key] = self._distance(*robot[i], *robot[j])
        return out

    def _distance(self, s1, t1, s2, t2) -> float:
        result = coal.DistanceResult()
        return coal.distance(s1, t1, s2, t2, self.request, result)
