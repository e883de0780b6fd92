"""The seed-vs-nutarm section: every number the seed prints beside ours, with its cause."""

from __future__ import annotations

from nutarm.report import seed
from nutarm.report import seed_errors as se
from nutarm.report.document import Section, Table, Text
from nutarm.report.forensics import (
    AGREES,
    REPRODUCED,
    UNEXPLAINED,
    fk_hypotheses,
    seed_vs_nutarm,
    span,
    stop_readings,
)
from nutarm.report.sections.common import Context, num, vec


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
            "When did the seed's gradient descent stop? nutarm runs it (`Robot.ik_gradient(..., "
            "record_q_history=True)`) towards Fig. 7 case 2 and keeps every "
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
