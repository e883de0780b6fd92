"""The seed's mistakes, rebuilt as code so that re-running them reproduces its numbers.

Everything here is deliberately wrong; each function names the error it implements.
Lengths are the seed code's (5, 11, 5) in its unit (1 unit = 0.1 m), see `seed.py`.

Findings (each checked by `nutarm.report.forensics`, which re-runs these and compares
with the printed literals):

1. Fig. 7 forward kinematics. The printed poses (R = diag(−1, 1, −1), p = (−16, 0, 6) and
   R = I, p = (16, 0, 6)) are exactly the product of exponentials of an arm whose elbow
   screw is the shoulder's: S3 = S1 = (0, −1, 0, L0, 0, 0), i.e. the elbow axis passes
   through the shoulder (0, 0, L0) instead of the elbow (L1, 0, L0). Solving for a −y
   revolute axis that maps M to the printed case-2 pose gives that point uniquely. The
   other screws are right (S2 = (0, 0, 0, 1, 0, 0) along the boom). Neither the printed
   table (v2 = (0, 0, 1), v3 = (L0, 0, L1)) nor the printed S1…S4 column vectors produce
   Fig. 7; they were not what the code ran. These screws are valid unit screws, so the
   erroneous arm is a real `nutarm.Robot.from_poe`.
2. Fig. 7 inverse kinematics. θ̂ = (·, 0.0572, 0.0223, 0.0166) is the gradient descent of
   Sec. II-C exactly as described: the planar model of Eq. 1 with the Jacobian of Eq. 3
   (θ1 + θ3 in the L3 term; Eq. 1's printed θ1 + θ2 gives 0.0555 instead), target
   X = (√(x² + y²), z − L0) = (16, 1), start θ = 0, learning rate 0.001. nutarm runs it
   (`Robot.ik_gradient(target, record_q_history=True)`); the iterate rounds to the
   printed θ̂ for iterations 1212–1221 and also gives the printed p̂ for 1216–1221. The
   stated threshold 1e-4 does not say on what. Read as a step on θ, ‖θ_{k+1} − θ_k‖ <
   1e-4 (nutarm's own `gradient_stop="step"`), it stops at iteration 17 with θ2 = 0.0005,
   far from θ̂; on the squared residual Σ(x − X)² at 1154 (θ̂2 = 0.0217); on (Σ(x − X))²
   — a precedence slip — at 1214, two iterations early for p̂ (6.1814). The rule that
   lands in the window is the step size ‖x_{k+1} − x_k‖₁ < 1e-5 (iteration 1218), which
   we use: an inference, the seed's exact rule is unknown. θ̂0 = atan2(y, x) (π for
   x < 0). p̂ is the erroneous PoE of finding 1 at θ̂, which is why it misses the target
   by 0.18 units although the planar residual is 0.0094: the GD model (correct geometry)
   and the FK (elbow at the shoulder) disagree.
3. "The reprojection error is 1e-4" is no measured error: it is the stopping threshold.
   The squared planar residual at the stop is 8.8e-5 (≈ 1e-4); ‖p − p̂‖ in the seed's own
   numbers is 0.183 units.
4. Eqs. 15–18, wrenches. F_i = (r_i × f_i, f_i) with f_i = (0, 0, w_i) upward (the holding
   force) and the printed r_i formulas reproduce every moment. The weights are
   w = (0.5, 0.5, 0.5, 1.0, 0.5) N: five masses where the text states three (50 g at the
   shoulder, 100 g at the elbow, 50 g at the tool); an extra 50 g at the base (r0) and at
   the fixed boom end (r2), g rounded to 10. The elbow weight is printed 0.01 but its
   moment −8.4852 = −(L1 + θ2) cos π/4 × 1.0 needs 1.0, and F_net's force 3 = 0.5·4 + 1.0
   counts F0's 0.5 although F0 is printed as zero and F_net is said to be F1 + … + F4.
   r4's z adds L3 although the tool link is horizontal (θ1 + θ3 = 0); vertical forces
   make that harmless. Printed values are truncated (−8.48528 → −8.4852, −19.117 → −19.11).
5. Eqs. 19–23, torques. τ = J_sᵀ F_net with the printed J (Eq. 21) reproduces Eq. 23,
   τ = (0, 19.11, 0, 1.11), but the method is wrong twice: each joint carries only the
   masses beyond it, not F_net, and J is not the Jacobian at θ = (0, π/4, 1, −π/4) — its
   slider column is the home screw (0, 0, 0, 1, 0, 0), un-rotated by θ1.
6. Unexplained: Eq. 12's elbow column (0, −1, 0, 22, 0, −6), an elbow axis through
   x = 6, z = 22. Searched: space Jacobians of the correct arm, of the printed table's
   screws, of the printed S1…S4 vectors and of finding 1's arm, at θ1, θ3 ∈ {0, ±π/4, ±π/2},
   θ2 ∈ {0, 1}, with the adjoint's blocks transposed or swapped. Given the un-rotated
   slider column, the only consistent elbow screws are (0, −1, 0, 22, 0, −6 + θ2), which no
   arm here has. Eq. 22: its matrix is another arm's (rows: prismatic along z, revolute
   about z, revolute about y through z = 2, and (0, 1, 0, −0.6, −1.4, 0), which has pitch
   −1.4 and is no revolute twist); in its vector 24.5 ≈ 2.5 × 9.81 (the seed's F1…F4
   weights read as kilograms) but 25.6 matches nothing; its product (24.5, 0, 25.6, 25.6)
   is neither side. The text's τ1 = 10.11 and τ3 = 11.11 (Eq. 23 says 19.11 and 1.11; with
   the printed m3 = 0.01 instead of 1.0, τ1 would be 10.72).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from nutarm import Robot, nut_arm
from nutarm.report.seed import SEED_LENGTHS


def seed_screws(lengths=SEED_LENGTHS) -> np.ndarray:
    """The screws the seed's code ran (finding 1): the elbow screw is the shoulder's."""
    l0, _, _ = lengths
    shoulder = [0.0, -1.0, 0.0, l0, 0.0, 0.0]
    return np.array(
        [
            [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            shoulder,
            [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
            shoulder,  # should be (0, −1, 0, L0, 0, −L1): the axis through the elbow
        ]
    )


def seed_home(lengths=SEED_LENGTHS) -> np.ndarray:
    l0, l1, l3 = lengths
    home = np.eye(4)
    home[:3, 3] = (l1 + l3, 0.0, l0)
    return home


def seed_fk_robot(lengths=SEED_LENGTHS) -> Robot:
    """The arm the seed's forward kinematics computed: elbow axis through the shoulder."""
    return Robot.from_poe(seed_screws(lengths), seed_home(lengths))


