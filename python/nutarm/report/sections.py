"""The report's sections, mirroring the seed; every number here is computed, none typed
(the seed's own printed numbers come from `seed.py`).

The seed's configurations are used with its slider value "1" read in its own length unit
(0.1 m), so that these sections and the seed-vs-nutarm table describe the same poses.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from nutarm import Robot
from nutarm.builtin import DH_JOINT_TYPES, dh_table, nut_arm_dh
from nutarm.report import figures, seed
from nutarm.report import seed_errors as se
from nutarm.report.document import Figure, Pre, Section, Table, Text
from nutarm.report.forensics import (
    AGREES,
    REPRODUCED,
    UNEXPLAINED,
    fk_hypotheses,
    mass_positions,
    seed_vs_nutarm,
    span,
    stop_readings,
)

G = 9.81


@dataclass
class Context:
    robot: Robot
    is_nut_arm: bool
    out: Path
    quick: bool
    progress: Callable[[str], None]

    def figure(self, name: str) -> Path:
        return self.out / name


# --- formatting -------------------------------------------------------------------------


def num(x: float, digits: int = 4) -> str:
    s = f"{x:.{digits}f}"
    return s[1:] if s.startswith("-") and float(s) == 0 else s


def vec(v, digits: int = 4) -> str:
    v = np.atleast_1d(np.asarray(v, dtype=float))
    if v.ndim == 1:
        return "(" + ", ".join(num(x, digits) for x in v) + ")"
    return "[" + "; ".join(vec(r, digits) for r in v) + "]"


def mat(m, digits: int = 4) -> str:
    cells = [[num(x, digits) for x in row] for row in np.atleast_2d(m)]
    w = max(len(c) for row in cells for c in row)
    return "\n".join("  ".join(c.rjust(w) for c in row) for row in cells)


def q_text(robot: Robot, q) -> str:
    return (
        "("
        + ", ".join(
            f"{v:.4g} m" if k == "prismatic" else f"{math.degrees(v):.4g}°"
            for v, k in zip(q, robot.joint_types, strict=True)
        )
        + ")"
    )


def effort_unit(kind: str) -> str:
    return "N" if kind == "prismatic" else "N·m"


def seed_q_si(q_seed: np.ndarray) -> np.ndarray:
    """A seed configuration with its slider converted from seed units to metres."""
    q = np.array(q_seed, dtype=float)
    q[2] *= seed.SEED_UNIT_M
    return q


def configurations(robot: Robot, is_nut_arm: bool) -> dict[str, np.ndarray]:
    """The configurations the sections evaluate: the seed's for the nut arm."""
    if is_nut_arm:
        return {
            "home": np.zeros(4),
            "Fig. 7 case 1": seed_q_si(seed.FIG7_CASE1),
            "Fig. 7 case 2 / Fig. 6": seed_q_si(seed.FIG6),
            "statics θ_g": seed_q_si(seed.STATICS),
        }
    lo, hi = finite_limits(robot)
    rng = np.random.default_rng(5)
    return {"home": np.zeros(robot.dof), "random (seed 5)": rng.uniform(lo, hi)}


def finite_limits(robot: Robot) -> tuple[np.ndarray, np.ndarray]:
    """Joint limits with infinite ones replaced by ±π (revolute) or [0, 1] m."""
    lim = np.array(robot.limits, dtype=float)
    for i, kind in enumerate(robot.joint_types):
        default = (-np.pi, np.pi) if kind != "prismatic" else (0.0, 1.0)
        lim[i] = [
            lim[i, 0] if np.isfinite(lim[i, 0]) else default[0],
            lim[i, 1] if np.isfinite(lim[i, 1]) else default[1],
        ]
    return lim[:, 0], lim[:, 1]


# --- seed vs nutarm -------------------------------------------------------------------


