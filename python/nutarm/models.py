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

    [[mass]]                    # point masses: link (0 = base, i + 1 moved by joint i)
    link = 1
    mass = 50
    at = [0, 0, 50]             # position in the base frame at home

A PoE joint's kind follows from its screw (ω = 0: prismatic; ‖ω‖ = 1 with ω·v = 0:
revolute; else helical); an optional ``type`` must agree with it. A DH joint gives
``type`` ("revolute", "prismatic" or "fixed") and all four columns ``a``, ``alpha``,
``d``, ``theta``; a row's variable holds the joint's value at q = 0.

Errors raise :class:`nutarm.ParseError` naming the file, the line and the table.
"""

from __future__ import annotations

import math
import os
import re
import tomllib
from pathlib import Path
from typing import NoReturn

import numpy as np

from nutarm import ModelError, NutarmError, ParseError, Robot

MAX_FILE_BYTES = 10 * 1024 * 1024
"""The largest model file read (the same bound as the URDF reader's)."""

LENGTH_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
ANGLE_UNITS = {"rad": 1.0, "deg": math.pi / 180.0}
MASS_UNITS = {"kg": 1.0, "g": 0.001}
DH_COLUMNS = ("a", "alpha", "d", "theta")
DH_TYPES = {"revolute": "R", "prismatic": "P", "fixed": "F"}


def load(path: str | os.PathLike[str], base: str | None = None, tip: str | None = None) -> Robot:
    """The robot described by the file at ``path``: ``.urdf`` or ``.toml``.

    ``base`` and ``tip`` choose the chain of a URDF tree (see ``Robot.from_urdf``).
    Another suffix (``.xml``, none) is read by its content: XML is URDF, else TOML.
    """
    if not os.fspath(path):
        raise ModelError("the model path is empty: give a .urdf or .toml file")
    suffix = Path(path).suffix.lower()
    if suffix not in (".urdf", ".toml"):
        suffix = _sniff(path) or suffix
    if suffix == ".urdf":
        return Robot.from_urdf(os.fspath(path), base=base, tip=tip)
    if suffix == ".toml":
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
    source = os.fspath(path)
    with open(path, "rb") as f:
        data = f.read(MAX_FILE_BYTES + 1)
    if len(data) > MAX_FILE_BYTES:
        _fail(source, 1, "the document", f"the file is over the bound of {MAX_FILE_BYTES} bytes")
    try:
        text = data.decode("utf-8-sig")  # a byte-order mark is not part of the text
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        _fail(source, line, "the document", "the file is not UTF-8 text")
    return from_toml(text, source)


def from_toml(text: str, source: str = "<string>") -> Robot:
    """The robot of TOML model text; ``source`` names it in errors."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        m = re.search(r"line (\d+)", str(e))
        _fail(source, int(m.group(1)) if m else 1, "the TOML", f"malformed TOML: {e}")
    return _Reader(text, source, doc).robot()


def _fail(source: str, line: int, element: str, message: str) -> NoReturn:
    err = ParseError(f"{source}: line {line}, {element}: {message}")
    err.source, err.line, err.element = source, line, element
    raise err


class _Reader:
    """Reads the parsed TOML, pointing errors at the lines of the raw text."""

    def __init__(self, text: str, source: str, doc: dict):
        self.lines = text.splitlines()
        self.source = source
        self.doc = doc

    # --- where things are in the text -------------------------------------------------

    def _header_line(self, table: str, index: int | None = None) -> int:
        """The line of ``[table]``, or of the ``index``-th ``[[table]]``; 1 if absent."""
        pattern = (
            re.compile(rf"^\s*\[\[\s*{table}\s*\]\]")
            if index is not None
            else re.compile(rf"^\s*\[\s*{table}\s*\]")
        )
        hits = [i + 1 for i, line in enumerate(self.lines) if pattern.match(line)]
        k = index or 0
        return hits[k] if k < len(hits) else 1

    def _key_line(self, table: str, index: int | None, key: str) -> int:
        """The line of ``key = …`` inside that table, else the table's header line."""
        start = self._header_line(table, index)
        key_re = re.compile(rf"^\s*{re.escape(key)}\s*=")
        for i in range(start, len(self.lines)):
            line = self.lines[i]
            if re.match(r"^\s*\[", line):
                break
            if key_re.match(line):
                return i + 1
        return start

    def fail(self, table: str, index: int | None, key: str | None, message: str) -> NoReturn:
        element = f"[{table}]" if index is None else f"[[{table}]] {index}"
        if key is not None:
            element = f"{key} in {element}"
            line = self._key_line(table, index, key)
        else:
            line = self._header_line(table, index)
        _fail(self.source, line, element, message)

    # --- typed reads --------------------------------------------------------------------

    def table(self, name: str, required: bool = True) -> dict:
        t = self.doc.get(name)
        if t is None and not required:
            return {}
        if not isinstance(t, dict):
            _fail(self.source, 1, f"[{name}]", f"a [{name}] table is required")
        return t

    def optional_table(self, name: str) -> dict | None:
        t = self.doc.get(name)
        if t is not None and not isinstance(t, dict):
            _fail(self.source, self._key_line_top(name), name, f"{name} must be a [{name}] table")
        return t

    def tables(self, name: str) -> list[dict]:
        """The ``[[name]]`` tables, each checked to be a table."""
        ts = self.doc.get(name, [])
        if not isinstance(ts, list) or not all(isinstance(t, dict) for t in ts):
            _fail(self.source, self._key_line_top(name), name, f"{name} must be [[{name}]] tables")
        return ts

    def _key_line_top(self, key: str) -> int:
        """The line of a top-level ``key = …`` (before any table header), else 1."""
        for i, line in enumerate(self.lines):
            if re.match(r"^\s*\[", line):
                break
            if re.match(rf"^\s*{re.escape(key)}\s*=", line):
                return i + 1
        return 1

    def text(self, t: dict, table: str, index: int | None, key: str, default: str) -> str:
        v = t.get(key, default)
        if not isinstance(v, str):
            self.fail(table, index, key, f"{key} = {v!r} is not a string")
        return v

    def number(self, t: dict, table: str, index: int | None, key: str, default=None) -> float:
        if key not in t:
            if default is not None:
                return default
            self.fail(table, index, None, f"the key '{key}' is required")
        v = t[key]
        if isinstance(v, bool) or not isinstance(v, int | float):
            self.fail(table, index, key, f"{key} = {v!r} is not a number")
        if not math.isfinite(v):
            self.fail(table, index, key, f"{key} = {v}: values must be finite")
        return float(v)

    def numbers(self, t: dict, table: str, index: int | None, key: str, n: int, default=None):
        if key not in t:
            if default is not None:
                return list(default)
            self.fail(table, index, None, f"the key '{key}' is required")
        v = t[key]
        if not isinstance(v, list) or len(v) != n:
            self.fail(table, index, key, f"{key} = {v!r} is not a list of {n} numbers")
        return [self.number({key: x}, table, index, key) for x in v]

    def choice(self, t: dict, table: str, key: str, choices, what: str) -> str:
        if key not in t:
            self.fail(
                table, None, None, f"{what} is required: give {key} = one of {sorted(choices)}"
            )
        v = t[key]
        if not isinstance(v, str) or v not in choices:
            self.fail(table, None, key, f"unknown {what} {v!r}: give one of {sorted(choices)}")
        return v

    # --- the model ----------------------------------------------------------------------

    def robot(self) -> Robot:
        model = self.table("model")
        kind = self.choice(model, "model", "kind", {"poe", "dh"}, "model kind")
        units = self.table("units")
        self.length = LENGTH_UNITS[
            self.choice(units, "units", "length", LENGTH_UNITS, "length unit")
        ]
        self.angle = ANGLE_UNITS[self.choice(units, "units", "angle", ANGLE_UNITS, "angle unit")]
        self.mass = MASS_UNITS[self.choice(units, "units", "mass", MASS_UNITS, "mass unit")]
        joints = self.tables("joint")
        if not joints:
            _fail(self.source, 1, "[[joint]]", "the model has no [[joint]] tables")
        try:
            if kind == "poe":
                return self.poe(joints)
            return self.dh(model, joints)
        except ParseError:
            raise
        except NutarmError as e:
            # The table as a whole does not make an arm; point at the model table.
            self.fail("model", None, None, str(e))

    def pose(self, name: str) -> np.ndarray | None:
        t = self.optional_table(name)
        if t is None:
            return None
        xyz = np.array(self.numbers(t, name, None, "xyz", 3)) * self.length
        roll, pitch, yaw = np.array(self.numbers(t, name, None, "rpy", 3, [0, 0, 0])) * self.angle
        t = np.eye(4)
        t[:3, :3] = _rot_z(yaw) @ _rot_y(pitch) @ _rot_x(roll)
        t[:3, 3] = xyz
        return t

    def names_and_limits(self, joints, moving: list[int], prismatic: list[bool]):
        names, limits = [], []
        for i, is_prismatic in zip(moving, prismatic, strict=True):
            j = joints[i]
            names.append(self.text(j, "joint", i, "name", f"joint{len(names)}"))
            if "limits" in j:
                lo, hi = self.numbers(j, "joint", i, "limits", 2)
                if lo > hi:
                    self.fail("joint", i, "limits", f"limits = [{lo}, {hi}]: lower exceeds upper")
                unit = self.length if is_prismatic else self.angle
                limits.append((lo * unit, hi * unit))
            else:
                limits.append((-math.inf, math.inf))
        if len(set(names)) != len(names):
            dup = next(n for n in names if names.count(n) > 1)
            i = moving[[k for k, n in enumerate(names) if n == dup][1]]
            self.fail("joint", i, "name", f"the joint name '{dup}' is used twice")
        return names, np.array(limits)

    def masses(self):
        out = []
        for k, m in enumerate(self.tables("mass")):
            link = m.get("link")
            if isinstance(link, bool) or not isinstance(link, int) or link < 0:
                self.fail(
                    "mass", k, "link" if "link" in m else None, "link must be a whole number ≥ 0"
                )
            kg = self.number(m, "mass", k, "mass") * self.mass
            if kg < 0:
                self.fail("mass", k, "mass", "a mass must not be negative")
            at = np.array(self.numbers(m, "mass", k, "at", 3)) * self.length
            out.append((link, kg, tuple(at)))
        return out

    def poe(self, joints) -> Robot:
        screws = []
        for i, j in enumerate(joints):
            s = np.array(self.numbers(j, "joint", i, "screw", 6))
            w = s[:3]
            kind = "prismatic" if np.linalg.norm(w) < 1e-9 else "revolute"
            # A screw axis is normalised: ‖ω‖ = 1, or ω = 0 and ‖v‖ = 1 (a slider).
            unit = np.linalg.norm(s[3:] if kind == "prismatic" else w)
            if abs(unit - 1) > 1e-9:
                part = "v (ω = 0)" if kind == "prismatic" else "ω"
                self.fail(
                    "joint", i, "screw", f"screw = {s.tolist()}: ‖{part}‖ = {unit:.6g}, not 1"
                )
            if kind == "revolute" and abs(w @ s[3:]) > 1e-12:
                kind = "helical"
            if "type" in j and self.text(j, "joint", i, "type", kind) != kind:
                self.fail(
                    "joint",
                    i,
                    "type",
                    f"type = {j['type']!r}, but the screw {s.tolist()} is {kind} "
                    "(ω = 0: prismatic; ω·v = 0: revolute; else helical)",
                )
            if kind != "prismatic":
                s[3:] *= self.length  # v = −ω × r carries length; a slider's v is a direction
            screws.append(s)
        prismatic = [np.linalg.norm(s[:3]) < 1e-9 for s in screws]
        names, limits = self.names_and_limits(joints, list(range(len(joints))), prismatic)
        home = self.pose("home")
        if home is None:
            self.fail("home", None, None, "a PoE model needs its home pose M: a [home] table")
        return Robot.from_poe(
            np.array(screws), home, limits=limits, names=names, masses=self.masses()
        )

    def dh(self, model: dict, joints) -> Robot:
        convention = self.choice(
            model, "model", "convention", {"standard", "modified"}, "DH convention"
        )
        rows, types = [], ""
        for i, j in enumerate(joints):
            if "type" not in j:
                self.fail("joint", i, None, f"the key 'type' is required: one of {list(DH_TYPES)}")
            if self.text(j, "joint", i, "type", "") not in DH_TYPES:
                self.fail(
                    "joint",
                    i,
                    "type",
                    f"unknown joint type {j['type']!r}: give one of {list(DH_TYPES)}",
                )
            types += DH_TYPES[j["type"]]
            for col in DH_COLUMNS:
                if col not in j:
                    self.fail(
                        "joint",
                        i,
                        None,
                        f"the DH column '{col}' is missing (a row has {', '.join(DH_COLUMNS)})",
                    )
            a, d = (self.number(j, "joint", i, c) * self.length for c in ("a", "d"))
            alpha, theta = (self.number(j, "joint", i, c) * self.angle for c in ("alpha", "theta"))
            rows.append((a, alpha, d, theta))
        moving = [i for i, t in enumerate(types) if t != "F"]
        names, limits = self.names_and_limits(joints, moving, [types[i] == "P" for i in moving])
        tool = self.pose("tool")
        return Robot.from_dh(
            np.array(rows),
            convention=convention,
            joint_types=types,
            tool=tool,
            limits=limits,
            names=names,
            masses=self.masses(),
        )


def _rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
