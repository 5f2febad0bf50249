"""One results folder's SUMMARY.md (benchmarks/harness/summary.py).

Usage (from the repository root)::

    python -m benchmarks.summary benchmarks/results/suite
"""

from benchmarks.harness.summary import main

if __name__ == "__main__":
    main()
