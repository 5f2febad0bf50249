"""One-off measurements, each a script that reads top to bottom (``python -m benchmarks.studies.NAME``): each writes
its results, with the command, versions and machine, under benchmarks/results."""
