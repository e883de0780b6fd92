"""Which arm should we build? Design sweeps over the nut arm's family.

`sweep("designs/flange_sweep.toml", out="design-out")` samples the sweep file's designs,
checks every nut of every scene for each (here, or on a Dask cluster with
``dask="tcp://HOST:8786"`` or ``dask="local:2"``), and writes `designs.csv`, `pareto.csv`,
`pareto.png` and `summary.html` (see `nutarm.design.report`)."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import nutarm
from nutarm.design import drives, execute, goals, pareto, sampling, spec
from nutarm.design.evaluate import Job, build_robot, evaluate_rows
from nutarm.design.spec import SEED_DESIGN, SweepError

__all__ = ["ResumeError", "SweepError", "SweepResult", "sweep"]


@dataclass(frozen=True)
class SweepResult:
    """The table (one row per design), its columns, the Pareto rows and the seed's row."""

    columns: list[str]
    rows: np.ndarray
    pareto: np.ndarray
    """Indices into `rows` of the designs no other dominates on the sweep's objectives,
    among those that meet its constraints."""
    seed: np.ndarray
    """The seed's own arm (lengths 0.5, 1.1, 0.5 m, travel 1 m), in the same columns."""
    out: Path | None
    units: list[str]
    """Each column's unit: m, deg (base_yaw), 1 (coverage, a fraction; a drive's choice;
    effort_ratio), N·m or N (efforts), kg (drive_mass), s (cycle_time)."""

    def column(self, name: str) -> np.ndarray:
        return self.rows[:, self.columns.index(name)]

    def headers(self) -> list[str]:
        """Each column's name with its unit: "L0 [m]", "coverage [1]", "effort_shoulder [N·m]"."""
        return [f"{c} [{u}]" for c, u in zip(self.columns, self.units, strict=True)]


class ResumeError(nutarm.NutarmError):
    """The output folder holds chunks of another sweep."""


def sweep(
    path: str | Path | spec.Sweep,
    out: str | Path | None = None,
    dask: str | None = None,
    chunk: int | None = None,
    progress: Callable[[execute.Progress], None] | None = None,
) -> SweepResult:
    """Runs a sweep file; with `out`, writes the tables, the plot and the summary there
    (and the finished chunks in `out/chunks`, so a re-run resumes). `chunk`: designs per
    task, a unitless count (None: sized from the nut count)."""
    from nutarm.design import report

    s = path if isinstance(path, spec.Sweep) else spec.load(path)
    scenes = tuple(nutarm.Scene.load(p) for p in s.scenes)
    # The columns' arm: with its wrist where the sweep turns one on for some designs.
    with_wrist = {"wrist": 1.0} if "wrist" in s.names else {}
    arm = build_robot(s.design(s.lows()) | with_wrist, s.fixed)
    columns = goals.columns(list(s.names), arm.joint_names, bool(s.choices), s.job is not None)
    efforts = ["N" if k == "prismatic" else "N·m" for k in arm.joint_types]
    units = [*(_unit(n) for n in s.names), "1", *efforts, "m"] + (["s"] if s.job else [])
    units += ["kg", "1", "1"] if s.choices else []
    size = chunk or execute.chunk_size(sum(len(sc.nuts) for sc in scenes), s.job is not None)
    base = {k: v for k, v in s.design(s.lows()).items() if k not in s.names}
    job = Job(s.names, np.zeros((0, len(s.names))), base, s.fixed, scenes, bool(s.choices), s.job)

    folder = Path(out) if out is not None else None
    if s.optimises:
        from nutarm.design import optimise

        designs, rows = optimise.run(s, job, columns, folder, size, dask, progress)
    else:
        designs = sampling.sample(s)
        job = dataclasses.replace(job, designs=designs)
        if folder is None:
            with tempfile.TemporaryDirectory() as tmp:
                rows = execute.run(job, Path(tmp), size, dask, progress)
        else:
            chunks = folder / "chunks"
            _claim(chunks, _fingerprint(s, designs, size))
            rows = execute.run(job, chunks, size, dask, progress)
        rows = drives.extend(s, rows)

    # The seed's own arm, whatever the sweep holds fixed of its geometry; its drives the
    # sweep's first choices.
    seed_design = np.array([[0.0 if n in s.choices else SEED_DESIGN[n] for n in s.names]])
    seed_job = Job(s.names, seed_design, dict(SEED_DESIGN), s.fixed, scenes, bool(s.choices), s.job)
    seed_row = drives.extend(s, evaluate_rows(seed_job, 0, 1))[0]
    ok = np.flatnonzero(goals.feasible(s.objectives, columns, rows))
    front = ok[pareto.front(goals.values(s.objectives, columns, rows[ok]))] if len(ok) else ok
    result = SweepResult(columns, rows, front, seed_row, folder, units)
    if folder is not None:
        report.write(result, s, folder)
    return result


def _unit(name: str) -> str:
    """A variable's unit in designs.csv: m, deg, or 1 for a drive (its choice's position)."""
    return spec.UNITS.get(name, "1")


def _fingerprint(s: spec.Sweep, designs: np.ndarray, size: int) -> str:
    """What the chunks' rows depend on: the designs, the fixed values, the scenes' text
    and the chunking."""
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(designs).tobytes())
    h.update(json.dumps([s.names, s.fixed, size], sort_keys=True, default=str).encode())
    if s.job is not None:
        h.update(json.dumps([s.job.options, s.job.start], sort_keys=True).encode())
        h.update(s.job.path.read_bytes())
    for p in s.scenes:
        h.update(p.read_bytes())
    return h.hexdigest()


def _claim(chunks: Path, fingerprint: str) -> None:
    """Marks the chunk folder as this sweep's, refusing one that holds another's."""
    chunks.mkdir(parents=True, exist_ok=True)
    mark = chunks / "sweep.sha256"
    if mark.exists() and mark.read_text().strip() != fingerprint:
        raise ResumeError(
            f"{chunks} holds the chunks of another sweep (other designs, scenes or chunk "
            "size): give another --out, or remove that folder to start afresh"
        )
    mark.write_text(fingerprint + "\n")
