"""Forward and velocity kinematics at the seed's configurations."""

from __future__ import annotations

import numpy as np

from nutarm.builtin import nut_arm_dh
from nutarm.report import figures
from nutarm.report.document import Figure, Pre, Section, Table, Text
from nutarm.report.sections.common import Context, configurations, mat, num, q_text, vec


def fk_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Forward kinematics")
    configs = configurations(ctx.robot, ctx.is_nut_arm)
    dh_robot = nut_arm_dh() if ctx.is_nut_arm else None
    rows = []
    for name, q in configs.items():
        pose = robot.fk(q, limits="ignore")
        row = [name, q_text(robot, q), vec(pose[:3, 3])]
        if dh_robot is not None:
            row.append(f"{np.abs(pose - dh_robot.fk(q, limits='ignore')).max():.1e}")
        rows.append(row)
        s.add(Text(f"base_T_tool at {name}, q = {q_text(robot, q)} (PoE):"), Pre(mat(pose)))
    headers = ["configuration", "q", "tool position (m)"]
    if dh_robot is not None:
        headers.append("max |T_PoE − T_DH|")
        s.add(Text("The same poses from the corrected DH table agree with the PoE ones:"))
    s.add(Table(headers, rows))
    path = figures.configurations(
        robot, configs, ctx.figure("fk_configurations.png"), "seed's configurations"
    )
    s.add(Figure(path, "The arm at each of the seed's configurations (slider 1 u = 0.1 m)."))
    return s


def velocity_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Velocity kinematics")
    configs = configurations(ctx.robot, ctx.is_nut_arm)
    name = "Fig. 7 case 2 / Fig. 6" if ctx.is_nut_arm else "random (seed 5)"
    q = configs[name]
    js = robot.jacobian(q, "space", limits="ignore")
    jw = robot.jacobian(q, "world", limits="ignore")
    sv = np.linalg.svd(js, compute_uv=False)
    rank = int(np.sum(sv > 1e-10 * max(sv.max(), 1.0)))
    jv = jw[3:, :]
    w_full = float(np.prod(sv)) if js.shape[1] <= 6 else float("nan")
    w_lin = float(np.sqrt(max(np.linalg.det(jv @ jv.T), 0.0)))
    s.add(
        Text(
            f"Space Jacobian J_s at {name}, q = {q_text(robot, q)} (rows ω, v; v in m/s per "
            "unit joint rate; the seed's Eq. 12 is at this pose):"
        ),
        Pre(mat(js)),
        Table(
            ["quantity", "value"],
            [
                ["rank of J_s", str(rank)],
                ["singular values of J_s", vec(sv)],
                ["manipulability √det(J_sᵀJ_s)", num(w_full, 5)],
                [
                    "translational manipulability √det(J_v J_vᵀ), J_v = world rows v (m³/s³)",
                    num(w_lin, 5),
                ],
            ],
        ),
        Figure(
            figures.velocity_ellipse(robot, q, jw, ctx.figure("velocity_ellipsoid.png")),
            "The tool's linear-velocity ellipsoid {J_v q̇ : ‖q̇‖ ≤ 1} drawn on the arm.",
        ),
    )
    return s
