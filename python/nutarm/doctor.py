"""The model doctor: a serial chain's joints as lines in space, its limits, masses, reach
and warnings, and whether two descriptions are the same arm.

Joints are compared as lines in space (from the columns of the space Jacobian,
S_i = (ω_i, v_i): a revolute joint is the line along ω through ω × v, a prismatic one the
direction v), at home and at random q, and two models also by the distance between their
tool poses. `nutarm check` prints what `examine` and `compare` return.

Random q are drawn uniformly within the joint limits; a joint without limits is drawn
from [-180°, 180°] (rotations) or [-1, 1] m (slides).
"""

from __future__ import annotations

import math

import numpy as np

from nutarm import Robot

TOL = 1e-9
"""Lines, directions and poses closer than this (m, rad) count as the same."""


# --- sampling and axes -----------------------------------------------------------------


def random_q(robot: Robot, n: int, rng: np.random.Generator) -> np.ndarray:
    """n configurations uniform within the limits (`Robot.sampling_limits` where open)."""
    lo, hi = robot.sampling_limits.T
    return lo + rng.random((n, robot.dof)) * (hi - lo)


def axis_lines(robot: Robot, q: np.ndarray) -> list[dict]:
    """Each joint's axis at q in the base frame: kind, unit direction, and (for
    rotations) the point of the line nearest the base origin."""
    s = robot.jacobian(q, "space", limits="ignore")
    lines = []
    for i, kind in enumerate(robot.joint_types):
        w, v = s[:3, i], s[3:, i]
        if kind == "prismatic":
            lines.append({"kind": kind, "direction": v, "point": None})
        else:
            # v = −ω × r + h ω, so ω × v is the point of the line nearest the origin.
            lines.append({"kind": kind, "direction": w, "point": np.cross(w, v)})
    return lines


def line_difference(a: dict, b: dict) -> tuple[float, float]:
    """(angle between directions in rad, distance between the lines in m)."""
    # atan2 keeps its digits for nearly equal directions, where arccos of the dot loses half.
    u, w = a["direction"], b["direction"]
    angle = float(np.arctan2(np.linalg.norm(np.cross(u, w)), u @ w))
    if a["point"] is None or b["point"] is None:
        return angle, 0.0
    d = b["point"] - a["point"]
    n = np.cross(a["direction"], b["direction"])
    if np.linalg.norm(n) < TOL:
        distance = float(np.linalg.norm(np.cross(d, a["direction"])))
    else:
        distance = float(abs(d @ n) / np.linalg.norm(n))
    return angle, distance


# --- one model -------------------------------------------------------------------------


def examine(robot: Robot, qs: np.ndarray) -> dict:
    home = axis_lines(robot, np.zeros(robot.dof))
    joints = []
    for i, (name, kind, (lo, hi), line) in enumerate(
        zip(robot.joint_names, robot.joint_types, robot.limits, home, strict=True)
    ):
        joints.append(
            {
                "index": i,
                "name": name,
                "type": kind_name(kind, lo, hi),
                # JSON has no infinity: a continuous joint's limits are null.
                "limits": [lo, hi] if np.isfinite(hi - lo) else None,
                "direction": line["direction"],
                "point": line["point"],
            }
        )
    frames = robot.fk_frames(np.zeros(robot.dof), limits="ignore")
    at_home = robot.mass_positions(np.zeros(robot.dof), limits="ignore")
    masses = [
        {"link": pm.link, "kg": pm.mass, "at_home": p}
        for pm, p in zip(robot.masses, at_home, strict=True)
    ]
    return {
        "dof": robot.dof,
        "joints": joints,
        "masses": masses,
        "reach": reach(robot, qs, home[0] if robot.dof else None, frames),
        "warnings": warnings(robot, qs, home),
        "samples": len(qs),
    }


def kind_name(kind: str, lo: float, hi: float) -> str:
    """The joint's type as URDF names it: a revolute joint without limits is continuous."""
    return "continuous" if kind == "revolute" and not np.isfinite(hi - lo) else kind


def reach(robot: Robot, qs: np.ndarray, first: dict | None, frames: np.ndarray) -> dict:
    """Min and max distance of the tool point from the first joint's axis line."""
    if first is None:
        return {"min": None, "max": None}
    p = robot.fk(qs, limits="ignore")[:, :3, 3]
    u = first["direction"]
    # A slide's line runs through its joint origin, which at home is link 1's origin.
    point = first["point"] if first["point"] is not None else frames[0][:3, 3]
    d = np.linalg.norm(np.cross(p - point, u), axis=1)
    return {"min": float(d.min()), "max": float(d.max())}


