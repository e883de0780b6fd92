"""The same arm in nutarm and in MuJoCo 4.2 (the exported MJCF, loaded without edits;
MuJoCo is a test dependency, requirements/sim.txt, imported without a skip so that a
broken install fails):
on the nut arm and the UR5, Panda, Kinova and Z1 of example-robot-data, at seeded random
(q, q̇, q̈) within the limits (q̇, q̈ standard normal), to 1e-9 relative
(|nutarm − MuJoCo|∞ ≤ 1e-9 · max(1, |MuJoCo|∞)):

- FK of every body (``xpos``, ``xmat``) against ``fk_frames`` and of every named link
  frame (the ``frame:<name>`` sites) against ``fk(q, link=name)``;
- the mass matrix (``mj_fullM``) against ``mass_matrix``;
- the bias forces (``qfrc_bias``) against ``nonlinear_effects`` and ``mj_inverse``'s
  ``qfrc_inverse`` against ``inverse_dynamics``, gravity the default 9.81 m/s² along −z
  and a tilted one.

MuJoCo's options make the two comparable: the MJCF has no damping, friction loss or
armature (unless given), and constraints are disabled for ``mj_inverse`` (a joint limit
would otherwise add its force). The nut arm's links carry point masses (no rotational
inertia) and one carries none; MuJoCo requires positive mass and inertia of a moving
body, so the MJCF bounds both at 1e-12 (``MIN_INERTIA``): the nut arm agrees to ~1e-11,
the URDF arms to ~1e-15.

Contacts: MuJoCo's verdict (a contact of the robot, at margin 0, after ``mj_forward``)
against ``robot.collides`` on seeded configurations. nutarm collides primitives exactly
(parry) and a URDF mesh as its convex hull, which is also what MuJoCo collides (its own
hull, by qhull); MuJoCo's convex-convex collider (MPR/GJK) stops at a tolerance and
reports contacts at ``dist < margin``. The verdicts must agree wherever nutarm's signed
distance is more than 1 mm from 0; inside that band a disagreement is counted and held
below 1% of the samples (none occur: 0 of 400 in the flange scene and on the UR5).
Distances: ``mj_geomDistance`` from every robot shape to every obstacle type against
``robot.contacts`` (the primitives to 1e-9 m; a mesh obstacle's hull, see the test).
"""

from importlib.metadata import distribution
from pathlib import Path

import mujoco
import numpy as np
import pytest
from test_pinocchio import ARMS, erd_robots

import nutarm
from nutarm.sim.mjcf import MIN_INERTIA

TOL = 1e-9
N = 60
SCENES = Path(__file__).resolve().parent.parent / "scenes"
COMPARED = ["nut_arm", "ur5", "panda", "kinova", "z1"]


def load(name: str) -> nutarm.Robot:
    if name == "nut_arm":
        return nutarm.nut_arm()
    relative, tip = ARMS[name]
    return nutarm.Robot.from_urdf(erd_robots() / relative, tip=tip)


def compiled(robot, tmp_path: Path, scene=None, **kwargs):
    path = robot.to_mjcf(tmp_path / "arm.xml", scene, **kwargs)
    model = mujoco.MjModel.from_xml_path(path)
    return model, mujoco.MjData(model)


def samples(robot: nutarm.Robot, seed: int, n: int = N):
    rng = np.random.default_rng(seed)
    lo, hi = robot.limits.T
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    q = rng.uniform(lo, hi, size=(n, robot.dof))
    return q, rng.standard_normal((n, robot.dof)), rng.standard_normal((n, robot.dof))


def rel(ours: np.ndarray, ref: np.ndarray) -> float:
    return float(np.abs(ours - ref).max() / max(1.0, np.abs(ref).max()))


