"""One table of the records in a results folder (report.py's statistics per run name), as SUMMARY.md in that folder.

Usage::

    python benchmarks/summary.py benchmarks/results/envpool
"""

from __future__ import annotations

import argparse
from pathlib import Path

from report import load, summary_row


def number(value: float | None, digits: int = 1) -> str:
    return "-" if value is None else f"{value:,.{digits}f}"


def table(folder: Path) -> list[str]:
    lines = [
        "| run | seeds | solved | final (mean ± std over seeds) | held-out ≥ 200 | first ≥ 200: env steps | wall s | CPU s |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, records in sorted(load(folder).items()):
        row = summary_row(name, records)
        lines.append(
            f"| {name} | {row['seeds']} | {row['solved']} | {row['final_mean']:.1f} ± {row['final_std']:.1f} | "
            f"{row['success_rate']:.1%} | {number(row['solve_steps'], 0)} | {number(row['solve_wall_s'])} | "
            f"{number(row['solve_cpu_s'])} |"
        )
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folder", type=Path)
    args = parser.parse_args()
    lines = [
        f"# Summary of {args.folder}",
        "",
        f"Command: `python benchmarks/summary.py {args.folder}`. Medians over the seeds that reached an evaluation "
        "≥ 200; seconds of training only (evaluations excluded). CPU seconds count worker processes only once they "
        "have exited: read wall seconds for runs with worker backends.",
        "",
        *table(args.folder),
    ]
    (args.folder / "SUMMARY.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
