"""A drive per joint as a design variable: categorical, its value an index into the sweep's
catalogue (`[variables] drives = "FILE.toml"`; ``drive_N = ["name", ...]`` narrows joint N
to those names). A joint takes only drives of its kind (a slider: linear).

Drives do not change the arm's task check (its statics at each nut); they add the columns
of `goals.DERIVED`: their total mass (unknown for a drive without ``mass``: an empty cell)
how far the worst joint's effort is into its drive's rated (continuous) output, and how
far the worst bearing load (axial, radial, tilting moment at each feasible nut's posture
under its tightening wrench and gravity) is into its drive's stated bearing limits."""

from __future__ import annotations

import re

import numpy as np

from nutarm.motion.catalogue import Drive

DRIVE = re.compile(r"^drive_(\d+)$")
"""A categorical variable's key: joint N's drive, among catalogue names."""


def kind(joint_type: str) -> str:
    return "linear" if joint_type == "prismatic" else "rotary"


def choices(
    variables: dict, drives: tuple[Drive, ...], joint_types: list[str], fail
) -> dict[str, tuple[int, ...]]:
    """drive_N → the catalogue indices joint N may take."""
    if not drives:
        return {}
    out = {}
    for key in variables:
        if (m := DRIVE.match(key)) and int(m.group(1)) >= len(joint_types):
            raise fail(f"variables.{key}", f"the arm has joints 0 to {len(joint_types) - 1}")
    for j, jt in enumerate(joint_types):
        own = [i for i, d in enumerate(drives) if d.kind == kind(jt)]
        key = f"drive_{j}"
        if key in variables:
            names = variables[key]
            if not (isinstance(names, list) and names and all(isinstance(n, str) for n in names)):
                raise fail(f"variables.{key}", f"{names!r}: give a list of drive names")
            by_name = {drives[i].name: i for i in own}
            for n in names:
                if n not in by_name:
                    have = ", ".join(sorted(by_name))
                    what = f"'{n}': no {kind(jt)} drive of that name ({have})"
                    raise fail(f"variables.{key}", what)
            own = [by_name[n] for n in names]
        if not own:
            raise fail("variables.drives", f"the catalogue has no {kind(jt)} drive for joint {j}")
        out[key] = tuple(own)
    return out


def index(unit: np.ndarray, n: int) -> np.ndarray:
    """A unit-interval sample → one of n choices (equal shares of [0, 1))."""
    return np.minimum(np.floor(unit * n), n - 1)


def derived(
    choices: dict[str, tuple[int, ...]],
    drives: tuple[Drive, ...],
    names: tuple[str, ...],
    rows: np.ndarray,
    efforts: np.ndarray,
    loads: np.ndarray,
) -> np.ndarray:
    """(n, 3): drive_mass (kg), effort_ratio and bearing_ratio per design; `rows` hold the
    variables in `names` order (a drive: its position among its joint's choices),
    `efforts` (n, dof), `loads` (n, dof, 3) the peak axial, radial, moment per joint."""
    mass = np.zeros(len(rows))
    ratio = np.zeros(len(rows))
    bearing = np.zeros(len(rows))
    for key, own in choices.items():
        j = int(key.removeprefix("drive_"))
        picked = [drives[own[int(k)]] for k in rows[:, names.index(key)]]
        mass += [np.nan if d.mass is None else d.mass for d in picked]
        ratio = np.fmax(ratio, np.abs(efforts[:, j]) / [d.rated_out for d in picked])
        for k, limit in enumerate(("bearing_axial", "bearing_radial", "bearing_moment")):
            # A limit the catalogue does not state is not checked (as `sizing.covers`).
            lim = np.array([getattr(d, limit) or np.inf for d in picked])
            bearing = np.fmax(bearing, loads[:, j, k] / lim)
    # No feasible nut: no effort or load known, so no ratio either (an empty cell).
    none = np.isnan(efforts).all(axis=1)
    ratio[none] = np.nan
    bearing[none] = np.nan
    return np.column_stack([mass, ratio, bearing])


def extend(sweep, rows: np.ndarray) -> np.ndarray:
    """The evaluated rows (variables, coverage, efforts, length, the cycle time with a job,
    and with drive variables the peak bearing loads) as designs.csv's: the loads replaced
    by `goals.DERIVED`."""
    if not sweep.choices:
        return rows
    v, job = len(sweep.names), int(sweep.job is not None)
    # efforts (dof) after coverage, length and the cycle time, then loads (3 dof)
    dof = (rows.shape[1] - v - 2 - job) // 4
    width = v + dof + 2 + job
    table, loads = rows[:, :width], rows[:, width:].reshape(len(rows), dof, 3)
    efforts = table[:, v + 1 : v + 1 + dof]
    return np.hstack(
        [table, derived(sweep.choices, sweep.drives, sweep.names, table, efforts, loads)]
    )