@pytest.mark.parametrize("gravity", [None, (1.5, -2.0, -9.0)])
@pytest.mark.parametrize("name", COMPARED)
def test_kinematics_and_dynamics_match_mujoco(name, gravity, tmp_path):
    robot = load(name)
    model, data = compiled(robot, tmp_path, gravity=gravity)
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    assert (model.nq, model.nv, model.nu) == (robot.dof,) * 3
    q, qd, qdd = samples(robot, seed=len(name))
    frames = robot.fk_frames(q)
    named = {f"frame:{f.name}": robot.fk(q, link=f.name) for f in robot.link_frames}
    mass = robot.mass_matrix(q)
    bias = robot.nonlinear_effects(q, qd, gravity)
    tau = robot.inverse_dynamics(q, qd, qdd, gravity)
    worst = dict.fromkeys(["xpos", "xmat", "site", "fullM", "bias", "inverse"], 0.0)
    full = np.zeros((robot.dof, robot.dof))
    bodies = [model.body(f"link{i + 1}").id for i in range(robot.dof)]
    for k in range(N):
        data.qpos[:], data.qvel[:], data.qacc[:] = q[k], qd[k], qdd[k]
        mujoco.mj_inverse(model, data)
        # Body "link{i + 1}" is the frame after joint i: fk_frames[i].
        worst["xpos"] = max(worst["xpos"], rel(data.xpos[bodies], frames[k, :-1, :3, 3]))
        xmat = data.xmat[bodies].reshape(-1, 3, 3)
        worst["xmat"] = max(worst["xmat"], rel(xmat, frames[k, :-1, :3, :3]))
        for site, poses in named.items():
            s = data.site(site)
            worst["site"] = max(
                worst["site"],
                rel(s.xpos, poses[k, :3, 3]),
                rel(s.xmat.reshape(3, 3), poses[k, :3, :3]),
            )
        mujoco.mj_fullM(model, data, full)
        worst["fullM"] = max(worst["fullM"], rel(mass[k], full))
        worst["bias"] = max(worst["bias"], rel(bias[k], data.qfrc_bias))
        worst["inverse"] = max(worst["inverse"], rel(tau[k], data.qfrc_inverse))
    assert max(worst.values()) < TOL, worst
    # A comparison of zeros would prove nothing: the arm must move and weigh.
    assert np.abs(mass).max() > 1e-3 and np.abs(bias).max() > 1e-2


def test_mjcf_carries_limits_ranges_and_armature(tmp_path):
    robot = nutarm.nut_arm(efforts=[60, 60, 80, 30])
    armature = np.array([0.5, 0.25, 2.0, 0.125])
    model, data = compiled(robot, tmp_path, armature=armature)
    np.testing.assert_array_equal(model.jnt_range, robot.limits)
    assert list(model.jnt_limited) == [1, 1, 1, 1]
    np.testing.assert_array_equal(model.actuator_forcerange[:, 1], [60, 60, 80, 30])
    np.testing.assert_array_equal(model.actuator_ctrlrange[:, 0], [-60, -60, -80, -30])
    assert list(model.jnt_type) == [mujoco.mjtJoint.mjJNT_HINGE] * 2 + [
        mujoco.mjtJoint.mjJNT_SLIDE,
        mujoco.mjtJoint.mjJNT_HINGE,
    ]
    # Armature is rotor inertia on the joint: M + diag(armature), by definition.
    q = samples(robot, seed=3, n=1)[0][0]
    data.qpos[:] = q
    mujoco.mj_forward(model, data)
    full = np.zeros((4, 4))
    mujoco.mj_fullM(model, data, full)
    np.testing.assert_allclose(full, robot.mass_matrix(q) + np.diag(armature), rtol=0, atol=1e-11)
    # The point masses, and the massless boom link bounded at MIN_INERTIA.
    masses = [model.body(f"link{i}").mass[0] for i in range(1, 5)]
    np.testing.assert_allclose(masses, [0.05, MIN_INERTIA, 0.1, 0.05], rtol=1e-15)


def test_bad_exports_are_refused(tmp_path):
    helical = nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0.1]], np.eye(4))
    assert helical.joint_types == ["helical"]
    with pytest.raises(nutarm.ModelError, match="helical"):
        helical.to_mjcf(tmp_path / "h.xml")
    with pytest.raises(nutarm.ModelError, match="armature must be 4"):
        nutarm.nut_arm().to_mjcf(tmp_path / "a.xml", armature=[1.0])
    with pytest.raises(nutarm.ModelError, match="timestep"):
        nutarm.nut_arm().to_mjcf(tmp_path / "a.xml", timestep=0)


def mujoco_collides(model, data, q: np.ndarray) -> bool:
    data.qpos[:] = q
    mujoco.mj_forward(model, data)
    return bool(data.ncon and (data.contact.dist[: data.ncon] < 0).any())


def compare_contacts(robot, scene, tmp_path, seed: int, n: int = 400):
    model, data = compiled(robot, tmp_path, scene)
    q = samples(robot, seed, n)[0]
    ours = robot.collides(q, scene)
    distance = robot.distance(q, scene)
    theirs = np.array([mujoco_collides(model, data, qk) for qk in q])
    clear = np.abs(distance) > 1e-3
    assert np.array_equal(ours[clear], theirs[clear]), np.flatnonzero(ours[clear] != theirs[clear])
    assert (ours != theirs).sum() <= 0.01 * n
    # Both verdicts must occur, or the comparison proves nothing.
    assert 0.05 * n < ours.sum() < 0.95 * n
    return ours


def test_nut_arm_contacts_match_mujoco_in_the_flange_scene(tmp_path):
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    compare_contacts(nutarm.nut_arm(), scene, tmp_path, seed=11)


