"""The report's sections, one module each; every number in them is computed, none typed
(the seed's own printed numbers, shown for the nut arm only, come from `seed.py`)."""

from nutarm.report.sections.common import Context, configurations, q_text, vec
from nutarm.report.sections.ik import ik_section
from nutarm.report.sections.kinematics import fk_section, velocity_section
from nutarm.report.sections.model import model_section
from nutarm.report.sections.seed_table import forensics_section
from nutarm.report.sections.statics import statics_section
from nutarm.report.sections.workspace import workspace_section

__all__ = [
    "Context",
    "configurations",
    "fk_section",
    "forensics_section",
    "ik_section",
    "model_section",
    "q_text",
    "statics_section",
    "vec",
    "velocity_section",
    "workspace_section",
]
