"""Every matplotlib drawing of the Python face, one module per subject; the numbers come
from the core, these modules only draw them.

- `scene_view`: a scene and an arm in three orthographic views (``nutarm scene``).
- `task_view`: the nut task's failing postures, the view along a bolt, the efforts, and
  the HTML page of ``nutarm task --html``.
- `motion_figures`: a plan's joints against their limits over time and its views.
- `job_figures`: a job's timeline and its order on the bolt circle.
- `report_figures`: the report's configurations, IK, ellipses, statics and maps.
- `capability`: a capability map's vertical section and top view.
"""