def test_ur5_mesh_hull_contacts_match_mujoco(tmp_path):
    share = Path(
        str(distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data"))
    )
    urdf = share / "robots/ur_description/urdf/ur5_robot.urdf"
    robot = nutarm.Robot.from_urdf(urdf, tip="tool0", package_dirs={"example-robot-data": share})
    assert any(s["type"] == "convex" for s in robot.collision_shapes)
    scene = nutarm.Scene()
    scene.add_box(
        "table",
        [0.6, 0.6, 0.1],
        np.array([[1, 0, 0, 0.45], [0, 1, 0, 0], [0, 0, 1, 0.2], [0, 0, 0, 1.0]]),
    )
    scene.add_sphere("lamp", 0.15, [-0.3, 0.3, 0.6])
    compare_contacts(robot, scene, tmp_path, seed=5)


def test_link_inertias_merge_the_bodies_of_a_link():
    """Two point masses on one link: one body at their centre of mass whose rotational
    inertia is the parallel-axis sum, m_i (|d_i|² I − d_i d_iᵀ) about that centre."""
    arm = nutarm.nut_arm().with_masses([(3, 2.0, (1.0, 0, 0)), (3, 1.0, (0, 0.3, 0))], "link")
    merged = arm.link_inertias
    assert merged[0] is None and merged[1] is None and merged[2] is None
    mass, com, rot = merged[3].mass, merged[3].com, merged[3].rotational
    assert mass == 3.0
    np.testing.assert_allclose(com, [2 / 3, 0.1, 0], rtol=0, atol=1e-15)
    expected = np.zeros((3, 3))
    for m, p in ((2.0, np.array([1.0, 0, 0])), (1.0, np.array([0, 0.3, 0]))):
        d = p - np.array(com)
        expected += m * (d @ d * np.eye(3) - np.outer(d, d))
    np.testing.assert_allclose(rot, expected, rtol=0, atol=1e-15)


def pose(rot: np.ndarray, p) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3], t[:3, 3] = rot, p
    return t


def test_every_obstacle_type_has_nutarms_distances_in_mujoco(tmp_path):
    """MuJoCo's mj_geomDistance between each robot shape and each obstacle against the
    distances of robot.contacts, at seeded configurations where they are apart: the
    primitives (box, sphere, cylinder, capsule, plane, turned and moved) to 1e-9 m; a
    mesh obstacle is a triangle surface in nutarm and its convex hull in MuJoCo, which
    holds it, so MuJoCo's distance is never larger (to its convex tolerance), and
    smaller where the mesh is concave."""
    rx = nutarm.lie.exp3([0.3, 0, 0])
    rz = nutarm.lie.exp3([0, 0, 0.4])
    scene = nutarm.Scene()
    scene.add_box("box", [0.3, 0.2, 0.4], pose(rz @ rx, [1.2, 0.6, 0.3]))
    scene.add_sphere("ball", 0.15, [0.9, -0.7, 1.2])
    scene.add_cylinder("can", 0.1, 0.5, pose(nutarm.lie.exp3([0.7, 0, 0]), [-0.8, 0.5, 0.6]))
    scene.add_capsule("rod", [-0.5, -0.8, 0.2], [-0.2, -0.9, 1.4], 0.07)
    scene.add_plane("ceiling", [0, 0, 2.2], [0.1, 0, -1])
    scene.add_mesh("bracket", SCENES / "meshes" / "bracket.obj", pose(rz, [0.3, 1.1, 0.9]))
    robot = nutarm.nut_arm()
    model, data = compiled(robot, tmp_path, scene)
    worst = {}
    fromto = np.zeros(6)
    for q in samples(robot, seed=1, n=100)[0]:
        data.qpos[:] = q
        mujoco.mj_forward(model, data)
        for c in robot.contacts(list(q), scene, margin=10.0, self_collision=False):
            if c["distance"] <= 0:
                continue
            a, b = model.geom(c["shape"]).id, model.geom(f"scene:{c['other']}").id
            theirs = mujoco.mj_geomDistance(model, data, a, b, 20.0, fromto)
            worst.setdefault(c["other"], []).append(theirs - c["distance"])
    assert set(worst) == {"box", "ball", "can", "rod", "ceiling", "bracket"}
    for name in ("box", "ball", "can", "rod", "ceiling"):
        assert np.abs(worst[name]).max() < 1e-9, (name, np.abs(worst[name]).max())
    # The hull's distance is GJK's, to MuJoCo's convex tolerance (ccd_tolerance, 1e-6).
    hull = np.array(worst["bracket"])
    assert hull.max() < model.opt.ccd_tolerance and hull.min() < -1e-3
