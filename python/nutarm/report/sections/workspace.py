"""The workspace: reach, manipulability and the shoulder's gravity torque over it."""

from __future__ import annotations

import numpy as np

from nutarm.report import figures
from nutarm.report.document import Figure, Section, Text
from nutarm.report.sections.common import Context, effort_unit, finite_limits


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
    pos, w, tau = [], [], []
    top_pos, top_w = [], []
    for k in range(chunks):
        ctx.progress(f"workspace sweep {k + 1}/{chunks} ({2 * n // chunks} configurations)")
        for planar, p_out, w_out in ((True, pos, w), (False, top_pos, top_w)):
            q = sample(ctx, n // chunks, planar, rng)
            p_out.append(robot.fk(q, limits="ignore")[:, :3, 3])
            jv = robot.jacobian(q, "world", limits="ignore")[:, 3:, :]
            w_out.append(np.sqrt(np.abs(np.linalg.det(jv @ np.swapaxes(jv, -1, -2)))))
            if planar:
                tau.append(robot.gravity_torques(q, limits="ignore"))
    pos, w, tau = np.concatenate(pos), np.concatenate(w), np.concatenate(tau)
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
            f"z ∈ [{pos[:, 2].min():.3f}, {pos[:, 2].max():.3f}] m."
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
                        "max √det(J_v J_vᵀ) (m³/s³)",
                        f"reachable region, {plane}",
                        "max",
                    ),
                    (
                        top_pos[:, 0],
                        top_pos[:, 1],
                        top_w,
                        "x (m)",
                        "y (m)",
                        "max √det(J_v J_vᵀ) (m³/s³)",
                        "reachable region seen from above",
                        "max",
                    ),
                ],
                ctx.figure("workspace.png"),
                bins,
                robot,
            ),
            "The reachable region coloured by translational manipulability.",
        )
    )
    torque = tau[:, joint]
    s.add(
        Text(
            f"Motor sizing: the {jname} holding torque over the same sweep ranges from "
            f"{torque.min():.3f} to {torque.max():.3f} {unit}; the map shows, per tool position, "
            f"the worst (largest) and the best (smallest) torque any posture needs there."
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
                        f"max τ {jname} ({unit})",
                        f"{jname} gravity torque, worst posture",
                        "max",
                    ),
                    (
                        pos[:, 0],
                        pos[:, 2],
                        torque,
                        "x (m)",
                        "z (m)",
                        f"min τ {jname} ({unit})",
                        f"{jname} gravity torque, best posture",
                        "min",
                    ),
                ],
                ctx.figure("shoulder_torque.png"),
                bins,
                robot,
            ),
            f"Holding torque of {jname} over the reachable region (point masses only).",
        )
    )
    return s
