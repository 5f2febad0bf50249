"""The suite section (benchmarks/configs/suite.yml): the env presets on RL Zoo's control suite and MuJoCo, beside the
zoo's ARS run here and its published numbers (benchmarks/configs/zoo_ars.yml)."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np

from benchmarks.report.evidence import mark
from benchmarks.report.figures import plot_suite_curves
from benchmarks.report.machines import (
    machines_line,
    most_seeds_machine,
    on_machine,
    seconds_records,
)
from benchmarks.report.results_table import CLASS_NAMES, changes
from benchmarks.report.statistics import (
    summary_row,
    threshold,
)
from benchmarks.report.tables import (
    fmt,
    incomplete_lines,
)

#: the learning curves of the suite's envs, in the report's folder (and the docs')
SUITE_CURVES = "suite_curves.png"
#: the markers of the suite's block in docs/benchmarks.md
SUITE_START = "<!-- suite: written by python -m benchmarks.report from benchmarks/results/suite; do not edit by hand -->"
SUITE_END = "<!-- /suite -->"


def suite_block(suite: dict[str, list[dict]], config: dict, zoo: dict) -> list[str]:
    """The docs' suite block: the suite table (every run of every env) and the learning curves (figures/)."""
    lines = suite_lines(suite, config, zoo, planned={})
    table = lines[next(i for i, line in enumerate(lines) if line.startswith("| env | algorithm |")) :]
    figure = (
        f"![learning curves per env: mean and 95 % band over seeds, RL Zoo's ARS and the threshold](figures/{SUITE_CURVES})"
    )
    return [SUITE_START, *[line for line in table if line], "", figure, SUITE_END]


#: the suite's goal against the zoo's ARS: our CPU seconds at most this share of its (measured here)
SUITE_CPU_SHARE = 0.2


#: the CPU share cell of a run whose env's ARS records were all measured on other machines
OTHER_MACHINE = "other machine"


def variant(records: list[dict]) -> str:
    """What a run changes in its preset as shipped (empty for the preset as shipped)."""
    changed = changes(records)
    return ", with " + ", ".join(f"{key} {value}" for key, value in changed.items()) if changed else ""


def suite_env_rows(env_id: str, runs: dict[str, list[dict]], recommended: str | None, zoo: dict | None) -> list[str]:
    """The rows of one env: each run of the suite (the recommended algorithm first), then the zoo's published ARS."""
    solved = threshold(env_id)
    ars = next((records for records in runs.values() if records[0]["algo"] == "ars"), None)
    names = sorted(runs, key=lambda name: (runs[name][0]["algo"] != recommended, runs[name][0]["algo"] == "ars", name))
    lines = []
    # ARS's seconds as measured on the machine of the recommended run (that of the goal), where it ran there
    ours = next((records for records in runs.values() if records[0]["algo"] == recommended), None)
    for name in names:
        records, row = runs[name], summary_row(name, runs[name], solved)
        timed, where = seconds_records(records, among=ours if records[0]["algo"] == "ars" else None)
        seconds = summary_row(name, timed, solved) if timed else {"solve_cpu_s": None, "train_cpu_s": None}
        algo = records[0]["algo"] + (" (recommended)" if records[0]["algo"] == recommended else "") + variant(records)
        algo += mark(records)
        if records[0]["algo"] == "ars":
            algo = "ARS, the zoo's settings (run here)"
        cpu_share = "-" if ars is None or records[0]["algo"] == "ars" else suite_cpu_share(records, ars)
        solved_cell = "-" if solved is None else f"{row['solved']}/{row['seeds']}"
        lines.append(
            f"| {env_id} | {algo} | {row['seeds']} | {row['env_steps']:,} | {row['final_mean']:.1f} ± {row['final_std']:.1f} "
            f"| {solved_cell} | {fmt(row['solve_steps'])} | {fmt(seconds['solve_cpu_s'], '{:,.1f}')}{where} "
            f"| {fmt(seconds['train_cpu_s'], '{:,.1f}')}{where} | {cpu_share} | {suite_goal(records, zoo, cpu_share)} |"
        )
    if zoo is not None:
        lines.append(
            f"| {env_id} | ARS, the zoo's published run ({zoo['zoo_env']}) | 1 | {zoo['n_timesteps']:,} | "
            f"{zoo['mean']:.1f} ± {zoo['std']:.1f} (episodes) | - | - | - | - | - | - |"
        )
    return lines


def suite_cpu_share(records: list[dict], ars: list[dict]) -> str:
    """Median training CPU seconds of ``records`` over those of the env's ARS run, on the machine that ran most of
    our seeds among those that ran ARS too (:data:`OTHER_MACHINE` where there is none)."""
    most = most_seeds_machine(records, among=ars)
    if most is None:
        return OTHER_MACHINE
    machine = most[0]
    ours, theirs = (np.median([record["train_cpu_s"] for record in on_machine(group, machine)]) for group in (records, ars))
    return f"{ours / theirs:.2f}"


