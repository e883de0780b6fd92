"""The sweep file: which family, which variables over which ranges, what stays fixed, how
designs are sampled and which nuts they must tighten.

```toml
[family]
kind = "nut_arm"
[variables]                 # [low, high]: metres (lengths, travel, base_x/y/z), degrees (base_yaw)
L0 = [0.3, 0.7]
travel = [0.4, 1.2]         # the slider's upper limit; its lower limit stays 0
base_x = [-0.5, 0.5]        # where the arm is mounted in the scenes (world_T_base)
[fixed]                     # anything of nut_arm(...) not varied
masses = [0.05, 0.10, 0.05]
drives = "../catalogues/example_drives.toml"   # a drive per joint from this catalogue,
drive_0 = ["EXAMPLE-R20 + 1:50", "EXAMPLE-R40 + 1:50"]  # or among these names for joint 0
[sampling]                  # or [search]: the same, or an optimiser
method = "sobol"            # sobol | grid | random   ([search]: also nsga2 | tpe | cmaes)
count = 256                 # [search]: budget = 256
seed = 0
[objectives]                # optional: columns of designs.csv (default: the Pareto set below)
maximize = ["coverage"]
minimize = ["drive_mass", "length"]
constraints = ["effort_ratio <= 1"]
[tasks]
scenes = ["../scenes/flange.toml"]   # relative to the sweep file
[job]                       # optional: the cycle_time column (see `design.cycle`)
scene = "../scenes/flange_job.toml"  # its [[job]]; nuts, pattern, passes, start, dwell, seed
```

Bad input raises `SweepError` naming the file, the key path and, where the key is
written in the file, its line.
"""

from __future__ import annotations

import json
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import nutarm
from nutarm._core import read_file
from nutarm.design import cycle
from nutarm.design import drives as drive_vars
from nutarm.design.drives import DRIVE
from nutarm.design.goals import Objectives
from nutarm.motion.catalogue import Drive


@dataclass(frozen=True)
class Variable:
    """One continuous design variable: a new one is one row of `TABLE` (and its use in
    `evaluate.build_robot`); the reader, the seed's design and `nutarm help sweep` follow."""

    name: str
    unit: str
    """"m" (a length, ≥ 0 unless `signed`), "deg", or "1" (a switch, ≥ 0)."""
    seed: float
    """Its value on the seed's own arm, and where a sweep neither varies nor fixes it."""
    signed: bool
    meaning: str


TABLE = (
    Variable("L0", "m", 0.5, False, "the shoulder's height"),
    Variable("L1", "m", 1.1, False, "the boom to the elbow at q2 = 0"),
    Variable("L3", "m", 0.5, False, "the forearm"),
    Variable("travel", "m", 1.0, False, "the slider's upper limit"),
    Variable("base_x", "m", 0.0, True, "the base's x in the scenes"),
    Variable("base_y", "m", 0.0, True, "the base's y in the scenes"),
    Variable("base_z", "m", 0.0, True, "the base's z in the scenes"),
    Variable("base_yaw", "deg", 0.0, True, "the base's turn about +z"),
    Variable("wrist", "1", 0.0, False, "a design has the wrist (±90°) where it is ≥ 0.5"),
    Variable("wrist_length", "m", 0.15, False, "the wrist axis to the tool point"),
)

BASE_VARIABLES = ("base_x", "base_y", "base_z", "base_yaw")
"""Where the arm is mounted in the scenes: x, y, z in metres, yaw about +z in degrees."""

WRIST_VARIABLES = ("wrist", "wrist_length")
"""The optional wrist (nut_arm(wrist=...)): `wrist` turns it on where a design's value is
≥ 0.5 (vary it over [0, 1] to sample arms with and without, or fix it at 1), and
`wrist_length` is the wrist axis to the tool point in metres."""

VARIABLES = tuple(v.name for v in TABLE)
"""The nut arm's continuous design variables (see `TABLE`)."""

UNITS = {v.name: v.unit for v in TABLE}

SEED_DESIGN = {v.name: v.seed for v in TABLE}
"""The seed's own arm: lengths (50, 110, 50) cm and 1 m of slider travel, at the origin."""

FIXED = ("masses", "radii", "efforts", "velocities", "accelerations", *VARIABLES)
"""What `[fixed]` may hold: the keywords of nut_arm(...) and any variable held constant."""

