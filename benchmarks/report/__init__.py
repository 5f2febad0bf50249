"""The benchmark report: statistics over seeds (rliable's IQM and bootstrap), figures, the Markdown of each
benchmark's section, README's results table and docs/benchmarks.md's headline and suite blocks
(``python -m benchmarks.report``)."""
