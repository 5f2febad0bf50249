"""REPORT.md: its header, the sections of each benchmark, the history (compare.yml) and the equal-CPU-seconds table."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from benchmarks.report.evidence import evidence_lines
from benchmarks.report.figures import plot_curves, plot_finals
from benchmarks.report.machines import (
    machines_line,
)
from benchmarks.report.main_comparison import (
    main_comparison_lines,
)
from benchmarks.report.presets import (
    presets_lines,
)
from benchmarks.report.statistics import (
    SOLVED,
    WATTS_PER_CORE,
    planned_seeds,
    summary_row,
)
from benchmarks.report.studies import (
    studies_lines,
)
from benchmarks.report.suite import (
    suite_lines,
)
from benchmarks.report.tables import (
    incomplete_lines,
    table_lines,
)

#: the repository root
REPOSITORY = Path(__file__).resolve().parents[2]
#: the training CPU seconds at which the history's table reads every curve
EQUAL_CPU_SECONDS = (40, 150)


def around_cpu_seconds(record: dict, seconds: float) -> tuple[dict, dict | None] | None:
    """The last periodic evaluation at or before ``seconds`` of training CPU and the next one (None at the end of the
    curve); None if the run trained for less than ``seconds``."""
    if record["train_cpu_s"] < seconds and record["env_steps"] > 0:
        return None
    before = [point for point in record["curve"] if point["train_cpu_s"] <= seconds]
    after = [point for point in record["curve"] if point["train_cpu_s"] > seconds]
    return before[-1], (after[0] if after else None)


def equal_cpu_lines(runs: dict[str, list[dict]]) -> list[str]:
    header = " | ".join(f"at {t} CPU s: last evaluation (its steps, CPU s) → next one" for t in EQUAL_CPU_SECONDS)
    lines = [f"| run | {header} |", "|---|" + "---|" * len(EQUAL_CPU_SECONDS)]
    for name, records in runs.items():
        cells = []
        for seconds in EQUAL_CPU_SECONDS:
            brackets = [around_cpu_seconds(record, seconds) for record in records]
            if any(bracket is None for bracket in brackets):
                cells.append(f"trained only {min(record['train_cpu_s'] for record in records):.0f} s")
                continue
            before = [bracket[0] for bracket in brackets if bracket is not None]
            after = [bracket[1] for bracket in brackets if bracket is not None and bracket[1] is not None]
            cell = (
                f"{np.mean([p['mean'] for p in before]):.1f} ({np.median([p['steps'] for p in before]):,.0f}, "
                f"{np.median([p['train_cpu_s'] for p in before]):.0f} s)"
            )
            if len(after) == len(before):
                cell += (
                    f" → {np.mean([p['mean'] for p in after]):.1f} ({np.median([p['steps'] for p in after]):,.0f}, "
                    f"{np.median([p['train_cpu_s'] for p in after]):.0f} s)"
                )
            cells.append(cell)
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


@dataclass
class Benchmarks:
    """Every benchmark's records (run name -> one record per seed), with the seeds each config plans."""

    history: dict[str, list[dict]]  # compare.yml: the side-by-side comparison before the presets
    history_planned: dict[str, int] = field(default_factory=dict)
    main: dict[str, list[dict]] = field(default_factory=dict)
    main_planned: dict[str, int] = field(default_factory=dict)
    presets: dict[str, list[dict]] = field(default_factory=dict)
    presets_planned: dict[str, int] = field(default_factory=dict)
    suite: dict[str, list[dict]] = field(default_factory=dict)
    suite_config: dict = field(default_factory=dict)
    zoo: dict = field(default_factory=dict)  # the zoo's published ARS numbers (configs/zoo_ars.yml)
    studies: dict[str, list[dict]] = field(default_factory=dict)
    studies_planned: dict[str, int] = field(default_factory=dict)
    claims: list[dict] = field(default_factory=list)
    notes: str | None = None  # discussion, appended

    def record_sets(self) -> list[dict[str, list[dict]]]:
        return [runs for runs in (self.history, self.studies, self.presets, self.main, self.suite) if runs]


