"""The main comparison (benchmarks/configs/main.yml): what the package ships against SB3's DDPG and SAC, sb3-contrib's
ARS and EvoTorch's PGPE at their full budgets."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from benchmarks.report.figures import plot_main
from benchmarks.report.machines import (
    MIXED,
    machine_of,
    machines_line,
    on_machine,
)
from benchmarks.report.statistics import (
    SOLVED,
    median_ratio_ci,
    rows_pooled_and_per_machine,
    to_first_solve,
)
from benchmarks.report.tables import (
    fmt_ratio,
    incomplete_lines,
    seeds_text,
    table_lines,
)

#: what the package ships, and what the main comparison sets it against
SHIPPED = ("population_es", "zeroth_order")


NEW_STRATEGIES = ("cem", "pgpe", "cmaes")


BASELINES = ("sac-zoo", "ddpg-zoo", "ars-zoo")


PEER = "evotorch-pgpe"


HEADLINE = (*SHIPPED, *BASELINES, "random")


#: the strategies' goal: a share of held-out episodes >= 200 of at least this
STEADY_SHARE = 0.99


def ratio_lines(runs: dict[str, list[dict]], names: dict[str, str] | None = None) -> list[str]:
    """Env steps to the first evaluation >= 200 over all seeds (they do not depend on the machine); training CPU
    seconds only between records of one machine. ``names``: how to call a run (its name where missing)."""
    ours = [name for name in SHIPPED if name in runs]
    baselines = [name for name in BASELINES if name in runs]
    called = {name: (names or {}).get(name, name) for name in runs}
    lines = [
        "| baseline | " + " | ".join(f"env steps over {called[name]}" for name in ours) + " |",
        "|---|" + "---:|" * len(ours),
    ]
    for baseline in baselines:
        cells = [
            fmt_ratio(*median_ratio_ci(to_first_solve(runs[baseline], "steps"), to_first_solve(runs[name], "steps")))
            for name in ours
        ]
        lines.append(f"| {called[baseline]} ({seeds_text(len(runs[baseline]))}) | " + " | ".join(cells) + " |")
    header = " | ".join(f"CPU s over {called[name]} (its seeds there)" for name in ours)
    lines += ["", f"| baseline, machine | {header} |"]
    lines.append("|---|" + "---:|" * len(ours))
    for baseline in baselines:
        for machine in sorted({machine_of(record) for record in runs[baseline]}):
            records, cells = on_machine(runs[baseline], machine), []
            for name in ours:
                theirs = on_machine(runs[name], machine) if machine != MIXED else []
                ratio = median_ratio_ci(to_first_solve(records, "train_cpu_s"), to_first_solve(theirs, "train_cpu_s"))
                no_pair = (
                    "resumed on another machine: compares with nothing" if machine == MIXED else "no records of ours there"
                )
                cells.append(f"{fmt_ratio(*ratio)} ({len(theirs)})" if theirs else no_pair)
            row_name = f"{called[baseline]}, machine {machine} ({seeds_text(len(records))})"
            lines.append(f"| {row_name} | " + " | ".join(cells) + " |")
    return lines


def strategy_goal_lines(runs: dict[str, list[dict]]) -> list[str]:
    """Whether a new strategy beats both shipped presets and the EvoTorch peer in median training CPU seconds to the
    first evaluation >= 200, with >= 99 % of its held-out episodes >= 200."""
    rivals = [name for name in (*SHIPPED, PEER) if name in runs]
    lines = [
        "| strategy | seeds | solved | median CPU s to first >= 200 | held-out episodes >= 200 | faster than "
        + ", ".join(rivals)
        + f" | goal (faster than all, >= {STEADY_SHARE:.0%} episodes) |",
        "|---|---:|---:|---:|---:|---|---|",
    ]
    strategies = [name for name in NEW_STRATEGIES if name in runs]
    machines = {machine_of(record) for name in strategies for record in runs[name]} - {MIXED}
    rival_medians = {  # the rivals' seeds measured on the strategies' machine(s)
        rival: float(np.median(to_first_solve(same, "train_cpu_s")))
        for rival in rivals
        if (same := [record for machine in machines for record in on_machine(runs[rival], machine)])
    }
    for name in strategies:
        records = runs[name]
        median = float(np.median(to_first_solve(records, "train_cpu_s")))
        share = float((np.concatenate([record["final_returns"] for record in records]) >= SOLVED).mean())
        faster = [rival for rival, value in rival_medians.items() if median < value]
        solved = int(sum(record["final_mean"] >= SOLVED for record in records))
        met = len(faster) == len(rivals) == len(SHIPPED) + 1 and share >= STEADY_SHARE
        lines.append(
            f"| {name} | {len(records)} | {solved}/{len(records)} | {median:.1f} | {share:.1%} | "
            f"{', '.join(faster) or 'none'} | {'met' if met else 'not met'} |"
        )
    medians = ", ".join(f"{name} {value:.1f} s" for name, value in rival_medians.items())
    missing = [rival for rival in rivals if rival not in rival_medians]
    absent = f" Not compared (no records on the strategies' machines): {', '.join(missing)}." if missing else ""
    return [
        *lines,
        "",
        f"Medians of the others, on the strategies' machines ({', '.join(sorted(machines))}): {medians}.{absent}",
    ]


def wall_over_cpu(records: list[dict]) -> str:
    ratios = [record["train_wall_s"] / record["train_cpu_s"] for record in records]
    return f"{min(ratios):.2f}-{max(ratios):.2f}"


def crowding_lines(runs: dict[str, list[dict]], reruns: dict[str, list[dict]]) -> list[str]:
    """What sharing a core did to CPU seconds, from the runs whose seeds also ran in ``reruns`` (another benchmark's
    records) along the same trajectory (the same held-out returns): both totals of training CPU seconds."""
    lines = []
    for name, records in runs.items():
        twins = {record["seed"]: record for record in reruns.get(name, [])}
        pairs = [(r, twins[r["seed"]]) for r in records if r["final_returns"] == twins.get(r["seed"], {}).get("final_returns")]
        if not pairs:
            continue
        here, there = [pair[0] for pair in pairs], [pair[1] for pair in pairs]
        cpu_here, cpu_there = (sum(record["train_cpu_s"] for record in side) for side in (here, there))
        if cpu_there < 1.0:  # random actions: no training
            continue
        lines.append(
            f"- {name}, {len(pairs)} seeds: {cpu_here:,.0f} training CPU s here (training wall / CPU s "
            f"{wall_over_cpu(here)}; {', '.join(sorted({machine_of(r) for r in here}))}) against {cpu_there:,.0f} in "
            f"the other records ({wall_over_cpu(there)}; {', '.join(sorted({machine_of(r) for r in there}))}): "
            f"{cpu_here / cpu_there - 1:+.1%}."
        )
    if not lines:
        return []
    return [
        "Sharing a core: where a run's train wall s is well above its train CPU s, more processes were runnable than "
        "cores (the baselines of Xeon-63ce ran so beside other work). CPU seconds leave the waiting out; the "
        "seeds that ran the same trajectory twice, here and alone in another benchmark's records (benchmarks/results/"
        "compare), show what sharing added to them otherwise:",
        "",
        *lines,
        "",
    ]


def main_comparison_lines(
    runs: dict[str, list[dict]], out: Path, planned: dict[str, int], reruns: dict[str, list[dict]]
) -> list[str]:
    plot_main(runs, HEADLINE, out / "main_curves.png")
    return [
        "## Main comparison: what the package ships against SB3's DDPG and SAC at their full budgets",
        "",
        "Made from the records of `python -m benchmarks.compare --jobs 2 --config benchmarks/configs/main.yml --out "
        "benchmarks/results/main`. One protocol for every row: the deterministic (for ours: unperturbed) policy "
        "plays 10 fixed-seed episodes every 10k env steps, the final policy 100 held-out episodes; one torch thread "
        "per run, two runs at a time on the 2-core machine (where more ran, see 'Sharing a core'; a seed "
        "in main.yml's `threads_by_seed` runs alone on that many threads, and its seconds compare with no other "
        "row). Our "
        "algorithms run their `LunarLanderContinuous-v3` presets (the constructor defaults) for 2M env steps; DDPG, "
        "SAC and ARS the RL Zoo's tuned settings at the zoo's budgets (300k, 500k, 2M). Time to solve: the first "
        "periodic evaluation with mean >= 200, in env steps and training seconds (evaluations and checkpoint "
        "writing excluded); medians over the seeds that got there.",
        "",
        *incomplete_lines(runs, planned, "main.yml"),
        "A run whose records were measured on several machines has a row over all its seeds (returns, solved "
        "count and env steps do not depend on the machine) and a row per machine (seconds compare only between "
        "records of one machine). Final mean ± std: the mean over seeds of each seed's 100 held-out episodes and "
        "the population standard deviation (ddof 0) of those seed means. " + machines_line(runs),
        "",
        *table_lines(rows_pooled_and_per_machine(runs)),
        "",
        "Ratios to the first evaluation >= 200 (median over seeds of the baseline / median of ours, 95 % bootstrap "
        "CI over seeds; a seed that never got there counts as infinitely slow): above 1, ours needs less. Env steps "
        "over all seeds; CPU seconds between the records of one machine (in brackets: our seeds on it).",
        "",
        *ratio_lines(runs),
        "",
        *crowding_lines(runs, reruns),
        "![main comparison: return against training CPU seconds and env steps](main_curves.png)",
        "",
        "### The new strategies against the presets and EvoTorch's PGPE recipe",
        "",
        *strategy_goal_lines(runs),
        "",
    ]
