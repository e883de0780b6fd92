"""Inverse kinematics: closed-form branches, numeric IK and the seed's gradient descent."""

from __future__ import annotations

import math

import numpy as np

from nutarm.report import figures, seed
from nutarm.report import seed_errors as se
from nutarm.report.document import Figure, Section, Table, Text
from nutarm.report.forensics import span, stop_readings
from nutarm.report.sections.common import Context, q_text, vec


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
