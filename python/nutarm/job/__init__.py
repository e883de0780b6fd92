"""Jobs: every nut of a joint, in a pattern (PCC-1's legacy cross, as given, or the
fastest) and in passes of rising torque, as one timed plan (``robot.plan_job``)."""

from nutarm.job.pattern import BoltCircle, fastest_order, legacy_cross, star_order
from nutarm.job.plan import PASSES, JobPlan, JobSegment, plan_job

__all__ = [
    "PASSES",
    "BoltCircle",
    "JobPlan",
    "JobSegment",
    "fastest_order",
    "legacy_cross",
    "plan_job",
    "star_order",
]