def printed_screw_hypotheses(lengths=SEED_LENGTHS) -> dict[str, np.ndarray]:
    """Other screw sets the seed prints, tried as the arm behind Fig. 7 (none reproduces it).

    All are valid unit screws (ω·v = 0 or ω = 0), so `Robot.from_poe` runs them.
    """
    l0, l1, l3 = lengths
    return {
        "Sec. II-A table (ω_i, v_i)": np.array(
            [[0, 0, 1, 0, 0, 0], [0, -1, 0, l0, 0, 0], [1, 0, 0, 0, 0, 1], [0, -1, 0, l0, 0, l1]],
            dtype=float,
        ),
        "table, slider as v2 = (0, 0, 1)": np.array(
            [[0, 0, 1, 0, 0, 0], [0, -1, 0, l0, 0, 0], [0, 0, 0, 0, 0, 1], [0, -1, 0, l0, 0, l1]],
            dtype=float,
        ),
        "printed S1…S4 (L2 = L3)": np.array(
            [[0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 1, 0], [1, 0, 0, 0, l1, 0], [1, 0, 0, 0, l1, -l3]],
            dtype=float,
        ),
        "elbow about the shoulder (finding 1)": seed_screws(lengths),
    }


# --- Inverse kinematics: Sec. II-C's gradient descent ----------------------------------
# nutarm runs the descent itself (`Robot.ik_gradient`, the seed's Eqs. 1–5 with
# Eq. 3's typo fixed); here it keeps every iterate so that each reading of the seed's
# stopping rule can be evaluated on one and the same run.

SEED_LEARNING_RATE = 1e-3
SEED_THRESHOLD = 1e-4
"""The threshold the seed states, without saying on what."""
SEED_STEP_TOLERANCE = 1e-5
"""‖x_{k+1} − x_k‖₁ below which we stop (finding 2: lands in the seed's window)."""


def seed_ik_robot(lengths=SEED_LENGTHS) -> Robot:
    """The arm the seed's gradient descent modelled: the described one (Eqs. 1 and 3 have
    the right geometry, unlike its forward kinematics)."""
    return nut_arm(lengths)


