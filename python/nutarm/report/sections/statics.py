"""Statics at one pose: gravity on the point masses, and a tool wrench, each with an
independent check (the outboard masses' wrenches through the space screws; the tool
wrench moved to the space frame by hand)."""

from __future__ import annotations

import numpy as np

from nutarm.drawing import report_figures as figures
from nutarm.report.document import Figure, Section, Table, Text
from nutarm.report.forensics import mass_positions
from nutarm.report.sections.common import (
    DEFAULT_POSE,
    DEFAULT_POSE_RULE,
    DEFAULT_WRENCH,
    Context,
    G,
    effort_unit,
    num,
    q_text,
    vec,
    wrench_text,
)

TOOL_FORCE = np.array([0.0, 0.0, -20.0])
"""The nut arm's stated task: the tool presses 20 N down on the nut …"""
TOOL_TORQUE = 2.0
"""… and tightens it with 2 N·m about the tool's own x axis."""


def tool_wrench(ctx: Context, tool: np.ndarray) -> tuple[np.ndarray, str, str]:
    """(wrench, frame, what it is) at the tool pose `tool`: the user's, else the nut
    task for the nut arm, else 10 N down."""
    if ctx.wrench is not None:
        return ctx.wrench, ctx.frame, "the chosen tool wrench (`--wrench`, `--frame`)"
    if ctx.is_nut_arm:
        wrench = np.concatenate([TOOL_TORQUE * tool[:3, 0], TOOL_FORCE])
        what = (
            f"the nut task: the tool presses {abs(TOOL_FORCE[2]):g} N down on the nut and "
            f"tightens it with {TOOL_TORQUE:g} N·m about its own x axis"
        )
        return wrench, "world", what
    return DEFAULT_WRENCH, "world", "the default tool wrench: the tool presses 10 N down"


def in_space_frame(wrench: np.ndarray, frame: str, tool: np.ndarray) -> np.ndarray:
    """The wrench as a spatial wrench about the base origin, from its own frame."""
    m, f = wrench[:3], wrench[3:]
    r, p = tool[:3, :3], tool[:3, 3]
    if frame == "body":  # tool axes, about the tool point
        m, f = r @ m, r @ f
    if frame in ("body", "world"):  # about the tool point: move the moment to the origin
        m = m + np.cross(p, f)
    return np.concatenate([m, f])


def statics_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Statics")
    name, q = ctx.pose("statics θ_g")
    where = f"At {name}, q = {q_text(robot, q)}"
    if name == DEFAULT_POSE:
        where += f" ({DEFAULT_POSE_RULE})"
    js = robot.jacobian(q, "space", limits="ignore")
    tool = robot.fk(q, limits="ignore")
    wrench, frame, what = tool_wrench(ctx, tool)
    tool_tau = robot.joint_torques(q, wrench, frame, limits="ignore")
    tool_check = js.T @ in_space_frame(wrench, frame, tool)
    torques = {"tool wrench": tool_tau}
    columns = [tool_tau, tool_check]
    headers = ["joint", "unit", "tool wrench τ = Jᵀ F", "J_sᵀ F_s check"]
    if robot.masses:
        s.add(
            Text(
                f"{where}; g = {G} m/s² along −z. Each point mass's holding force is "
                "f = +m·g ẑ (the force the arm exerts to hold it); its wrench about the base "
                "origin is (r × f, f):"
            )
        )
        points, forces, gravity, check = gravity_table(ctx, q, js, s)
        torques = {"gravity": gravity, **torques, "total": gravity + tool_tau}
        columns = [gravity, check, *columns, gravity + tool_tau]
        headers = [*headers[:2], "gravity τ", "Σ over outboard masses S_iᵀF_k", *headers[2:]]
        headers.append("total")
        checks = f"Gravity and its check differ by at most {np.abs(gravity - check).max():.1e}; "
    else:
        s.add(
            Text(
                f"{where}. The model has no masses, so gravity needs no joint effort; only "
                "the tool wrench's efforts are shown."
            )
        )
        points, forces, checks = np.zeros((0, 3)), np.zeros((0, 3)), ""
    s.add(
        Table(
            headers,
            [
                [n, effort_unit(k), *(num(c[i]) for c in columns)]
                for i, (n, k) in enumerate(zip(robot.joint_names, robot.joint_types, strict=True))
            ],
        ),
        Text(
            f"Tool wrench: {what}; {wrench_text(wrench, frame)}, τ = J_{frame}ᵀ F. {checks}"
            f"the tool torques and their check (the wrench moved to the base origin by hand, "
            f"through the space Jacobian) by {np.abs(tool_tau - tool_check).max():.1e}."
        ),
    )
    title = f"at {name}: q = {q_text(robot, q)}; tool wrench {wrench_text(wrench, frame)}"
    path = figures.statics(robot, q, points, forces, torques, title, ctx.figure("statics.png"))
    caption = (
        f"Statics at {name}, q = {q_text(robot, q)}, with {wrench_text(wrench, frame)}. "
        + (
            "Left: the holding forces +m·g on the arm's point masses. "
            if robot.masses
            else "Left: the arm (it has no masses). "
        )
        + "Right: the joint efforts that hold the pose."
    )
    s.add(Figure(path, caption))
    return s


def gravity_table(ctx: Context, q: np.ndarray, js: np.ndarray, s: Section):
    """The masses' holding wrenches (a table in `s`), gravity τ and its check."""
    robot = ctx.robot
    points = mass_positions(robot, q)
    forces = np.zeros_like(points)
    forces[:, 2] = [pm.mass * G for pm in robot.masses]
    wrenches = np.hstack([np.cross(points, forces), forces])
    rows = [
        [str(pm.link), num(pm.mass), vec(p), vec(f), vec(w[:3])]
        for pm, p, f, w in zip(robot.masses, points, forces, wrenches, strict=True)
    ]
    rows.append(
        [
            "F_net",
            num(sum(pm.mass for pm in robot.masses)),
            "—",
            vec(wrenches[:, 3:].sum(0)),
            vec(wrenches[:, :3].sum(0)),
        ]
    )
    s.add(Table(["link", "mass (kg)", "r (m)", "f (N)", "r × f (N·m)"], rows))
    gravity = robot.gravity_torques(q, limits="ignore")
    # Independent check: joint i carries only the masses on links beyond it, τ_i = S_iᵀ F_k.
    check = np.array(
        [
            sum(
                js[:, i] @ w
                for pm, w in zip(robot.masses, wrenches, strict=True)
                if pm.link >= i + 1
            )
            for i in range(robot.dof)
        ]
    )
    return points, forces, gravity, check
