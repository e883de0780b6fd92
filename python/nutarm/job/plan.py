"""``Robot.plan_job``: every nut of a joint in a pattern and in passes of rising torque,
as one :class:`JobPlan` from ``start`` to ``park``, timed as a task plan is.

The core chains the nut task's pieces (``motion::task``): for each tightening the free
transfer to the nut's standoff, the approach along the bolt, the dwell and the retract;
then free to ``park``. A pass's fraction scales the nut's torque and push during its
dwell. Infeasible nuts are reported with the task's reasons (``PlanningError``, reason
``"task"``, ``infeasible`` naming them); with ``skip_infeasible=True`` the job is planned
for the rest and ``plan.skipped`` holds the answers of those left out.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from nutarm import NutarmError, PlanningError
from nutarm._core import PlanOptions, Tightening
from nutarm.job.pattern import PATTERNS, BoltCircle, fastest_order, star_order
from nutarm.motion.plan import Plan, Segment

if TYPE_CHECKING:
    from nutarm import Nut, Robot, Scene, TaskResult
    from nutarm.motion.timing import Trajectory

PASSES = (0.3, 0.6, 1.0)
"""PCC-1's legacy passes: 30 %, 60 % and 100 % of the target torque."""


@dataclass(frozen=True)
class JobSegment(Segment):
    """A segment of a job: of tightening ``step`` (its ``nut`` in pass ``pass_index``),
    or, with all three None, the last free motion to the park posture."""

    step: int | None = None
    nut: str | None = None
    pass_index: int | None = None


@dataclass
class JobPlan(Plan):
    """A job's plan: a :class:`Plan` whose segments are :class:`JobSegment`, with

    - ``order``: per pass, the nut names in the order tightened;
    - ``passes``: each pass's fraction of the nuts' torque (the check pass last, 1.0);
    - ``steps``: (nut, pass index) of each tightening, in order;
    - ``wrenches`` (steps, 6): the socket's wrench (m, f) during each dwell;
    - ``tasks``: the task answer of each nut tightened; ``skipped``: of those left out.
    """

    pattern: str = "given"
    order: list[list[str]] = field(default_factory=list)
    passes: list[float] = field(default_factory=list)
    check_pass: bool = False
    steps: list[tuple[str, int]] = field(default_factory=list)
    wrenches: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    tasks: dict[str, TaskResult] = field(default_factory=dict)
    skipped: dict[str, TaskResult] = field(default_factory=dict)
    circle: BoltCircle | None = None
    scene: Scene | None = field(default=None, repr=False)
    start: np.ndarray | None = None
    park: np.ndarray | None = None
    plan_options: dict = field(default_factory=dict, repr=False)
    """The planner's keywords: ``options`` (a ``nutarm.PlanOptions``) and ``gravity``."""
    _matrix: np.ndarray | None = field(default=None, repr=False)

    def dwell_wrench(self, seg: Segment) -> np.ndarray | None:
        return self.wrenches[seg.step]  # type: ignore[attr-defined]

    @property
    def duration(self) -> float:
        """The cycle time (s): start to park."""
        return self.trajectory.duration

    @property
    def nuts(self) -> list[str]:
        """The nuts tightened, in the order of ``transfer_matrix``'s seats."""
        return list(self.tasks)

    def dwell_posture(self, step: int) -> np.ndarray:
        """The posture (rad, m for prismatic joints) held through tightening ``step`` (an
        index into ``steps``, unitless)."""
        return self.path[self._segment_of(step, "dwell").start]

    def _segment_of(self, step: int, name: str) -> JobSegment:
        for s in self.segments:
            if s.step == step and s.name == name:  # type: ignore[attr-defined]
                return s  # type: ignore[return-value]
        raise NutarmError(f"the job has no step {step} ({len(self.steps)} steps)")

    def holdings(self) -> np.ndarray:
        """(steps, dof): the efforts that hold each dwell's posture against gravity and
        that pass's wrench (N·m or N)."""
        q = np.array([self.dwell_posture(k) for k in range(len(self.steps))])
        z = np.zeros_like(q)
        return self.robot.inverse_dynamics(q, z, z, wrench=self.wrenches, frame="world")

    def holding(self) -> np.ndarray | None:
        """Per joint, the holding effort of largest magnitude over the job's dwells."""
        h = self.holdings()
        if not len(h):
            return None
        return h[np.abs(h).argmax(axis=0), np.arange(h.shape[1])]

    def timeline(
        self, trajectory: Trajectory | None = None
    ) -> list[tuple[JobSegment, float, float]]:
        """Each segment with its start and end time (s) in ``trajectory`` (default the
        plan's; the simulation's is re-timed at its rate); segments the timing left out
        (no motion: a transfer from a seat to itself) last no time."""
        phases = list((trajectory or self.trajectory).phases)
        out, t, k = [], 0.0, 0
        for seg in self.segments:
            if k < len(phases) and phases[k][0] == seg.name:
                _, t0, t1 = phases[k]
                out.append((seg, t0, t1))
                t, k = t1, k + 1
            else:
                out.append((seg, t, t))
        return out  # type: ignore[return-value]

    def pass_times(self) -> list[float]:
        """Seconds (s) of each pass: from leaving for its first nut to its last retract."""
        spans: dict[int, list[float]] = {}
        for seg, t0, t1 in self.timeline():
            if seg.pass_index is not None:
                s = spans.setdefault(seg.pass_index, [t0, t1])
                s[0], s[1] = min(s[0], t0), max(s[1], t1)
        return [spans[p][1] - spans[p][0] for p in sorted(spans)]

    def nut_times(self) -> dict[str, float]:
        """Seconds (s) per nut over the job: transfers to it, approaches, dwells, retracts."""
        out = dict.fromkeys(self.tasks, 0.0)
        for seg, t0, t1 in self.timeline():
            if seg.nut is not None:
                out[seg.nut] += t1 - t0
        return out

    def transfer_matrix(self) -> np.ndarray:
        """(n + 1, n + 1) transfer times (s) between the job's places: row 0 from
        ``start``, row 1 + k from nut k's standoff; column k to nut k's standoff, column
        n to ``park`` (NaN from a seat to itself); nuts in the order of ``nuts``."""
        if self._matrix is None:
            self._matrix = _transfer_matrix(
                self.robot,
                self.scene,
                [self.scene.nut(n) for n in self.nuts],  # type: ignore[union-attr]
                self.start,
                self.park,
                self.jerk,
                self.plan_options,
            )
        return self._matrix


