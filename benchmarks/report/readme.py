"""The headline block of docs/benchmarks.md: the main comparison on LunarLanderContinuous-v3, written from its records
between its markers (never by hand)."""

from __future__ import annotations

import numpy as np

from benchmarks.report.evidence import FOOTNOTE, mark
from benchmarks.report.machines import (
    MIXED,
    machine_conditions,
    machine_of,
    on_machine,
)
from benchmarks.report.main_comparison import (
    BASELINES,
    SHIPPED,
    ratio_lines,
)
from benchmarks.report.statistics import (
    first_solve,
    median_ratio,
    summary_row,
    to_first_solve,
)
from benchmarks.report.tables import (
    fmt,
    iqm_ci_text,
    ratio_text,
    seeds_text,
)

#: the main comparison's runs as the headline block names them, in its order
README_NAMES = {
    "pgpe": "PGPE (defaults)",
    "zeroth_order": "ZerothOrder (defaults)",
    "population_es": "PopulationES (defaults)",
    "cem": "CEM (defaults)",
    "cmaes": "CMAES (defaults)",
    "evotorch-pgpe": "EvoTorch's PGPE recipe (popsize 200)",
    "sac-zoo": "SB3 SAC (zoo settings, 500k env steps)",
    "ddpg-zoo": "SB3 DDPG (zoo settings, 300k env steps)",
    "ars-zoo": "sb3-contrib ARS (zoo settings, 2M env steps)",
    "zeroth_order-seed-report": "ZerothOrder (the seminar report's preset: σ 0.5, learning rate 0.01, one episode)",
    "population_es-seed-report": "PopulationES (the seminar report's preset: n 10, σ 0.5, one episode)",
    "random": "random actions",
}


README_START = "<!-- headline: written by python -m benchmarks.report from benchmarks/results/main; do not edit by hand -->"


README_END = "<!-- /headline -->"


def solved_of(records: list[dict]) -> str:
    """``k of n`` where only k of the n seeds had an evaluation >= 200, else ``n``."""
    got_there = sum(first_solve(record) is not None for record in records)
    return f"{len(records)}" if got_there == len(records) else f"{got_there} of {len(records)}"