METHODS = ("sobol", "grid", "random")
OPTIMISERS = ("nsga2", "tpe", "cmaes")
SECTIONS = {
    "family": {"kind"},
    "variables": {*VARIABLES, "drives"},
    "fixed": set(FIXED),
    "sampling": {"method", "count", "seed"},
    "search": {"method", "budget", "seed", "batch"},
    "objectives": {"maximize", "minimize", "constraints"},
    "tasks": {"scenes"},
    "job": set(cycle.KEYS),
}
REQUIRED = {
    "family": {"kind"},
    "variables": set(),
    "tasks": {"scenes"},
}
ONE_OF = {"sampling": {"method", "count"}, "search": {"method", "budget"}}
"""A sweep gives one of these tables, with its required keys."""
BATCH = 16
"""Designs an optimiser asks for at once (`[search] batch`): evaluated together (on the
cores or the Dask workers), then told in trial order, so the study is the same however
they are computed."""


class SweepError(nutarm.ParseError):
    """A bad sweep file: `file`, `key` (a dotted path such as ``variables.L0``) and
    `line` (1-based, or None where the key is missing from the file)."""

    def __init__(self, file: str, key: str, problem: str, line: int | None = None) -> None:
        self.file, self.key, self.line = file, key, line
        where = f"{file}: line {line}, {key}" if line else f"{file}: {key}"
        super().__init__(f"{where}: {problem}")


@dataclass(frozen=True)
class Sweep:
    """A checked sweep: every range in metres (base_yaw: degrees), every scene path
    absolute. `method` is a sampling (sobol, grid, random: `count` designs) or an
    optimiser (nsga2, tpe, cmaes: a budget of `count` designs asked `batch` at a time)."""

    path: Path
    kind: str
    variables: dict[str, tuple[float, float]]
    fixed: dict[str, object]
    method: str
    count: int
    seed: int
    scenes: tuple[Path, ...]
    batch: int = BATCH
    objectives: Objectives = field(default_factory=Objectives)
    choices: dict[str, tuple[int, ...]] = field(default_factory=dict)
    """drive_N: the catalogue indices joint N may take (a categorical variable, whose
    value in a design is the position in this tuple)."""
    drives: tuple[Drive, ...] = ()
    """The catalogue the drive variables choose from."""
    job: cycle.CycleJob | None = None
    """`[job]`: planned for each design that covers its nuts (the `cycle_time` column)."""
    names: tuple[str, ...] = field(init=False)

    def __post_init__(self) -> None:
        continuous = tuple(v for v in VARIABLES if v in self.variables)
        drives = sorted(self.choices, key=lambda n: int(DRIVE.match(n).group(1)))
        object.__setattr__(self, "names", (*continuous, *drives))

    def lows(self) -> list[float]:
        """The design at every range's low end (a drive: its first choice)."""
        return [0.0 if n in self.choices else self.variables[n][0] for n in self.names]

    @property
    def optimises(self) -> bool:
        return self.method in OPTIMISERS

    def design(self, row) -> dict[str, float]:
        """One design's full parameter set: the sampled variables (a drive: its position
        among its joint's choices), then the fixed ones and the seed's values for the rest."""
        values = {**SEED_DESIGN, **{k: v for k, v in self.fixed.items() if k in VARIABLES}}
        values.update(zip(self.names, (float(x) for x in row), strict=True))
        return values


def text(
    variables: dict[str, tuple[float, float]],
    scenes: list[str | Path],
    method: str = "sobol",
    count: int = 256,
    seed: int | None = None,
) -> str:
    """The text of a sweep file of the nut arm's family (what `load` reads), for
    programs that write sweeps: `variables` {name: (low, high)} in metres."""
    lines = ["[family]", 'kind = "nut_arm"', "[variables]"]
    lines += [f"{k} = [{lo}, {hi}]" for k, (lo, hi) in variables.items()]
    lines += ["[sampling]", f'method = "{method}"', f"count = {count}"]
    lines += [] if seed is None else [f"seed = {seed}"]
    lines += ["[tasks]", f"scenes = {json.dumps([str(s) for s in scenes])}"]
    return "\n".join(lines) + "\n"