def forensics_section(ctx: Context) -> Section:
    rows = seed_vs_nutarm()
    counts = {s: sum(r.status == s for r in rows) for s in (AGREES, REPRODUCED, UNEXPLAINED)}
    s = Section("Seed vs nutarm: every number the seed prints")
    s.add(
        Text(
            f"{len(rows)} printed quantities: {counts[AGREES]} agree with nutarm, "
            f"{counts[REPRODUCED]} differ and are reproduced by re-running the seed's "
            f"erroneous model (`nutarm.report.seed_errors`), {counts[UNEXPLAINED]} are "
            "unexplained. Units are the seed's: lengths in its unit u = 0.1 m (its code's "
            "L0, L1, L3 = 5, 11, 5), forces in N, moments in N·u; nutarm computes the "
            "described arm in the same unit (masses 50/100/50 g, g = 9.81 m/s²). A number "
            "is 'reproduced' only if the erroneous model's output prints as the seed's "
            "(within one unit of its last printed digit, which admits its truncations)."
        ),
        Text(
            "Main causes: (1) its forward kinematics turned the elbow about the shoulder "
            "(S3 = S1); (2) its inverse kinematics is a planar gradient descent stopped "
            "after ~1200 steps, and its p̂ is then the wrong FK again; (3) its statics adds "
            "two masses, rounds g to 10, and gives every joint the whole F_net through a "
            "Jacobian not evaluated at the statics pose. Details and the search behind "
            "each finding are in the docstring of `nutarm/report/seed_errors.py`."
        ),
        Table(
            [
                "quantity",
                "seed (printed)",
                "nutarm",
                "max |Δ|",
                "seed's error re-run",
                "status",
                "cause",
            ],
            [
                [
                    r.item,
                    vec(r.seed),
                    vec(r.ours),
                    num(r.difference, 4),
                    "—" if r.reproduction is None else vec(r.reproduction),
                    r.status,
                    r.cause or "—",
                ]
                for r in rows
            ],
        ),
    )
    s.add(
        Text(
            "Which arm produced Fig. 7? Each screw set the seed prints, run through "
            "`Robot.from_poe` at its two configurations (seed units); only the elbow turning "
            "about the shoulder gives both printed poses:"
        ),
        Table(
            ["screws", "p at case 1", "p at case 2", "reproduces Fig. 7"],
            [
                [name, vec(p1), vec(p2), "yes" if ok else "no"]
                for name, p1, p2, ok in fk_hypotheses()
            ],
        ),
    )
    readings, windows = stop_readings()
    (stated,) = [r for r in readings if r.rule == se.THETA_STEP_RULE.name]
    s.add(
        Text(
            "When did the seed's gradient descent stop? nutarm runs it (`Robot.ik(..., "
            "method='gradient', record_q_history=True)`) towards Fig. 7 case 2 and keeps every "
            f"iterate: θ_k rounds to the printed θ̂ {vec(seed.IK_THETA_CASE2.value)} only at "
            f"iterations {span(windows.theta)}, and the seed's erroneous FK at θ_k also gives "
            f"the printed p̂ only at {span(windows.both)}. The seed states a threshold of 1e-4 "
            "without saying on what; each reading of it, applied to the same run:"
        ),
        Table(
            [
                "stopping rule",
                "stops at iteration",
                "θ there",
                "erroneous FK p̂ there",
                "prints as θ̂, p̂",
            ],
            [
                [
                    r.rule,
                    str(r.iteration),
                    vec(r.theta),
                    vec(r.p_hat),
                    "yes" if r.prints_as_seed else "no",
                ]
                for r in readings
            ],
        ),
        Text(
            "So the stated rule read as a step on θ (nutarm's own `gradient_stop='step'`) stops "
            f"at iteration {stated.iteration}, far from the printed θ̂; the rule that "
            "lands in the printed window is inferred from the printed numbers, not stated."
        ),
    )
    return s


# --- model ----------------------------------------------------------------------------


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
                [str(link), num(m, 4), vec(p)]
                for (link, m, _), p in zip(robot.masses, home_points, strict=True)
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


# --- forward kinematics ---------------------------------------------------------------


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


# --- inverse kinematics ---------------------------------------------------------------


def ik_targets() -> dict[str, np.ndarray]:
    """The seed's IK targets (Fig. 7, its FK's output) in metres."""
    return {
        "case 1 (−1.6, 0, 0.6)": seed.FK_T_CASE1.value[:3, 3] * seed.SEED_UNIT_M,
        "case 2 (1.6, 0, 0.6)": seed.FK_T_CASE2.value[:3, 3] * seed.SEED_UNIT_M,
    }


