"""nutarm: kinematics and statics of small serial robot arms.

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
from nutarm.viewer import Viewer, view  # noqa: E402, F401  (the browser viewer; viser loads on use)

# The shipped examples (scenes, design sweeps, drive catalogues, models) as a folder of
# the installed package; `nutarm examples DIR` copies them out.
examples = __import__("pathlib").Path(__file__).parent / "_examples"
