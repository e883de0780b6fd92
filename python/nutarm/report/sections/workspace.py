"""The workspace: reach, a dimensionless manipulability index and the shoulder's gravity
torque over it."""

from __future__ import annotations

import numpy as np

from nutarm.drawing import report_figures as figures
from nutarm.report.document import Figure, Section, Text
from nutarm.report.sections.common import (
    Context,
    characteristic_length,
    effort_unit,
    finite_limits,
    manipulability_index,
)

INDEX_LABEL = "max manipulability index w̃ (dimensionless)"


def sample(ctx: Context, n: int, planar: bool, rng) -> np.ndarray:
    lo, hi = finite_limits(ctx.robot)
    q = rng.uniform(lo, hi, size=(n, ctx.robot.dof))
    if planar and ctx.is_nut_arm:
        q[:, 0] = 0.0
    return q


def workspace_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Workspace")
    rng = np.random.default_rng(2021)
    n = 20_000 if ctx.quick else 1_600_000
    bins = 40 if ctx.quick else 150
    chunks = 1 if ctx.quick else 8
    length = characteristic_length(robot)
    pos, w, tau = [], [], []
    top_pos, top_w = [], []
    for k in range(chunks):
        ctx.progress(f"workspace sweep {k + 1}/{chunks} ({2 * n // chunks} configurations)")
        for planar, p_out, w_out in ((True, pos, w), (False, top_pos, top_w)):
            q = sample(ctx, n // chunks, planar, rng)
            p_out.append(robot.fk(q, limits="ignore")[:, :3, 3])
            w_out.append(manipulability_index(robot, q, length))
            if planar and robot.masses:
                tau.append(robot.gravity_torques(q, limits="ignore"))
    pos, w = np.concatenate(pos), np.concatenate(w)
    top_pos, top_w = np.concatenate(top_pos), np.concatenate(top_w)
    joint = 1 if robot.dof > 1 else 0
    jname = robot.joint_names[joint]
    unit = effort_unit(robot.joint_types[joint])
    plane = "vertical plane y = 0 (base yaw 0)" if ctx.is_nut_arm else "x–z projection"
    s.add(
        Text(
            f"{len(pos) + len(top_pos)} random configurations within the joint limits "
            f"(seeded); each map cell shows the largest value among the configurations whose "
            f"tool falls in it. Reach: |x| ≤ {np.abs(pos[:, 0]).max():.3f} m, "
            f"z ∈ [{pos[:, 2].min():.3f}, {pos[:, 2].max():.3f}] m. The colour is the "
            f"translational manipulability index w̃ = √det(J̃ J̃ᵀ), J̃ the tool-point velocity "
            f"rows of the world Jacobian with each revolute column divided by the arm's "
            f"length at home L = {length:.3g} m (prismatic columns are m/m already), so that "
            "w̃ has no unit and does not change when the arm is scaled; w̃ = 0 is a singular "
            "posture, and larger w̃ means the tool moves more readily in every direction."
        )
    )
    s.add(
        Figure(
            figures.maps(
                [
                    (
                        pos[:, 0],
                        pos[:, 2],
                        w,
                        "x (m)",
                        "z (m)",
                        INDEX_LABEL,
                        f"reachable region, {plane}",
                        "max",
                    ),
                    (
                        top_pos[:, 0],
                        top_pos[:, 1],
                        top_w,
                        "x (m)",
                        "y (m)",
                        INDEX_LABEL,
                        "reachable region seen from above",
                        "max",
                    ),
                ],
                ctx.figure("workspace.png"),
                bins,
                robot,
            ),
            "The reachable region coloured by the dimensionless manipulability index w̃ "
            f"(revolute columns of J_v divided by L = {length:.3g} m).",
        )
    )
    if not robot.masses:
        return s.add(Text("The model has no masses: it needs no holding torque anywhere."))
    torque = np.abs(np.concatenate(tau)[:, joint])
    s.add(
        Text(
            f"Motor sizing: the {jname} holding torque |τ| over the same sweep ranges from "
            f"{torque.min():.3f} to {torque.max():.3f} {unit}; the maps show, per tool "
            f"position, the worst (largest |τ|) and the best (smallest |τ|) posture there."
        )
    )
    s.add(
        Figure(
            figures.maps(
                [
                    (
                        pos[:, 0],
                        pos[:, 2],
                        torque,
                        "x (m)",
                        "z (m)",
                        f"max |τ| {jname} ({unit})",
                        f"{jname} holding torque, worst posture (largest |τ|)",
                        "max",
                    ),
                    (
                        pos[:, 0],
                        pos[:, 2],
                        torque,
                        "x (m)",
                        "z (m)",
                        f"min |τ| {jname} ({unit})",
                        f"{jname} holding torque, best posture (smallest |τ|)",
                        "min",
                    ),
                ],
                ctx.figure("shoulder_torque.png"),
                bins,
                robot,
            ),
            f"Holding torque magnitude |τ| of {jname} over the reachable region (point masses "
            "only): left the largest any posture reaching the cell needs, right the smallest.",
        )
    )
    return s