def warnings(robot: Robot, qs: np.ndarray, home: list[dict]) -> list[str]:
    out = []
    j = robot.jacobian(qs, "world", limits="ignore")  # rows (ω, ṗ) of the tool point
    for i, name in enumerate(robot.joint_names):
        if np.abs(j[:, 3:, i]).max() < TOL:
            out.append(f"joint {i} ('{name}') never moves the tool point (it only turns the tool)")
    lines = [axis_lines(robot, q) for q in qs[: min(len(qs), 100)]]
    for a in range(robot.dof):
        for b in range(a + 1, robot.dof):
            same = [
                home[a]["kind"] == home[b]["kind"] and max(line_difference(x[a], x[b])) < TOL
                for x in lines
            ]
            names = f"joints {a} and {b} ('{robot.joint_names[a]}', '{robot.joint_names[b]}')"
            if all(same):
                out.append(
                    f"{names} have coincident axes at every q tried: one of them is redundant"
                )
            elif (
                max(line_difference(home[a], home[b])) < TOL and home[a]["kind"] == home[b]["kind"]
            ):
                out.append(f"{names} have coincident axes at home (a singular home pose)")
    for i, (kind, (lo, hi)) in enumerate(zip(robot.joint_types, robot.limits, strict=True)):
        if kind != "prismatic" and np.isfinite(hi - lo) and hi - lo > 2 * math.pi + TOL:
            out.append(
                f"joint {i} ('{robot.joint_names[i]}') limits span {math.degrees(hi - lo):.1f}°, "
                "more than a full turn"
            )
    for i, (kind, (lo, hi)) in enumerate(zip(robot.joint_types, robot.limits, strict=True)):
        if lo == hi:
            unit = "m" if kind == "prismatic" else "°"
            value = lo if kind == "prismatic" else math.degrees(lo)
            out.append(
                f"joint {i} ('{robot.joint_names[i]}') has the limits [{value:g}, {value:g}] "
                f"{unit}: it cannot move (a URDF <limit> without lower and upper reads as "
                "[0, 0])"
            )
    if not robot.masses:
        out.append("the model has no masses: its gravity torques are zero")
    return out


# --- two models ------------------------------------------------------------------------


def compare(a: Robot, b: Robot, samples: int, rng: np.random.Generator) -> dict:
    """Whether two descriptions are the same arm; if not, the first joint that differs."""
    result: dict = {"agree": False, "samples": samples}
    if a.dof != b.dof:
        result["difference"] = f"the models have {a.dof} and {b.dof} joints"
        return result
    qs = np.vstack([np.zeros(a.dof), random_q(a, samples, rng)])
    first = None
    for k, q in enumerate(qs):
        for i, (la, lb) in enumerate(zip(axis_lines(a, q), axis_lines(b, q), strict=True)):
            angle, distance = line_difference(la, lb)
            if la["kind"] != lb["kind"] or angle > TOL or distance > TOL:
                first = {
                    "joint": i,
                    "name": a.joint_names[i],
                    "at_home": k == 0,
                    "q": q,
                    "a": la,
                    "b": lb,
                    "angle_deg": math.degrees(angle),
                    "distance": distance,
                }
                break
        if first is not None:
            break
    ta, tb = a.fk(qs, limits="ignore"), b.fk(qs, limits="ignore")
    dp = np.linalg.norm(ta[:, :3, 3] - tb[:, :3, 3], axis=1)
    # ‖Ra − Rb‖_F = 2√2 sin(θ/2) for the angle θ of Raᵀ Rb, exact also for small θ.
    chord = np.linalg.norm(ta[:, :3, :3] - tb[:, :3, :3], axis=(1, 2)) / (2 * math.sqrt(2))
    dr = np.degrees(2 * np.arcsin(np.clip(chord, 0.0, 1.0)))
    result.update(
        agree=first is None and dp.max() < TOL and dr.max() < math.degrees(TOL),
        first_difference=first,
        tool_position_max=float(dp.max()),
        tool_rotation_max_deg=float(dr.max()),
        tool_position_at_home=float(dp[0]),
    )
    return result
