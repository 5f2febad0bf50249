"""Where each record's code came from: a clean commit in this checkout's history, or not (a checkout with uncommitted
changes, no commit recorded, or a commit the history does not hold). Rows whose records are not all clean are marked
where they are quoted, and REPORT.md lists them."""

from __future__ import annotations

import functools
import subprocess
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CLEAN = "clean"
#: the mark of a row with records that are not all from a clean commit in the history, and its footnote
MARK = "†"
FOOTNOTE = (
    f"{MARK} Some of the row's records were not made from a clean commit in the history (uncommitted changes, no "
    "commit recorded, or a commit the history does not hold): REPORT.md's 'Provenance of the records' lists them."
)


@functools.cache
def in_history(commit: str) -> bool:
    done = subprocess.run(["git", "merge-base", "--is-ancestor", commit, "HEAD"], cwd=ROOT, capture_output=True)
    return done.returncode == 0


def record_state(record: dict) -> str:
    """``"clean"``, ``"uncommitted changes"``, ``"no commit"`` or ``"commit not in the history"``."""
    commit = record.get("git_commit")
    if not commit:
        return "no commit"
    if not in_history(commit):
        return "commit not in the history"
    return "uncommitted changes" if record.get("git_dirty") else CLEAN


def unclean_counts(records: list[dict]) -> Counter:
    return Counter(state for state in map(record_state, records) if state != CLEAN)


def mark(records: list[dict]) -> str:
    """:data:`MARK` after a row name whose records are not all clean, else nothing."""
    return f" {MARK}" if unclean_counts(records) else ""


def evidence_lines(record_sets: dict[str, dict[str, list[dict]]]) -> list[str]:
    """REPORT.md's list of the runs (per benchmark folder) with records not made from a clean commit in the history."""
    rows = []
    for folder, runs in record_sets.items():
        for name, records in runs.items():
            counts = unclean_counts(records)
            if counts:
                kinds = ", ".join(f"{count} {state}" for state, count in sorted(counts.items()))
                rows.append(f"| {folder} | {name} | {len(records)} | {kinds} |")
    lines = [
        "## Provenance of the records",
        "",
        "Every record stores the commit it was made from and whether the checkout had uncommitted changes. The runs "
        f"below have records that are not from a clean commit in this history; tables mark their rows with {MARK}. "
        "Their numbers are kept as measured (rerunning them would take another machine's seconds into the tables).",
        "",
    ]
    if not rows:
        return [*lines, "None: every record comes from a clean commit in the history.", ""]
    return [*lines, "| benchmark | run | seeds | records not from a clean commit |", "|---|---|---:|---|", *rows, ""]