def headline_returns_lines(runs: dict[str, list[dict]]) -> list[str]:
    lines = [
        "| run | seeds | final return | IQM [95% CI] | final mean ≥ 200 | held-out episodes ≥ 200 | env steps to the "
        "first evaluation ≥ 200 (median; seeds that got there) |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name in (name for name in README_NAMES if name in runs):
        row = summary_row(name, runs[name])
        lines.append(
            f"| {README_NAMES[name]}{mark(runs[name])} | {row['seeds']} | {row['final_mean']:.1f} ± {row['final_std']:.1f} "
            f"| {row['iqm']:.1f} {iqm_ci_text(row)} | {row['solved']}/{row['seeds']} | {row['success_rate']:.0%} "
            f"| {fmt(row['solve_steps'])} ({solved_of(runs[name])}) |"
        )
    if any(mark(runs[name]) for name in README_NAMES if name in runs):
        lines += ["", FOOTNOTE]
    return lines


def headline_seconds_lines(runs: dict[str, list[dict]]) -> list[str]:
    """Per machine (a column each): the training CPU seconds to the first evaluation >= 200 and for the whole
    budget, medians over the run's seeds there."""
    machines = sorted({machine_of(record) for records in runs.values() for record in records} - {MIXED})
    speed = [machine_conditions(on_machine([r for rs in runs.values() for r in rs], m))["python_ms"] for m in machines]
    lines = [
        "| training CPU s: to the first evaluation ≥ 200 / for the whole budget (median; seeds) | "
        + " | ".join(f"`{machine}`" for machine in machines)
        + " |",
        "|---|" + "---:|" * len(machines),
        "| the machine's `sum(range(10**6))`, ms (median of its records) | " + " | ".join(fmt(ms) for ms in speed) + " |",
    ]
    for name in (name for name in README_NAMES if name in runs and name != "random"):
        cells = []
        for machine in machines:
            records = on_machine(runs[name], machine)
            row = summary_row(name, records) if records else None
            cells.append(f"{fmt(row['solve_cpu_s'])} / {fmt(row['train_cpu_s'])} ({solved_of(records)})" if row else "")
        lines.append(f"| {README_NAMES[name]} | " + " | ".join(cells) + " |")
    mixed = [f"{README_NAMES.get(name, name)} {len(found)}" for name, records in runs.items()
             if (found := [record for record in records if machine_of(record) == MIXED])]  # fmt: skip
    if mixed:
        lines += ["", f"Seeds resumed on another machine than they started on are in no column: {', '.join(mixed)}."]
    return lines


def short_name(name: str) -> str:
    """README's name of a run without its parenthesis (``PopulationES``)."""
    return README_NAMES.get(name, name).split(" (")[0]


def cpu_ratios(runs: dict[str, list[dict]], baseline: str, ours: str) -> list[tuple[str, float, int]]:
    """Per machine that ran both: (machine, the baseline's median training CPU s to the first evaluation >= 200
    over ours, the baseline's seeds there)."""
    ratios = []
    for machine in sorted({machine_of(record) for record in runs[baseline]} - {MIXED}):
        if theirs := on_machine(runs[ours], machine):
            records = on_machine(runs[baseline], machine)
            ratio = median_ratio(to_first_solve(records, "train_cpu_s"), to_first_solve(theirs, "train_cpu_s"))
            ratios.append((machine, ratio, len(records)))
    return ratios


def span_text(ratios: list[tuple[str, float, int]]) -> str:
    """The range of the finite ratios, then the machines where the ratio is not finite."""
    finite = sorted(ratio for _, ratio, _ in ratios if np.isfinite(ratio))
    text = f"{ratio_text(finite[0])}–{ratio_text(finite[-1])}×" if len(finite) > 1 else ""
    text = f"{ratio_text(finite[0])}×" if len(finite) == 1 else text
    others = [
        f"∞ on `{machine}`, where half its seeds or more never got there"
        if np.isinf(ratio)
        else f"none on `{machine}`, where neither got there"
        for machine, ratio, _ in ratios
        if not np.isfinite(ratio)
    ]
    if not text:
        return "; ".join(others) or "none (no machine ran both)"
    return f"{text} ({'; '.join(others)})" if others else text


def comparison_word(ratios: list[float], below: str, above: str) -> str:
    """``below`` where every finite ratio is below 1, ``above`` where every one is above 1, else "about as many"."""
    finite = [ratio for ratio in ratios if np.isfinite(ratio)]
    return below if finite and max(finite) < 1 else above if finite and min(finite) > 1 else "about as many"


def headline_sentences(runs: dict[str, list[dict]]) -> list[str]:
    """Per baseline: whether it needs fewer env steps and more CPU seconds than ours to the first evaluation >= 200,
    from the ratio medians (the tables give their CIs)."""
    if not all(name in runs for name in SHIPPED):
        return []
    sentences = []
    for baseline in (name for name in BASELINES if name in runs):
        records, label = runs[baseline], short_name(baseline)
        steps = [median_ratio(to_first_solve(records, "steps"), to_first_solve(runs[ours], "steps")) for ours in SHIPPED]
        cpu = {ours: cpu_ratios(runs, baseline, ours) for ours in SHIPPED}
        per_machine = ", ".join(f"{count} on `{machine}`" for machine, _, count in cpu[SHIPPED[0]])
        sentences.append(
            f"**{label}** ({seeds_text(len(records))}, {summary_row(baseline, records)['solved']} with a final mean ≥ 200) "
            f"needs {comparison_word(steps, 'fewer', 'more')} env steps and "
            f"{comparison_word([r for rs in cpu.values() for _, r, _ in rs], 'fewer', 'more')} training CPU seconds "
            f"to its first evaluation ≥ 200 than the defaults: env steps (medians over all seeds) "
            + ", ".join(f"{ratio_text(ratio)}× {short_name(ours)}'s" for ours, ratio in zip(SHIPPED, steps))
            + "; training CPU seconds (a ratio per machine, against our seeds there; its seeds: "
            + f"{per_machine or 'none there'}) "
            + ", ".join(f"{span_text(cpu[ours])} {short_name(ours)}'s" for ours in SHIPPED)
            + "."
        )
    return [f"- {sentence}" for sentence in sentences]


def headline_lines(runs: dict[str, list[dict]]) -> list[str]:
    """The headline block (docs/benchmarks.md): who wins on env steps and on CPU seconds, the returns over all seeds,
    the seconds per machine and the ratios with their CIs."""
    names = {name: README_NAMES.get(name, name) for name in runs}
    return [
        README_START,
        *headline_sentences(runs),
        "",
        *headline_returns_lines(runs),
        "",
        "Seconds compare only within a column: machines with one CPU model name differ several-fold in speed, and which "
        "machine ran which seeds is in `benchmarks/results/REPORT.md` (with the wall seconds: the first machine's "
        "baselines shared their cores, see its 'Sharing a core').",
        "",
        *headline_seconds_lines(runs),
        "",
        "Ratios to the first evaluation ≥ 200 (median over the baseline's seeds / median over ours, 95 % bootstrap "
        "CI; a seed that never got there counts as infinitely slow, so a bound may be ∞): above 1, ours needs less. "
        "Env steps over all seeds; CPU seconds between the seeds of one machine (in brackets: ours there).",
        "",
        *ratio_lines(runs, names),
        README_END,
    ]
