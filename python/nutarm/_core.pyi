"""Type stubs of the Rust extension ``nutarm._core``."""

import os
from collections.abc import Mapping, Sequence
from typing import Literal

import numpy as np
import numpy.typing as npt

from nutarm.job import JobPlan
from nutarm.motion import Plan
from nutarm.motion.catalogue import Drive

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
Frame = Literal["space", "body", "world"]
LimitPolicy = Literal["raise", "warn", "ignore"]
PointMassSpec = (
    tuple[int, float, tuple[float, float, float]]
    | tuple[int, float, tuple[float, float, float], Sequence[Sequence[float]]]
)

# Every error also carries the fields of its problem as attributes (the core's
# `Error::fields`): `name`/`value`/`expected` for a bad option, `index`/`joint`/`lower`/
# `upper` for bad limits, `name`/`known` for an unknown name, and so on.
class NutarmError(ValueError): ...

class ShapeError(NutarmError):
    what: str
    got: int
    expected: int

class NonFiniteError(NutarmError):
    what: str  # the entry, e.g. "q[2, 1]"
    value: float

class JointLimitError(NutarmError): ...
class ModelError(NutarmError): ...
class ConventionError(ModelError): ...

class ParseError(ModelError):
    source: str
    line: int
    element: str
    key: str  # scene files: the key at fault

class PlanningError(NutarmError):
    reason: Literal["start_collision", "goal_collision", "limits", "task", "exhausted"]
    failures: list[str]  # reason "task": the task check's failure codes
    reasons: list[str]  # ... and its sentences

class JointLimitWarning(UserWarning): ...

class IkResult:
    """One IK solve; `converged` only if FK of `q` meets both tolerances."""

    @property
    def q(self) -> FloatArray:
        """The solution, rad (m for prismatic joints)."""
    @property
    def converged(self) -> bool: ...
    @property
    def position_error(self) -> float:
        """The tool's position error at q, m."""
    @property
    def orientation_error(self) -> float:
        """The tool's orientation error at q, rad."""
    @property
    def iterations(self) -> int: ...
    @property
    def restarts(self) -> int: ...
    @property
    def stop(self) -> str: ...
    @property
    def reason(self) -> str: ...
    @property
    def method(self) -> str: ...
    @property
    def solutions(self) -> list[FloatArray]:
        """Every distinct solution found (all_solutions), rad (m for prismatic joints)."""
    @property
    def history(self) -> list[float] | None:
        """The error per iteration (ik_gradient with a record), m."""
    @property
    def q_history(self) -> FloatArray | None:
        """Every iterate (record_q_history), rad (m for prismatic joints)."""
    @property
    def solutions_summary(self) -> str: ...

class IkBatchResult:
    @property
    def q(self) -> FloatArray:
        """(N, dof) solutions, rad (m for prismatic joints)."""
    @property
    def converged(self) -> npt.NDArray[np.bool_]: ...
    @property
    def position_error(self) -> FloatArray:
        """(N,) position errors, m."""
    @property
    def orientation_error(self) -> FloatArray:
        """(N,) orientation errors, rad."""
    @property
    def iterations(self) -> FloatArray: ...
    @property
    def stop(self) -> list[str]: ...
    def __len__(self) -> int: ...

class IkBranch:
    @property
    def branch(self) -> Literal["front", "back"]: ...
    @property
    def q(self) -> FloatArray:
        """The branch's posture, rad (m for prismatic joints)."""
    @property
    def within_limits(self) -> bool: ...
    @property
    def blocked_by(self) -> str | None: ...
    @property
    def message(self) -> str | None: ...

class ClosedFormIk:
    @property
    def task(self) -> Literal["pitch", "position", "pose"]: ...
    @property
    def q(self) -> FloatArray | None:
        """The chosen branch's posture, rad (m for prismatic joints); None when unreachable."""
    @property
    def reachable(self) -> bool: ...
    @property
    def branches(self) -> list[IkBranch]: ...
    @property
    def pitch_intervals(self) -> dict[str, list[tuple[float, float]]] | None:
        """Per branch, the tool pitches φ that reach the point, rad."""
    @property
    def yaw_free(self) -> bool: ...
    @property
    def orientation_error(self) -> float:
        """The orientation error of the answer, rad."""
    @property
    def reason(self) -> str | None: ...

class ClosedFormBatch:
    @property
    def q(self) -> FloatArray:
        """(N, dof) postures (NaN rows where unreachable), rad (m for prismatic joints)."""
    @property
    def reachable(self) -> npt.NDArray[np.bool_]: ...
    @property
    def status(self) -> list[str]: ...
    @property
    def orientation_error(self) -> FloatArray | None:
        """(N,) orientation errors, rad."""
    def __len__(self) -> int: ...

