"""Inverse kinematics: for the nut arm closed-form branches, numeric IK and the seed's
gradient descent; for any other chain numeric IK (Levenberg–Marquardt) of poses it can
reach, each answer checked by forward kinematics."""

from __future__ import annotations

import math

import numpy as np

from nutarm.drawing import report_figures as figures
from nutarm.report import seed
from nutarm.report import seed_errors as se
from nutarm.report.document import Figure, Section, Table, Text
from nutarm.report.forensics import span, stop_readings
from nutarm.report.sections.common import (
    DEFAULT_POSE,
    DEFAULT_POSE_RULE,
    Context,
    finite_limits,
    q_text,
    vec,
)

CURVE_ITERATIONS = 40
"""The convergence curve of another arm: the error after 1 … this many iterations."""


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
        return any_chain_ik(ctx, s)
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
            "`Robot.ik_gradient` on the seed-unit arm) for target case 2. Its "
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
            r = robot.ik(p, task="position") if method == "lm" else robot.ik_gradient(p)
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


def any_chain_targets(ctx: Context) -> dict[str, np.ndarray]:
    """Two reachable targets: the tool pose at the analysis pose and at its mirror image
    within the limits (q → lower + upper − q); name → base_T_tool."""
    robot = ctx.robot
    name, q = ctx.pose(DEFAULT_POSE)
    lo, hi = finite_limits(robot)
    out = {}
    for label, qq in ((name, q), (f"{name} mirrored", lo + hi - q)):
        out[label] = robot.fk(qq, limits="ignore")
    return out


def any_chain_ik(ctx: Context, s: Section) -> Section:
    robot = ctx.robot
    targets = any_chain_targets(ctx)
    first = next(iter(targets))
    rule = f" ({DEFAULT_POSE_RULE})" if first == DEFAULT_POSE else ""
    s.add(
        Text(
            f"Numeric IK (Levenberg–Marquardt, `Robot.ik`, joint limits kept) of two reachable "
            f"targets: the tool pose at {first}{rule}, and at its mirror image within the "
            "limits (each joint's q → lower + upper − q). Each is solved as a full pose and as "
            "a position only, from nutarm's default start; `converged` means forward "
            "kinematics of the answer meets both tolerances (1e-9 m, 1e-9 rad)."
        )
    )
    rows, drawn = [], {}
    for tname, pose in targets.items():
        for task, target in (("pose", pose), ("position", pose[:3, 3])):
            r = robot.ik(target, task=task)
            reached = robot.fk(r.q, limits="ignore")
            dp = float(np.linalg.norm(reached[:3, 3] - pose[:3, 3]))
            dr = rotation_angle(reached[:3, :3].T @ pose[:3, :3])
            rows.append(
                [
                    tname,
                    task,
                    q_text(robot, r.q),
                    "yes" if r.converged else "no",
                    f"{dp:.1e}",
                    f"{math.degrees(dr):.1e}" if task == "pose" else "—",
                    str(r.iterations),
                    str(r.restarts),
                ]
            )
            if r.converged:
                drawn[f"{tname}, {task}"] = r.q
    s.add(
        Table(
            [
                "target",
                "task",
                "q",
                "converged",
                "‖FK(q) − p‖ (m)",
                "orientation error (°)",
                "iterations",
                "restarts",
            ],
            rows,
        ),
        Text(
            "A position task leaves the extra joints free: its answer need not be the pose "
            "the target came from."
        ),
        Figure(
            figures.ik_solutions(
                robot,
                {t: pose[:3, 3] for t, pose in targets.items()},
                drawn,
                ctx.figure("ik_solutions.png"),
            ),
            "The converged IK answers drawn on the arm, the targets' tool points as × marks.",
        ),
    )
    iterations, position, orientation = convergence(robot, targets[first])
    curves = {
        "position error (m)": (iterations, position),
        "orientation error (rad)": (iterations, orientation),
    }
    s.add(
        Figure(
            figures.ik_convergence(curves, ctx.figure("ik_convergence.png"), "error (m or rad)"),
            f"Levenberg–Marquardt on the pose target at {first}: the errors of one attempt "
            f"(no restarts) stopped after k = 1 … {CURVE_ITERATIONS} iterations; the curve "
            "ends where the attempt converged.",
        )
    )
    return s


def convergence(robot, pose: np.ndarray):
    """Errors of one LM attempt after k iterations, k = 1 … until it converges."""
    its, dp, dr = [], [], []
    for k in range(1, CURVE_ITERATIONS + 1):
        r = robot.ik(pose, task="pose", restarts=0, max_iterations=k)
        its.append(r.iterations)
        dp.append(r.position_error)
        dr.append(r.orientation_error)
        if r.converged:
            break
    return np.array(its), np.array(dp), np.array(dr)


def rotation_angle(r: np.ndarray) -> float:
    """The angle of a rotation matrix (rad), by atan2 so that small angles keep digits."""
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    return float(np.arctan2(np.linalg.norm(w), np.trace(r) - 1.0))