def suite_goal(records: list[dict], zoo: dict | None, cpu_share: str) -> str:
    """Whether a run of ours meets the suite's goal against the zoo's ARS: a mean final at or above the zoo's
    published mean, with a budget (``n_timesteps``; the last iteration may pass it, as ARS's does) at most the zoo's,
    with at most SUITE_CPU_SHARE of the CPU seconds of its ARS run here."""
    if zoo is None or records[0]["algo"] == "ars":
        return "-"
    final = float(np.mean([record["final_mean"] for record in records]))
    budget = max(record["settings"]["budget_steps"] for record in records)  # n_timesteps, as the zoo's budget
    final_ok, steps_ok = final >= zoo["mean"], budget <= zoo["n_timesteps"]
    parts = [f"final {'>=' if final_ok else '<'} zoo's", f"budget {'<=' if steps_ok else '>'} zoo's"]
    if cpu_share in ("-", OTHER_MACHINE):
        why = "no ARS run here" if cpu_share == "-" else "ARS ran on another machine"
        return f"{'open' if final_ok and steps_ok else 'not met'}: {', '.join(parts)}, CPU not compared ({why})"
    cpu_ok = float(cpu_share) <= SUITE_CPU_SHARE
    parts.append(f"CPU share {'<=' if cpu_ok else '>'} {SUITE_CPU_SHARE}")
    return f"{'met' if final_ok and steps_ok and cpu_ok else 'not met'}: {', '.join(parts)}"


def pending_suite_lines(config: dict) -> list[str]:
    """The suite's envs (suite.yml's ``envs``) without runs of some algorithm of ours: their presets are not shipped. A
    run of ours that names no preset counts where its algorithm ships a preset for its env (the run may train it)."""
    from sb3_gradfree.hyperparams import preset_names

    ours = [
        spec
        for spec in config["runs"].values()
        if spec.get("preset") or (spec["algo"] in CLASS_NAMES and spec["env"] in preset_names(spec["algo"]))
    ]
    algorithms = list(dict.fromkeys(spec["algo"] for spec in ours))
    pending = []
    for env_id in config.get("envs", []):
        have = {spec["algo"] for spec in ours if spec["env"] == env_id}
        missing = [algo for algo in algorithms if algo not in have]
        if missing:
            pending.append(f"{env_id} ({', '.join(missing) if have else 'every algorithm'})")
    if not pending:
        return []
    return [
        f"**Suite envs without runs of some algorithms** (no preset of theirs yet; docs/presets.md): {'; '.join(pending)}.",
        "",
    ]


def suite_lines(
    suite: dict[str, list[dict]], config: dict, zoo: dict, planned: dict[str, int], out: Path | None = None
) -> list[str]:
    by_env: dict[str, dict[str, list[dict]]] = defaultdict(dict)
    for name, records in suite.items():
        by_env[records[0]["env"]][name] = records
    lines = [
        "## Suite: the env presets on RL Zoo's control suite and MuJoCo, beside the zoo's ARS",
        "",
        "Made from the records of `python -m benchmarks.compare --jobs 2 --config benchmarks/configs/suite.yml --out "
        'benchmarks/results/suite`. Each run of ours trains with the env\'s preset (`from_preset("auto", env_id)`, '
        "found by `python -m benchmarks.tune` on search seeds 100 and up, disjoint from the benchmark seeds: "
        "configs/tune.yml) "
        "for its `n_timesteps`, on the benchmark seeds of suite.yml (at least 5 for the algorithm README recommends for "
        "the env, at least 2 for the others: the seeds column); ARS with the zoo's settings runs under the same "
        "protocol. Final: the mean over seeds of each seed's 100 held-out episodes (± the std over seeds). "
        "Threshold: gymnasium's `reward_threshold`, the ARS paper's for MuJoCo (Swimmer 325, Hopper 3120, "
        "HalfCheetah 3430, Walker2d 4390, Ant 3580), none for Pendulum; solved: final >= threshold; env steps and training "
        "CPU seconds to the first periodic evaluation >= threshold, medians over the seeds that got there (seconds: of "
        "the machine that ran most of the run's seeds, for ARS among the machines of the recommended run, named where "
        "others ran elsewhere). CPU share: "
        "median training CPU seconds over those of the ARS run here, on the same machine. The zoo's published "
        "numbers are single runs "
        f"(source: {zoo['source']}, configs/zoo_ars.yml). Goal: final at or above the zoo's, with a budget "
        f"(`n_timesteps`) at most the zoo's, and at most {SUITE_CPU_SHARE:.0%} of ARS's CPU seconds.",
        "",
        *incomplete_lines(suite, planned, "suite.yml"),
        *pending_suite_lines(config),
        machines_line(suite),
        "",
        "| env | algorithm | seeds | env steps | final (mean ± std over seeds) | solved | env steps to threshold | "
        "CPU s to threshold | train CPU s | CPU share of ARS | goal against the zoo's ARS |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    recommended = config.get("recommended", {})
    config_order = list(dict.fromkeys(spec["env"] for spec in config["runs"].values()))
    for env_id in sorted(by_env, key=lambda env: config_order.index(env) if env in config_order else len(config_order)):
        lines += suite_env_rows(env_id, by_env[env_id], recommended.get(env_id), zoo["envs"].get(env_id))
    if out is None:
        return [*lines, ""]
    ordered = {env: by_env[env] for env in config.get("envs", []) if env in by_env}
    plot_suite_curves(ordered, zoo, out / SUITE_CURVES)
    return [
        *lines,
        "",
        f"![learning curves per env]({SUITE_CURVES})",
        "",
        "Learning curves per env: each algorithm's run of its preset as shipped with at least 5 seeds (its longest "
        "budget; variants are in the table only), mean and 95 % bootstrap band over seeds of the periodic evaluations "
        "(10 episodes) against env steps; the solid line is RL Zoo's published ARS final, the dashed one the threshold.",
        "",
    ]
