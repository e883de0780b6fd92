"""Seed vs nutarm: every number the seed prints, nutarm's value, and the cause.

"Ours" is the described arm computed by nutarm in the seed's own length unit (lengths
(5, 11, 5), 1 unit = 0.1 m, masses 50/100/50 g, g = 9.81 m/s²), so differences are model
errors and not unit conversions. A difference is "reproduced" only when re-running the
erroneous model of `seed_errors` prints as the seed's number; otherwise it is marked
"unexplained". The findings are described in `seed_errors`' docstring.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import nutarm
from nutarm.builtin import DEFAULT_MASSES
from nutarm.report import seed
from nutarm.report import seed_errors as se

AGREES = "agrees"
REPRODUCED = "reproduced"
UNEXPLAINED = "unexplained"


@dataclass(frozen=True)
class Row:
    item: str
    seed: np.ndarray
    ours: np.ndarray
    cause: str
    status: str
    reproduction: np.ndarray | None = None

    @property
    def difference(self) -> float:
        """max |ours − seed| (NaN when the shapes differ)."""
        if self.ours.shape != self.seed.shape:
            return float("nan")
        return float(np.max(np.abs(self.ours - self.seed)))


def judge(item: str, printed: seed.Printed, ours, cause: str, reproduction=None) -> Row:
    """A row whose status follows from the numbers: agrees if ours prints as the seed's,
    reproduced if the erroneous model does, else unexplained."""
    ours = np.asarray(ours, dtype=float)
    if printed.matches(ours):
        status = AGREES
    elif reproduction is not None and printed.matches(reproduction):
        status = REPRODUCED
    else:
        status = UNEXPLAINED
    repro = None if reproduction is None else np.asarray(reproduction, dtype=float)
    return Row(item, printed.value, ours, cause, status, repro)


def described_arm() -> nutarm.Robot:
    """The arm the seed describes, in its length unit."""
    return nutarm.nut_arm(seed.SEED_LENGTHS, DEFAULT_MASSES)


def mass_positions(robot: nutarm.Robot, q: np.ndarray) -> np.ndarray:
    """Base-frame position of each point mass at q, shape (n, 3)."""
    return robot.mass_positions(q, limits="ignore")


def mass_wrenches(robot: nutarm.Robot, q: np.ndarray, g: float = 9.81) -> np.ndarray:
    """(r × f, f) of each point mass with f = +m g ẑ, the force holding it (the seed's sign)."""
    r = mass_positions(robot, q)
    f = np.zeros_like(r)
    f[:, 2] = [pm.mass * g for pm in robot.masses]
    return np.hstack([np.cross(r, f), f])


FK_CAUSE = (
    "The seed's PoE used the shoulder screw for the elbow (S3 = S1 = (0, −1, 0, L0, 0, 0)): "
    "the elbow turns about the shoulder, so the boom length adds along the final pitch."
)
IK_TARGETS = (
    ("case 1", (-16.0, 0.0, 6.0), seed.IK_THETA_CASE1, seed.IK_P_CASE1),
    ("case 2", (16.0, 0.0, 6.0), seed.IK_THETA_CASE2, seed.IK_P_CASE2),
)
"""Fig. 7's IK targets (its FK's output) with the printed θ̂ and p̂, seed units."""


@dataclass(frozen=True)
class Windows:
    """The iterations k of the seed's descent at which its printed results appear."""

    theta: list[int]
    """θ_k rounds to the printed θ̂."""
    both: list[int]
    """θ_k does, and the erroneous FK at θ_k rounds to the printed p̂."""


def printed_windows(
    descent: se.SeedDescent, theta: seed.Printed, p_hat: seed.Printed, erroneous
) -> Windows:
    reached = erroneous.fk(descent.q)[:, :3, 3]
    at_theta = [k for k, q in enumerate(descent.q) if theta.rounds_to(q)]
    return Windows(at_theta, [k for k in at_theta if p_hat.rounds_to(reached[k])])


def span(ks: list[int]) -> str:
    return f"{ks[0]}–{ks[-1]}" if ks else "none"


def gd_cause(descent: se.SeedDescent, windows: Windows) -> str:
    stated = descent.stop(se.THETA_STEP_RULE)
    squared = descent.stop(se.STOP_RULES[1])
    return (
        "The seed's gradient descent as described (planar Eq. 1/3, target (√(x²+y²), z − L0), "
        f"lr 0.001 from θ = 0), run by nutarm: the printed θ̂ holds only for iterations "
        f"{span(windows.theta)}, and with p̂ for {span(windows.both)}. Its stated 1e-4 read "
        f"as a step on θ stops at {stated} (θ = {np.round(descent.q[stated], 4).tolist()}), "
        f"read on Σ(x − X)² at {squared}; the inferred rule ‖Δx‖₁ < 1e-5 gives "
        f"{descent.seed_stop}. A position target leaves a one-parameter family; ours keeps "
        "the tool level (pitch 0), exactly on target."
    )


def fk_rows(arm, erroneous) -> list[Row]:
    rows = []
    for label, q, printed in (
        ("Fig. 7 case 1", seed.FIG7_CASE1, seed.FK_T_CASE1),
        ("Fig. 7 case 2", seed.FIG6, seed.FK_T_CASE2),
    ):
        ours, wrong = arm.fk(q, limits="ignore"), erroneous.fk(q)
        rot, pos = printed.part(np.s_[:3, :3]), printed.part(np.s_[:3, 3])
        rows.append(judge(f"{label}: FK rotation", rot, ours[:3, :3], "", wrong[:3, :3]))
        rows.append(judge(f"{label}: FK position p", pos, ours[:3, 3], FK_CAUSE, wrong[:3, 3]))
    return rows


def fk_hypotheses() -> list[tuple[str, np.ndarray, np.ndarray, bool]]:
    """Each screw set the seed prints, run as an arm at Fig. 7's two θ: (name, p case 1,
    p case 2, reproduces both printed poses)."""
    out = []
    for name, screws in se.printed_screw_hypotheses().items():
        robot = nutarm.Robot.from_poe(screws, se.seed_home())
        t1, t2 = robot.fk(seed.FIG7_CASE1), robot.fk(seed.FIG6)
        ok = seed.FK_T_CASE1.matches(t1) and seed.FK_T_CASE2.matches(t2)
        out.append((name, t1[:3, 3], t2[:3, 3], ok))
    return out


def ik_rows(arm, erroneous) -> list[Row]:
    rows = []
    for label, target, theta_p, p_p in IK_TARGETS:
        descent = se.seed_descent(target)
        theta = descent.q[descent.seed_stop]
        level = [b.q for b in arm.ik_closed_form(target, pitch=0.0).branches if b.within_limits]
        level.append(np.full(4, np.nan))  # NaN when no branch is within the limits
        windows = printed_windows(descent, theta_p, p_p, erroneous)
        rows.append(
            judge(f"Fig. 7 {label}: IK θ̂", theta_p, level[0], gd_cause(descent, windows), theta)
        )
        rows.append(
            judge(
                f"Fig. 7 {label}: p̂ = FK(θ̂)",
                p_p,
                arm.fk(theta_p.value, limits="ignore")[:3, 3],
                "p̂ is the seed's erroneous PoE (elbow about the shoulder) at θ̂; ours is the "
                "described arm at the same θ̂.",
                erroneous.fk(theta)[:3, 3],
            )
        )
    target = IK_TARGETS[1][1]
    descent = se.seed_descent(target)
    theta = descent.q[descent.seed_stop]
    squared = descent.squared[descent.seed_stop]
    true_error = np.linalg.norm(arm.fk(theta, limits="ignore")[:3, 3] - target)
    rows.append(
        judge(
            "Sec. III-A: reprojection error",
            seed.REPROJECTION_ERROR,
            [true_error],
            f"Not a measured distance: it is the stopping threshold; Σ(x − X)² of the planar "
            f"model at the stop is {squared:.1e}. ‖p − p̂‖ in the seed's own "
            "numbers is 0.18 units; ours is ‖p − FK(θ̂)‖ on the described arm.",
            [squared],
        )
    )
    return rows


@dataclass(frozen=True)
class StopReading:
    rule: str
    iteration: int
    theta: np.ndarray
    p_hat: np.ndarray
    """The erroneous FK at θ (what the seed would have printed as p̂)."""
    prints_as_seed: bool
    """θ and p̂ both round to the printed ones."""


def stop_readings() -> tuple[list[StopReading], Windows]:
    """Fig. 7 case 2 under each reading of the seed's stopping rule, and the window of
    iterations that print as its θ̂ and p̂."""
    _, target, theta_p, p_p = IK_TARGETS[1]
    erroneous = se.seed_fk_robot()
    descent = se.seed_descent(target)
    windows = printed_windows(descent, theta_p, p_p, erroneous)
    readings = []
    for rule in se.STOP_RULES:
        k = descent.stop(rule)
        readings.append(
            StopReading(
                rule.name,
                k,
                descent.q[k],
                erroneous.fk(descent.q[k])[:3, 3],
                k in windows.both,
            )
        )
    return readings, windows


def jacobian_rows(arm, erroneous) -> list[Row]:
    ours = arm.jacobian(seed.FIG6, "space", limits="ignore")
    wrong = erroneous.jacobian(seed.FIG6, "space")
    # Eq. 21's rows are J's columns in joint order; Eq. 12 prints them right to left.
    printed_columns = seed.JACOBIAN_T_EQ21.value
    assert np.array_equal(printed_columns, seed.JACOBIAN_EQ12.value[:, ::-1].T)
    causes = [
        ("", None),
        ("", None),
        (
            "The slider's home screw S2 un-rotated (as if θ1 = 0): Ad(e^[S1]θ1) was not applied.",
            se.seed_screws()[2],
        ),
        (
            "No model tried reproduces it: an elbow axis through x = 6, z = 22. The seed's own "
            "FK arm gives the column shown as reproduction attempt; the correct elbow is at "
            "z = L0 + L1 + θ2 = 17.",
            wrong[:, 3],
        ),
    ]
    rows = []
    for j, (cause, repro) in enumerate(causes):
        printed = seed.printed(printed_columns[j], 0.5)  # integers as printed
        rows.append(
            judge(f"Eq. 12 at Fig. 6's θ: J_s column {j}", printed, ours[:, j], cause, repro)
        )
    return rows


def statics_rows(arm) -> list[Row]:
    q = seed.STATICS
    rows = []
    seed_r = se.seed_mass_points(q)
    shoulder, elbow, tool = mass_positions(arm, q)
    boom = (elbow - shoulder) / np.linalg.norm(elbow - shoulder)
    # The boom's fixed end is the elbow with the slider retracted by its extension q2.
    correct_points = [np.zeros(3), shoulder, elbow - q[2] * boom, elbow, tool]
    for k in range(5):
        formula = seed.printed(seed_r[k], 1e-9)  # the printed formula, evaluated
        cause = ""
        if k == 4:
            cause = "Eq. 18's formula adds L3 to z, but θ1 + θ3 = 0 makes the tool link horizontal."
        rows.append(
            judge(
                f"Eq. 16–18: r{k} = {seed.R_FORMULAS[f'r{k}']}",
                formula,
                correct_points[k],
                cause,
                seed_r[k],
            )
        )
    ours_w = mass_wrenches(arm, q)
    # The seed's five points are base, shoulder, fixed boom end, elbow, tool; the stated
    # masses sit at the shoulder, elbow and tool only.
    ours_by_point = np.zeros((5, 6))
    ours_by_point[[1, 3, 4]] = ours_w
    wrong_w = se.seed_wrenches(q)
    extra = (
        "A mass the text does not state (50 g at g ≈ 10): the seed has five where three are given."
    )
    rounded_g = "g rounded to 10 m/s² (ours 9.81); the point is right."
    typo = "Printed 0.01, but F3's moment and F_net need 1.0 (100 g at g ≈ 10): a typo."
    force_causes = [extra, "", extra, typo, ""]
    moment_causes = ["", "", extra, rounded_g, rounded_g]
    for k in range(5):
        rows.append(
            judge(
                f"Eq. 18: force m{k} (N)",
                seed.FORCES_M.part(np.s_[k : k + 1]),
                ours_by_point[k, 5:],
                force_causes[k],
                se.SEED_WEIGHTS[k : k + 1],
            )
        )
    for k in range(5):
        name = f"F{k}"
        full = seed.WRENCHES[name]
        rows.append(
            judge(
                f"Eq. 18: {name} moment r{k} × f{k} (N·u)",
                full.part(np.s_[:3]),
                ours_by_point[k, :3],
                moment_causes[k],
                wrong_w[k, :3],
            )
        )
        force_cause = force_causes[k]
        if k == 0:
            force_cause = (
                "Printed zero, yet F_net's force 3 counts F0's 0.5: the seed contradicts itself."
            )
        rows.append(
            judge(
                f"Eq. 18: {name} force (N)",
                full.part(np.s_[3:]),
                ours_by_point[k, 3:],
                force_cause,
                wrong_w[k, 3:],
            )
        )
    wrong_net = se.seed_net_wrench(q)
    rows.append(
        judge(
            "Eq. 18: F_net",
            seed.WRENCHES["Fnet"],
            ours_w.sum(axis=0),
            "Sum of the seed's five wrenches (F0's force included); printed truncated.",
            wrong_net,
        )
    )
    wrong_tau = se.seed_torques(seed.JACOBIAN_T_EQ21.value, wrong_net)
    tau_cause = (
        "τ = J_sᵀ F_net with Eq. 21's J: every joint is given all masses (each carries only "
        "those beyond it), and that J is not J_s(θ_g) (its slider column is un-rotated)."
    )
    ours_tau = arm.gravity_torques(q, limits="ignore")
    rows.append(judge("Eq. 23: τ (N·u; slider N)", seed.TAU_EQ23, ours_tau, tau_cause, wrong_tau))
    rows.append(
        judge(
            "Sec. III-B text: τ1 = 10.11, τ3 = 11.11",
            seed.TAU_TEXT,
            ours_tau,
            "Unexplained: Eq. 23 itself gives 19.11 and 1.11; no model tried gives 10.11, 11.11.",
            wrong_tau,
        )
    )
    rows.append(
        judge(
            "Eq. 21: J_s(θ_g)ᵀ used for τ",
            seed.JACOBIAN_T_EQ21,
            arm.jacobian(q, "space", limits="ignore").T,
            "Eq. 12's matrix reused, not evaluated at θ_g = (0, π/4, 1, −π/4); see Eq. 12's rows.",
        )
    )
    rows.append(
        judge(
            "Eq. 22: left matrix",
            seed.EQ22_LEFT,
            arm.jacobian(q, "space", limits="ignore").T,
            "Unexplained: matches no Jacobian of the seed's or the described arm.",
        )
    )
    product = seed.EQ22_LEFT.value @ seed.EQ22_RIGHT.value
    rows.append(
        judge(
            "Eq. 22: right vector",
            seed.EQ22_RIGHT,
            ours_w.sum(axis=0),
            f"Unexplained: not F_net; Eq. 22's own product {np.round(product, 2).tolist()} is "
            "not Eq. 23 either.",
        )
    )
    return rows


def seed_vs_nutarm() -> list[Row]:
    """The whole table, in the seed's order."""
    arm = described_arm()
    erroneous = se.seed_fk_robot()
    return (
        fk_rows(arm, erroneous)
        + ik_rows(arm, erroneous)
        + jacobian_rows(arm, erroneous)
        + statics_rows(arm)
    )
