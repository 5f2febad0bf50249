"""The ranking of an earlier grid search (``python -m benchmarks.tune --rank FOLDER``): the candidate settings of a
search config (benchmarks/configs/search*.yml, each candidate a run of ``python -m benchmarks.compare`` on the search
seeds) ranked by how reliably and how fast they solve, as a Markdown table (the folder's SEARCH.md).

Ranking: most seeds solved (final 100-episode mean >= 200), then the highest median final return, then the shortest
median training wall-clock to the first periodic evaluation >= 200. The search seeds (100+) are disjoint from the
benchmark's (0-9), so a preset is not measured on the seeds that chose it.
"""

from __future__ import annotations

import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from benchmarks.harness.records import read_record, record_files
from benchmarks.report.statistics import SOLVED, first_solve


def summarize(records: list[dict]) -> dict:
    finals = [r["final_mean"] for r in records]
    solves = [first_solve(r) for r in records]
    times = [point["train_wall_s"] for point in solves if point is not None]
    return {
        "seeds": len(records),
        "solved": sum(final >= SOLVED for final in finals),
        "median_final": float(np.median(finals)),
        "min_final": float(np.min(finals)),
        "finals": finals,
        "reached": len(times),
        "median_solve_s": float(np.median(times)) if times else None,
        "median_steps": float(np.median([r["env_steps"] for r in records])),
        "settings": records[0]["settings"],
    }


def rank(folder: Path) -> list[tuple[str, dict]]:
    groups: dict[str, list[dict]] = defaultdict(list)
    for path in record_files(folder):
        record = read_record(path)
        groups[record["name"]].append(record)
    rows = [(name, summarize(records)) for name, records in groups.items()]
    return sorted(
        rows,
        key=lambda row: (
            -row[1]["solved"] / row[1]["seeds"],
            -row[1]["median_final"],
            row[1]["median_solve_s"] if row[1]["median_solve_s"] is not None else 1e9,
        ),
    )


def table(rows: list[tuple[str, dict]]) -> str:
    lines = [
        "| rank | candidate | solved | median final | min final | finals | first eval >= 200: seeds, median s | "
        "median steps | settings |",
        "|---:|---|---:|---:|---:|---|---|---:|---|",
    ]
    for index, (name, row) in enumerate(rows, start=1):
        solve = f"{row['reached']}/{row['seeds']}, " + (f"{row['median_solve_s']:.0f} s" if row["median_solve_s"] else "-")
        finals = " ".join(f"{final:.0f}" for final in row["finals"])
        settings = {key: row["settings"][key] for key in ("preset", "budget_seconds", "hyperparams") if key in row["settings"]}
        lines.append(
            f"| {index} | {name} | {row['solved']}/{row['seeds']} | {row['median_final']:.1f} | "
            f"{row['min_final']:.1f} | {finals} | {solve} | {row['median_steps']:.0f} | `{json.dumps(settings)}` |"
        )
    return "\n".join(lines)


def search_markdown(folder: Path) -> str:
    """The SEARCH.md of a grid search's results folder."""
    return f"# Preset search: {folder.name}\n\nMade by `python -m benchmarks.tune --rank {folder}`.\n\n{table(rank(folder))}\n"
