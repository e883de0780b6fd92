"""The report as text for the terminal: the model, then each of the seed's
configurations with its tool pose by PoE and by DH, space Jacobian and gravity torques."""

from __future__ import annotations

import math

import numpy as np

from nutarm import Robot
from nutarm.builtin import DH_JOINT_TYPES, dh_table, nut_arm_dh, seed_configurations
from nutarm.cli.common import effort_units, fmt, matrix, table


def model_section(robot: Robot, dh_rows: list[dict[str, float]] | None) -> str:
    lines = ["MODEL", ""]
    rows = []
    for name, kind, (lo, hi) in zip(
        robot.joint_names, robot.joint_types, robot.limits, strict=True
    ):
        if kind == "prismatic":
            rows.append([name, kind, f"[{lo:g}, {hi:g}] m"])
        else:
            rows.append([name, kind, f"[{math.degrees(lo):g}°, {math.degrees(hi):g}°]"])
    lines += [table(["joint", "type", "limits"], rows), ""]
    frames = robot.fk_frames(np.zeros(robot.dof), limits="ignore")
    mass_rows = []
    for link, mass, com in robot.masses:
        home = com if link == 0 else frames[link - 1][:3, :3] @ com + frames[link - 1][:3, 3]
        mass_rows.append([str(link), f"{mass:g} kg", ", ".join(fmt(v, 4) for v in home)])
    lines += [table(["link", "mass", "position at home (m)"], mass_rows), ""]
    lines += ["space screw axes S_i = (ω, v) at home:"]
    screw_rows = [
        [n] + [fmt(v, 4) for v in s] for n, s in zip(robot.joint_names, robot.screws(), strict=True)
    ]
    lines += [table(["joint", "ωx", "ωy", "ωz", "vx", "vy", "vz"], screw_rows), ""]
    lines += ["home pose M:", matrix(robot.home, 4), ""]
    if dh_rows is not None:
        lines += ["modified (Craig) DH table, the seed's Fig. 4 with θ1's +90° offset restored:"]
        dh = [
            [str(i), t, f"{r['alpha']:g}°", fmt(r["a"], 4), fmt(r["d"], 4), f"{r['theta']:g}°"]
            for i, (r, t) in enumerate(zip(dh_rows, DH_JOINT_TYPES, strict=True))
        ]
        lines += [table(["row", "type", "α_{i−1}", "a_{i−1}", "d_i (+q)", "θ_i (+q)"], dh), ""]
    return "\n".join(lines)


def configuration_section(robot: Robot, dh_robot: Robot | None, name: str, q: np.ndarray) -> str:
    q_text = ", ".join(
        f"{v:g} m" if k == "prismatic" else f"{math.degrees(v):g}°"
        for v, k in zip(q, robot.joint_types, strict=True)
    )
    pose = robot.fk(q, limits="ignore")
    lines = [f"CONFIGURATION {name}: q = ({q_text})", "", "tool pose by PoE:", matrix(pose)]
    if dh_robot is not None:
        dh_pose = dh_robot.fk(q, limits="ignore")
        diff = float(np.abs(pose - dh_pose).max())
        lines += ["tool pose by DH:", matrix(dh_pose), f"max |PoE − DH| = {diff:.2e}"]
    j = robot.jacobian(q, "space", limits="ignore")
    lines += ["", "space Jacobian (rows ω, v):", matrix(j)]
    lines += [f"rank {np.linalg.matrix_rank(j, tol=1e-10)}"]
    tau = robot.gravity_torques(q, limits="ignore")
    rows = [
        [n, u, fmt(t)] for n, u, t in zip(robot.joint_names, effort_units(robot), tau, strict=True)
    ]
    lines += ["", "gravity torques (g = 9.81 m/s² along −z):", table(["joint", "unit", "τ"], rows)]
    return "\n".join(lines)


def terminal_report(robot: Robot, is_nut_arm: bool = True) -> str:
    """The whole text report. For the nut arm the DH table is built and compared."""
    dh_robot = nut_arm_dh() if is_nut_arm else None
    parts = [model_section(robot, dh_table() if is_nut_arm else None)]
    configs = seed_configurations() if is_nut_arm else {"home": np.zeros(robot.dof)}
    for name, q in configs.items():
        parts.append(configuration_section(robot, dh_robot, name, q))
    return "\n\n".join(parts) + "\n"