def _transfer_time(robot: Robot, path: np.ndarray, jerk: np.ndarray | None) -> float:
    """The time of a free path as a plan's free segment is timed (rest to rest per edge)."""
    if jerk is None:
        from nutarm.motion.timing import edges

        return float(sum(p.duration for p in edges(robot, path)))
    from nutarm.motion import jerk as ruckig_timing

    lim = ruckig_timing.limits(robot, jerk)
    return float(sum(p.duration for p in ruckig_timing.edges(path, lim)))


def _transfer_matrix(robot, scene, nuts, start, park, jerk, options) -> np.ndarray:
    raw = robot._job_transfers(scene, nuts, list(start), list(park), **options)
    return np.array(
        [[np.nan if p is None else _transfer_time(robot, p, jerk) for p in row] for row in raw]
    )


def _nut_list(scene: Scene, nuts) -> list[Nut]:
    if nuts is None:
        return list(scene.nuts)
    out = [scene.nut(n) if isinstance(n, str) else n for n in nuts]
    names = [n.name for n in out]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise NutarmError(
            f"nuts {twice} are named more than once: a job tightens each nut once a pass"
        )
    return out


def _check_passes(passes) -> list[float]:
    p = [float(x) for x in np.atleast_1d(np.asarray(passes, dtype=float))]
    if not p:
        raise NutarmError("passes is empty: a job needs at least one pass, e.g. (0.3, 0.6, 1.0)")
    for i, x in enumerate(p):
        if not 0 < x <= 1:
            raise NutarmError(f"passes[{i}] = {x}: give a fraction of the torque in (0, 1]")
    return p


