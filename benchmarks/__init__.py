"""The benchmarks of sb3_gradfree (not part of the installed package; run from the repository root).

- ``python -m benchmarks.compare``: trains and evaluates the runs of a config (benchmarks/configs) under one protocol;
- ``python -m benchmarks.report``: REPORT.md, its figures, README's results table and docs/benchmarks.md's
  headline and suite blocks from the records;
- ``python -m benchmarks.summary FOLDER``: one results folder's SUMMARY.md;
- ``python -m benchmarks.tune``: the preset search (Optuna);
- ``benchmarks.harness``: the protocol, runs, records, checkpoints and provenance the commands share;
- ``benchmarks.report``: statistics, figures and Markdown of the report;
- ``benchmarks.studies``: one-off measurements, each a script that reads top to bottom.
"""
