"""The presets section (benchmarks/configs/presets.yml): the defaults of PopulationES and ZerothOrder against their
targets, and the ablations."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from benchmarks.report.figures import plot_curves
from benchmarks.report.statistics import (
    SOLVED,
    difference_ci,
    first_solve,
    seed_of,
    summary_row,
    to_first_solve,
)
from benchmarks.report.tables import (
    incomplete_lines,
    table_lines,
)

#: the presets' targets: (solved seeds out of 10, median training wall seconds to the first evaluation >= 200,
#: median final return); None: no target
PRESET_TARGETS = {"population_es-preset": (9, 60.0, 250.0), "zeroth_order-preset": (8, None, None)}


def per_seed_solve(record: dict) -> str:
    point = first_solve(record)
    return "never" if point is None else f"{point['train_wall_s']:.0f} s ({point['steps']:,} steps)"


def preset_target_lines(presets: dict[str, list[dict]]) -> list[str]:
    lines = [
        "| preset | seeds | solved (final >= 200) | median wall s to first evaluation >= 200 | median final | target | met |",
        "|---|---:|---:|---:|---:|---|---|",
    ]
    for name, (seeds_target, seconds_target, final_target) in PRESET_TARGETS.items():
        records = presets.get(name, [])
        if not records:
            continue
        finals = np.array([r["final_mean"] for r in records])
        # a seed that never reached 200 counts as infinitely slow in the median
        times = list(to_first_solve(records, "train_wall_s"))
        solved, median_time, median_final = int((finals >= SOLVED).sum()), float(np.median(times)), float(np.median(finals))
        met = solved >= seeds_target * len(records) / 10
        target = f">= {seeds_target}/10 solved"
        if seconds_target is not None:
            target += f", median <= {seconds_target:.0f} s"
            met = met and median_time <= seconds_target
        if final_target is not None:
            target += f", median final >= {final_target:.0f}"
            met = met and median_final >= final_target
        lines.append(
            f"| {name} | {len(records)} | {solved}/{len(records)} | {median_time:.1f} | {median_final:.1f} | "
            f"{target} | {'yes' if met else 'no'} |"
        )
    return lines


def preset_seed_lines(presets: dict[str, list[dict]]) -> list[str]:
    names = [name for name in PRESET_TARGETS if name in presets]
    by_seed = {name: {r["seed"]: r for r in presets[name]} for name in names}
    seeds = sorted({seed for table in by_seed.values() for seed in table})
    header = " | ".join(f"{name}: final mean ± std (100 episodes) | first evaluation >= 200" for name in names)
    lines = [f"| seed | {header} |", "|---:|" + "---:|---:|" * len(names)]
    for seed in seeds:
        cells = []
        for name in names:
            record = by_seed[name].get(seed)
            cells += (
                ["-", "-"]
                if record is None
                else [f"{record['final_mean']:.1f} ± {record['final_std']:.1f}", per_seed_solve(record)]
            )
        lines.append(f"| {seed} | " + " | ".join(cells) + " |")
    return lines


def median_seconds(times: list[float]) -> str:
    """The median of per-seed seconds, where a seed that never got there counts as infinitely slow."""
    median = float(np.median(times))
    return f"{median:.0f}" if np.isfinite(median) else "never (on most seeds)"


def ablation_change(spec: dict) -> str:
    changes = [f"{key}={json.dumps(value)}" for key, value in spec.get("hyperparams", {}).items()]
    if "sigma_annealing" in spec:
        changes.append(f"SigmaAnnealingCallback({', '.join(f'{k}={v}' for k, v in spec['sigma_annealing'].items())})")
    return ", ".join(changes)


def ablation_lines(presets: dict[str, list[dict]]) -> list[str]:
    lines = [
        "| variant | change against the preset | seeds | final per seed | mean | solved | median wall s to "
        "first >= 200 | difference of the mean vs preset [paired 95% CI] | verdict |",
        "|---|---|---:|---|---:|---:|---:|---:|---|",
    ]
    for name, records in presets.items():
        if name in PRESET_TARGETS:
            continue
        records = sorted(records, key=seed_of)
        baseline_name = f"{records[0]['algo']}-preset-1M"
        finals = np.array([r["final_mean"] for r in records])
        times = list(to_first_solve(records, "train_wall_s"))
        row = (
            f"| {name} | {ablation_change(records[0]['settings']) or '(the preset)'} | {len(records)} | "
            f"{' '.join(f'{f:.0f}' for f in finals)} | {finals.mean():.1f} | {int((finals >= SOLVED).sum())}"
            f"/{len(records)} | {median_seconds(times)} |"
        )
        baseline = {r["seed"]: r["final_mean"] for r in presets.get(baseline_name, [])}
        if name == baseline_name or not all(r["seed"] in baseline for r in records):
            lines.append(row + (" (baseline) | |" if name == baseline_name else " baseline seeds missing | not tested |"))
            continue
        differences = finals - np.array([baseline[r["seed"]] for r in records])
        low, high = difference_ci(finals, finals - differences, paired=True)
        verdict_text = "the preset is better" if high < 0 else "the variant is better" if low > 0 else "not shown"
        lines.append(row + f" {differences.mean():+.1f} [{low:+.1f}, {high:+.1f}] | {verdict_text} |")
    return lines


def presets_lines(presets: dict[str, list[dict]], out: Path, planned: dict[str, int]) -> list[str]:
    main_runs = {name: records for name, records in presets.items() if name in PRESET_TARGETS}
    lines = [
        "## Presets: the defaults of PopulationES and ZerothOrder",
        "",
        "Made from the records of `python -m benchmarks.compare --jobs 2 --config benchmarks/configs/presets.yml "
        "--out benchmarks/results/presets`. The presets are `sb3_gradfree/hyperparams/*.yml` (the constructor "
        "defaults), chosen by the grid searches of benchmarks/configs/search*.yml on seeds 100-102 (ranked by "
        "`python -m benchmarks.tune --rank`: benchmarks/results/search/); the seeds "
        "here (0-9) did not choose them. Each run trains 2M env steps on one core (two runs at a time on the "
        "2-core machine), evaluating the unperturbed policy on 10 fixed-seed episodes every 25k steps; the final "
        "policy plays 100 held-out episodes. Time to solve: training wall-clock seconds (evaluations excluded) "
        "at the first periodic evaluation with mean >= 200.",
        "",
    ]
    lines += incomplete_lines(presets, planned, "presets.yml")
    lines += [*preset_target_lines(main_runs), "", *table_lines([summary_row(n, r) for n, r in main_runs.items()]), ""]
    if main_runs:
        plot_curves(
            main_runs, "train_wall_s", "training wall-clock seconds (one core, evaluations excluded)", out / "presets_wall.png"
        )
        lines += [
            "![preset learning curves against wall-clock seconds](presets_wall.png)",
            "",
            "Per seed:",
            "",
            *preset_seed_lines(main_runs),
            "",
        ]
    lines += [
        "### Ablations",
        "",
        "Each variant changes one option of the preset (turns it off, or turns on one the preset leaves off) "
        "and trains 1M env steps on seeds 0-4, against the preset at the same budget (`*-preset-1M`, same "
        "seeds). The difference is paired by seed (same initial policy and noise seed); the verdict needs the "
        "95 % CI to exclude 0.",
        "",
        *ablation_lines(presets),
        "",
    ]
    return lines
