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

# Submodules; they need the names above. (Robot.plan, plan_task, plan_job and to_mjcf
# are Robot's own methods, in the bindings' python_face.rs, which call the functions of
# motion, job and sim: nothing is patched onto the class here.) sim: MJCF out, MuJoCo
# runs (mujoco loads on use); job: every nut of a joint, in passes.
from nutarm import job, lie, models, motion, sim  # noqa: E402, F401

# Base placement (issue 22): nutarm.place and its result class.
from nutarm._core import Placement  # noqa: E402
from nutarm.placement import place  # noqa: E402
from nutarm.viewer import Viewer, view  # noqa: E402, F401  (the browser viewer; viser loads on use)

__all__ += ["Placement", "place"]

# A shape's surface as collision tessellates it (the viewer's meshes).
from nutarm._core import surface  # noqa: E402

__all__ += ["surface"]
# The shipped examples (scenes, design sweeps, drive catalogues, models) as a folder of
# the installed package; `nutarm examples DIR` copies them out.
examples = __import__("pathlib").Path(__file__).parent / "_examples"

# The core's option structs and planners' answers as classes (issue 21): options=
# takes them wherever the keywords are taken.
from nutarm._core import CollisionOptions, PlanOptions, TaskOptions  # noqa: E402

__all__ += ["CollisionOptions", "PlanOptions", "TaskOptions"]

# The IK's option classes (issue 21): options= of Robot.ik, ik_batch and ik_gradient.
from nutarm._core import GradientOptions, IkOptions  # noqa: E402

__all__ += ["GradientOptions", "IkOptions"]

# The viewer's drag path (issue 21): the seat verdict made once, called per posture.
from nutarm._core import SeatProbe  # noqa: E402

__all__ += ["SeatProbe"]
