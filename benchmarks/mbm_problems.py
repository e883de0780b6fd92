"""MotionBenchMaker's (MBM) Panda problems, read from the MoveIt YAML of VAMP's
`resources/panda/problems.tar.bz2` (or from a directory of the same files), and built as
nutarm scenes.

The problems are MotionBenchMaker's (Chamzas, Quintero-Peña, Kingston, Orthey, Rakita,
Gleicher, Toussaint and Kavraki, "MotionBenchMaker", RA-L 2022), as VAMP (Apache-2.0,
KavrakiLab/vamp) ships them; they are not committed here (the test fixture
`tests/fixtures/mbm_panda.json` holds a handful, with that notice).

Each problem: `scene####.yaml` (collision objects: box dimensions are full sizes,
cylinder dimensions are [length, radius] with the length along the local z) and
`request####.yaml` (start state and one joint goal). Poses are position + quaternion
(x, y, z, w) in the robot's base frame.
"""

from __future__ import annotations

import io
import re
import tarfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

JOINTS = [f"panda_joint{i}" for i in range(1, 8)]


@dataclass
class Problem:
    set: str
    index: int
    start: list[float]
    goal: list[float]
    boxes: list[dict] = field(default_factory=list)
    cylinders: list[dict] = field(default_factory=list)

    def as_json(self) -> dict:
        return {
            "set": self.set,
            "index": self.index,
            "start": self.start,
            "goal": self.goal,
            "box": self.boxes,
            "cylinder": self.cylinders,
        }

    @staticmethod
    def from_json(d: dict) -> Problem:
        return Problem(d["set"], d["index"], d["start"], d["goal"], d["box"], d["cylinder"])


def quat_matrix(xyzw) -> np.ndarray:
    """The rotation of a unit quaternion (x, y, z, w), normalised first."""
    x, y, z, w = np.asarray(xyzw, float) / np.linalg.norm(xyzw)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def pose_matrix(p) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = quat_matrix(p["orientation"])
    t[:3, 3] = p["position"]
    return t


def _objects(scene: dict) -> tuple[list[dict], list[dict]]:
    boxes, cylinders = [], []
    for co in scene["world"]["collision_objects"]:
        base = pose_matrix(co["pose"]) if "pose" in co else np.eye(4)
        prim, prim_pose = co["primitives"][0], co["primitive_poses"][0]
        pose = (base @ pose_matrix(prim_pose)).tolist()
        dims = [float(x) for x in prim["dimensions"]]
        if prim["type"] == "box":
            boxes.append({"name": co["id"], "pose": pose, "size": dims})
        elif prim["type"] == "cylinder":
            cylinders.append({"name": co["id"], "pose": pose, "length": dims[0], "radius": dims[1]})
        else:
            raise ValueError(f"{co['id']}: primitive type {prim['type']!r} is not read")
    return boxes, cylinders


def _request(req: dict) -> tuple[list[float], list[float]]:
    js = req["start_state"]["joint_state"]
    start = [float(js["position"][js["name"].index(j)]) for j in JOINTS]
    goal_of = {
        c["joint_name"]: c["position"] for c in req["goal_constraints"][0]["joint_constraints"]
    }
    return start, [float(goal_of[j]) for j in JOINTS]


def _members(source: Path):
    """(set, file name, bytes) of every problem file in a tarball or a directory."""
    if source.is_dir():
        for f in sorted(source.rglob("*.yaml")):
            yield f.parent.name, f.name, f.read_bytes()
        return
    with tarfile.open(source, "r:*") as tar:
        for m in tar.getmembers():
            if m.isfile() and m.name.endswith(".yaml"):
                data = tar.extractfile(m)
                assert data is not None
                yield Path(m.name).parent.name, Path(m.name).name, data.read()


def load(source: str | Path, sets: list[str] | None = None) -> dict[str, list[Problem]]:
    """Every problem per set (set names without `_panda`), sorted by index."""
    import yaml  # here, so that VAMP's interpreter (the worker) needs no PyYAML

    scenes: dict[tuple[str, int], dict] = {}
    requests: dict[tuple[str, int], dict] = {}
    for folder, name, data in _members(Path(source)):
        s = folder.removesuffix("_panda")
        if sets is not None and s not in sets:
            continue
        index = int(re.findall(r"\d+", name)[0])
        doc = yaml.load(io.BytesIO(data), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
        (scenes if name.startswith("scene") else requests)[(s, index)] = doc
    out: dict[str, list[Problem]] = {}
    for key in sorted(scenes):
        boxes, cylinders = _objects(scenes[key])
        start, goal = _request(requests[key])
        out.setdefault(key[0], []).append(Problem(key[0], key[1], start, goal, boxes, cylinders))
    return out


def scene(problem: Problem):
    """The problem's obstacles as a nutarm Scene."""
    import nutarm

    sc = nutarm.Scene()
    for b in problem.boxes:
        sc.add_box(b["name"], b["size"], pose=np.array(b["pose"]))
    for c in problem.cylinders:
        sc.add_cylinder(c["name"], c["radius"], c["length"], pose=np.array(c["pose"]))
    return sc


def panda(resources: str | Path, spheres: bool):
    """VAMP's Panda (`resources/panda`): OBJ collision meshes or its 59 spheres, with
    the SRDF's disabled pairs."""
    import nutarm

    res = Path(resources)
    urdf = res / ("panda_spherized.urdf" if spheres else "panda.urdf")
    return nutarm.Robot.from_urdf(
        urdf, tip="panda_hand", package_dirs={"meshes": res / "meshes"}, srdf=res / "panda.srdf"
    )