def load(path: str | Path) -> Sweep:
    """Reads and checks a sweep file."""
    path = Path(path)
    # A file that cannot be read is an OSError with errno and filename, as a model's or
    # a scene's (EFBIG over the bound).
    text = read_file(path).decode("utf-8")
    lines = _KeyLines(text)
    file = str(path)
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        line = getattr(e, "lineno", None)
        raise SweepError(file, "(file)", f"not valid TOML: {e}", line) from None

    def fail(key: str, problem: str) -> SweepError:
        return SweepError(file, key, problem, lines.find(key))

    for section, value in doc.items():
        if section not in SECTIONS:
            raise fail(section, f"unknown section; a sweep has {', '.join(SECTIONS)}")
        if not isinstance(value, dict):
            raise fail(section, f"must be a table [{section}]")
        for key in value:
            if key not in SECTIONS[section] and not (section == "variables" and DRIVE.match(key)):
                allowed = ", ".join(sorted(SECTIONS[section]))
                more = ", drive_N (joint N's drive)" if section == "variables" else ""
                raise fail(f"{section}.{key}", f"unknown key; [{section}] takes {allowed}{more}")
    for section, keys in REQUIRED.items():
        if section not in doc:
            raise fail(section, f"missing: the sweep needs a [{section}] table")
        for key in keys:
            if key not in doc[section]:
                raise fail(f"{section}.{key}", "missing")
    if ("sampling" in doc) == ("search" in doc):
        both = "give one of them, not both" if "sampling" in doc else "the sweep needs one"
        raise fail("search" if "search" in doc else "sampling", f"[sampling] or [search]: {both}")
    table = "sampling" if "sampling" in doc else "search"
    for key in sorted(ONE_OF[table]):
        if key not in doc[table]:
            raise fail(f"{table}.{key}", "missing")

    kind = doc["family"]["kind"]
    if kind != "nut_arm":
        raise fail("family.kind", f"'{kind}': the only family is \"nut_arm\"")

    variables = {}
    for name in VARIABLES:
        if name in doc["variables"]:
            variables[name] = _range(doc["variables"][name], f"variables.{name}", fail)
    drives: tuple[Drive, ...] = ()
    if "drives" in doc["variables"]:
        drives = read_catalogue(path.parent, doc["variables"]["drives"], fail)
    elif any(DRIVE.match(k) for k in doc["variables"]):
        key = next(k for k in doc["variables"] if DRIVE.match(k))
        raise fail(f"variables.{key}", 'give the catalogue too: drives = "FILE.toml"')
    if not variables and not drives:
        raise fail("variables", f"empty: vary at least one of {', '.join(VARIABLES)}, drives")
    fixed = dict(doc.get("fixed", {}))
    for name in fixed:
        if name in variables:
            raise fail(f"fixed.{name}", "is also a variable: give it in one table")
        signed = name in VARIABLES and next(v for v in TABLE if v.name == name).signed
        if signed and not _finite(fixed[name]):
            raise fail(f"fixed.{name}", f"{fixed[name]!r}: give a finite number")
        elif name in VARIABLES and not signed and not _nonnegative(fixed[name]):
            raise fail(f"fixed.{name}", f"{fixed[name]!r}: give a length ≥ 0 in metres")

    search = doc[table]
    method = search["method"]
    allowed = METHODS if table == "sampling" else (*METHODS, *OPTIMISERS)
    if method not in allowed:
        raise fail(f"{table}.method", f"'{method}': give one of {', '.join(allowed)}")
    counted = "count" if table == "sampling" else "budget"
    count, seed, batch = search[counted], search.get("seed", 0), search.get("batch", BATCH)
    if not _whole(count, 1):
        raise fail(f"{table}.{counted}", f"{count!r}: give a whole number of designs ≥ 1")
    if not _whole(seed, 0):
        raise fail(f"{table}.seed", f"{seed!r}: give a whole number ≥ 0")
    if not _whole(batch, 1):
        raise fail(f"{table}.batch", f"{batch!r}: give a whole number of designs ≥ 1")

    scenes = doc["tasks"]["scenes"]
    if not isinstance(scenes, list) or not scenes or not all(isinstance(s, str) for s in scenes):
        raise fail("tasks.scenes", "give a non-empty list of scene files")
    resolved = tuple((path.parent / s).resolve() for s in scenes)
    for s, r in zip(scenes, resolved, strict=True):
        if not r.is_file():
            raise fail("tasks.scenes", f"'{s}' (read as {r}): no such file")

    # The fixed keywords are the core's to judge: build one arm now, not on a worker later.
    from nutarm.design import goals
    from nutarm.design.evaluate import build_robot

    first = {**SEED_DESIGN, **{k: v for k, v in fixed.items() if k in VARIABLES}}
    first.update({k: lo for k, (lo, _) in variables.items()})
    try:
        arm = build_robot(first, fixed)
    except (ValueError, TypeError) as e:  # NutarmError is a ValueError
        # Name the key: the first fixed value that nut_arm refuses on its own.
        key = next((k for k in fixed if _refused(first, {k: fixed[k]})), None)
        if key is None:
            raise fail("fixed", f"nut_arm(...) refuses these values together: {e}") from None
        raise fail(f"fixed.{key}", f"{fixed[key]!r}: nut_arm(...) refuses it: {e}") from None
    choices = drive_vars.choices(doc["variables"], drives, arm.joint_types, fail)
    job = None
    if "job" in doc:
        # The start and the limits are checked on the arm with the most joints.
        widest = build_robot(first | {"wrist": 1.0}, fixed) if "wrist" in variables else arm
        job = cycle.read(doc["job"], path.parent, resolved, widest, fail)
    objectives = goals.read(doc.get("objectives", {}), fail)
    names = list(variables) + sorted(choices)
    columns = goals.columns(names, arm.joint_names, bool(choices), job is not None)
    goals.check(objectives, columns, method, fail)
    return Sweep(
        path.resolve(), kind, variables, fixed, method, count, seed, resolved, batch,
        objectives, choices, drives, job,
    )  # fmt: skip


