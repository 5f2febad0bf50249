"""The seminar report's studies (benchmarks/configs/studies.yml): their table, figures, and each claim of the report
benchmarks/configs/claims.yml tested with a bootstrap CI over seeds."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from benchmarks.report.figures import plot_finals, plot_training_curves
from benchmarks.report.statistics import (
    bootstrap_ci,
    difference_ci,
    per_seed,
    seed_of,
    summary_row,
)
from benchmarks.report.tables import (
    incomplete_lines,
    table_lines,
)

MIN_SEEDS = 3


ITERATION_METRICS = ("first_success", "first_solve_iteration")


def identical_until_first(better: list[dict], worse: list[dict], a: np.ndarray, b: np.ndarray) -> bool:
    """Whether each seed's two runs have the same training curve up to the later of their first iterations: the
    first iteration is then the same by construction (e.g. annealing that changes nothing before it first fires)."""
    for run_a, run_b, first_a, first_b in zip(better, worse, a, b):
        until = int(max(first_a, first_b))
        if run_a.get("train_curve", [])[:until] != run_b.get("train_curve", [])[:until]:
            return False
    return True


def verdict(claim: dict, runs: dict[str, list[dict]]) -> tuple[str, str]:
    """(what we measured, verdict) for one claim of claims.yml."""
    metric = claim["metric"]
    names = [claim[key] for key in ("run", "better", "worse") if key in claim]
    missing = [name for name in names if len(runs.get(name, [])) < MIN_SEEDS]
    if missing:
        return f"fewer than {MIN_SEEDS} seeds of {', '.join(missing)}", "not tested"
    if "run" in claim:
        values = per_seed(runs[claim["run"]], metric)
        low, high = bootstrap_ci(values, np.mean)
        value, relation = claim["value"], claim["relation"]
        measured = f"{claim['run']}: {metric} {values.mean():.2f} [{low:.2f}, {high:.2f}] (report: {value})"
        if relation == "in_range":  # the report's number is one run: is it a plausible run of our distribution?
            coverage = (len(values) - 1) / (len(values) + 1)
            measured += (
                f"; per seed {values.min():.1f} to {values.max():.1f}, the range of {len(values)} runs: a "
                f"prediction interval for one more run with {coverage:.0%} coverage"
            )
            return measured, "agrees" if values.min() <= value <= values.max() else "disagrees"
        agree, disagree = (low >= value, high < value) if relation == ">=" else (high <= value, low > value)
        return measured, "agrees" if agree else "disagrees" if disagree else "not shown"
    better, worse = sorted(runs[claim["better"]], key=seed_of), sorted(runs[claim["worse"]], key=seed_of)
    a, b = per_seed(better, metric), per_seed(worse, metric)
    measured = f"{metric}: {claim['better']} {a.mean():.1f} vs {claim['worse']} {b.mean():.1f}"
    if [r.get("train_curve") for r in better] == [r.get("train_curve") for r in worse]:
        return measured + " (the runs are identical, seed by seed)", "not tested"
    if metric in ITERATION_METRICS:
        budget = [len(r.get("train_curve", [])) + 1 for r in [*better, *worse]]
        if all(value >= limit for value, limit in zip([*a, *b], budget)):
            return measured + " (no seed of either run gets there within its budget)", "not tested"
        paired = [r["seed"] for r in better] == [r["seed"] for r in worse]
        if paired and identical_until_first(better, worse, a, b):
            return measured + " (each seed's runs are identical until then: equal by construction)", "not tested"
    low, high = difference_ci(a, b, paired=[r["seed"] for r in better] == [r["seed"] for r in worse])
    measured += f", difference [{low:.1f}, {high:.1f}]"
    return measured, "agrees" if low > 0 else "disagrees" if high < 0 else "not shown"


STUDY_FIGURES = {
    "study_hidden.png": ("Fig. 2: hidden units (ZerothOrder)", ["zo-base", "zo-hidden64"]),
    "study_sigma.png": ("Fig. 3: sigma (ZerothOrder)", ["zo-sigma0.1", "zo-base", "zo-sigma1"]),
    "study_lr_sigma.png": ("Fig. 4: lr / sigma (ZerothOrder)", ["zo-base", "zo-sigma0.05-lr0.1"]),
    "study_zo_adaptive.png": ("Fig. 5: adaptive vs constant sigma (ZerothOrder)", ["zo-base", "zo-adaptive"]),
    "study_pes_adaptive.png": ("Fig. 6: adaptive vs constant sigma (PopulationES)", ["pes-base", "pes-adaptive"]),
    "study_zo_adaptive_1M.png": ("Fig. 5 at 1M steps (ZerothOrder)", ["zo-base-1M", "zo-adaptive-1M"]),
    "study_pes_adaptive_1M.png": ("Fig. 6 at 1M steps (PopulationES)", ["pes-base-1M", "pes-adaptive-1M"]),
}


def sigma_lines(runs: dict[str, list[dict]]) -> list[str]:
    """How far the annealing moved sigma, per annealed run."""
    lines = []
    for name, records in runs.items():
        if not any("sigma_annealing" in r["settings"] for r in records):
            continue
        sigma0 = records[0]["settings"]["hyperparams"]["sigma"]
        ordered = sorted((r for r in records if r.get("train_curve")), key=seed_of)
        smallest = [min(p["sigma"] for p in r["train_curve"]) for r in ordered]
        fired = sum(value < sigma0 for value in smallest)
        lines.append(
            f"- {name}: sigma went below sigma0 = {sigma0} in {fired} of {len(smallest)} seeds "
            f"(smallest sigma per seed, in seed order: {', '.join(f'{v:.3f}' for v in smallest)})"
        )
    return lines


def studies_lines(studies: dict[str, list[dict]], claims: list[dict], out: Path, planned: dict[str, int]) -> list[str]:
    for file_name, (title, names) in STUDY_FIGURES.items():
        plot_training_curves(studies, title, names, out / file_name)
    plot_finals(studies, out / "study_final_returns.png")
    lines = [
        "## The seminar report's studies",
        "",
        "Settings: `benchmarks/configs/studies.yml` (the seminar report's settings; 500 iterations, and 1M env steps for the "
        "`*-1M` runs); the claims and the rule for each verdict: `benchmarks/configs/claims.yml`. The iteration "
        "reward is the training curve the report plots; the final return is our protocol (100 held-out episodes of "
        "the unperturbed policy).",
        "",
    ]
    lines += incomplete_lines(studies, planned, "studies.yml")
    lines += table_lines([summary_row(name, records) for name, records in studies.items()])
    lines += [
        "",
        "The seminar report's own measures, from the iteration rewards (mean over seeds, 95 % bootstrap CI):",
        "",
        "| run | iterations (median) | env steps (range over seeds) | training CPU s (range) | last-100 iteration "
        "reward | its std | first iteration with reward >= 200 (median; never = iterations + 1) |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name, records in studies.items():
        if not all(record.get("train_curve") for record in records):
            continue
        means, spreads = per_seed(records, "last100_mean"), per_seed(records, "last100_std")
        low, high = bootstrap_ci(means, np.mean)
        iterations = int(np.median([len(record["train_curve"]) for record in records]))
        steps, cpu = [record["env_steps"] for record in records], [record["train_cpu_s"] for record in records]
        lines.append(
            f"| {name} | {iterations:,} | {min(steps):,}-{max(steps):,} | {min(cpu):.1f}-{max(cpu):.1f} "
            f"| {means.mean():.1f} [{low:.1f}, {high:.1f}] | {spreads.mean():.1f} "
            f"| {np.median(per_seed(records, 'first_success')):.0f} |"
        )
    lines += ["", *(f"![{title}]({name})" for name, (title, _) in STUDY_FIGURES.items())]
    lines += ["![Fig. 7: final returns of every study run](study_final_returns.png)", "", "Sigma annealing:", ""]
    lines += [
        *sigma_lines(studies),
        "",
        "| figure | the report's claim | what we measured (mean over seeds, 95 % CI) | verdict |",
        "|---|---|---|---|",
    ]
    tally: Counter[str] = Counter()
    for claim in claims:
        measured, result = verdict(claim, studies)
        tally[result] += 1
        why = f" {claim['why']}" if claim.get("why") else ""
        lines.append(f"| {claim['figure']} | {claim['claim']} | {measured} | **{result}**{why} |")
    counts = ", ".join(f"{count} {result}" for result, count in sorted(tally.items(), key=lambda item: -item[1]))
    lines += [
        "",
        f'Verdicts over {len(claims)} claims: {counts}. A claim stays "not shown" where the 95 % CI of its difference '
        'over the seeds spans 0 (each line says why); "not tested" where the two runs are equal by construction.',
    ]
    return [*lines, ""]