def ik_section(ctx: Context) -> Section:
    robot = ctx.robot
    s = Section("Inverse kinematics")
    if not ctx.is_nut_arm:
        return s.add(Text("The seed's targets and closed form belong to the nut arm; skipped."))
    targets = ik_targets()
    s.add(
        Text(
            "The seed's targets are positions. A position leaves a one-parameter family of "
            "solutions (4 joints, 3 equations); fixing the tool pitch φ = q1 + q3 makes it "
            "finite: two branches per pitch, front (boom towards the target) and back (base "
            "turned half a turn). nutarm's closed form (`Robot.ik_closed_form(p, pitch=φ)`) "
            "gives both for the pitches 0 (tool level), −90° (tool pointing down at a nut) and "
            "+90°, each checked by forward kinematics:"
        )
    )
    rows, drawn = [], {}
    for tname, p in targets.items():
        for pitch in (0.0, -np.pi / 2, np.pi / 2):
            for b in robot.ik_closed_form(p, pitch=pitch).branches:
                err = np.linalg.norm(robot.fk(b.q, limits="ignore")[:3, 3] - p)
                rows.append(
                    [
                        tname,
                        f"{math.degrees(pitch):g}°",
                        b.branch,
                        q_text(robot, b.q),
                        "yes" if b.within_limits else f"no: {b.message}",
                        f"{err:.1e}",
                    ]
                )
                if b.within_limits:
                    drawn[f"{tname[:6]} φ={math.degrees(pitch):g}° {b.branch}"] = b.q
    s.add(Table(["target", "pitch φ", "branch", "q", "within limits", "‖FK(q) − p‖ (m)"], rows))
    s.add(
        Figure(
            figures.ik_solutions(robot, targets, drawn, ctx.figure("ik_solutions.png")),
            "Every in-limit closed-form branch for the seed's two targets (× marks).",
        )
    )

    # The seed's gradient descent, run by nutarm on the seed-unit arm (errors → metres).
    run_on = 2000 if ctx.quick else 20000
    descent = se.seed_descent(seed.FK_T_CASE2.value[:3, 3], iterations=run_on)
    error = descent.error * seed.SEED_UNIT_M
    stated, inferred = descent.stop(se.THETA_STEP_RULE), descent.seed_stop
    _, windows = stop_readings()
    curves = {
        f"seed's GD, stopped by the inferred rule (it. {inferred})": (
            np.arange(inferred + 1),
            error[: inferred + 1],
        ),
        "the same GD run on (no stop)": (np.arange(len(error)), error),
        f"stated 1e-4 as a step on θ: stops at it. {stated}": (
            np.array([stated]),
            error[stated : stated + 1],
        ),
    }
    s.add(
        Text(
            "The seed's gradient descent (its Sec. II-C, run by nutarm's "
            "`Robot.ik(method='gradient')` on the seed-unit arm) for target case 2. Its "
            f"stated threshold 1e-4, read as a step on θ, stops at iteration {stated} with a "
            f"position error of {error[stated]:.2e} m and θ = {vec(descent.q[stated])} "
            f"(θ2 in u), far from the printed θ̂ {vec(seed.IK_THETA_CASE2.value)}. The "
            f"printed θ̂ appears only at iterations {span(windows.theta)} (and p̂ with it at "
            f"{span(windows.both)}); the rule that lands there, ‖x_(k+1) − x_k‖₁ < 1e-5 "
            f"(iteration {inferred}, error {error[inferred]:.2e} m), is an inference. Run on, "
            f"the descent reaches {error[-1]:.1e} m after {len(error) - 1} iterations."
        )
    )
    s.add(*numeric_ik(ctx, targets, curves))
    s.add(
        Figure(
            figures.ik_convergence(curves, ctx.figure("ik_convergence.png")),
            "Tool position error against iteration: the seed's gradient descent beside "
            "nutarm's solvers (LM keeps no per-iteration history: its final point is shown).",
        )
    )
    return s


def numeric_ik(ctx: Context, targets, curves) -> list:
    """nutarm's numeric IK for the seed's targets: Levenberg–Marquardt and, for
    comparison, the seed's gradient descent with nutarm's default stop."""
    robot = ctx.robot
    rows = []
    for tname, p in targets.items():
        for method in ("lm", "gradient"):
            r = robot.ik(p, task="position", method=method)
            rows.append(
                [
                    tname,
                    method,
                    q_text(robot, r.q),
                    str(bool(r.converged)),
                    f"{r.position_error:.1e}",
                    str(r.iterations),
                ]
            )
            if not tname.startswith("case 2"):
                continue
            if r.history is not None:  # the gradient method's error per iteration
                curves[f"nutarm {method} (metre arm)"] = (np.arange(len(r.history)), r.history)
            else:
                curves[f"nutarm {method} (final)"] = (
                    np.array([r.iterations]),
                    np.array([r.position_error]),
                )
    return [
        Text("nutarm's numeric IK (position task, from q = 0, on the arm in metres):"),
        Table(["target", "method", "q", "converged", "position error (m)", "iterations"], rows),
    ]


# --- velocity kinematics --------------------------------------------------------------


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


# --- statics --------------------------------------------------------------------------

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


# --- workspace ------------------------------------------------------------------------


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
