"""Cross-checks against Pinocchio (the `pin` package, reading URDF through urdfdom): FK,
the three Jacobian frames and gravity torques, on the nut arm's URDF and on serial arms
of the `example-robot-data` package, at 1,000 random q each, to 1e-10.

Frames: Pinocchio's twists are (v, ω); ours are (ω, v). LOCAL_WORLD_ALIGNED is our
"world", WORLD our "space", LOCAL our "body". Gravity: Pinocchio's
computeGeneralizedGravity is ∂V/∂q, the efforts that hold the arm still, as ours.
Joints off the chosen chain (fingers, wheels, a head) are locked at 0 in Pinocchio's
reduced model, which is what nutarm's reader does with them.

Pinocchio and example-robot-data are test dependencies (requirements/test-peers.txt),
installed by ./dev test; they are imported without a skip, so a broken install fails.
"""

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import nutarm

TOL = 1e-10
N = 1000
MODELS = Path(__file__).resolve().parent.parent / "models"


def erd_robots() -> Path:
    root = Path(pin.__file__).resolve()
    for parent in root.parents:
        candidate = parent / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
        if candidate.is_dir():
            return candidate
    pytest.fail("example-robot-data's URDF files (cmeel.prefix/share/...) were not found")


# (URDF under example-robot-data's robots/, tip link): the tip's chain from the root.
ARMS = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "tool0"),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "tool0"),
    "panda": ("panda_description/urdf/panda.urdf", "panda_hand_tcp"),
    "kinova": ("kinova_description/robots/kinova.urdf", "j2s6s200_end_effector"),
    "z1": ("z1_description/urdf/z1.urdf", None),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", None),
    "so100": ("so_arm_description/urdf/so100.urdf", None),
    # A prismatic torso lift under a 7-joint arm, wheels and head off the chain.
    "tiago": ("tiago_description/robots/tiago_no_hand.urdf", "arm_tool_link"),
    "baxter_left": ("baxter_description/urdf/baxter.urdf", "left_gripper"),
}


def pin_chain(path: Path, tip: str, chain_names: list[str]):
    """Pinocchio's model of the file with every joint off the chain locked at 0."""
    full = pin.buildModelFromUrdf(str(path))
    lock = [i for i in range(1, full.njoints) if full.names[i] not in chain_names]
    model = pin.buildReducedModel(full, lock, pin.neutral(full)) if lock else full
    assert list(model.names)[1:] == chain_names
    return model, model.getFrameId(tip)


def pin_q(model, q: np.ndarray) -> np.ndarray:
    """Our joint values as Pinocchio's configuration (continuous joints: cos, sin)."""
    out = []
    for joint, value in zip(list(model.joints)[1:], q, strict=True):
        out.extend([np.cos(value), np.sin(value)] if joint.nq == 2 else [value])
    return np.array(out)


def random_q(robot: nutarm.Robot, rng: np.random.Generator) -> np.ndarray:
    lo, hi = robot.limits.T
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    return rng.uniform(lo, hi, size=(N, robot.dof))


def swap(j: np.ndarray) -> np.ndarray:
    """(v, ω) rows → (ω, v) rows."""
    return np.vstack([j[3:], j[:3]])


def check_against_pinocchio(robot: nutarm.Robot, path: Path, tip: str, seed: int):
    model, frame = pin_chain(path, tip, robot.joint_names)
    data = model.createData()
    qs = random_q(robot, np.random.default_rng(seed))
    poses = robot.fk(qs)
    jacobians = {f: robot.jacobian(qs, f) for f in ("space", "body", "world")}
    gravity = robot.gravity_torques(qs)
    worst = dict.fromkeys(["fk", "space", "body", "world", "gravity"], 0.0)
    frames = {"space": pin.WORLD, "body": pin.LOCAL, "world": pin.LOCAL_WORLD_ALIGNED}
    for k, q in enumerate(qs):
        pq = pin_q(model, q)
        pin.forwardKinematics(model, data, pq)
        pin.updateFramePlacements(model, data)
        worst["fk"] = max(worst["fk"], np.abs(data.oMf[frame].homogeneous - poses[k]).max())
        pin.computeJointJacobians(model, data, pq)
        for name, ref in frames.items():
            j = swap(pin.getFrameJacobian(model, data, frame, ref))
            worst[name] = max(worst[name], np.abs(j - jacobians[name][k]).max())
        g = pin.computeGeneralizedGravity(model, data, pq)
        worst["gravity"] = max(worst["gravity"], np.abs(g - gravity[k]).max())
    assert max(worst.values()) < TOL, worst
    # A check that could not fail would prove nothing: the arms must carry mass.
    assert np.abs(gravity).max() > 1e-3


def test_nut_arm_urdf_matches_pinocchio():
    path = MODELS / "nut_arm.urdf"
    check_against_pinocchio(nutarm.nut_arm(), path, "tool", seed=1)
    check_against_pinocchio(nutarm.Robot.from_urdf(path), path, "tool", seed=2)


@pytest.mark.parametrize("name", sorted(ARMS))
def test_example_robot_data_arm_matches_pinocchio(name):
    relative, tip = ARMS[name]
    path = erd_robots() / relative
    robot = nutarm.Robot.from_urdf(path, tip=tip)
    tip = tip or robot_tip(path)
    check_against_pinocchio(robot, path, tip, seed=len(name))
    if name == "tiago":
        assert "prismatic" in robot.joint_types


def robot_tip(path: Path) -> str:
    """The single leaf link, found independently of nutarm by Pinocchio's frames."""
    model = pin.buildModelFromUrdf(str(path))
    parents = {f.parentFrame for f in model.frames}
    leaves = [f.name for i, f in enumerate(model.frames) if i not in parents and f.type == pin.BODY]
    assert len(leaves) == 1, leaves
    return leaves[0]


def test_writer_output_reads_the_same_in_pinocchio(tmp_path):
    """A random 6-joint arm (tilted axes, offsets, masses on every link) written by
    to_urdf and read by Pinocchio."""
    rng = np.random.default_rng(7)
    screws, points = [], []
    for i in range(6):
        w = rng.normal(size=3)
        w /= np.linalg.norm(w)
        if i == 2:
            screws.append(np.r_[0, 0, 0, w])  # a slider
        else:
            r = rng.uniform(-1, 1, 3)
            screws.append(np.r_[w, -np.cross(w, r)])
        points.append(rng.uniform(-1, 1, 3))
    home = np.eye(4)
    home[:3, 3] = [0.3, -0.2, 1.0]
    robot = nutarm.Robot.from_poe(
        np.array(screws),
        home,
        limits=[[-2, 2]] * 6,
        masses=[(k + 1, 0.5 + k, tuple(p)) for k, p in enumerate(points)],
    )
    path = tmp_path / "random.urdf"
    path.write_text(robot.to_urdf("random"))
    check_against_pinocchio(robot, path, "tool", seed=3)
