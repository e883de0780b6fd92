"""nutarm: kinematics, statics and dynamics of small serial robot arms, with collision
checking, the nut-tightening task check and motion planning (the RRPR nut arm built in).

Conventions (Lynch & Park, *Modern Robotics*): twist = (ω, v), wrench = (m, f); SI units,
radians for angles, metres for prismatic joints. Jacobian frames are always named:
``"space"``, ``"body"`` or ``"world"`` (tool origin velocity in base axes).
"""

from nutarm._core import (
    CapabilityMap,
    ClosedFormBatch,
    ClosedFormIk,
    ConventionError,
    IkBatchResult,
    IkBranch,
    IkResult,
    JointLimitError,
    JointLimitWarning,
    ModelError,
    NonFiniteError,
    Nut,
    NutarmError,
    ParseError,
    PlanningError,
    Robot,
    Scene,
    ShapeError,
    TaskCandidate,
    TaskResult,
    nut_arm,
)

__all__ = [
    "CapabilityMap",
    "ClosedFormBatch",
    "ClosedFormIk",
    "ConventionError",
    "IkBatchResult",
    "IkBranch",
    "IkResult",
    "JointLimitError",
    "JointLimitWarning",
    "ModelError",
    "NonFiniteError",
    "Nut",
    "NutarmError",
    "ParseError",
    "PlanningError",
    "Robot",
    "Scene",
    "ShapeError",
    "Viewer",
    "TaskCandidate",
    "TaskResult",
    "nut_arm",
    "view",
]

from nutarm import lie, models, motion  # noqa: E402, F401  (submodules; they need the names above)

Robot.plan = motion.plan  # type: ignore[attr-defined]
Robot.plan_task = motion.plan_task  # type: ignore[attr-defined]
from nutarm import sim  # noqa: E402  (MJCF out, MuJoCo runs; mujoco loads on use)

Robot.to_mjcf = sim.to_mjcf  # type: ignore[attr-defined]
from nutarm import job  # noqa: E402  (jobs: every nut of a joint, in passes)

Robot.plan_job = job.plan_job  # type: ignore[attr-defined]
# Base placement (issue 22): nutarm.place and its result class.
from nutarm._core import Placement  # noqa: E402
from nutarm.placement import place  # noqa: E402
from nutarm.viewer import Viewer, view  # noqa: E402, F401  (the browser viewer; viser loads on use)

__all__ += ["Placement", "place"]
# The shipped examples (scenes, design sweeps, drive catalogues, models) as a folder of
# the installed package; `nutarm examples DIR` copies them out.
examples = __import__("pathlib").Path(__file__).parent / "_examples"
