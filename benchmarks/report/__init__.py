"""The benchmark report: statistics over seeds (rliable's IQM and bootstrap), figures, the Markdown of each
benchmark's section, and README's headline block (``python -m benchmarks.report``)."""
