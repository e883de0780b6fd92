"""The numbers the seed report prints, transcribed from its text as literals.

These are the only typed numbers of the report: everything they are compared with is
computed. Each literal keeps the resolution it was printed with (numpy's 4 decimals in
Fig. 7, 2–4 decimals in Eqs. 12–23) so that a reproduction can be judged "equal as
printed". The seed's code used the lengths (L0, L1, L3) = (5, 11, 5) in unnamed units;
they match the stated 50/110/50 cm only as decimetres, so one seed unit is 0.1 m, and its
forces (0.5 for a 50 g mass) are newtons with g rounded to 10 m/s².
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SEED_LENGTHS = (5.0, 11.0, 5.0)
"""(L0, L1, L3) in the seed's code, in its unnamed length unit."""

SEED_UNIT_M = 0.1
"""One seed length unit in metres (L0 = 5 units = 50 cm)."""

FIG6 = np.array([0.0, np.pi / 2, 1.0, -np.pi / 2])
"""θ of Fig. 6 / Fig. 7 case 2 (the slider value 1 in seed units)."""

FIG7_CASE1 = np.array([0.0, np.pi / 2, 1.0, np.pi / 2])
STATICS = np.array([0.0, np.pi / 4, 1.0, -np.pi / 4])
"""θ of Eqs. 15–23, slider in seed units."""


@dataclass(frozen=True)
class Printed:
    """A number block as the seed prints it: its value and the last printed digit's size."""

    value: np.ndarray
    resolution: np.ndarray
    """Size of the last printed digit, per entry (broadcast)."""

    def matches(self, computed: np.ndarray) -> bool:
        """True when `computed` prints as the seed's value: within one unit of the last
        digit, which admits both rounding and the truncation the seed uses in places
        (−8.48528 printed −8.4852, −19.117 printed −19.11)."""
        computed = np.asarray(computed, dtype=float)
        if computed.shape != self.value.shape:
            return False
        return bool(np.all(np.abs(computed - self.value) < self.resolution * (1 + 1e-9)))

    def rounds_to(self, computed: np.ndarray) -> bool:
        """True when `computed`, rounded to the printed digits, is exactly the seed's value
        (strict: no truncation slack, unlike `matches`)."""
        computed = np.asarray(computed, dtype=float)
        if computed.shape != self.value.shape:
            return False
        digits = np.round(computed / self.resolution)
        return bool(np.array_equal(digits, np.round(self.value / self.resolution)))

    def part(self, index) -> Printed:
        """A slice of the block, with its resolutions."""
        return Printed(self.value[index], self.resolution[index])


def printed(value, resolution) -> Printed:
    value = np.array(value, dtype=float)
    return Printed(value, np.broadcast_to(np.asarray(resolution, dtype=float), value.shape))


# Fig. 7 (numpy output, 4 decimals; "-16." is -16.0000).
FK_T_CASE1 = printed([[-1, 0, 0, -16], [0, 1, 0, 0], [0, 0, -1, 6], [0, 0, 0, 1]], 1e-4)
FK_T_CASE2 = printed([[1, 0, 0, 16], [0, 1, 0, 0], [0, 0, 1, 6], [0, 0, 0, 1]], 1e-4)
IK_THETA_CASE1 = printed([3.1416, 0.0572, 0.0223, 0.0166], 1e-4)
IK_THETA_CASE2 = printed([0.0, 0.0572, 0.0223, 0.0166], 1e-4)
IK_P_CASE1 = printed([-15.9787, 0.0, 6.1813], 1e-4)
IK_P_CASE2 = printed([15.9787, 0.0, 6.1813], 1e-4)
REPROJECTION_ERROR = printed([1e-4], 0.5e-4)
"""Sec. III-A: "The reprojection error is 1 × 10^-4" (one significant digit)."""

# Eq. 12, columns as printed (left to right); Eq. 21 lists the same columns as the rows
# of J_sᵀ in the opposite order, which is the order it multiplies with.
JACOBIAN_EQ12 = printed(
    [
        [0, 0, 0, 0],
        [-1, 0, -1, 0],
        [0, 0, 0, 1],
        [22, 1, 5, 0],
        [0, 0, 0, 0],
        [-6, 0, 0, 0],
    ],
    1.0,
)
JACOBIAN_T_EQ21 = printed(
    [
        [0, 0, 1, 0, 0, 0],
        [0, -1, 0, 5, 0, 0],
        [0, 0, 0, 1, 0, 0],
        [0, -1, 0, 22, 0, -6],
    ],
    1.0,
)

# Eqs. 16–18 (symbolic) are reproduced from their formulas; Eq. 18's m_i are forces.
R_FORMULAS = {
    "r0": "(0, 0, 0)",
    "r1": "(0, 0, L0)",
    "r2": "(L1 cos π/4, 0, L0 + L1 cos π/4)",
    "r3": "((L1+θ2) cos π/4, 0, L0 + (L1+θ2) cos π/4)",
    "r4": "((L1+θ2) cos π/4 + L3, 0, (L1+θ2) cos π/4 + L3 + L0)",
}
FORCES_M = printed([0.5, 0.5, 0.5, 0.01, 0.5], [0.1, 0.1, 0.1, 0.01, 0.1])
"""The vertical forces "m_0 … m_4" (N) of Eq. 18."""

WRENCHES = {
    "F0": printed([0, 0, 0, 0, 0, 0], [1, 1, 1, 1, 1, 1]),
    "F1": printed([0, 0, 0, 0, 0, 0.5], [1, 1, 1, 1, 1, 0.1]),
    "F2": printed([0, -3.889, 0, 0, 0, 0.5], [1, 1e-3, 1, 1, 1, 0.1]),
    "F3": printed([0, -8.4852, 0, 0, 0, 0.01], [1, 1e-4, 1, 1, 1, 0.01]),
    "F4": printed([0, -6.7426, 0, 0, 0, 0.5], [1, 1e-4, 1, 1, 1, 0.1]),
    "Fnet": printed([0, -19.11, 0, 0, 0, 3], [1, 1e-2, 1, 1, 1, 1]),
}
"""Eq. 18's wrenches (m, f), moments in N·(seed unit), forces in N."""

EQ22_LEFT = printed(
    [
        [0, 0, 0, 0, 0, 1],
        [0, 0, 1, 0, 0, 0],
        [0, 1, 0, -2, 0, 0],
        [0, 1, 0, -0.60, -1.4, 0],
    ],
    0.01,
)
EQ22_RIGHT = printed([0, 25.6, 0, 0, 0, 24.5], 0.1)
TAU_EQ23 = printed([0, 19.11, 0, 1.11], [1, 1e-2, 1, 1e-2])
TAU_TEXT = printed([0, 10.11, 0, 11.11], [1, 1e-2, 1, 1e-2])
"""Sec. III-B's sentence: τ0 = 0, τ1 = 10.11, τ2 = 0, τ3 = 11.11 N·m."""
