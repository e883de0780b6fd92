"""The model section: joints, limits, masses, screws, DH table, the arm at home."""

from __future__ import annotations

import math

import numpy as np

from nutarm.builtin import DH_JOINT_TYPES, dh_table
from nutarm.drawing import report_figures as figures
from nutarm.report.document import Figure, Pre, Section, Table, Text
from nutarm.report.forensics import mass_positions
from nutarm.report.sections.common import Context, mat, num, vec


def model_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("The model")
    joint_rows = []
    for name, kind, (lo, hi), pitch in zip(
        robot.joint_names, robot.joint_types, robot.limits, robot.pitches, strict=True
    ):
        if kind == "prismatic":
            limits = f"[{lo:.4g}, {hi:.4g}] m"
        else:
            limits = f"[{math.degrees(lo):.4g}°, {math.degrees(hi):.4g}°]"
        joint_rows.append([name, kind + (f" (pitch {pitch:g} m/rad)" if pitch else ""), limits])
    s.add(Table(["joint", "type", "limits"], joint_rows))
    home_points = mass_positions(robot, np.zeros(robot.dof)) if robot.masses else []
    s.add(
        Table(
            ["link", "mass (kg)", "position at home (m)"],
            [
                [str(pm.link), num(pm.mass, 4), vec(p)]
                for pm, p in zip(robot.masses, home_points, strict=True)
            ],
        )
    )
    s.add(
        Text("Space screw axes S_i = (ω, v) at home (v in m), and the home pose M:"),
        Table(
            ["joint", "ωx", "ωy", "ωz", "vx", "vy", "vz"],
            [
                [n] + [num(x) for x in sc]
                for n, sc in zip(robot.joint_names, robot.screws(), strict=True)
            ],
        ),
        Pre(mat(robot.home)),
    )
    if ctx.is_nut_arm:
        s.add(
            Text(
                "Modified (Craig) DH table: the seed's Fig. 4 with the +90° offset on θ1 "
                "that it lacks (without it the boom points at the floor at home); the joint "
                "variable adds to the d (P) or θ (R) entry:"
            ),
            Table(
                ["row", "type", "α_{i−1}", "a_{i−1} (m)", "d_i (m)", "θ_i"],
                [
                    [str(i), t, f"{r['alpha']:g}°", num(r["a"]), num(r["d"]), f"{r['theta']:g}°"]
                    for i, (r, t) in enumerate(zip(dh_table(), DH_JOINT_TYPES, strict=True))
                ],
            ),
        )
    path = figures.configurations(
        robot, {"home": np.zeros(robot.dof)}, ctx.figure("model_home.png"), "the arm at home"
    )
    s.add(Figure(path, "The arm at home (q = 0): joints as dots, the tool as a square."))
    return s
