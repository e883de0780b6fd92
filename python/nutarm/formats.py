"""The file formats' keys, for ``nutarm help FORMAT`` and the manual's format pages (one
text for both). The model and scene schemas are the Rust readers' own (``_core.file_keys``);
the sweep and catalogue readers are Python's (``design.spec``, ``motion.catalogue``), and
their rows below are checked against those readers' key lists by the tests."""

from __future__ import annotations

from nutarm import _core

FORMATS = ("model", "scene", "sweep", "catalogue")

Row = tuple[str, str, str, str, str, str]
"""(table, key, type, units, default, meaning)."""

INTRO = {
    "model": (
        "A model file (TOML; `nutarm.models.load`, `--model FILE`) describes an arm by PoE "
        "screws or a DH table, every number in the units its [units] table states. An "
        "unknown key is an error naming its line and the nearest known key. "
        "Examples: models/*.toml."
    ),
    "scene": (
        "A scene file (TOML; `nutarm.Scene.load`, `--scene FILE`) holds obstacles and nuts "
        "in the arm's base frame, lengths and angles in the units of its `units` table. An "
        "unknown key is an error naming its line and the nearest known key. "
        "Examples: scenes/*.toml."
    ),
    "sweep": (
        "A sweep file (TOML; `nutarm design FILE`, `nutarm.design.sweep`) names the nut "
        "arm's design variables, what stays fixed, the sampling and the scenes whose nuts "
        "every design must tighten, with `[sampling]`, or `[search]` and `[objectives]` for an "
        "optimiser, and `[job]` for the job's cycle time (`cycle_time`, s, a column of "
        "designs.csv). An unknown section or key is a SweepError naming its line. Examples: "
        "designs/flange_sweep.toml, designs/flange_search.toml, designs/flange_job_sweep.toml."
    ),
    "catalogue": (
        "A drive catalogue (TOML; `nutarm size --catalogue FILE`, "
        "`nutarm.motion.sizing.load_catalogue`) lists motors with their gearboxes, or "
        "linear actuators. A missing or bad value is an error naming the drive and key. "
        "Example: catalogues/example_drives.toml (made-up values)."
    ),
}


def _sweep_rows() -> list[Row]:
    """The sweep reader's keys; the design variables' rows from its table
    (`design.spec.TABLE`), so a new variable is documented where it is declared."""
    from nutarm.design.spec import TABLE

    def shown(x: float) -> str:
        return f"{x:g}"

    variables = [
        ("[variables]", v.name, "[low, high]", v.unit, f"fixed at {shown(v.seed)}", v.meaning)
        for v in TABLE
    ]
    held = [
        ("[fixed]", v.name, "number", v.unit, shown(v.seed), "a variable held constant")
        for v in TABLE
    ]
    search = "the same as [sampling], or an optimiser (Optuna)"
    return [
        ("[family]", "kind", "string", "", "required", '"nut_arm", the only family so far'),
        *variables,
        ("[variables]", "drives", "string", "", "none", "a catalogue: every joint's drive varies"),
        ("[variables]", "drive_N", "[names]", "", "every drive of its kind", "joint N's drives"),
        ("[fixed]", "masses", "[m1, m2, m3]", "kg", "(0.05, 0.10, 0.05)", "nut_arm(masses=...)"),
        ("[fixed]", "radii", "table", "m", "the built-in arm's", "nut_arm(radii=...)"),
        (
            "[fixed]",
            "efforts",
            "[4 numbers]",
            "N·m (slider: N)",
            "unlimited",
            "nut_arm(efforts=...)",
        ),
        ("[fixed]", "velocities", "[4 numbers]", "rad/s (slider: m/s)", "unlimited", ""),
        ("[fixed]", "accelerations", "[4 numbers]", "rad/s² (slider: m/s²)", "unlimited", ""),
        *held,
        ("[sampling]", "method", "string", "", "required", "sobol, grid or random"),
        ("[sampling]", "count", "integer", "designs", "required", "≥ 1"),
        ("[sampling]", "seed", "integer", "", "0", "≥ 0"),
        (
            "[search]",
            "method",
            "string",
            "",
            "required",
            f"sobol, grid, random; nsga2, tpe, cmaes: {search}",
        ),
        ("[search]", "budget", "integer", "designs", "required", "designs evaluated, ≥ 1"),
        ("[search]", "seed", "integer", "", "0", "≥ 0; the same seed, the same designs"),
        ("[search]", "batch", "integer", "designs", "16", "an optimiser's designs asked at once"),
        ("[objectives]", "maximize", "[columns]", "", "coverage", "designs.csv columns to raise"),
        ("[objectives]", "minimize", "[columns]", "", "length, efforts", "columns to lower"),
        ("[objectives]", "constraints", '["COL <= X"]', "", "none", "or >=; a design meets all"),
        (
            "[tasks]",
            "scenes",
            "[strings]",
            "",
            "required",
            "scene files, relative to the sweep file",
        ),
        *JOB,
    ]