def write_report(benchmarks: Benchmarks, out: Path, command: str) -> Path:
    """REPORT.md and its figures in ``out``, and summary.json (the history's rows)."""
    out.mkdir(parents=True, exist_ok=True)
    lines = header_lines(benchmarks, command)
    if benchmarks.main:
        lines += main_comparison_lines(benchmarks.main, out, benchmarks.main_planned, benchmarks.history)
    if benchmarks.presets:
        lines += presets_lines(benchmarks.presets, out, benchmarks.presets_planned)
    if benchmarks.suite:
        suite_planned = planned_seeds(benchmarks.suite_config)
        lines += suite_lines(benchmarks.suite, benchmarks.suite_config, benchmarks.zoo, suite_planned, out)
    if benchmarks.main or benchmarks.presets:
        lines += [
            "## History: the side-by-side comparison before the presets (the seminar report's settings, DDPG at 60k "
            "and SAC at 50k env steps, ARS)",
            "",
        ]
    rows = [summary_row(name, records) for name, records in benchmarks.history.items()]
    lines += history_lines(benchmarks.history, rows, benchmarks.history_planned, out)
    if benchmarks.studies:
        lines += studies_lines(benchmarks.studies, benchmarks.claims, out, benchmarks.studies_planned)
    lines += evidence_lines(
        {"compare": benchmarks.history, "main": benchmarks.main, "presets": benchmarks.presets,
         "suite": benchmarks.suite, "studies": benchmarks.studies}
    )  # fmt: skip
    if benchmarks.notes:
        lines += [benchmarks.notes.strip(), ""]
    report = out / "REPORT.md"
    report.write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps(rows, indent=1) + "\n")
    return report


def header_lines(benchmarks: Benchmarks, command: str) -> list[str]:
    """The title, the command that made the report, the machines and the versions of the newest record."""
    record_sets = benchmarks.record_sets()
    records = (record for runs in record_sets for group in runs.values() for record in group)
    newest = max(records, key=lambda record: record.get("date", ""))
    return [
        "# Benchmark report: LunarLanderContinuous-v3 and the env suite",
        "",
        f"Produced by `{command}` from the records of `python -m benchmarks.compare` (one gzip'd JSON per run).  ",
        machines_line(*record_sets) + "  ",
        "Versions of the newest record: " + ", ".join(f"{k} {v}" for k, v in newest["versions"].items()) + "  ",
        f"Solved on LunarLanderContinuous-v3 = mean return >= {SOLVED:.0f} (the suite's thresholds: its section). "
        f"Energy assumes {WATTS_PER_CORE:.0f} W per busy core (not measured).",
        "",
    ]


def history_lines(runs: dict[str, list[dict]], rows: list[dict], planned: dict[str, int], out: Path) -> list[str]:
    """compare.yml's table, figures and finals per seed, and every run read at equal CPU seconds."""
    plot_curves(runs, "steps", "env steps", out / "curves_steps.png")
    plot_curves(runs, "train_wall_s", "training wall-clock seconds (evaluations excluded)", out / "curves_wall.png")
    plot_curves(runs, "train_cpu_s", "training CPU seconds (evaluations excluded)", out / "curves_cpu.png")
    plot_finals(runs, out / "final_returns.png")
    lines = [*incomplete_lines(runs, planned, "the config"), *table_lines(rows)]
    lines += [
        "",
        "![learning curves against env steps](curves_steps.png)",
        "![learning curves against wall-clock seconds](curves_wall.png)",
        "![learning curves against CPU seconds](curves_cpu.png)",
        "![final returns](final_returns.png)",
        "",
        "Per seed (final 100-episode mean):",
        "",
    ]
    for name, records in runs.items():
        listing = ", ".join(f"seed {r['seed']}: {r['final_mean']:.1f}" for r in sorted(records, key=lambda r: r["seed"]))
        lines.append(f"- {name}: {listing}")
    lines += [
        "",
        "## Equal CPU seconds",
        "",
        "Every run's learning curve read at the same training CPU seconds T (evaluations excluded): the mean over "
        "seeds of its last periodic evaluation (10 episodes) at or before T, with the env steps and CPU seconds "
        "of that evaluation (medians over seeds), then the same for the first evaluation after T. The protocol "
        "evaluates every 10k env steps (100k for the `*-150s` runs), which is seconds of training for ours and "
        "ARS but about 2 min for DDPG and SAC: the pair brackets what they had at T. A run that trained for less "
        "than T says so.",
        "",
    ]
    return [*lines, *equal_cpu_lines(runs), ""]


def shown(path: Path) -> str:
    """A path as the reproducing command should show it: relative to the repository when inside it."""
    try:
        return str(path.resolve().relative_to(REPOSITORY))
    except ValueError:
        return str(path)
