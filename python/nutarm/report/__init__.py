"""The seed's analysis redone on an arm: ``nutarm report``.

Modules: `seed` (the seed's printed numbers, transcribed), `seed_errors` (its mistakes as
code), `forensics` (seed vs nutarm, each difference reproduced or marked unexplained),
`sections` (one module per section of the report), `figures`, `document` (Markdown and HTML) and
`terminal` (the short summary). Import `nutarm.report.build.build_report` to run it all.
"""
