"""Statics at the seed's case: gravity, a tool wrench, and the seed's link wrenches."""

from __future__ import annotations

import numpy as np

from nutarm.report import figures
from nutarm.report.document import Figure, Section, Table, Text
from nutarm.report.forensics import mass_positions
from nutarm.report.sections.common import Context, G, configurations, effort_unit, num, q_text, vec

TOOL_FORCE = np.array([0.0, 0.0, -20.0])
"""The stated tool wrench: the tool presses 20 N down on the nut …"""
TOOL_TORQUE = 2.0
"""… and tightens it with 2 N·m about the tool's own x axis."""


def statics_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Statics")
    configs = configurations(ctx.robot, ctx.is_nut_arm)
    name = "statics θ_g" if ctx.is_nut_arm else "random (seed 5)"
    q = configs[name]
    s.add(
        Text(
            f"At {name}, q = {q_text(robot, q)}; g = {G} m/s² along −z. Each point mass's "
            "holding force is f = +m·g ẑ (the force the arm exerts to hold it); its wrench "
            "about the base origin is (r × f, f), as the seed's Eqs. 15–18 tabulate:"
        )
    )
    if not robot.masses:
        return s.add(Text("The model has no masses: no gravity torques."))
    points = mass_positions(robot, q)
    forces = np.zeros_like(points)
    forces[:, 2] = [m * G for _, m, _ in robot.masses]
    wrenches = np.hstack([np.cross(points, forces), forces])
    rows = [
        [str(link), num(m), vec(p), vec(f), vec(w[:3])]
        for (link, m, _), p, f, w in zip(robot.masses, points, forces, wrenches, strict=True)
    ]
    rows.append(
        [
            "F_net",
            num(sum(m for _, m, _ in robot.masses)),
            "—",
            vec(wrenches[:, 3:].sum(0)),
            vec(wrenches[:, :3].sum(0)),
        ]
    )
    s.add(Table(["link", "mass (kg)", "r (m)", "f (N)", "r × f (N·m)"], rows))
    gravity = robot.gravity_torques(q, limits="ignore")
    # Independent check: joint i carries only the masses on links beyond it, τ_i = S_iᵀ F_k.
    js = robot.jacobian(q, "space", limits="ignore")
    check = np.array(
        [
            sum(
                js[:, i] @ w
                for (link, _, _), w in zip(robot.masses, wrenches, strict=True)
                if link >= i + 1
            )
            for i in range(robot.dof)
        ]
    )
    tool = robot.fk(q, limits="ignore")
    wrench_world = np.concatenate([TOOL_TORQUE * tool[:3, 0], TOOL_FORCE])
    tool_tau = robot.joint_torques(q, wrench_world, "world", limits="ignore")
    p = tool[:3, 3]
    wrench_space = np.concatenate([wrench_world[:3] + np.cross(p, TOOL_FORCE), TOOL_FORCE])
    tool_check = js.T @ wrench_space
    kinds = robot.joint_types
    s.add(
        Table(
            [
                "joint",
                "unit",
                "gravity τ (nutarm)",
                "Σ over outboard masses S_iᵀF_k",
                "tool wrench τ",
                "J_sᵀ F_s check",
                "total",
            ],
            [
                [n, effort_unit(k), num(g), num(c), num(t), num(tc), num(g + t)]
                for n, k, g, c, t, tc in zip(
                    robot.joint_names, kinds, gravity, check, tool_tau, tool_check, strict=True
                )
            ],
        ),
        Text(
            f"Stated tool wrench: the tool presses {abs(TOOL_FORCE[2]):g} N down on the nut and "
            f"tightens it with {TOOL_TORQUE:g} N·m about its own x axis; in the world frame "
            f"F = {vec(wrench_world)} (m in N·m, f in N), τ = J_worldᵀ F. Gravity and its check "
            f"differ by at most {np.abs(gravity - check).max():.1e}; the tool torques and "
            f"their space-frame check by {np.abs(tool_tau - tool_check).max():.1e}."
        ),
        Figure(
            figures.statics(
                robot,
                q,
                points,
                forces,
                {"gravity": gravity, "tool wrench": tool_tau, "total": gravity + tool_tau},
                ctx.figure("statics.png"),
            ),
            "Left: the holding forces on the arm. Right: the joint efforts (gravity, the stated "
            "tool wrench, and both).",
        ),
    )
    return s
