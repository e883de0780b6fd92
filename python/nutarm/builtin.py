"""The seed's nut arm described a second way: by its Denavit–Hartenberg table.

The seed's Fig. 4 is a Craig (modified) table, columns α_{i−1}, a_{i−1}, d_i, θ_i, with a
fifth, fixed row for the tool. As printed it lacks a +90° offset on θ1 (row 2): without it
frame 2's x axis lies along the boom instead of across it, row 3's α = 90° then turns the
slider's z axis straight down, and the table describes an arm whose boom points at the
floor at home. With the offset the table gives exactly the arm of docs/conventions.md, tool
orientation included (identity at home), so no extra tool transform is needed.
"""

from __future__ import annotations

from nutarm import Robot

DEFAULT_LENGTHS = (0.5, 1.1, 0.5)
DEFAULT_MASSES = (0.05, 0.10, 0.05)


def dh_table(lengths=DEFAULT_LENGTHS, as_printed: bool = False) -> list[dict[str, float]]:
    """The nut arm's modified-DH rows (a, alpha, d, theta in m and degrees).

    The joint variable entries hold the offsets: θ1 = q1 + 90° (0 as printed),
    d2 = q2 + L1, θ3 = q3 − 90°.
    """
    l0, l1, l3 = lengths
    theta1_offset = 0.0 if as_printed else 90.0
    return [
        {"alpha": 0.0, "a": 0.0, "d": l0, "theta": 0.0},
        {"alpha": 90.0, "a": 0.0, "d": 0.0, "theta": theta1_offset},
        {"alpha": 90.0, "a": 0.0, "d": l1, "theta": 0.0},
        {"alpha": -90.0, "a": 0.0, "d": 0.0, "theta": -90.0},
        {"alpha": -90.0, "a": l3, "d": 0.0, "theta": 0.0},
    ]


DH_JOINT_TYPES = "RRPRF"


def nut_arm_dh(lengths=DEFAULT_LENGTHS, masses=DEFAULT_MASSES, as_printed: bool = False) -> Robot:
    """The nut arm built from its DH table (see the module's note on the seed's error)."""
    from nutarm import nut_arm

    reference = nut_arm(lengths, masses)
    l0, l1, l3 = lengths
    home_positions = [(0.0, 0.0, l0), (l1, 0.0, l0), (l1 + l3, 0.0, l0)]
    links = [1, 3, 4]
    return Robot.from_dh(
        dh_table(lengths, as_printed),
        convention="modified",
        joint_types=DH_JOINT_TYPES,
        degrees=True,
        limits=reference.limits,
        names=reference.joint_names,
        masses=[(k, m, p) for k, m, p in zip(links, masses, home_positions, strict=True)],
    )