@dataclass(frozen=True)
class SeedDescent:
    """Every iterate k = 0 … K of the seed's gradient descent towards one target."""

    q: np.ndarray
    """(K + 1, 4): q_k = (atan2(y, x), θ_k), from nutarm's `IkResult.q_history`."""
    planar: np.ndarray
    """(K + 1, 2): x(θ_k) = (radial, height) of the tool by nutarm's forward kinematics."""
    goal: np.ndarray
    """X = (√(x² + y²), z)."""

    @property
    def error(self) -> np.ndarray:
        """‖x − X‖, the planar position error."""
        return np.linalg.norm(self.planar - self.goal, axis=1)

    @property
    def squared(self) -> np.ndarray:
        """Σ(x − X)², the seed's "reprojection error" (finding 3)."""
        return np.sum((self.planar - self.goal) ** 2, axis=1)

    @property
    def sum_squared(self) -> np.ndarray:
        return np.sum(self.planar - self.goal, axis=1) ** 2

    @property
    def theta_step(self) -> np.ndarray:
        """‖θ_k − θ_{k−1}‖ (inf at k = 0, where no step was taken)."""
        return np.r_[np.inf, np.linalg.norm(np.diff(self.q[:, 1:], axis=0), axis=1)]

    @property
    def planar_step(self) -> np.ndarray:
        """‖x_k − x_{k−1}‖₁ (inf at k = 0)."""
        return np.r_[np.inf, np.abs(np.diff(self.planar, axis=0)).sum(axis=1)]

    def stop(self, rule: StopRule) -> int:
        """The iteration at which `rule` stops the descent."""
        met = np.flatnonzero(rule.measure(self) < rule.threshold)
        if not len(met):
            raise ValueError(f"{rule.name} is not met within {len(self.q) - 1} iterations")
        return int(met[0])

    @property
    def seed_stop(self) -> int:
        """Where the seed stopped, as far as its printed numbers tell (finding 2)."""
        return self.stop(INFERRED_RULE)


@dataclass(frozen=True)
class StopRule:
    name: str
    measure: Callable[[SeedDescent], np.ndarray]
    """One entry per iteration, compared with `threshold`."""
    threshold: float


STOP_RULES = (
    StopRule(
        "‖θ_{k+1} − θ_k‖ < 1e-4: the stated rule read as a step on θ (nutarm's gradient_stop)",
        lambda d: d.theta_step,
        SEED_THRESHOLD,
    ),
    StopRule(
        "Σ(x − X)² < 1e-4: the stated threshold on the squared residual",
        lambda d: d.squared,
        SEED_THRESHOLD,
    ),
    StopRule(
        "(Σ(x − X))² < 1e-4: the same with a precedence slip",
        lambda d: d.sum_squared,
        SEED_THRESHOLD,
    ),
    StopRule(
        "‖x_{k+1} − x_k‖₁ < 1e-5: inferred, the rule that lands in the printed window",
        lambda d: d.planar_step,
        SEED_STEP_TOLERANCE,
    ),
)
THETA_STEP_RULE, *_, INFERRED_RULE = STOP_RULES


def seed_descent(target, iterations: int = 1300, lengths=SEED_LENGTHS) -> SeedDescent:
    """`iterations` steps of the seed's descent from θ = 0 (no stopping rule applied)."""
    robot = seed_ik_robot(lengths)
    run = robot.ik_gradient(
        target,
        rate=SEED_LEARNING_RATE,
        threshold=0.0,  # run the whole budget; the rules are applied afterwards
        max_iterations=iterations,
        record_q_history=True,
    )
    q = run.q_history
    p = robot.fk(q, limits="ignore")[:, :3, 3]
    radial = p[:, 0] * np.cos(q[:, 0]) + p[:, 1] * np.sin(q[:, 0])
    x, y, z = np.asarray(target, dtype=float)
    return SeedDescent(q, np.column_stack([radial, p[:, 2]]), np.array([np.hypot(x, y), z]))


# --- Statics: Eqs. 15–23 ---------------------------------------------------------------

SEED_WEIGHTS = np.array([0.5, 0.5, 0.5, 1.0, 0.5])
"""The vertical forces (N) behind Eq. 18's moments and F_net (finding 4)."""


def seed_mass_points(theta: np.ndarray, lengths=SEED_LENGTHS) -> np.ndarray:
    """r0 … r4 exactly as Eqs. 16–18 write them (r4's z wrongly adds L3; r2's z uses cos)."""
    l0, l1, l3 = lengths
    c1 = np.cos(theta[1])
    boom = l1 + theta[2]
    return np.array(
        [
            [0.0, 0.0, 0.0],
            [0.0, 0.0, l0],
            [l1 * c1, 0.0, l0 + l1 * c1],
            [boom * c1, 0.0, l0 + boom * c1],
            [boom * c1 + l3, 0.0, boom * c1 + l3 + l0],
        ]
    )


def seed_wrenches(theta: np.ndarray, lengths=SEED_LENGTHS) -> np.ndarray:
    """F_i = (r_i × f_i, f_i) for the seed's five upward forces, shape (5, 6)."""
    r = seed_mass_points(theta, lengths)
    f = np.zeros((5, 3))
    f[:, 2] = SEED_WEIGHTS
    return np.hstack([np.cross(r, f), f])


def seed_net_wrench(theta: np.ndarray, lengths=SEED_LENGTHS) -> np.ndarray:
    """F_net as Eq. 18 prints it: the sum of all five, F0's force included."""
    return seed_wrenches(theta, lengths).sum(axis=0)


def seed_torques(jacobian_t: np.ndarray, net_wrench: np.ndarray) -> np.ndarray:
    """Eq. 19: every joint given the whole F_net (each should carry only its outboard
    masses), with whichever J the caller supplies (the seed's is Eq. 21's)."""
    return jacobian_t @ net_wrench
