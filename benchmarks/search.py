"""Preset search: rank candidate settings by how reliably and how fast they solve, from compare.py records.

The search itself is compare.py run on a search config (each candidate is a run, trained on the search seeds under
the benchmark protocol); this script ranks the candidates and writes a Markdown table. Stages::

    python benchmarks/compare.py --jobs 2 --config benchmarks/configs/search.yml --out benchmarks/results/search/stage1
    python benchmarks/search.py benchmarks/results/search/stage1            # -> stage1/SEARCH.md

Ranking: most seeds solved (final 100-episode mean >= 200), then the highest median final return, then the shortest
median training wall-clock to the first periodic evaluation >= 200. The search seeds (100+) are disjoint from the
benchmark's (0-9), so a preset is not measured on the seeds that chose it.
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import numpy as np
from records import read_record, record_files
from report import SOLVED, first_solve  # the report's definition of solving (benchmarks/report.py)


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folders", nargs="+", type=Path, help="results folders of compare.py search runs")
    args = parser.parse_args()
    for folder in args.folders:
        text = f"# Preset search: {folder.name}\n\nMade by `python benchmarks/search.py {folder}`.\n\n{table(rank(folder))}\n"
        (folder / "SEARCH.md").write_text(text)
        print(text)


if __name__ == "__main__":
    main()