JOB: list[Row] = [
    ("[job]", "scene", "string", "", "the first [tasks] scene", "its [[job]] and nuts"),
    ("[job]", "name", "string", "", "the scene's first [[job]]", "which [[job]]"),
    ("[job]", "nuts", "[names]", "", "the job's, else all", "the nuts tightened"),
    ("[job]", "pattern", "string", "", "the job's, else star", "star, given or optimize"),
    ("[job]", "passes", "[numbers]", "%", "the job's, else 30 60 100", "torque per pass"),
    ("[job]", "check_pass", "boolean", "", "the job's, else false", "a pass at 100 % after"),
    ("[job]", "start", "[numbers]", "deg (slider: m)", "home (0)", "the first and last q"),
    ("[job]", "dwell", "number", "s", "1", "held at each seat"),
    ("[job]", "seed", "integer", "", "0", "the planner's; cycle_time: the plan's duration"),
]
"""A sweep's job: planned for every design that covers its nuts (the `cycle_time` column,
s); needs `[fixed]` velocities and accelerations."""


T = "N·m (linear: N)"
CATALOGUE: list[Row] = [
    ("the file", "drive", "array of tables", "", "required", "one [[drive]] per motor and gearbox"),
    ("[[drive]]", "name", "string", "", "drive N", "printed in the sizing table"),
    ("[[drive]]", "kind", "string", "", '"rotary"', '"rotary" or "linear" (for a slider)'),
    ("[[drive]]", "rated_torque", "number", T, "required", "continuous, at the motor shaft, > 0"),
    ("[[drive]]", "peak_torque", "number", T, "required", "at the motor shaft, > 0"),
    ("[[drive]]", "speed", "number", "rad/s (linear: m/s)", "required", "the motor's rated speed"),
    ("[[drive]]", "ratio", "number", "unitless", "required", "gearbox reduction (linear: 1), > 0"),
    ("[[drive]]", "efficiency", "number", "unitless", "required", "of the gearbox, 0 < η ≤ 1"),
    ("[[drive]]", "source", "string", "", "none", "where the numbers come from (a datasheet)"),
    ("[[drive]]", "momentary_torque", "number", T, "unknown", "the short, rare limit, motor"),
    ("[[drive]]", "torsional_stiffness", "number", "N·m/rad (linear: N/m)", "unknown", "output"),
    ("[[drive]]", "rotor_inertia", "number", "kg·m² (linear: kg)", "unknown", "motor shaft"),
    ("[[drive]]", "mass", "number", "kg", "unknown", "of the drive"),
    ("[[drive]]", "bearing_axial", "number", "N", "unknown", "output bearing's axial limit"),
    ("[[drive]]", "bearing_radial", "number", "N", "unknown", "output bearing's radial limit"),
    ("[[drive]]", "bearing_moment", "number", "N·m", "unknown", "output bearing's tilting limit"),
    (
        "[[drive]]",
        "torque_speed",
        "[[speed, torque], ...]",
        "rad/s, N·m (motor)",
        "none",
        "peak torque up to each speed, 2 to 64 points",
    ),
]


def rows(name: str) -> list[Row]:
    """Every key of a format, as documented."""
    if name in ("model", "scene"):
        return [
            (k.table, k.key, k.kind, k.units, k.default, k.meaning) for k in _core.file_keys(name)
        ]
    if name == "sweep":
        return _sweep_rows()
    if name == "catalogue":
        return CATALOGUE
    raise ValueError(f"format = '{name}': give one of {', '.join(FORMATS)}")


def text(name: str) -> str:
    """The format's reference as Markdown: an introduction and a table per table."""
    keys = rows(name)  # an unknown name is refused here
    out = [INTRO[name]]
    table = None
    for tab, key, kind, units, default, meaning in keys:
        if tab != table:
            table = tab
            out += ["", f"## {tab}", "", "| key | type | units | default | meaning |"]
            out.append("|---|---|---|---|---|")
        out.append(f"| `{key}` | {kind} | {units} | {default} | {meaning} |")
    return "\n".join(out) + "\n"
