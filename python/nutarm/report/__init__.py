"""An arm's analysis — model, kinematics, IK, statics, workspace — as ``nutarm report``;
for the built-in nut arm, the seed's printed numbers checked after it.

Modules: `sections` (one per section, the arm's own numbers), `seed` (the seed's printed
numbers, transcribed), `seed_errors` (its mistakes as code), `forensics` (seed vs nutarm,
each difference reproduced or marked unexplained), `document` (Markdown and HTML) and
`terminal` (the short summary); its figures are `nutarm.drawing.report_figures`.
Import `nutarm.report.build.build_report` to run it all.
"""
