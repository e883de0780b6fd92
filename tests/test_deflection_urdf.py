"""Link beams on a URDF arm (the UR5 of example-robot-data), their ends named by the
URDF's links: against the cantilever formulas δ = F L³/3EI, δ = F L/EA, θ = T L/GJ,
with the beam's ends placed here by `fk(q, link=...)` (1e-12 relative), at seeded
postures; a fixed child link's name (merged into its moving parent) works the same.
"""

import numpy as np
import pytest
from test_dynamics_pinocchio import load

import nutarm

STEEL = {"youngs_modulus": 210e9, "shear_modulus": 81e9}
OUTER, INNER = 0.06, 0.05
SECOND_MOMENT = np.pi * (OUTER**4 - INNER**4) / 64
A = np.pi * (OUTER**2 - INNER**2) / 4
E, G = STEEL["youngs_modulus"], STEEL["shear_modulus"]


def world_point(robot, q, link, point):
    return (robot.fk(q, link=link, limits="ignore") @ np.r_[point, 1])[:3]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_ur5_forearm_tube_is_a_cantilever(seed):
    """A rigid UR5 but for one tube from a point of its forearm to its tool point: the
    tool (the tube's tip) moves as a cantilever's tip under the work's reaction."""
    robot, _, _ = load("ur5")
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, robot.dof)
    root = ("forearm_link", [0.0, 0.0, 0.05])
    beam = robot.with_beam(
        "forearm",
        root,
        ("tool", [0.0, 0.0, 0.0]),
        outer_diameter=OUTER,
        inner_diameter=INNER,
        **STEEL,
    )
    start = world_point(robot, q, *root)
    tool = robot.fk(q)[:3, 3]
    x = tool - start
    L = np.linalg.norm(x)
    x /= L
    across = np.cross(x, rng.standard_normal(3))
    across /= np.linalg.norm(across)
    side, along, twist = rng.uniform(-200, 200, 3)
    d = beam.deflection(q, np.r_[0, 0, 0, side * across + along * x])
    want = -(side * L**3 / (3 * E * SECOND_MOMENT) * across + along * L / (E * A) * x)
    np.testing.assert_allclose(d[3:], want, rtol=0, atol=1e-12 * np.abs(want).max())
    t = beam.deflection(q, np.r_[twist * x, 0, 0, 0])
    np.testing.assert_allclose(
        t[:3],
        -twist * L / (G * 2 * SECOND_MOMENT) * x,
        rtol=0,
        atol=1e-12 * abs(twist * L / (G * 2 * SECOND_MOMENT)),
    )
    np.testing.assert_allclose(t[3:], 0, atol=1e-15)


def test_names_and_indices_give_the_same_beam():
    """A named frame's point becomes the same point of its moving link: by name, or by
    index with the point carried into the link's frame here through FK."""
    robot, _, _ = load("ur5")
    names = robot.link_names
    assert "tool0" in names  # a fixed child of wrist_3_link
    q = np.random.default_rng(5).uniform(-np.pi, np.pi, robot.dof)
    point = [0.01, -0.02, 0.03]
    by_name = robot.with_beam(
        "b", ("upper_arm_link", [0, 0, 0.1]), ("tool0", point), outer_diameter=0.05, **STEEL
    )
    frames = [robot.base, *robot.fk_frames(q)]  # the base, links 1 … 6, the tool
    tip_world = world_point(robot, q, "tool0", point)
    root_world = world_point(robot, q, "upper_arm_link", [0, 0, 0.1])
    link_of = {f.name: f.link for f in robot.link_frames}
    r, t = link_of["upper_arm_link"], link_of["tool0"]
    local = lambda k, p: (np.linalg.inv(frames[k]) @ np.r_[p, 1])[:3]  # noqa: E731
    by_index = robot.with_beam(
        "b", (r, local(r, root_world)), (t, local(t, tip_world)), outer_diameter=0.05, **STEEL
    )
    w = np.array([3.0, -1.0, 2.0, 40.0, -25.0, 60.0])
    a, b = by_name.deflection(q, w), by_index.deflection(q, w)
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-12 * np.abs(a).max())
    assert np.abs(a).max() > 0


def test_unknown_link_name_is_named():
    robot, _, _ = load("ur5")
    with pytest.raises(nutarm.NutarmError, match="no_such_link"):
        robot.with_beam(
            "b", ("no_such_link", [0, 0, 0]), (6, [0, 0, 0.1]), outer_diameter=0.05, **STEEL
        )