def plan_job(
    robot: Robot,
    scene: Scene,
    nuts: list[Nut | str] | None = None,
    *,
    start: ArrayLike,
    park: ArrayLike | None = None,
    pattern: str = "star",
    passes: ArrayLike = PASSES,
    check_pass: bool = False,
    dwell: float = 1.0,
    skip_infeasible: bool = False,
    rate: float = 100.0,
    gravity: ArrayLike | None = None,
    jerk: ArrayLike | None = None,
    options: PlanOptions | None = None,
    **planner: Any,
) -> JobPlan:
    """One plan from ``start`` through every nut (default: the scene's) in every pass and
    back to ``park`` (default ``start``).

    ``pattern``: ``"star"`` (PCC-1's legacy cross pattern round the fitted bolt circle,
    bolt 1 the first nut), ``"given"`` (the order of ``nuts``) or ``"optimize"`` (per
    pass the order of least transfer time over the matrix of planned transfer times:
    exact up to 16 nuts, OR-Tools' routing beyond). ``passes``: fractions of each nut's
    torque (and push), one pass each; ``check_pass`` adds a pass at 1.0 round the
    circle (star), in the given order (given) or the fastest (optimize). The dwell lasts
    ``dwell`` seconds. The ``trajectory`` is TOPP-RA's, or ruckig's with ``jerk`` limits.

    Args:
        start: the first posture, rad (m for prismatic joints); ``park`` the last.
        passes: fractions of each nut's torque and push, unitless in (0, 1].
        dwell: seconds held at each seat.
        rate: trajectory samples per second, Hz.
        gravity: (3,) the acceleration of gravity, m/s² (None: 9.81 m/s² down).
        jerk: jerk limits, rad/s³ (m/s³ for prismatic joints), one or one per joint.
        options: a ``nutarm.PlanOptions`` (default: its defaults, the core's); its
            ``max_time`` (s) bounds each free motion.
        planner: ``PlanOptions`` fields by keyword (seed, resolution m, step m of the
            chain's motion bound, max_iterations, max_time s, self_collision, ...),
            replacing those of ``options``.
    """
    if pattern not in PATTERNS:
        raise NutarmError(f"pattern = {pattern!r}: give 'star', 'given' or 'optimize'")
    fractions = _check_passes(passes) + ([1.0] if check_pass else [])
    start = np.asarray(start, dtype=float)
    park = start if park is None else np.asarray(park, dtype=float)
    job_nuts = _nut_list(scene, nuts)
    chosen = PlanOptions(**planner) if options is None else options.replace(**planner)
    keywords = dict(options=chosen, gravity=gravity)
    collision = dict(self_collision=chosen.self_collision, check_base=chosen.check_base)
    answers = [robot.check_task(scene, n, gravity=gravity, **collision) for n in job_nuts]
    bad = {a.nut: a for a in answers if not a.feasible}
    if bad and not skip_infeasible:
        lines = "; ".join(f"'{k}': {', '.join(a.reasons)}" for k, a in bad.items())
        e = PlanningError(
            f"{len(bad)} of the job's {len(job_nuts)} nuts cannot be tightened here ({lines}); "
            "plan the rest with skip_infeasible=True"
        )
        e.reason, e.infeasible = "task", bad
        raise e
    keep = [i for i, n in enumerate(job_nuts) if n.name not in bad]
    if not keep:
        raise NutarmError("no nut of the job can be tightened here: nothing to plan")
    seats = [job_nuts[i] for i in keep]
    circle = None
    if pattern == "star":
        order, circle = star_order(job_nuts)
        # The pattern of the whole joint, less the nuts left out.
        seq = [keep.index(i) for i in order if i in keep]
        ring = [keep.index(i) for i in circle.numbering() if i in keep]
        orders = [seq] * (len(fractions) - check_pass) + ([ring] if check_pass else [])
    elif pattern == "given":
        orders = [list(range(len(seats)))] * len(fractions)
    jerk_limits = None if jerk is None else np.broadcast_to(np.asarray(jerk, float), (robot.dof,))
    matrix = None
    if pattern == "optimize":
        matrix = _transfer_matrix(robot, scene, seats, start, park, jerk_limits, keywords)
        orders, at = [], None
        for k in range(len(fractions)):
            entry = matrix[0, :-1] if at is None else matrix[1 + at, :-1]
            exit = matrix[1:, -1] if k == len(fractions) - 1 else np.zeros(len(seats))
            o, _ = fastest_order(np.nan_to_num(entry), np.nan_to_num(matrix[1:, :-1]), exit)
            orders.append(o)
            at = o[-1]
    passes = enumerate(zip(fractions, orders, strict=True))
    steps = [Tightening(i, p, f) for p, (f, o) in passes for i in o]
    raw = robot._plan_job(scene, seats, steps, list(start), list(park), **keywords)
    names = [n.name for n in seats]
    segs = [
        JobSegment(
            s.name,
            s.start,
            s.stop,
            s.step,
            None if s.step is None else names[steps[s.step].nut],
            None if s.step is None else steps[s.step].pass_index,
        )
        for s in raw.segments
    ]
    return JobPlan(
        robot=robot,
        path=raw.path,
        segments=segs,
        resolution=chosen.resolution,
        iterations=raw.iterations,
        nodes=raw.nodes,
        bound=raw.bound,
        rate=rate,
        dwell=float(dwell),
        jerk=jerk,
        pattern=pattern,
        order=[[names[i] for i in o] for o in orders],
        passes=fractions,
        check_pass=check_pass,
        steps=[(names[t.nut], t.pass_index) for t in steps],
        wrenches=raw.wrenches,
        tasks=dict(zip(names, raw.tasks, strict=True)),
        skipped=bad,
        circle=circle,
        scene=scene,
        start=start,
        park=park,
        options=raw.options,
        plan_options=keywords,
        _matrix=matrix,
    )
