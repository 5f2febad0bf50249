"""The benchmark harness: the evaluation protocol, one run and the driver of ``python -m benchmarks.compare``, and
what every benchmark script shares (records, checkpoints, provenance, peers, summaries)."""