class Robot:
    """A serial chain of revolute, prismatic and helical joints."""

    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[Literal["revolute", "prismatic", "helical"]]: ...
    @property
    def limits(self) -> FloatArray:
        """(dof, 2) of [lower, upper], rad or m."""
    def outside_limits(self, q: Sequence[float]) -> list[int]:
        """The joints (indices) whose value in q is outside their limits, by the rule every
        check uses: within 1e-9 of a limit counts as inside.

        Args:
            q: one posture, rad (m for prismatic joints)
        """
    @property
    def pitches(self) -> list[float]:
        """Per joint, the screw pitch: m/rad for helical joints, 0 otherwise."""
    @property
    def home(self) -> FloatArray:
        """The tool pose at q = 0, (4, 4).

        Translation in m.
        """
    @property
    def masses(self) -> list[PointMass]:
        """The point masses (link, kg, position in m in the link's frame); link 0 is the
        base. ``with_masses(masses, frame="link")`` takes them back."""
    def screws(self, frame: Literal["space", "body"] = "space") -> FloatArray:
        """(dof, 6) screw axes (ω, v) at home.

        Returns:
            ω unitless; v in m for revolute joints (−ω × a point on the axis), unitless
            for prismatic ones.
        """
    @property
    def link_names(self) -> list[str]:
        """The link frames `fk` and `jacobian` take as link=, and "tool"."""
    def fk(
        self, q: ArrayLike, *, link: str | None = None, limits: LimitPolicy = "warn"
    ) -> FloatArray:
        """(..., 4, 4) tool (or `link`) poses for q of shape (..., dof).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)

        Returns:
            Translation in m.
        """
    def fk_frames(self, q: ArrayLike, *, limits: LimitPolicy = "warn") -> FloatArray:
        """(..., dof + 1, 4, 4): every link frame, then the tool.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)

        Returns:
            Translation in m.
        """
    def plan(
        self,
        scene: Scene,
        start: ArrayLike,
        goal: ArrayLike,
        *,
        options: PlanOptions | None = None,
        seed: int = 0,
        resolution: float = 0.002,
        rate: float = 100.0,
        step: float = 1.5,
        max_iterations: int = 20000,
        max_time: float = 10.0,
        self_collision: bool = True,
    ) -> Plan:
        """A collision-free path timed within the limits (nutarm.motion; set on Robot by
        the package).

        Args:
            options: the planner's settings; the keywords given replace its fields
            start: the first posture, rad (m for prismatic joints)
            goal: the last posture, rad (m for prismatic joints)
            resolution: the planner's edges keep this far from contact, m
            rate: trajectory samples per second, Hz
            step: the planner's longest tree edge, m of the chain's motion bound
            max_time: the search gives up after this, s
        """
    def plan_task(
        self,
        scene: Scene,
        nut: Nut | str,
        start: ArrayLike,
        *,
        options: PlanOptions | None = None,
        dwell: float = 1.0,
        seed: int = 0,
        resolution: float = 0.002,
        rate: float = 100.0,
        step: float = 1.5,
        max_iterations: int = 20000,
        max_time: float = 10.0,
        self_collision: bool = True,
        gravity: ArrayLike | None = None,
    ) -> Plan:
        """The motion that tightens `nut`: free to the standoff, approach, dwell, retract
        (nutarm.motion; set on Robot by the package).

        Args:
            options: the planner's settings; the keywords given replace its fields
            start: the first posture, rad (m for prismatic joints)
            dwell: time held at the seat, s
            resolution: the planner's edges keep this far from contact, m
            rate: trajectory samples per second, Hz
            step: the planner's longest tree edge, m of the chain's motion bound
            max_time: the search gives up after this, s
            gravity: the acceleration of gravity, (3,) m/s² (None: 9.81 m/s² down)
        """
    def plan_job(
        self,
        scene: Scene,
        nuts: Sequence[Nut | str] | None = None,
        *,
        options: PlanOptions | None = None,
        start: ArrayLike,
        park: ArrayLike | None = None,
        pattern: Literal["star", "given", "optimize"] = "star",
        passes: ArrayLike = (0.3, 0.6, 1.0),
        check_pass: bool = False,
        dwell: float = 1.0,
        skip_infeasible: bool = False,
        seed: int = 0,
        resolution: float = 0.002,
        rate: float = 100.0,
        step: float = 1.5,
        max_iterations: int = 20000,
        max_time: float = 10.0,
        self_collision: bool = True,
        gravity: ArrayLike | None = None,
        jerk: ArrayLike | None = None,
    ) -> JobPlan:
        """Every nut of a joint in a pattern and passes, start to park, as one timed plan
        (nutarm.job; set on Robot by the package).

        Args:
            options: the planner's settings; the keywords given replace its fields
            start: the first posture, rad (m for prismatic joints)
            park: the last posture, rad (m for prismatic joints) (None: ``start``)
            passes: fractions of each nut's torque and push, unitless in (0, 1]
            dwell: time held at the seat, s
            resolution: the planner's edges keep this far from contact, m
            rate: trajectory samples per second, Hz
            step: the planner's longest tree edge, m of the chain's motion bound
            max_time: the search gives up after this, s
            gravity: the acceleration of gravity, (3,) m/s² (None: 9.81 m/s² down)
            jerk: jerk limits, rad/s³ (m/s³ for prismatic joints): one, or one per joint
        """
    def collides(
        self,
        q: ArrayLike,
        scene: Scene,
        *,
        limits: LimitPolicy = "warn",
        options: CollisionOptions | None = None,
        self_collision: bool = True,
        check_base: bool = False,
    ) -> bool | npt.NDArray[np.bool_]:
        """Whether the robot touches the scene or itself; a bool array over q's leading axes.

        ``options=`` (a ``CollisionOptions``) starts from those options instead of the
        defaults; ``self_collision`` and ``check_base`` given beside it replace its fields.
        """
    def distance(
        self,
        q: ArrayLike,
        scene: Scene,
        *,
        limits: LimitPolicy = "warn",
        options: CollisionOptions | None = None,
        self_collision: bool = True,
        check_base: bool = False,
    ) -> float | FloatArray:
        """Signed minimum distance (m; negative = penetration depth); ``options=`` as for
        ``collides``.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
        """
    def contacts(
        self,
        q: Sequence[float],
        scene: Scene,
        margin: float = 0.0,
        *,
        options: CollisionOptions | None = None,
        self_collision: bool = True,
        check_base: bool = False,
    ) -> list[dict[str, object]]:
        """Every pair within `margin`: shape, link, other, other_link, distance, points;
        ``options=`` as for ``collides``.

        Args:
            q: one posture, rad (m for prismatic joints)
            margin: pairs closer than this are listed, m
        """
    def check_task(
        self,
        scene: Scene,
        nut: Nut | str,
        *,
        options: TaskOptions | None = None,
        tool_axis: Sequence[float] | None = None,
        gravity: Sequence[float] | None = None,
        resolution: float = 1e-3,
        self_collision: bool = True,
        check_base: bool = False,
        seeds: int = 8,
        method: Literal["auto", "numeric"] = "auto",
        stiffness: bool | Mapping[str, float] | None = None,
    ) -> TaskResult:
        """Can the arm tighten this nut here, and in which posture (see TaskResult).

        Args:
            options: the check's settings; the keywords given replace its fields
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
            gravity: the acceleration of gravity, (3,) m/s² (None: 9.81 m/s² down)
            resolution: the step of the approach's collision checks, m
            stiffness: the opt-in stiffness check: True (play 1 mm, tilt 0.5°) or
                {"play": m, "tilt": rad}; None or False: off
        """
    def capability_map(
        self, *, resolution: float = 0.02, directions: int = 500, tolerance: float = 0.0
    ) -> CapabilityMap:
        """The reachability index over (r, z), reduced by the base yaw's symmetry.

        Args:
            resolution: the (r, z) cell size, m
            tolerance: the misalignment the socket accepts, rad
        """
    def check_tasks(
        self,
        scene: Scene,
        nuts: Sequence[Nut | str] | None = None,
        *,
        options: TaskOptions | None = None,
        positions: ArrayLike | None = None,
        axes: ArrayLike | None = None,
        torque: float = 0.0,
        push: float = 0.0,
        tolerance: float = 0.0,
        standoff: float = 0.05,
        seat: float = 0.0,
        tool_axis: Sequence[float] | None = None,
        gravity: Sequence[float] | None = None,
        resolution: float = 1e-3,
        self_collision: bool = True,
        check_base: bool = False,
        seeds: int = 8,
        method: Literal["auto", "numeric"] = "auto",
        stiffness: bool | Mapping[str, float] | None = None,
    ) -> list[TaskResult]:
        """check_task for the scene's nuts, a list, or (N, 3) positions and axes, on all cores.

        Args:
            options: the check's settings; the keywords given replace its fields
            positions: (N, 3) nut positions, m
            axes: (N, 3) bolt axes, unitless unit vectors
            torque: the tightening torque, N·m (negative loosens)
            push: the push along the bolt, N
            tolerance: the misalignment the socket accepts, rad
            standoff: the approach starts this far back along the bolt, m
            seat: how far the socket seats over the nut, m
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
            gravity: the acceleration of gravity, (3,) m/s² (None: 9.81 m/s² down)
            resolution: the step of the approach's collision checks, m
            stiffness: the opt-in stiffness check: True (play 1 mm, tilt 0.5°) or
                {"play": m, "tilt": rad}; None or False: off
        """
    def seat_probe(
        self,
        scene: Scene,
        nut: Nut | str,
        *,
        tool_axis: Sequence[float] | None = None,
    ) -> SeatProbe:
        """seat_collision made once for (scene, nut) and called per posture (a drag).

        Args:
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
        """
    def task_verdicts(
        self,
        scene: Scene,
        *,
        options: TaskOptions | None = None,
        tool_axis: Sequence[float] | None = None,
        gravity: Sequence[float] | None = None,
        resolution: float = 1e-3,
        self_collision: bool = True,
        check_base: bool = False,
        seeds: int = 8,
        method: Literal["auto", "numeric"] = "auto",
        stiffness: bool | Mapping[str, float] | None = None,
    ) -> TaskVerdicts:
        """check_tasks' verdicts and efforts for the scene's nuts, without the reasons.

        Args:
            options: the check's settings; the keywords given replace its fields
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
            gravity: the acceleration of gravity, (3,) m/s² (None: 9.81 m/s² down)
            resolution: the step of the approach's collision checks, m
            stiffness: the opt-in stiffness check: True (play 1 mm, tilt 0.5°) or
                {"play": m, "tilt": rad}; None or False: off
        """
    def seat_collision(
        self,
        q: Sequence[float],
        scene: Scene,
        nut: Nut | str,
        *,
        tool_axis: Sequence[float] | None = None,
    ) -> dict[str, object] | None:
        """check_task's collision at q with the socket on nut: part, link, other, depth, reason.

        Args:
            q: one posture, rad (m for prismatic joints)
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
        """
    def shape_poses(self, q: Sequence[float]) -> FloatArray:
        """(n, 4, 4) each collision shape's pose at q in the base frame (its link's frame
        times its placement), as collision places it; limits not checked.

        Args:
            q: one posture, rad (m for prismatic joints)
        """
    @property
    def collision_shapes(self) -> list[dict[str, object]]: ...
    @property
    def disabled_collision_pairs(self) -> list[DisabledPair]:
        """The link pairs left out of self-collision, and why."""
    def with_disabled_collisions(self, pairs: Sequence[tuple[str, str]]) -> Robot: ...
    def jacobian(
        self,
        q: ArrayLike,
        frame: Frame = "space",
        *,
        link: str | None = None,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., 6, dof), rows (ω, v).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)

        Returns:
            Per joint rate (rad/s or m/s): ω rad/s, v m/s.
        """
    def joint_torques(
        self,
        q: ArrayLike,
        wrench: ArrayLike,
        frame: Frame = "world",
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof): τ = Jᵀ F for the wrench (m, f) the tool applies, by default in
        the world frame (at the tool point, base axes).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
        """
    @property
    def sampling_limits(self) -> FloatArray:
        """(dof, 2) ranges random configurations are drawn from (finite where limits are not).

        In rad (m for prismatic joints).
        """
    def mass_positions(self, q: ArrayLike, *, limits: LimitPolicy = "warn") -> FloatArray:
        """The point masses' positions in the base frame.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)

        Returns:
            (..., masses, 3) positions of the point masses, m.
        """
    def gravity_torques(
        self,
        q: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof) efforts holding the point masses; g along −z or a 3-vector.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            g: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)

        Returns:
            N·m (N for prismatic joints).
        """
    def potential_energy(
        self,
        q: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """The point masses' potential energy m g h.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            g: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)

        Returns:
            (...) the point masses' potential energy, J.
        """
    @property
    def effort_limits(self) -> FloatArray:
        """(dof,) N·m (N for prismatic joints), inf where unlimited."""
    @property
    def velocity_limits(self) -> FloatArray:
        """(dof,) rad/s or m/s, inf where unlimited."""
    @property
    def acceleration_limits(self) -> FloatArray:
        """(dof,) rad/s² or m/s², inf where unlimited."""
    @property
    def inertias(self) -> list[Body]:
        """The rigid bodies (``Body``: link, and its ``Inertia`` in kg, m and kg·m²)."""
    @property
    def joint_placements(self) -> FloatArray:
        """(dof, 4, 4): joint i's frame in link i's frame (link 0 the base) at q = 0."""
    @property
    def joint_axes(self) -> FloatArray:
        """(dof, 3): each joint's unit axis in its own frame."""
    @property
    def tool_transform(self) -> FloatArray:
        """(4, 4): the tool frame in the last link's frame."""
    @property
    def link_inertias(self) -> list[Inertia | None]:
        """Per link 0 … dof: the ``Inertia`` (kg, centre of mass in m, 3×3 kg·m² about it)
        of its bodies merged, in the link's frame; None where it carries none."""
    @property
    def link_frames(self) -> list[LinkFrame]:
        """Every named frame (``LinkFrame``: name, link index, 4×4 offset in m)."""
    def to_mjcf(
        self,
        path: str | os.PathLike[str],
        scene: Scene | None = None,
        *,
        name: str = "robot",
        timestep: float = 0.001,
        gravity: float | ArrayLike | None = None,
        armature: Sequence[float] | None = None,
        drives: Sequence[Drive | None] | None = None,
    ) -> str:
        """Write the robot (and the scene) as MuJoCo MJCF at path, meshes beside it
        (nutarm.sim.mjcf; set on Robot by the package); returns the path.

        Args:
            timestep: the simulation's time step, s
            gravity: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)
            armature: reflected rotor inertia per joint, kg·m² (kg for prismatic joints)
        """
    def with_motion_limits(
        self,
        *,
        efforts: Sequence[float | None] | None = None,
        velocities: Sequence[float | None] | None = None,
        accelerations: Sequence[float | None] | None = None,
    ) -> Robot:
        """The same chain with other limits; an argument left None keeps the robot's own.

        Args:
            efforts: effort limits per joint, N·m (N for prismatic joints); None: unlimited
            velocities: velocity limits per joint, rad/s (m/s); None: unlimited
            accelerations: acceleration limits per joint, rad/s² (m/s²); None: unlimited
        """
    def inverse_dynamics(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        wrench: ArrayLike | None = None,
        frame: Frame = "space",
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof): τ = M q̈ + C q̇ + g(q) (+ Jᵀ F for the wrench the tool applies).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            qd: joint velocities, rad/s (m/s for prismatic joints)
            qdd: joint accelerations, rad/s² (m/s² for prismatic joints)
            g: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)
            wrench: the wrench (m, f) the tool applies, N·m and N, in ``frame``

        Returns:
            N·m (N for prismatic joints).
        """
    def mass_matrix(self, q: ArrayLike, *, limits: LimitPolicy = "warn") -> FloatArray:
        """(..., dof, dof) joint-space mass matrix M(q).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)

        Returns:
            kg·m² (kg for prismatic rows and columns; kg·m between them).
        """
    def nonlinear_effects(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof): C(q, q̇) q̇ + g(q).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            qd: joint velocities, rad/s (m/s for prismatic joints)
            g: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)

        Returns:
            N·m (N for prismatic joints).
        """
    def coriolis_matrix(
        self, q: ArrayLike, qd: ArrayLike, *, limits: LimitPolicy = "warn"
    ) -> FloatArray:
        """(..., dof, dof): C(q, q̇), Ṁ − 2C skew-symmetric.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            qd: joint velocities, rad/s (m/s for prismatic joints)

        Returns:
            N·m·s (N·s for prismatic joints): C q̇ is in N·m (N).
        """
    def forward_dynamics(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        tau: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof): q̈ = M⁻¹ (τ − C q̇ − g(q)).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            qd: joint velocities, rad/s (m/s for prismatic joints)
            tau: joint efforts, N·m (N for prismatic joints)
            g: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)

        Returns:
            rad/s² (m/s² for prismatic joints).
        """
    # What the structure carries and how far it gives (docs/structure.md).
    def joint_wrenches(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        wrench: ArrayLike | None = None,
        frame: Frame = "space",
        wrench_frame: Literal["joint", "world"] = "joint",
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof, 6): the wrench (m, f) each joint's parent transmits to its child.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            qd: joint velocities, rad/s (m/s for prismatic joints)
            qdd: joint accelerations, rad/s² (m/s² for prismatic joints)
            g: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)
        """
    def bearing_loads(
        self,
        q: ArrayLike,
        qd: ArrayLike,
        qdd: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        wrench: ArrayLike | None = None,
        frame: Frame = "space",
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof, 4): effort, axial force, radial force, tilting moment per joint.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            qd: joint velocities, rad/s (m/s for prismatic joints)
            qdd: joint accelerations, rad/s² (m/s² for prismatic joints)
            g: gravity, m/s²: a magnitude along −z or a 3-vector (None: 9.81 m/s² down)
            wrench: the wrench (m, f) the tool applies, N·m and N, in ``frame``

        Returns:
            N·m or N (effort), N (axial, radial), N·m (tilting).
        """
    @property
    def armature(self) -> list[float]:
        """Reflected rotor inertia per joint, J_rotor·N² (kg·m², kg for a slider)."""
    def with_armature(self, armature: Sequence[float]) -> Robot:
        """The same chain with this armature per joint (in M's diagonal and τ)."""
    @property
    def joint_stiffness(self) -> list[float]:
        """Joint stiffness per joint (N·m/rad, N/m; inf: rigid)."""
    def with_joint_stiffness(self, stiffness: Sequence[float]) -> Robot:
        """The same chain with this stiffness per joint (N·m/rad, N/m; inf: rigid)."""
    @property
    def beams(self) -> list[Beam]:
        """Each link beam (``Beam``: name, root and tip ends, points in m in their
        link's frame)."""
    def with_beam(
        self,
        name: str,
        root: tuple[int | str, Sequence[float]],
        tip: tuple[int | str, Sequence[float]],
        *,
        outer_diameter: float,
        inner_diameter: float = 0.0,
        youngs_modulus: float,
        shear_modulus: float,
    ) -> Robot:
        """The same chain with one more straight tube from root to tip, each end given as
        (link index or frame name, point in that frame, m).

        Args:
            outer_diameter: the tube's outer diameter, m
            inner_diameter: the tube's inner diameter, m (0: solid)
            youngs_modulus: Young's modulus E, Pa
            shear_modulus: the shear modulus G, Pa
        """
    def with_tubes(
        self,
        outer_diameter: float,
        inner_diameter: float = 0.0,
        *,
        youngs_modulus: float = 210e9,
        shear_modulus: float = 81e9,
    ) -> Robot:
        """The nut arm's column, sleeve, slider and forearm as tubes of one section.

        Args:
            outer_diameter: the tube's outer diameter, m
            inner_diameter: the tube's inner diameter, m (0: solid)
            youngs_modulus: Young's modulus E, Pa
            shear_modulus: the shear modulus G, Pa
        """
    def deflection(
        self,
        q: ArrayLike,
        wrench: ArrayLike,
        *,
        frame: Frame = "world",
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., 6): the tool's small displacement twist under the wrench it applies.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            wrench: the wrench (m, f) the tool applies, N·m and N, in ``frame``
        """
    def with_tool(self, tip_T_tool: ArrayLike) -> Robot:
        """The same chain, its tool frame moved by tip_T_tool (4×4) in the old one.

        Args:
            tip_T_tool: (4, 4) the new tool frame in the old one, translation in m
        """
    def manipulability(
        self,
        q: ArrayLike,
        frame: Frame = "world",
        rows: Literal["all", "angular", "linear"] = "all",
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(...): Yoshikawa's ∏σ of the Jacobian's rows (√det(J Jᵀ) for dof ≥ rows).

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
        """
    def inverse_condition_number(
        self,
        q: ArrayLike,
        length: float,
        frame: Frame = "world",
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(...): σ_min / σ_max of the length-normalised Jacobian.

        Args:
            q: joint positions, rad (m for prismatic joints), shape (..., dof)
            length: the characteristic length that normalises the Jacobian's rows, m

        Returns:
            A unitless ratio in [0, 1].
        """
    def with_masses(
        self,
        masses: Sequence[PointMassSpec | PointMass | Body],
        frame: Literal["home", "link"] = "home",
    ) -> Robot:
        """The same chain with these point masses (or the ``PointMass`` and ``Body``
        objects ``masses`` and ``inertias`` give); positions in the base frame at home
        or in each link's frame (as those report them)."""
    @staticmethod
    def from_poe(
        screws: ArrayLike,
        home: ArrayLike,
        *,
        limits: ArrayLike | None = None,
        names: Sequence[str] | None = None,
        masses: Sequence[PointMassSpec] | None = None,
    ) -> Robot:
        """A robot from product-of-exponentials screws and its home pose.

        Args:
            screws: (dof, 6) screw axes (ω, v) at home: ω unitless, v in m (pitch in m/rad)
            home: (4, 4) the tool pose at q = 0, translation in m
            limits: (dof, 2) [lower, upper] per joint, rad (m for prismatic joints)
        """
    @staticmethod
    def from_dh(
        rows: ArrayLike | Sequence[dict[str, float]],
        *,
        convention: Literal["standard", "modified"],
        joint_types: str | Sequence[str],
        offsets: Sequence[float] | None = None,
        degrees: bool = False,
        tool: ArrayLike | None = None,
        limits: ArrayLike | None = None,
        names: Sequence[str] | None = None,
        masses: Sequence[PointMassSpec] | None = None,
    ) -> Robot:
        """A robot from Denavit–Hartenberg rows (standard or modified).

        Args:
            rows: DH rows (a m, α rad, d m, θ rad; rad in degrees with ``degrees``)
            offsets: joint offsets added to q, rad (m for prismatic joints)
            tool: (4, 4) the tool frame in the last DH frame, translation in m
            limits: (dof, 2) [lower, upper] per joint, rad (m for prismatic joints)
        """
    @staticmethod
    def from_urdf(
        path_or_text: str | os.PathLike[str],
        base: str | None = None,
        tip: str | None = None,
        package_dirs: dict[str, str | os.PathLike[str]] | None = None,
        srdf: str | os.PathLike[str] | None = None,
        tool_axis: Sequence[float] | None = None,
    ) -> Robot:
        """A robot from a URDF file or text, the chain from base to tip.

        Args:
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
        """
    @staticmethod
    def urdf_visuals(
        path: str | os.PathLike[str], base: str | None = None, tip: str | None = None
    ) -> list[dict[str, object]]: ...
    def to_urdf(self, name: str = "robot") -> str: ...
    @staticmethod
    def from_toml(text: str, source: str = "<string>") -> Robot:
        """The robot of TOML model text; a bad text raises ParseError naming line and key."""
    @staticmethod
    def load_toml(path: str | os.PathLike[str]) -> Robot:
        """The robot of a TOML model file (at most 10 MiB of UTF-8 text)."""
    def to_toml(self, name: str = "robot") -> str:
        """The robot as a TOML model file (PoE form, m/rad/kg) that reads back to it."""
    @property
    def tool_axis(self) -> FloatArray:
        """(3,) unit vector in the tool frame along which the tool points into the work.

        A unit vector, unitless.
        """
    def with_tool_axis(self, axis: Sequence[float]) -> Robot:
        """The same chain with another tool axis.

        Args:
            axis: (3,) the tool's axis in the tool frame, a unitless unit vector
        """
    def ik(
        self,
        target: ArrayLike,
        task: Literal["pose", "position", "axis"] = "pose",
        q0: ArrayLike | None = None,
        method: Literal["lm"] = "lm",
        *,
        options: IkOptions | None = None,
        position_tolerance: float = 1e-9,
        orientation_tolerance: float = 1e-9,
        max_iterations: int = 30,
        restarts: int = 60,
        seed: int = 0,
        tool_axis: ArrayLike | None = None,
        axis: ArrayLike | None = None,
        all_solutions: bool = False,
    ) -> IkResult:
        """Inverse kinematics by Levenberg–Marquardt with seeded restarts.

        ``options=`` (an ``IkOptions``) starts from those options instead of the
        defaults; the keywords given beside it replace its fields.

        Args:
            target: (4, 4) tool pose, translation in m (task 'position': a (3,) point, m)
            q0: the first guess, rad (m for prismatic joints) (None: home, then seeded restarts)
            position_tolerance: converged when the position error is below this, m
            orientation_tolerance: converged when the orientation error is below this, rad
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
            axis: (3,) the bolt axis the tool axis must align with (task 'axis'), unitless
        """
    def ik_gradient(
        self,
        target: ArrayLike,
        *,
        options: GradientOptions | None = None,
        rate: float = 0.001,
        threshold: float = 0.0001,
        gradient_stop: Literal["step", "error"] = "step",
        max_iterations: int = 1000000,
        record_q_history: bool = False,
        position_tolerance: float = 1e-9,
    ) -> IkResult:
        """The seed's gradient descent on the position error (for comparison);
        ``options=`` (a ``GradientOptions``), the keywords given beside it replacing its
        fields.

        Args:
            target: (4, 4) tool pose, translation in m (task 'position': a (3,) point, m)
            rate: the learning rate α, unitless (the seed's rule mixes rad and m)
            threshold: stop when two iterates differ by less than this, rad (m for the slider)
            position_tolerance: converged when the position error is below this, m
        """
    def ik_batch(
        self,
        targets: ArrayLike,
        task: Literal["pose", "position", "axis"] = "pose",
        q0: ArrayLike | None = None,
        *,
        options: IkOptions | None = None,
        position_tolerance: float = 1e-9,
        orientation_tolerance: float = 1e-9,
        max_iterations: int = 30,
        restarts: int = 60,
        seed: int = 0,
        tool_axis: ArrayLike | None = None,
        axis: ArrayLike | None = None,
    ) -> IkBatchResult:
        """ik for many targets, on all cores (``options=`` as for ``ik``; one solution
        per target, so not ``all_solutions``).

        Args:
            targets: (N, 4, 4) tool poses, translation in m (task 'position': (N, 3) points, m)
            q0: the first guess, rad (m for prismatic joints) (None: home, then seeded restarts)
            position_tolerance: converged when the position error is below this, m
            orientation_tolerance: converged when the orientation error is below this, rad
            tool_axis: (3,) the tool's axis in the tool frame, a unitless unit vector
            axis: (3,) the bolt axis the tool axis must align with (task 'axis'), unitless
        """
    def ik_closed_form(
        self, target: ArrayLike, pitch: float | None = None, q_near: ArrayLike | None = None
    ) -> ClosedFormIk:
        """The nut arm's closed-form IK: both branches, limits named.

        Args:
            target: (4, 4) tool pose, translation in m (task 'position': a (3,) point, m)
            pitch: the tool's pitch φ = q1 + q3 of the front branch, rad (None: free)
            q_near: the branch nearest this posture is chosen, rad (m for prismatic joints)
        """
    def ik_closed_form_batch(
        self, targets: ArrayLike, pitch: float | ArrayLike | None = None
    ) -> ClosedFormBatch:
        """ik_closed_form for many targets, on all cores.

        Args:
            targets: (N, 4, 4) tool poses, translation in m (task 'position': (N, 3) points, m)
            pitch: the tool's pitch φ = q1 + q3 of the front branch, rad (None: free)
        """

    # The core's decisions for the viewer's drag follower (issue 21)
    @property
    def has_closed_form(self) -> bool:
        """Whether ik_closed_form takes this chain (the nut arm's family)."""
    def posture_gap(self, a: ArrayLike, b: ArrayLike) -> float:
        """The largest joint-wise |a − b|, revolute joints modulo a turn.

        Args:
            a: (dof,) a posture, rad (m for prismatic joints)
            b: (dof,) another posture, rad (m for prismatic joints)
        """

    # Base placement (issue 22)
    def with_base(self, world_T_base: ArrayLike) -> Robot:
        """The same robot mounted at world_T_base (4×4): every answer in the world frame.

        Args:
            world_T_base: (4, 4) the base in the world, translation in m
        """
    @property
    def base(self) -> FloatArray:
        """world_T_base (4×4), identity unless with_base.

        Translation in m.
        """
    def advise(
        self,
        scene: Scene,
        nut: Nut | str,
        *,
        base_radius: float = 1.0,
        base_resolution: float = 0.05,
        base_yaws: int = 8,
        stiffness: bool | Mapping[str, float] | None = None,
    ) -> dict[str, list[dict[str, object]]]:
        """suggestions (verified, per failure: kind, fixes and the kind's numbers) and
        unsuggested (kind, fixes, reason, why: a failure a kind gave no change for).

        Args:
            base_radius: bases within this distance are tried, m
            base_resolution: the grid of bases tried, m
            stiffness: the stiffness check, as check_task takes it ({"play": m,
                "tilt": rad})
        """
    def approach_stop(self, scene: Scene, nut: Nut | str) -> FloatArray | None:
        """q where the chosen posture's approach stops when it fails, rad (m for prismatic
        joints), else None."""

def nut_arm(
    lengths: tuple[float, float, float] = (0.5, 1.1, 0.5),
    masses: tuple[float, float, float] = (0.05, 0.10, 0.05),
    radii: dict[str, float] | None = None,
    *,
    efforts: Sequence[float | None] | None = None,
    velocities: Sequence[float | None] | None = None,
    accelerations: Sequence[float | None] | None = None,
    limits: ArrayLike | None = None,
    travel: float | None = None,
    wrist: bool | dict[str, float | tuple[float, float]] | None = None,
) -> Robot:
    """The seed's 4-DOF RRPR nut-tightening arm: base yaw, shoulder pitch, boom extension,
    elbow pitch.

    Args:
        lengths: (L0, L1, L3), m
        masses: point masses at the shoulder, the elbow and the tool point, kg
        radii: collision radii overriding the default ones, m
        efforts: effort limits per joint, N·m (N for prismatic joints); None: unlimited
        velocities: velocity limits per joint, rad/s (m/s); None: unlimited
        accelerations: acceleration limits per joint, rad/s² (m/s²); None: unlimited
        limits: (dof, 2) [lower, upper] per joint, rad (m for prismatic joints)
        travel: the slider's travel, m: limits [0, travel]
        wrist: a fifth joint (wrist_yaw) after the elbow that turns the socket out of the
            arm's plane: True (0.15 m, ±90°) or {"length": m, "limits": (lo, hi) rad}
    """

def se3_exp(xi: ArrayLike) -> FloatArray:
    """The exponential of a twist.

    Args:
        xi: a twist (ω, v): ω in rad, v in m (a unit-time displacement)

    Returns:
        (4, 4) the transform exp([ξ]), translation in m.
    """

def se3_log(t: ArrayLike) -> FloatArray:
    """The logarithm of a transform.

    Args:
        t: (4, 4) a homogeneous transform, translation in m

    Returns:
        (6,) the twist (ω, v): ω rad, v m.
    """

def so3_exp(omega: ArrayLike) -> FloatArray:
    """The exponential of a rotation vector.

    Args:
        omega: (3,) a rotation vector, rad

    Returns:
        (3, 3) the rotation exp([ω]), unitless.
    """

def so3_log(r: ArrayLike) -> FloatArray:
    """The logarithm of a rotation.

    Args:
        r: (3, 3) a rotation matrix, unitless

    Returns:
        (3,) the rotation vector, rad.
    """

def adjoint(t: ArrayLike) -> FloatArray:
    """The adjoint of a transform.

    Args:
        t: (4, 4) a homogeneous transform, translation in m

    Returns:
        (6, 6) Ad_T for twists (ω, v): unitless blocks and one in m.
    """

def rpy_to_rotation(rpy: ArrayLike) -> FloatArray:
    """The rotation of roll, pitch, yaw (URDF's fixed-axis x-y-z).

    Args:
        rpy: (3,) roll, pitch, yaw, rad

    Returns:
        (3, 3) the rotation, unitless.
    """

def rotation_to_rpy(r: ArrayLike) -> FloatArray:
    """Roll, pitch, yaw (URDF's fixed-axis x-y-z) of a rotation.

    Args:
        r: (3, 3) a rotation matrix, unitless

    Returns:
        (3,) roll, pitch, yaw, rad.
    """

def quaternion_to_rotation(q: ArrayLike) -> FloatArray:
    """The rotation of a unit quaternion.

    Args:
        q: (4,) a unit quaternion (w, x, y, z), unitless

    Returns:
        (3, 3) the rotation, unitless.
    """

def rotation_to_quaternion(r: ArrayLike) -> FloatArray:
    """The unit quaternion of a rotation.

    Args:
        r: (3, 3) a rotation matrix, unitless

    Returns:
        (4,) the unit quaternion (w, x, y, z), unitless.
    """

def read_file(path: str | os.PathLike[str], limit: int = 67108864) -> bytes:
    """The bytes of a file; its failures are OSError subclasses with errno and filename
    (EFBIG over `limit`).

    Args:
        limit: the largest file read, in bytes (a count, unitless)
    """

def surface(shape: Mapping[str, object]) -> dict[str, object] | None:
    """A shape's surface as a mesh shape dict ("type": "mesh", "vertices" (n, 3) m in the
    shape's frame, "triangles" (m, 3) uint32 wound outwards), tessellated by the
    collision library from the solid it tests (a convex shape's hull is its hull); None
    for a plane.

    Args:
        shape: a shape dict as ``Scene.obstacles`` and ``Robot.collision_shapes`` give
    """

def option_defaults() -> dict[str, dict[str, object]]:
    """The core's option defaults by method ("Robot.method" written "method",
    "Scene.add_nut", "_core.nut_arm") and keyword."""

def file_keys(name: Literal["model", "scene"]) -> list[FileKey]:
    """Every key of a model or scene file, as documented, in the manual's order."""

def reader_keys(name: Literal["model", "scene"]) -> dict[str, list[str]]:
    """The keys the core's model-file or scene reader accepts, by table."""

class FileKey:
    """One documented key of a model or scene file (the core's ``FileKey``)."""

    @property
    def table(self) -> str:
        """ "the file" for top-level keys, "[units]", "[[nut]]", ..."""
    @property
    def key(self) -> str: ...
    @property
    def kind(self) -> str:
        """The TOML type: "string", "number", "[x, y, z]", "table", ..."""
    @property
    def units(self) -> str: ...
    @property
    def default(self) -> str:
        """The default as the manual shows it ("required" where it has none)."""
    @property
    def meaning(self) -> str: ...

class Inertia:
    """A mass, its centre and rotational inertia in a link's frame (the core's ``Inertia``)."""

    @property
    def mass(self) -> float:
        """kg."""
    @property
    def com(self) -> list[float]:
        """(3,) the centre of mass, m."""
    @property
    def rotational(self) -> list[list[float]]:
        """3×3 rotational inertia about the centre of mass, kg·m²."""

class Body:
    """A rigid body fixed to a link (0: the base; the core's ``Body``)."""

    @property
    def link(self) -> int: ...
    @property
    def inertia(self) -> Inertia: ...

class PointMass:
    """A point mass on a link (0: the base; the core's ``PointMass``)."""

    @property
    def link(self) -> int: ...
    @property
    def mass(self) -> float:
        """kg."""
    @property
    def com(self) -> list[float]:
        """(3,) its position in the link's frame, m."""

class LinkFrame:
    """A named frame fixed to a link (0: the base; the core's ``LinkFrame``)."""

    @property
    def name(self) -> str: ...
    @property
    def link(self) -> int: ...
    @property
    def offset(self) -> list[list[float]]:
        """4×4 pose in the link's frame, translation in m."""

class BeamEnd:
    """One end of a beam: a point fixed in a link's frame (0: the base)."""

    @property
    def link(self) -> int: ...
    @property
    def point(self) -> list[float]:
        """(3,) m, in the link's frame."""

class Beam:
    """A link's beam for the deflection model, from ``root`` (held) to ``tip``."""

    @property
    def name(self) -> str: ...
    @property
    def root(self) -> BeamEnd: ...
    @property
    def tip(self) -> BeamEnd: ...

class DisabledPair:
    """Two links whose self-collision is not tested (MoveIt's ``<disable_collisions>``)."""

    @property
    def link1(self) -> str: ...
    @property
    def link2(self) -> str: ...
    @property
    def reason(self) -> Literal["adjacent", "never", "always", "by hand"]:
        """ "adjacent" (a joint joins them), "never" or "always" (by sampling), "by hand"."""

class Nut:
    """A nut kept for the task: SI units, angles in radians."""

    @property
    def name(self) -> str: ...
    @property
    def position(self) -> list[float]:
        """(3,) the nut's position, m."""
    @property
    def axis(self) -> list[float]:
        """(3,) the bolt's axis, a unitless unit vector."""
    @property
    def torque(self) -> float:
        """The tightening torque, N·m (negative loosens)."""
    @property
    def push(self) -> float:
        """The push along the bolt, N."""
    @property
    def tolerance(self) -> float:
        """The misalignment the socket accepts, rad."""
    @property
    def standoff(self) -> float:
        """The approach starts this far back along the bolt, m."""
    @property
    def seat(self) -> float:
        """How far the socket seats over the nut, m."""
    @property
    def breakaway(self) -> float:
        """The factor on torque to break the nut loose, unitless ratio (≥ 1)."""
    @property
    def wrench(self) -> list[float]:
        """(6,) what the socket applies, world frame at the tool point: the moment
        −torque·breakaway·axis (N·m) then the force −push·axis (N)."""

Vec3 = Sequence[float]

class Scene:
    """Obstacles and nuts in the robot's base frame (metres)."""

    def __init__(self) -> None: ...
    def add_box(self, name: str, size: Vec3, pose: ArrayLike | None = None) -> None:
        """A box of full side lengths ``size`` (m).

        Args:
            pose: (4, 4) the shape's pose, translation in m (None: identity)
        """
    def add_sphere(self, name: str, radius: float, position: Vec3 = (0.0, 0.0, 0.0)) -> None:
        """A sphere at ``position`` (m).

        Args:
            radius: the radius, m
        """
    def add_cylinder(
        self, name: str, radius: float, length: float, pose: ArrayLike | None = None
    ) -> None:
        """A cylinder along its z axis, centred on its pose.

        Args:
            radius: the radius, m
            length: the cylinder's length along its z axis, m
            pose: (4, 4) the shape's pose, translation in m (None: identity)
        """
    def add_capsule(self, name: str, a: Vec3, b: Vec3, radius: float) -> None:
        """A capsule from ``a`` to ``b`` (m).

        Args:
            radius: the radius, m
        """
    def add_plane(self, name: str, point: Vec3, normal: Vec3) -> None: ...
    def add_mesh(
        self,
        name: str,
        path: str | os.PathLike[str],
        pose: ArrayLike | None = None,
        scale: float = 1.0,
    ) -> None:
        """A triangle mesh from a file (STL or OBJ).

        Args:
            pose: (4, 4) the shape's pose, translation in m (None: identity)
            scale: a unitless factor on the mesh's coordinates (1: metres)
        """
    def add_nut(
        self,
        name: str,
        position: Vec3,
        axis: Vec3,
        torque: float = 0.0,
        push: float = 0.0,
        tolerance: float = 0.0,
        standoff: float = 0.05,
        seat: float = 0.0,
        *,
        breakaway: float = 1.0,
    ) -> None:
        """A nut to tighten: its position (m) and bolt axis, torque and push.

        Args:
            torque: the tightening torque, N·m (negative loosens)
            push: the push along the bolt, N
            tolerance: the misalignment the socket accepts, rad
            standoff: the approach starts this far back along the bolt, m
            seat: how far the socket seats over the nut, m
            breakaway: the factor on torque to break the nut loose, unitless ratio (≥ 1)
        """
    @staticmethod
    def load(path: str | os.PathLike[str]) -> Scene: ...
    @staticmethod
    def from_toml(text: str) -> Scene: ...
    @property
    def obstacles(self) -> list[dict[str, object]]: ...
    @property
    def jobs(self) -> list[dict[str, object]]:
        """The file's [[job]] tables: name, nuts, pattern, passes (fractions), check_pass."""
    @property
    def nuts(self) -> list[Nut]: ...
    def nut(self, name: str) -> Nut: ...
    def __len__(self) -> int: ...
    @property
    def base(self) -> FloatArray | None:
        """world_T_base from the file's [base], or None."""

class TaskCandidate:
    """One posture considered for a nut, with every check's outcome."""

    @property
    def label(self) -> str: ...
    @property
    def q(self) -> FloatArray:
        """The candidate's posture, rad (m for prismatic joints)."""
    @property
    def feasible(self) -> bool: ...
    @property
    def failures(self) -> list[str]: ...
    @property
    def reasons(self) -> list[str]: ...
    @property
    def misalignment(self) -> float:
        """The angle between the tool axis and the bolt, rad."""
    @property
    def clearance(self) -> float:
        """The least distance to the scene along the approach, m."""
    @property
    def efforts(self) -> FloatArray:
        """(dof,) holding efforts, N·m (N for prismatic joints)."""
    @property
    def margins(self) -> FloatArray:
        """(dof,) effort limit minus |effort|, N·m (N)."""
    @property
    def margin_ratio(self) -> float:
        """The smallest (limit − |effort|) / limit over the joints with a limit, unitless
        (1 when none has one)."""
    @property
    def unheld_wrench(self) -> FloatArray:
        """(6,) the wrench no joint holds, N·m and N."""
    @property
    def deflection(self) -> FloatArray | None:
        """(6,) the tool's small displacement under the nut's wrench (rad, m), when the
        stiffness check ran."""
    @property
    def approach_checks(self) -> int: ...
    @property
    def worst_joint(self) -> int | None: ...

class CapabilityMap:
    """Which bolt directions the socket can take at each (r, z) cell (yaw 0)."""

    @property
    def r(self) -> FloatArray:
        """(R,) cell centres' distance from the base axis, m."""
    @property
    def z(self) -> FloatArray:
        """(Z,) cell centres' heights, m."""
    @property
    def index(self) -> FloatArray: ...
    @property
    def directions(self) -> FloatArray: ...
    @property
    def capable(self) -> npt.NDArray[np.bool_]: ...
    @property
    def resolution(self) -> float:
        """The cell size, m."""
    @property
    def tolerance(self) -> float:
        """The misalignment the socket accepts, rad."""
    def lookup(self, position: ArrayLike, axis: ArrayLike) -> bool | npt.NDArray[np.bool_]:
        """By the map: the cell of each position and the sampled direction nearest axis.

        Args:
            position: (..., 3) nut positions, m
            axis: (..., 3) bolt axes, unitless unit vectors
        """

class TaskResult:
    """The best candidate's answer for one nut, and every candidate in rank order."""

    @property
    def nut(self) -> str: ...
    @property
    def feasible(self) -> bool: ...
    @property
    def failures(self) -> list[str]: ...
    @property
    def reasons(self) -> list[str]: ...
    @property
    def candidates(self) -> list[TaskCandidate]: ...
    @property
    def q(self) -> FloatArray | None:
        """The chosen posture, rad (m for prismatic joints); None when infeasible."""
    @property
    def misalignment(self) -> float | None:
        """The angle between the tool axis and the bolt, rad."""
    @property
    def clearance(self) -> float | None:
        """The least distance to the scene along the approach, m."""
    @property
    def efforts(self) -> FloatArray | None:
        """(dof,) holding efforts, N·m (N for prismatic joints)."""
    @property
    def margins(self) -> FloatArray | None:
        """(dof,) effort limit minus |effort|, N·m (N)."""
    @property
    def unheld_wrench(self) -> FloatArray | None:
        """(6,) the wrench no joint holds, N·m and N."""
    @property
    def deflection(self) -> FloatArray | None:
        """(6,) the tool's small displacement under the nut's wrench (rad, m), when the
        stiffness check ran."""
    @property
    def margin_ratio(self) -> float | None:
        """The smallest (limit − |effort|) / limit over the joints with a limit, unitless
        (1 when none has one)."""
    @property
    def worst_joint(self) -> int | None: ...

class Placement:
    """Base poses over a floor region and yaws, scored by the task check (nutarm.place)."""

    @property
    def best(self) -> FloatArray:
        """world_T_base (4×4) of the best pose, translation in m."""
    @property
    def feasible(self) -> list[bool]: ...
    @property
    def coverage(self) -> float:
        """The fraction of the nuts feasible at the best pose, unitless."""
    @property
    def nuts(self) -> list[str]: ...
    @property
    def worst_margin_ratio(self) -> float:
        """At the best pose, the worst |effort| / limit, a unitless ratio."""
    @property
    def clearance(self) -> float:
        """At the best pose, the least clearance, m."""
    @property
    def best_index(self) -> tuple[int, int, int]: ...
    @property
    def x(self) -> FloatArray:
        """(X,) base x positions tried, m."""
    @property
    def y(self) -> FloatArray:
        """(Y,) base y positions tried, m."""
    @property
    def yaws(self) -> FloatArray: ...
    @property
    def count_map(self) -> FloatArray:
        """(yaws, Y, X) feasible nuts per base pose, a unitless count."""
    @property
    def feasible_map(self) -> FloatArray:
        """(yaws, Y, X, nuts) 1.0 where the nut is feasible at the pose, else 0.0; unitless."""
    @property
    def task_checks(self) -> int: ...
    @property
    def candidates(self) -> int: ...
    @property
    def brute_force(self) -> int: ...
    @property
    def yaw_symmetric(self) -> bool: ...

# The core's option structs and planners' answers (issue 21). Each options class's
# constructor takes the keywords of the methods that take it; a keyword not given is
# the core's default (tests/test_stubs.py checks these defaults against the core).
class CollisionOptions:
    """Which collision pairs are tested (the core's ``CollisionOptions``)."""

    def __init__(self, *, self_collision: bool = True, check_base: bool = False) -> None: ...
    @property
    def self_collision(self) -> bool:
        """Test the robot's links against each other (the enabled pairs)."""
    @property
    def check_base(self) -> bool:
        """Test the shapes on the base link against the scene too."""

class PlanOptions:
    """How to plan (the core's ``PlanOptions``); ``options=`` of ``Robot.plan``,
    ``plan_task`` and ``plan_job``, whose planner keywords then replace its fields."""

    def __init__(
        self,
        *,
        seed: int = 0,
        resolution: float = 0.002,
        step: float = 1.5,
        max_iterations: int = 20000,
        max_time: float = 10.0,
        shortcut_rounds: int = 100,
        self_collision: bool = True,
        check_base: bool = False,
        single_joint_samples: bool = True,
        dynamic_domain: float | None = None,
        keep_blocked_part: bool = True,
    ) -> None:
        """Args:
        resolution: edges keep this far from contact, m
        shortcut_rounds: a count, unitless
        step: the longest tree edge, m of the chain's motion bound
        max_time: the search gives up after this, s
        dynamic_domain: the dynamic-domain sampling radius, m of the motion bound
            (None: off)
        """
    def replace(
        self,
        *,
        seed: int = ...,
        resolution: float = ...,
        step: float = ...,
        max_iterations: int = ...,
        max_time: float = ...,
        shortcut_rounds: int = ...,
        self_collision: bool = ...,
        check_base: bool = ...,
        single_joint_samples: bool = ...,
        dynamic_domain: float | None = ...,
        keep_blocked_part: bool = ...,
    ) -> PlanOptions:
        """These options with the keywords given replaced (units as in the constructor).

        Args:
            resolution: m
            step: m of the chain's motion bound
            max_time: s
            shortcut_rounds: a count, unitless
            dynamic_domain: m of the motion bound (None: off)
        """
    @staticmethod
    def vamp_like() -> PlanOptions:
        """VAMP's RRT-Connect settings in nutarm's units (step 1 m, dynamic domain 2 m)."""
    @property
    def seed(self) -> int: ...
    @property
    def resolution(self) -> float:
        """m."""
    @property
    def step(self) -> float:
        """m of the chain's motion bound."""
    @property
    def max_iterations(self) -> int: ...
    @property
    def max_time(self) -> float:
        """s."""
    @property
    def shortcut_rounds(self) -> int:
        """A count, unitless."""
    @property
    def collision(self) -> CollisionOptions: ...
    @property
    def self_collision(self) -> bool: ...
    @property
    def check_base(self) -> bool: ...
    @property
    def single_joint_samples(self) -> bool: ...
    @property
    def dynamic_domain(self) -> float | None:
        """m of the motion bound; None: off."""
    @property
    def keep_blocked_part(self) -> bool: ...

class TaskOptions:
    """Settings of the task check (the core's ``TaskOptions``); ``options=`` of
    ``Robot.check_task`` and ``check_tasks``, whose keywords then replace its fields."""

    def __init__(
        self,
        *,
        tool_axis: Sequence[float] | None = None,
        gravity: Sequence[float] | float | None = None,
        resolution: float = 1e-3,
        self_collision: bool = True,
        check_base: bool = False,
        seeds: int = 8,
        method: Literal["auto", "numeric"] = "auto",
        stiffness: bool | Mapping[str, float] | None = None,
    ) -> None:
        """Args:
        tool_axis: (3,) the socket's axis in the tool frame, unitless (None: the robot's)
        gravity: (3,) m/s², or a number of m/s² along −z (None: 9.81 m/s² down)
        resolution: the step of the approach's collision checks, m
        stiffness: True (play 1 mm, tilt 0.5°) or {"play": m, "tilt": rad}; None or
            False: off
        """
    def replace(
        self,
        *,
        tool_axis: Sequence[float] | None = ...,
        gravity: Sequence[float] | float | None = ...,
        resolution: float = ...,
        self_collision: bool = ...,
        check_base: bool = ...,
        seeds: int = ...,
        method: Literal["auto", "numeric"] = ...,
        stiffness: bool | Mapping[str, float] | None = ...,
    ) -> TaskOptions:
        """These options with the keywords given replaced (None: kept).

        Args:
            tool_axis: (3,) unitless, tool frame
            gravity: (3,) m/s², or a number of m/s² along −z
            resolution: m
            stiffness: True or {"play": m, "tilt": rad}
        """
    @property
    def tool_axis(self) -> tuple[float, float, float] | None:
        """Unitless, tool frame; None: the robot's."""
    @property
    def gravity(self) -> tuple[float, float, float]:
        """m/s², world frame."""
    @property
    def resolution(self) -> float:
        """m."""
    @property
    def collision(self) -> CollisionOptions: ...
    @property
    def self_collision(self) -> bool: ...
    @property
    def check_base(self) -> bool: ...
    @property
    def seeds(self) -> int: ...
    @property
    def seed(self) -> int:
        """The numeric IK's random seed."""
    @property
    def method(self) -> Literal["auto", "numeric"]: ...
    @property
    def stiffness(self) -> dict[str, float] | None:
        """{"play": m, "tilt": rad}, or None (not checked)."""

class IkOptions:
    """Settings of the numeric IK (the core's ``IkOptions``); ``options=`` of
    ``Robot.ik`` and ``ik_batch``, whose keywords then replace its fields."""

    def __init__(
        self,
        *,
        position_tolerance: float = 1e-9,
        orientation_tolerance: float = 1e-9,
        max_iterations: int = 30,
        restarts: int = 60,
        seed: int = 0,
        tool_axis: Sequence[float] | None = None,
        all_solutions: bool = False,
    ) -> None:
        """Args:
        position_tolerance: converged when the position error is below this, m
        orientation_tolerance: converged when the orientation (pose) or axis (task
            'axis') error is below this, rad
        tool_axis: (3,) the axis task's tool axis in the tool frame, unitless (None:
            the robot's)
        """
    def replace(
        self,
        *,
        position_tolerance: float = ...,
        orientation_tolerance: float = ...,
        max_iterations: int = ...,
        restarts: int = ...,
        seed: int = ...,
        tool_axis: Sequence[float] | None = ...,
        all_solutions: bool = ...,
    ) -> IkOptions:
        """These options with the keywords given replaced (None: kept).

        Args:
            position_tolerance: m
            orientation_tolerance: rad
            tool_axis: (3,) unitless, tool frame
        """
    @property
    def position_tolerance(self) -> float:
        """m."""
    @property
    def orientation_tolerance(self) -> float:
        """rad."""
    @property
    def max_iterations(self) -> int: ...
    @property
    def restarts(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def tool_axis(self) -> tuple[float, float, float] | None:
        """Unitless, tool frame; None: the robot's."""
    @property
    def all_solutions(self) -> bool: ...

class GradientOptions:
    """Settings of the seed's gradient descent (the core's ``GradientOptions``);
    ``options=`` of ``Robot.ik_gradient``, whose keywords then replace its fields."""

    def __init__(
        self,
        *,
        rate: float = 0.001,
        threshold: float = 0.0001,
        gradient_stop: Literal["step", "error"] = "step",
        max_iterations: int = 1000000,
        record_q_history: bool = False,
        position_tolerance: float = 1e-9,
    ) -> None:
        """Args:
        rate: the learning rate α, unitless (the seed's rule mixes rad and m)
        threshold: the stopping rule's bound, rad (m for the slider; gradient_stop
            'error': m)
        position_tolerance: converged when the position error is below this, m
        """
    def replace(
        self,
        *,
        rate: float = ...,
        threshold: float = ...,
        gradient_stop: Literal["step", "error"] = ...,
        max_iterations: int = ...,
        record_q_history: bool = ...,
        position_tolerance: float = ...,
    ) -> GradientOptions:
        """These options with the keywords given replaced.

        Args:
            rate: unitless
            threshold: rad (m for the slider; gradient_stop 'error': m)
            position_tolerance: m
        """
    @property
    def rate(self) -> float:
        """The learning rate α, unitless (the seed's rule mixes rad and m)."""
    @property
    def threshold(self) -> float:
        """rad (m for the slider; gradient_stop 'error': m)."""
    @property
    def gradient_stop(self) -> Literal["step", "error"]: ...
    @property
    def max_iterations(self) -> int: ...
    @property
    def record_q_history(self) -> bool: ...
    @property
    def position_tolerance(self) -> float:
        """m."""

class PathSegment:
    """Waypoints ``start..=stop`` of a planned path: "free", "approach", "dwell" or
    "retract"; ``step`` the job's tightening (None: a task's, or the way to park)."""

    @property
    def name(self) -> str: ...
    @property
    def start(self) -> int:
        """The first waypoint's index, unitless."""
    @property
    def stop(self) -> int:
        """The last waypoint's index, unitless."""
    @property
    def step(self) -> int | None:
        """The job's tightening index, unitless; None for a task's or the way to park."""

class Planned:
    """The core planner's free path (``Robot._plan_path``); ``Robot.plan`` times it."""

    @property
    def path(self) -> FloatArray:
        """(K, dof) waypoints, rad (m for prismatic joints)."""
    @property
    def iterations(self) -> int: ...
    @property
    def nodes(self) -> int: ...
    @property
    def bound(self) -> FloatArray:
        """The motion bound's weights, m per rad (m per m)."""
    @property
    def search_seconds(self) -> float:
        """s."""
    @property
    def shortcut_seconds(self) -> float:
        """s."""
    @property
    def options(self) -> PlanOptions: ...

class PlannedTask:
    """A nut task's motion from the core (``Robot._plan_task``)."""

    @property
    def path(self) -> FloatArray:
        """(K, dof) waypoints, rad (m for prismatic joints)."""
    @property
    def segments(self) -> list[PathSegment]: ...
    @property
    def iterations(self) -> int: ...
    @property
    def nodes(self) -> int: ...
    @property
    def bound(self) -> FloatArray:
        """The motion bound's weights, m per rad (m per m)."""
    @property
    def wrench(self) -> FloatArray:
        """(6,) the socket's (m, f) in the dwell, N·m and N, world frame."""
    @property
    def task(self) -> TaskResult: ...
    @property
    def options(self) -> PlanOptions: ...

class PlannedJob:
    """A job's chained motion from the core (``Robot._plan_job``)."""

    @property
    def path(self) -> FloatArray:
        """(K, dof) waypoints, rad (m for prismatic joints)."""
    @property
    def segments(self) -> list[PathSegment]: ...
    @property
    def wrenches(self) -> FloatArray:
        """(steps, 6) each dwell's (m, f), N·m and N, world frame."""
    @property
    def tasks(self) -> list[TaskResult]: ...
    @property
    def iterations(self) -> int: ...
    @property
    def nodes(self) -> int: ...
    @property
    def bound(self) -> FloatArray:
        """The motion bound's weights, m per rad (m per m)."""
    @property
    def options(self) -> PlanOptions: ...

class BoltCircle:
    """The circle fitted to a joint's nuts (the core's ``job::BoltCircle``)."""

    @property
    def center(self) -> FloatArray:
        """(3,) m."""
    @property
    def normal(self) -> FloatArray:
        """(3,) unitless unit vector, the nuts' mean axis."""
    @property
    def radius(self) -> float:
        """m."""
    @property
    def rms(self) -> float:
        """The RMS distance of the projected nuts from the circle, m."""
    @property
    def angles(self) -> FloatArray:
        """Each nut's angle round the circle, rad, counter-clockwise from the first."""
    def numbering(self) -> list[int]:
        """The nuts' indices round the circle, bolt 1 (the first nut) first."""

class StarOrder:
    """A pass in PCC-1's legacy cross pattern (``_star_order``)."""

    @property
    def order(self) -> list[int]:
        """The nuts' indices (unitless) in the order tightened."""
    @property
    def circle(self) -> BoltCircle: ...

class SeatProbe:
    """check_task's collision at one posture for one robot, scene and nut, kept between calls."""
    def __call__(self, q: Sequence[float]) -> dict[str, object] | None:
        """part, link, other, depth, reason of the collision at q, or None.

        Args:
            q: one posture, rad (m for prismatic joints)
        """

class Tightening:
    """One tightening of a job (``Robot._plan_job``'s steps)."""

    def __init__(self, nut: int, pass_index: int, fraction: float) -> None:
        """Args:
        nut: an index into the job's nuts, unitless
        pass_index: the pass, from 0, unitless
        fraction: the share of the nut's torque and push, unitless ratio
        """
    @property
    def nut(self) -> int:
        """An index into the job's nuts, unitless."""
    @property
    def pass_index(self) -> int: ...
    @property
    def fraction(self) -> float:
        """The share of the nut's torque and push, unitless ratio."""

class FastestOrder:
    """The order of least time through a pass (``_fastest_order``, an exact search)."""

    @property
    def order(self) -> list[int]:
        """The seats' indices (unitless) in the order visited."""
    @property
    def seconds(self) -> float:
        """The pass's time in that order, s."""

class TaskVerdicts:
    """``Robot.task_verdicts``: the scene's nuts in order, without the reasons."""

    @property
    def feasible(self) -> npt.NDArray[np.bool_]:
        """(N,) whether each nut is feasible."""
    @property
    def efforts(self) -> FloatArray:
        """(N, dof) the chosen posture's efforts, N·m (N for a slide); NaN rows where infeasible."""
