"""Forward and velocity kinematics at the seed's configurations."""

from __future__ import annotations

import numpy as np

from nutarm.builtin import nut_arm_dh
from nutarm.drawing import report_figures as figures
from nutarm.report.document import Figure, Pre, Section, Table, Text
from nutarm.report.sections.common import (
    DEFAULT_POSE,
    DEFAULT_POSE_RULE,
    Context,
    characteristic_length,
    configurations,
    manipulability_index,
    mat,
    num,
    q_text,
    vec,
)


def fk_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Forward kinematics")
    configs = configurations(ctx.robot, ctx.is_nut_arm, ctx.q)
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
    if ctx.is_nut_arm:
        title = "the seed's configurations"
        caption = "The arm at each of the seed's configurations (slider 1 u = 0.1 m)."
    else:
        title = "configurations"
        caption = f"The arm at {' and at '.join(configs)}."
        if DEFAULT_POSE in configs:
            caption += f" The default pose: {DEFAULT_POSE_RULE}."
    path = figures.configurations(robot, configs, ctx.figure("fk_configurations.png"), title)
    s.add(Figure(path, caption + " Joints as dots, the tool as a square."))
    return s


def velocity_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Velocity kinematics")
    name, q = ctx.pose("Fig. 7 case 2 / Fig. 6")
    js = robot.jacobian(q, "space", limits="ignore")
    jw = robot.jacobian(q, "world", limits="ignore")
    sv = np.linalg.svd(js, compute_uv=False)
    rank = int(np.sum(sv > 1e-10 * max(sv.max(), 1.0)))
    pose = f"{name}, q = {q_text(robot, q)}"
    length = characteristic_length(robot)
    w_lin = float(manipulability_index(robot, q, length))
    seed_note = "; the seed's Eq. 12 is at this pose" if ctx.q is None and ctx.is_nut_arm else ""
    s.add(
        Text(
            f"Space Jacobian J_s at {name}, q = {q_text(robot, q)} (rows ω, v; v in m/s per "
            f"unit joint rate{seed_note}):"
        ),
        Pre(mat(js)),
        Table(
            ["quantity", "value"],
            [
                ["rank of J_s", str(rank)],
                ["singular values of J_s", vec(sv)],
                [
                    "translational manipulability index √det(J̃ J̃ᵀ) (dimensionless; "
                    f"J̃: J_v with revolute columns ÷ L = {length:.3g} m)",
                    num(w_lin, 5),
                ],
            ],
        ),
        Figure(
            figures.velocity_ellipse(robot, q, jw, pose, ctx.figure("velocity_ellipsoid.png")),
            f"The tool's linear-velocity ellipsoid {{J_v q̇ : ‖q̇‖ ≤ 1}} at {name}, "
            f"q = {q_text(robot, q)}: every tool velocity that joint rates of norm at most 1 "
            "(rad/s and m/s mixed, as J_v mixes them) can give. Right: its x–z section; the "
            "arrows are the section's principal semi-axes, labelled with their speed, the "
            "longest pointing where the tool moves fastest. Velocities are drawn as the "
            "distance covered in the stated time (the scale in each title).",
        ),
    )
    return s
