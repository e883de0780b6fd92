"""Model files: URDF (``.urdf``) and nutarm's TOML model file (``.toml``).

A TOML model describes an arm by a DH table (its convention stated) or by PoE screws,
with its units stated::

    [model]
    name = "nut_arm"
    kind = "poe"                # "poe" or "dh"
    # convention = "modified"   # DH only, required there: "standard" or "modified" (Craig)

    [units]                     # all three required
    length = "cm"               # m, cm or mm
    angle = "deg"               # deg or rad
    mass = "g"                  # kg or g

    [home]                      # PoE: the home pose M (DH: an optional [tool] transform
                                # after the last row, same keys)
    xyz = [160, 0, 50]
    rpy = [0, 0, 0]             # R = Rz(yaw) Ry(pitch) Rx(roll), as in URDF

    [[joint]]                   # one per joint (DH: one per row), base first
    name = "base_yaw"
    screw = [0, 0, 1, 0, 0, 0]  # PoE: S = (ω, v) in the space frame, v in length units
    limits = [-180, 180]        # angle units for rotations, length units for sliders

    [[mass]]                    # bodies: link (0 = base, i + 1 moved by joint i)
    link = 1
    mass = 50
    at = [0, 0, 50]             # centre of mass in the base frame at home

A PoE joint's kind follows from its screw (ω = 0: prismatic; ‖ω‖ = 1 with ω·v = 0:
revolute; else helical); an optional ``type`` must agree with it. A DH joint gives
``type`` ("revolute", "prismatic" or "fixed") and all four columns ``a``, ``alpha``,
``d``, ``theta``; a row's variable holds the joint's value at q = 0.

The Rust core reads the file (``Robot.from_toml``, ``Robot.load_toml``) and writes it
(``Robot.to_toml``); docs/conventions.md lists every key with its units, the new ones
too (``tool_axis``, ``effort``/``velocity``/``acceleration``, ``inertia``/``rpy`` of a
body, ``[radii]``). Errors raise :class:`nutarm.ParseError` naming the file, the line
and the key; an unknown key is an error that suggests the nearest known one.
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from nutarm import ModelError, Robot

MAX_FILE_BYTES = 10 * 1024 * 1024
"""The largest model file read (the bound of the core's readers)."""


def load(
    path: str | os.PathLike[str],
    base: str | None = None,
    tip: str | None = None,
    package_dirs: dict[str, str | os.PathLike[str]] | None = None,
    srdf: str | os.PathLike[str] | None = None,
) -> Robot:
    """The robot described by the file at ``path``: ``.urdf`` or ``.toml``.

    ``base`` and ``tip`` choose the chain of a URDF tree, ``package_dirs`` and ``srdf``
    its collision meshes and pairs (see ``Robot.from_urdf``). Another suffix (``.xml``,
    none) is read by its content: XML is URDF, else TOML.
    """
    if not os.fspath(path):
        raise ModelError("the model path is empty: give a .urdf or .toml file")
    suffix = Path(path).suffix.lower()
    if suffix not in (".urdf", ".toml"):
        suffix = _sniff(path) or suffix
    if suffix == ".urdf":
        return Robot.from_urdf(
            os.fspath(path), base=base, tip=tip, package_dirs=package_dirs, srdf=srdf
        )
    if suffix == ".toml":
        if package_dirs or srdf is not None:
            raise ModelError(
                f"{path}: package_dirs and srdf find a URDF's collision meshes, not a TOML model's"
            )
        if base is not None or tip is not None:
            raise ModelError(
                f"{path}: base and tip choose a chain of a URDF tree, not of a TOML model"
            )
        return load_toml(path)
    raise ModelError(
        f"{path}: unknown model file type '{suffix}', and the text is neither XML (URDF) nor "
        "a TOML model (no [model] table): give a .urdf or .toml file"
    )


def _sniff(path: str | os.PathLike[str]) -> str | None:
    """ ".urdf" for text starting with '<' (after a byte-order mark and white space),
    ".toml" for text with a [model] table, else None."""
    with open(path, "rb") as f:
        head = f.read(MAX_FILE_BYTES)
    if head.removeprefix(b"\xef\xbb\xbf").lstrip().startswith(b"<"):
        return ".urdf"
    if re.search(rb"^\s*\[model\]", head, re.MULTILINE):
        return ".toml"
    return None


def load_toml(path: str | os.PathLike[str]) -> Robot:
    """The robot of a TOML model file (see the module's documentation)."""
    return Robot.load_toml(os.fspath(path))


def from_toml(text: str, source: str = "<string>") -> Robot:
    """The robot of TOML model text; ``source`` names it in errors."""
    return Robot.from_toml(text, source)