def _whole(x, least: int) -> bool:
    return isinstance(x, int) and not isinstance(x, bool) and x >= least


def read_catalogue(folder: Path, value, fail) -> tuple[Drive, ...]:
    """`[variables] drives = "FILE.toml"`: the catalogue (relative to the sweep file)."""
    from nutarm.motion.catalogue import load_catalogue

    if not isinstance(value, str):
        raise fail("variables.drives", f"{value!r}: give a catalogue file name")
    file = (folder / value).resolve()
    if not file.is_file():
        raise fail("variables.drives", f"'{value}' (read as {file}): no such file")
    try:
        return tuple(load_catalogue(file))
    except nutarm.NutarmError as e:
        raise fail("variables.drives", f"'{value}': {e}") from None


def _finite(x) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)


def _refused(design: dict[str, float], fixed: dict[str, object]) -> bool:
    from nutarm.design.evaluate import build_robot

    try:
        build_robot(design, fixed)
    except (ValueError, TypeError):
        return True
    return False


def _nonnegative(x) -> bool:
    return _finite(x) and x >= 0


def _range(value, key: str, fail) -> tuple[float, float]:
    var = next(v for v in TABLE if v.name == key.split(".")[-1])
    unit = {"deg": "degrees", "1": "units of 1"}.get(var.unit, "metres")
    if var.signed:
        if not (isinstance(value, list) and len(value) == 2 and all(_finite(v) for v in value)):
            raise fail(key, f"{value!r}: give [low, high] in {unit}, both finite")
    elif not (isinstance(value, list) and len(value) == 2 and all(_nonnegative(v) for v in value)):
        raise fail(key, f"{value!r}: give [low, high] in {unit}, both finite and ≥ 0")
    low, high = float(value[0]), float(value[1])
    if low > high:
        raise fail(key, f"[{low}, {high}]: low is above high")
    return low, high


class _KeyLines:
    """Where each key path is written: tomllib keeps no positions, so the text is scanned
    for the table headers and the `key =` lines beneath them."""

    HEADER = re.compile(r"^\s*\[\s*([A-Za-z0-9_.-]+)\s*\]")
    KEY = re.compile(r"^\s*([A-Za-z0-9_-]+)\s*=")

    def __init__(self, text: str) -> None:
        self.where: dict[str, int] = {}
        table = ""
        for number, line in enumerate(text.splitlines(), 1):
            if m := self.HEADER.match(line):
                table = m.group(1)
                self.where.setdefault(table, number)
            elif m := self.KEY.match(line):
                self.where.setdefault(f"{table}.{m.group(1)}" if table else m.group(1), number)

    def find(self, key: str) -> int | None:
        return self.where.get(key)
