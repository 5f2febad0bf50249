"""Turn the records of benchmarks/compare.py into REPORT.md with PNG figures.

Usage::

    python benchmarks/report.py          # benchmarks/results/{compare,studies} -> benchmarks/results/REPORT.md + PNGs
    python benchmarks/report.py --readme README.md  # the same, and README's headline from benchmarks/results/main
    python benchmarks/report.py --results /tmp/quick --studies /tmp/quick-studies --out /tmp/quick-report

Statistics, per run setting (one record per seed):

- final return: mean +/- std over seeds of each seed's 100-episode mean; IQM (interquartile mean over seeds) with a
  95 % percentile-bootstrap CI (2,000 resamples of the seeds, as rliable's IQM on one task);
- success rate: share of the final episodes with return >= 200, pooled over seeds; solved: seeds whose final mean
  is >= 200;
- time to first solve: the first periodic evaluation (10 episodes) with mean >= 200, in env steps and in training
  wall / CPU seconds (evaluation time excluded); median over the seeds that got there;
- energy: training CPU seconds x WATTS_PER_CORE (an assumption, stated in the report; no power was measured);
- equal CPU: each run's last periodic evaluation at or before T training CPU seconds, mean over seeds;
- the seed's studies (benchmarks/configs/studies.yml): the same table, the training curves of the iteration rewards
  (the seed's figures) and each seed claim of benchmarks/configs/claims.yml tested with a bootstrap CI over seeds.
"""

from __future__ import annotations

import argparse
import itertools
import json
from collections import Counter, defaultdict
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import yaml
from records import read_record, record_files

ROOT = Path(__file__).resolve().parent
SOLVED = 200.0
#: the ARS paper's thresholds for the MuJoCo tasks (Mania et al., 2018, https://arxiv.org/abs/1803.07055, Table 1)
ARS_THRESHOLDS = {"Swimmer-v5": 325.0, "Hopper-v5": 3120.0, "HalfCheetah-v5": 3430.0, "Walker2d-v5": 4390.0}
WATTS_PER_CORE = 10.0  # assumption: a busy server core draws about 10 W (no measurement)
BOOTSTRAP = 2_000


def load(results: Path) -> dict[str, list[dict]]:
    runs: dict[str, list[dict]] = defaultdict(list)
    for path in record_files(results):
        record = read_record(path)
        runs[record["name"]].append(record)
    return dict(runs)


def iqm(values: np.ndarray) -> float:
    """The mean of the values between the 25th and the 75th percentile (of two different values: none, so their mean)."""
    low, high = np.percentile(values, [25, 75])
    middle = values[(values >= low) & (values <= high)]
    return float(middle.mean() if len(middle) else values.mean())


def bootstrap_ci(values: np.ndarray, statistic, seed: int = 0) -> tuple[float, float]:
    """95 % percentile-bootstrap CI of ``statistic`` (``np.mean`` is applied to all resamples at once: the figures'
    bands call this at every point of every curve; the resamples are the same either way)."""
    if len(values) < 2:
        return float("nan"), float("nan")
    resamples = np.random.default_rng(seed).choice(values, size=(BOOTSTRAP, len(values)), replace=True)
    samples = resamples.mean(axis=1) if statistic is np.mean else [statistic(sample) for sample in resamples]
    low, high = np.percentile(samples, [2.5, 97.5])
    return float(low), float(high)


def threshold(env_id: str) -> float | None:
    """The return that counts as solving ``env_id``: the ARS paper's for the MuJoCo tasks, else gymnasium's
    ``reward_threshold`` (None where it has none, e.g. Pendulum-v1; 200 for LunarLander)."""
    if env_id in ARS_THRESHOLDS:
        return ARS_THRESHOLDS[env_id]
    import gymnasium as gym

    return gym.spec(env_id).reward_threshold


def first_solve(record: dict, solved: float | None = SOLVED) -> dict | None:
    """The first periodic evaluation with mean >= ``solved`` (None if none, or no threshold)."""
    return next((point for point in record["curve"] if solved is not None and point["mean"] >= solved), None)


def summary_row(name: str, records: list[dict], solved: float | None = SOLVED) -> dict:
    """The row of one run setting; ``solved``: the threshold (None: no success rate, solved count or time to solve)."""
    finals = np.array([record["final_mean"] for record in records])
    episodes = np.concatenate([record["final_returns"] for record in records])
    solves = [point for record in records if (point := first_solve(record, solved)) is not None]
    cpu = np.array([record["train_cpu_s"] for record in records])
    return {
        "name": name,
        "seeds": len(records),
        "env_steps": int(np.median([record["env_steps"] for record in records])),
        "final_mean": float(finals.mean()),
        "final_std": float(finals.std()),
        "iqm": iqm(finals),
        "iqm_ci": bootstrap_ci(finals, iqm),
        "success_rate": None if solved is None else float((episodes >= solved).mean()),
        "solved": None if solved is None else int((finals >= solved).sum()),
        "solve_steps": float(np.median([p["steps"] for p in solves])) if solves else None,
        "solve_wall_s": float(np.median([p["train_wall_s"] for p in solves])) if solves else None,
        "solve_cpu_s": float(np.median([p["train_cpu_s"] for p in solves])) if solves else None,
        "train_wall_s": float(np.median([record["train_wall_s"] for record in records])),
        "train_cpu_s": float(np.median(cpu)),
        "energy_wh": float(np.median(cpu)) * WATTS_PER_CORE / 3600,
        **machine_conditions(records),
    }


#: the seconds of a row: they compare only between records of one machine
SECONDS_FIELDS = ("solve_wall_s", "solve_cpu_s", "train_wall_s", "train_cpu_s", "energy_wh", "python_ms", "load_1min")


def pooled_row(name: str, records: list[dict]) -> dict:
    """The row of one run setting over all its seeds and machines: returns, solved count and env steps, without the
    seconds (the rows per machine give those)."""
    return {**summary_row(name, records), **dict.fromkeys(SECONDS_FIELDS)}


def rows_pooled_and_per_machine(runs: dict[str, list[dict]]) -> list[dict]:
    """A row per run; a run measured on several machines gets its pooled row first, then one row per machine."""
    rows = []
    for name, records in runs.items():
        per_machine = split_by_machine({name: records})
        if len(per_machine) > 1:
            rows.append(pooled_row(f"{name}, all machines", records))
        rows += [
            pooled_row(row_name, row_records) if row_name.endswith(MIXED) else summary_row(row_name, row_records)
            for row_name, row_records in per_machine.items()
        ]
    return rows


def machine_conditions(records: list[dict]) -> dict:
    """The median over the records (those that store them) of the machine's speed yardstick and its load during the
    run: a row's seconds compare only with rows measured on a machine of similar speed and load."""
    speeds = [record["machine_speed"]["python_ms"] for record in records if "machine_speed" in record]
    loads = [record["load_1min_median"] for record in records if record.get("load_1min_median") is not None]
    return {
        "machines": sorted({machine_of(record) for record in records}),
        "python_ms": float(np.median(speeds)) if speeds else None,
        "load_1min": float(np.median(loads)) if loads else None,
    }


def machine_cell(row: dict) -> str:
    """``build(s): python ms / load`` of :func:`machine_conditions` ("-" where the records predate them)."""
    speed, load = row["python_ms"], row["load_1min"]
    if len(row["machines"]) > 1:
        return f"{', '.join(row['machines'])}: see each machine's row"
    return f"{', '.join(row['machines'])}: {fmt(speed)} / {'-' if load is None else f'{load:.1f}'}"


#: the machine of a record resumed on another machine than it started on: its seconds compare with nothing
MIXED = "mixed machines"


def machine_of(record: dict) -> str:
    """The machine a record's seconds were measured on, named by its kernel build (the machines lent here differ in
    it; a record says where it ran, ``machine``), with its torch threads where more than one, or :data:`MIXED` for a
    run resumed on another machine. Records before ``machines`` was stored were never resumed on another machine:
    their checkpoints stayed on the machine."""
    builds = {machine.rsplit(" ", 1)[-1] for machine in record.get("machines", [record["machine"]])}
    if len(builds) != 1:
        return MIXED
    threads = record.get("torch_threads", 1)  # a run on more threads counts their CPU seconds: another yardstick
    return builds.pop() + ("" if threads == 1 else f", {threads} torch threads")


def machines_line(*record_sets: dict[str, list[dict]]) -> str:
    """Each kernel build of the records with the machine it names."""
    machines = {
        machine_of(record): record["machine"]
        for runs in record_sets
        for records in runs.values()
        for record in records
        if machine_of(record) != MIXED
    }
    return "Machines of the records: " + "; ".join(f"{build} = {machine}" for build, machine in sorted(machines.items())) + "."


def on_machine(records: list[dict], machine: str) -> list[dict]:
    return [record for record in records if machine_of(record) == machine]


def split_by_machine(runs: dict[str, list[dict]]) -> dict[str, list[dict]]:
    """The runs, each run whose records were measured on several machines as one entry per machine ("name, machine
    BUILD"): seconds compare only between records of one machine, so no row of seconds mixes them."""
    split: dict[str, list[dict]] = {}
    for name, records in runs.items():
        machines = sorted({machine_of(record) for record in records})
        if len(machines) == 1:
            split[name] = records
            continue
        for machine in machines:
            split[f"{name}, machine {machine}"] = on_machine(records, machine)
    return split


def curve_band(records: list[dict], x_key: str, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean and 95 % bootstrap CI over seeds of the evaluation curves, interpolated (step-wise) on ``grid``."""
    curves = []
    for record in records:
        xs = np.array([point[x_key] for point in record["curve"]])
        ys = np.array([point["mean"] for point in record["curve"]])
        index = np.clip(np.searchsorted(xs, grid, side="right") - 1, 0, len(ys) - 1)
        curves.append(np.where(grid <= xs[-1], ys[index], np.nan))
    table = np.array(curves)
    mean = np.nanmean(table, axis=0)
    bands = [
        bootstrap_ci(column[~np.isnan(column)], np.mean) if (~np.isnan(column)).sum() > 1 else (np.nan, np.nan)
        for column in table.T
    ]
    return mean, np.array([band[0] for band in bands]), np.array([band[1] for band in bands])


def plot_curves(runs: dict[str, list[dict]], x_key: str, label: str, path: Path) -> None:
    figure, axis = plt.subplots(figsize=(8, 5))
    for name, records in runs.items():
        if all(len(record["curve"]) < 2 for record in records):
            continue
        end = min(record["curve"][-1][x_key] for record in records)  # the range every seed covers
        grid = np.unique(np.concatenate([np.linspace(0, end, 100), np.geomspace(min(1.0, end), end, 100)]))
        mean, low, high = curve_band(records, x_key, grid)
        axis.plot(grid, mean, label=f"{name} ({len(records)} seeds)")
        axis.fill_between(grid, low, high, alpha=0.2)
    axis.axhline(SOLVED, color="grey", linestyle="--", linewidth=1)
    if x_key != "steps":  # ours train for a minute, DDPG / SAC for many: seconds on a log scale (linear below 10 s)
        axis.set_xscale("symlog", linthresh=10)
        axis.set_xlim(left=0)
    axis.set_xlabel(label + (" (log scale above 10 s)" if x_key != "steps" else ""))
    axis.set_ylabel("evaluation return (10 episodes, deterministic policy)")
    axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def plot_finals(runs: dict[str, list[dict]], path: Path) -> None:
    figure, axis = plt.subplots(figsize=(8, 5))
    names = list(runs)
    axis.boxplot([np.concatenate([r["final_returns"] for r in runs[name]]) for name in names])
    axis.set_xticks(range(1, len(names) + 1), names, rotation=30, ha="right", fontsize=8)
    axis.axhline(SOLVED, color="grey", linestyle="--", linewidth=1)
    axis.set_ylabel("final return (held-out episodes, pooled over seeds)")
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def fmt(value: float | None, pattern: str = "{:,.0f}") -> str:
    return "-" if value is None else pattern.format(value)


def incomplete_lines(runs: dict[str, list[dict]], planned: dict[str, int], config: str) -> list[str]:
    """A warning naming the planned runs that have fewer records than seeds (none when all are there)."""
    missing = [
        f"{name} ({count - len(runs.get(name, []))} of {count} seeds)"
        for name, count in planned.items()
        if len(runs.get(name, [])) < count
    ]
    return [f"**Incomplete: runs of {config} without records yet:** {', '.join(missing)}.", ""] if missing else []


def iqm_ci_text(row: dict) -> str:
    low, high = row["iqm_ci"]
    return f"[{low:.1f}, {high:.1f}]" if np.isfinite([low, high]).all() else "[-] (one seed)"


def table_lines(rows: list[dict]) -> list[str]:
    lines = [
        "| run | seeds | env steps | final mean ± std | IQM [95% CI] | success rate | solved | steps / wall s / CPU s "
        "to first solve | train wall s | train CPU s | energy Wh | machine: kernel build: Python ms / load¹ |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for row in rows:
        lines.append(
            f"| {row['name']} | {row['seeds']} | {row['env_steps']:,} | {row['final_mean']:.1f} ± {row['final_std']:.1f} "
            f"| {row['iqm']:.1f} {iqm_ci_text(row)} | {row['success_rate']:.0%} | {row['solved']}/{row['seeds']} "
            f"| {fmt(row['solve_steps'])} / {fmt(row['solve_wall_s'])} / {fmt(row['solve_cpu_s'])} "
            f"| {fmt(row['train_wall_s'])} | {fmt(row['train_cpu_s'])} | {fmt(row['energy_wh'], '{:.2f}')} "
            f"| {machine_cell(row)} |"
        )
    return [*lines, "", MACHINE_NOTE]


#: the footnote of every table with a machine column
MACHINE_NOTE = (
    "¹ The kernel build of the machine(s) that ran the row's records (see the machines line), and medians over "
    "them: `sum(range(10**6))` in ms on the machine that ran them (`machine_speed`; "
    "lower is faster: 10-12 on the fastest machine here (fc-v3296), about 24 on fc-v2836, up to 80 on a slow one) and "
    "the 1-minute load average during "
    "the run (2 cores); '-' where the records predate these fields. Compare seconds only between rows of one "
    "machine and a load of at most 2."
)


# ------------------------------------------------------------------------------------------------ equal CPU seconds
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


# ------------------------------------------------------------------------------------------------ the seed's studies
def per_seed(records: list[dict], metric: str) -> np.ndarray:
    """One value of ``metric`` per seed (see benchmarks/configs/claims.yml)."""
    values = []
    for record in records:
        finals, rewards = np.array(record["final_returns"]), np.array([p["reward"] for p in record.get("train_curve", [])])
        if metric == "final_mean":
            values.append(finals.mean())
        elif metric == "final_median":
            values.append(np.median(finals))
        elif metric == "final_spread":
            values.append(finals.std())
        elif metric == "success_share":
            values.append((finals >= SOLVED).mean())
        elif metric == "solved_share":
            values.append(float(finals.mean() >= SOLVED))
        elif metric == "last100_mean":
            values.append(rewards[-100:].mean())
        elif metric == "last100_std":
            values.append(rewards[-100:].std())
        elif metric == "first_success":
            reached = np.flatnonzero(rewards >= SOLVED)
            values.append(reached[0] + 1 if len(reached) else len(rewards) + 1)
        elif metric == "first_solve_iteration":
            values.append(first_solve_iteration(record))
        else:
            raise ValueError(f"unknown metric {metric!r}")
    return np.array(values, dtype=float)


def first_solve_iteration(record: dict) -> int:
    """The iterations done at the first periodic evaluation (unperturbed policy, 10 episodes) with mean >= 200;
    the budget + 1 when none got there."""
    point, iterations = first_solve(record), record.get("train_curve", [])
    if point is None:
        return len(iterations) + 1
    return sum(1 for entry in iterations if entry["steps"] <= point["steps"])


ITERATION_METRICS = ("first_success", "first_solve_iteration")


def identical_until_first(better: list[dict], worse: list[dict], a: np.ndarray, b: np.ndarray) -> bool:
    """Whether each seed's two runs have the same training curve up to the later of their first iterations: the
    first iteration is then the same by construction (e.g. annealing that changes nothing before it first fires)."""
    for run_a, run_b, first_a, first_b in zip(better, worse, a, b):
        until = int(max(first_a, first_b))
        if run_a.get("train_curve", [])[:until] != run_b.get("train_curve", [])[:until]:
            return False
    return True


def difference_ci(a: np.ndarray, b: np.ndarray, paired: bool, seed: int = 0) -> tuple[float, float]:
    """95 % percentile-bootstrap CI of mean(a) - mean(b) over seeds: the per-seed differences are resampled when
    ``paired`` (same seeds, whose runs share noise and episode seeds), otherwise each group's seeds independently."""
    rng = np.random.default_rng(seed)
    if paired:
        samples = [rng.choice(a - b, len(a)).mean() for _ in range(BOOTSTRAP)]
    else:
        samples = [rng.choice(a, len(a)).mean() - rng.choice(b, len(b)).mean() for _ in range(BOOTSTRAP)]
    low, high = np.percentile(samples, [2.5, 97.5])
    return float(low), float(high)


MIN_SEEDS = 3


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
        measured = f"{claim['run']}: {metric} {values.mean():.2f} [{low:.2f}, {high:.2f}] (seed: {value})"
        if relation == "in_range":  # the seed's number is one run: is it a plausible run of our distribution?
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


def seed_of(record: dict) -> int:
    return record["seed"]


STUDY_FIGURES = {
    "study_hidden.png": ("Fig. 2: hidden units (ZerothOrder)", ["zo-base", "zo-hidden64"]),
    "study_sigma.png": ("Fig. 3: sigma (ZerothOrder)", ["zo-sigma0.1", "zo-base", "zo-sigma1"]),
    "study_lr_sigma.png": ("Fig. 4: lr / sigma (ZerothOrder)", ["zo-base", "zo-sigma0.05-lr0.1"]),
    "study_zo_adaptive.png": ("Fig. 5: adaptive vs constant sigma (ZerothOrder)", ["zo-base", "zo-adaptive"]),
    "study_pes_adaptive.png": ("Fig. 6: adaptive vs constant sigma (PopulationES)", ["pes-base", "pes-adaptive"]),
    "study_zo_adaptive_1M.png": ("Fig. 5 at 1M steps (ZerothOrder)", ["zo-base-1M", "zo-adaptive-1M"]),
    "study_pes_adaptive_1M.png": ("Fig. 6 at 1M steps (PopulationES)", ["pes-base-1M", "pes-adaptive-1M"]),
}


def plot_training_curves(runs: dict[str, list[dict]], title: str, names: list[str], path: Path) -> None:
    """The seed's figures: iteration reward against iteration, mean and 95 % bootstrap CI over seeds."""
    figure, axis = plt.subplots(figsize=(7, 4))
    for name in names:
        records = [r for r in runs.get(name, []) if r.get("train_curve")]
        if not records:
            continue
        length = min(len(r["train_curve"]) for r in records)
        table = np.array([[p["reward"] for p in r["train_curve"][:length]] for r in records])
        bands = np.array([bootstrap_ci(column, np.mean) for column in table.T]) if len(records) > 1 else None
        iterations = np.arange(1, length + 1)
        axis.plot(iterations, table.mean(axis=0), label=f"{name} ({len(records)} seeds)", linewidth=1)
        if bands is not None:
            axis.fill_between(iterations, bands[:, 0], bands[:, 1], alpha=0.2)
    axis.axhline(SOLVED, color="grey", linestyle="--", linewidth=1)
    axis.set_title(title, fontsize=10)
    axis.set_xlabel("iteration")
    axis.set_ylabel("iteration reward (training)")
    if axis.get_legend_handles_labels()[0]:
        axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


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
        "## The seed's studies",
        "",
        "Settings: `benchmarks/configs/studies.yml` (the seed's settings; 500 iterations, and 1M env steps for the "
        "`*-1M` runs); the claims and the rule for each verdict: `benchmarks/configs/claims.yml`. The iteration "
        "reward is the training curve the seed plots; the final return is our protocol (100 held-out episodes of "
        "the unperturbed policy).",
        "",
    ]
    lines += incomplete_lines(studies, planned, "studies.yml")
    lines += table_lines([summary_row(name, records) for name, records in studies.items()])
    lines += [
        "",
        "The seed's own measures, from the iteration rewards (mean over seeds, 95 % bootstrap CI):",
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
        "| figure | seed's claim | what we measured (mean over seeds, 95 % CI) | verdict |",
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


# ------------------------------------------------------------------------------------------------ main comparison
#: what the package ships, and what the main comparison sets it against
SHIPPED = ("population_es", "zeroth_order")
NEW_STRATEGIES = ("cem", "pgpe", "cmaes")
BASELINES = ("sac-zoo", "ddpg-zoo", "ars-zoo")
PEER = "evotorch-pgpe"
HEADLINE = (*SHIPPED, *BASELINES, "random")
#: the strategies' goal: a share of held-out episodes >= 200 of at least this
STEADY_SHARE = 0.99


def to_first_solve(records: list[dict], key: str) -> np.ndarray:
    """Per seed, ``key`` (env steps or training seconds) at the first evaluation >= 200; inf where it never got there."""
    return np.array([point[key] if (point := first_solve(record)) else np.inf for record in records], dtype=float)


def median_ratio(numerator: np.ndarray, denominator: np.ndarray) -> float:
    """median(numerator) / median(denominator): inf where the baseline's median never got there, nan where neither did."""
    with np.errstate(invalid="ignore", divide="ignore"):
        return float(np.median(numerator) / np.median(denominator))


def median_ratio_ci(numerator: np.ndarray, denominator: np.ndarray, seed: int = 0) -> tuple[float, float, float]:
    """median(numerator) / median(denominator), with a 95 % percentile-bootstrap CI (each run's seeds resampled
    independently; a seed that never solved counts as infinitely slow, so a bound may be inf)."""
    rng = np.random.default_rng(seed)
    with np.errstate(invalid="ignore", divide="ignore"):
        samples = np.array(
            [
                np.median(rng.choice(numerator, len(numerator))) / np.median(rng.choice(denominator, len(denominator)))
                for _ in range(BOOTSTRAP)
            ]
        )
        point = median_ratio(numerator, denominator)
    samples = samples[~np.isnan(samples)]
    if not len(samples):
        return point, np.nan, np.nan
    with np.errstate(invalid="ignore"):  # interpolating between two infinite samples is nan: take the nearer sample
        bounds = [bound if not np.isnan(bound) else np.percentile(samples, q, method="nearest")
                  for q, bound in zip((2.5, 97.5), np.percentile(samples, [2.5, 97.5]))]  # fmt: skip
    return point, float(bounds[0]), float(bounds[1])


def ratio_text(value: float) -> str:
    return "∞" if np.isinf(value) else "-" if np.isnan(value) else f"{value:.2g}" if value < 10 else f"{value:,.0f}"


def fmt_ratio(point: float, low: float, high: float) -> str:
    return f"{ratio_text(point)} [{ratio_text(low)}, {ratio_text(high)}]"


def short_machine(machine: str) -> str:
    """A kernel build without the kernel version the machines lent here share (``fc-v1782``)."""
    return machine.removeprefix("6.18.44-")


def seeds_text(count: int) -> str:
    return f"{count} seed" if count == 1 else f"{count} seeds"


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
            row_name = f"{called[baseline]}, machine {short_machine(machine)} ({seeds_text(len(records))})"
            lines.append(f"| {row_name} | " + " | ".join(cells) + " |")
    return lines


def plot_band(axis: Any, records: list[dict], key: str, label: str, color: str, style: str) -> None:
    """The mean evaluation curve of the records against ``key`` with its 95 % CI band (log-spaced in seconds)."""
    end = min(record["curve"][-1][key] for record in records)
    if key == "steps":
        grid = np.linspace(0, end, 200)
    else:
        grid = np.geomspace(min(max(record["curve"][1][key], 1e-3) for record in records), end, 200)
    mean, low, high = curve_band(records, key, grid)
    axis.plot(grid, mean, label=label, color=color, linestyle=style)
    axis.fill_between(grid, low, high, alpha=0.2, color=color)


def plot_main(runs: dict[str, list[dict]], path: Path) -> None:
    """Two panels: evaluation return against training CPU seconds (log x; a curve per machine, dashed for all but
    the first) and against env steps (all seeds), with CI bands."""
    figure, axes = plt.subplots(1, 2, figsize=(13, 5))
    for index, name in enumerate(name for name in HEADLINE if name in runs):
        records, color = runs[name], f"C{index}"
        if all(len(record["curve"]) < 2 for record in records):  # random: no training, one evaluation
            mean = float(np.mean([record["final_mean"] for record in records]))
            for axis in axes:
                axis.axhline(mean, color="black", linestyle=":", linewidth=1, label=f"{name} ({len(records)} seeds)")
            continue
        for style, machine in zip(itertools.cycle(("-", "--", "-.", ":")), sorted({machine_of(r) for r in records})):
            group = on_machine(records, machine)
            plot_band(axes[0], group, "train_cpu_s", f"{name}, machine {machine} ({len(group)} seeds)", color, style)
        plot_band(axes[1], records, "steps", f"{name} ({len(records)} seeds)", color, "-")
    axes[0].set_xscale("log")
    axes[0].set_xlabel("training CPU seconds (one core, evaluations excluded; log scale)")
    axes[1].set_xlabel("env steps")
    for axis in axes:
        axis.axhline(SOLVED, color="grey", linestyle="--", linewidth=1)
        axis.set_ylabel("evaluation return (10 fixed-seed episodes)")
        axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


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
        "cores (the baselines of 6.18.44-fc-v1782 ran so beside other work). CPU seconds leave the waiting out; the "
        "seeds that ran the same trajectory twice, here and alone in another benchmark's records (benchmarks/results/"
        "compare), show what sharing added to them otherwise:",
        "",
        *lines,
        "",
    ]


def main_comparison_lines(
    runs: dict[str, list[dict]], out: Path, planned: dict[str, int], reruns: dict[str, list[dict]]
) -> list[str]:
    plot_main(runs, out / "main_curves.png")
    return [
        "## Main comparison: what the package ships against SB3's DDPG and SAC at their full budgets",
        "",
        "Made from the records of `python benchmarks/compare.py --jobs 2 --config benchmarks/configs/main.yml --out "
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


# ------------------------------------------------------------------------------------------------ README headline
#: the main comparison's runs as README's headline names them, in its order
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
    "zeroth_order-seed-report": "ZerothOrder (the seed report's preset: σ 0.5, learning rate 0.01, one episode)",
    "population_es-seed-report": "PopulationES (the seed report's preset: n 10, σ 0.5, one episode)",
    "random": "random actions",
}
README_START = "<!-- headline: written by benchmarks/report.py from benchmarks/results/main; do not edit by hand -->"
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
            f"| {README_NAMES[name]} | {row['seeds']} | {row['final_mean']:.1f} ± {row['final_std']:.1f} "
            f"| {row['iqm']:.1f} {iqm_ci_text(row)} | {row['solved']}/{row['seeds']} | {row['success_rate']:.0%} "
            f"| {fmt(row['solve_steps'])} ({solved_of(runs[name])}) |"
        )
    return lines


def headline_seconds_lines(runs: dict[str, list[dict]]) -> list[str]:
    """Per machine (a column each): the training CPU seconds to the first evaluation >= 200 and for the whole
    budget, medians over the run's seeds there."""
    machines = sorted({machine_of(record) for records in runs.values() for record in records} - {MIXED})
    speed = [machine_conditions(on_machine([r for rs in runs.values() for r in rs], m))["python_ms"] for m in machines]
    lines = [
        "| training CPU s: to the first evaluation ≥ 200 / for the whole budget (median; seeds) | "
        + " | ".join(f"`{short_machine(machine)}`" for machine in machines)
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
        f"∞ on `{short_machine(machine)}`, where half its seeds or more never got there"
        if np.isinf(ratio)
        else f"none on `{short_machine(machine)}`, where neither got there"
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
        per_machine = ", ".join(f"{count} on `{short_machine(machine)}`" for machine, _, count in cpu[SHIPPED[0]])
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
    """README's headline block: who wins on env steps and on CPU seconds, the returns over all seeds, the seconds
    per machine and the ratios with their CIs."""
    names = {name: README_NAMES.get(name, name) for name in runs}
    return [
        README_START,
        *headline_sentences(runs),
        "",
        *headline_returns_lines(runs),
        "",
        "Seconds compare only within a column: the machines lent here differ several-fold in speed, and which "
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


def write_readme_headline(runs: dict[str, list[dict]], readme: Path) -> None:
    """Replace README's headline block (between its markers) with :func:`headline_lines` of ``runs``."""
    text = readme.read_text()
    if README_START not in text or README_END not in text:
        raise SystemExit(f"{readme} has no headline block: put {README_START!r} and {README_END!r} where it goes")
    before, rest = text.split(README_START, 1)
    after = rest.split(README_END, 1)[1]
    readme.write_text(before + "\n".join(headline_lines(runs)) + after)


# ------------------------------------------------------------------------------------------------ presets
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
        "Made from the records of `python benchmarks/compare.py --jobs 2 --config benchmarks/configs/presets.yml "
        "--out benchmarks/results/presets`. The presets are `sb3_gradfree/hyperparams/*.yml` (the constructor "
        "defaults), chosen by `benchmarks/search.py` on seeds 100-102 (benchmarks/results/search/); the seeds "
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


# ------------------------------------------------------------------------------------------------ suite
#: the suite's goal against the zoo's ARS: our CPU seconds at most this share of its (measured here)
SUITE_CPU_SHARE = 0.2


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
        algo = records[0]["algo"] + (" (recommended)" if records[0]["algo"] == recommended else "")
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


def most_seeds_machine(records: list[dict], among: list[dict] | None = None) -> tuple[str, int] | None:
    """The machine that ran most of ``records`` (only machines that also ran one of ``among``, if given), with its
    count; None where there is none (runs resumed on another machine count for none)."""
    counts = Counter(machine_of(record) for record in records if among is None or on_machine(among, machine_of(record)))
    counts.pop(MIXED, None)
    return counts.most_common(1)[0] if counts else None


def seconds_records(records: list[dict], among: list[dict] | None = None) -> tuple[list[dict], str]:
    """The records whose seconds a suite row shows, those of the machine that ran most of its seeds (only machines
    that also ran one of ``among``, if given and any did), and a note that names that machine where other seeds ran
    elsewhere (no records: every seed was resumed on another machine)."""
    most = (among is not None and most_seeds_machine(records, among)) or most_seeds_machine(records)
    if most is None:
        return [], f" ({MIXED})"
    machine, count = most
    if count == len(records):
        return records, ""
    return on_machine(records, machine), f" ({count} of {len(records)} seeds, machine {machine})"


#: the CPU share cell of a run whose env's ARS records were all measured on other machines
OTHER_MACHINE = "other machine"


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
    """The suite's envs (suite.yml's ``envs``) without runs of some algorithm of ours: their presets are not shipped."""
    ours = [spec for spec in config["runs"].values() if spec.get("preset")]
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
        "**Not in the suite yet, without presets** (their searches wait in `benchmarks/long_runs.sh`'s queue: "
        f"docs/modules/presets.md): {'; '.join(pending)}.",
        "",
    ]


def suite_lines(suite: dict[str, list[dict]], config: dict, zoo: dict, planned: dict[str, int]) -> list[str]:
    by_env: dict[str, dict[str, list[dict]]] = defaultdict(dict)
    for name, records in suite.items():
        by_env[records[0]["env"]][name] = records
    lines = [
        "## Suite: the env presets on RL Zoo's control suite and MuJoCo, beside the zoo's ARS",
        "",
        "Made from the records of `python benchmarks/compare.py --jobs 2 --config benchmarks/configs/suite.yml --out "
        'benchmarks/results/suite`. Each run of ours trains with the env\'s preset (`from_preset("auto", env_id)`, '
        "found by `benchmarks/tune.py` on search seeds 100 and up, disjoint from the benchmark seeds: configs/tune.yml) "
        "for its `n_timesteps`, on the benchmark seeds of suite.yml (at least 5 for the algorithm README recommends for "
        "the env, at least 2 for the others: the seeds column); ARS with the zoo's settings runs under the same "
        "protocol. Final: the mean over seeds of each seed's 100 held-out episodes (± the std over seeds). "
        "Threshold: gymnasium's `reward_threshold`, the ARS paper's for MuJoCo (Swimmer 325, Hopper 3120, "
        "HalfCheetah 3430, Walker2d 4390), none for Pendulum; solved: final >= threshold; env steps and training "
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
    return [*lines, ""]


def write_report(
    runs: dict[str, list[dict]],
    out: Path,
    command: str,
    planned: dict[str, int] | None = None,
    studies: dict[str, list[dict]] | None = None,
    claims: list[dict] | None = None,
    notes: str | None = None,
    studies_planned: dict[str, int] | None = None,
    presets: dict[str, list[dict]] | None = None,
    presets_planned: dict[str, int] | None = None,
    main_runs: dict[str, list[dict]] | None = None,
    main_planned: dict[str, int] | None = None,
    suite: tuple[dict[str, list[dict]], dict, dict] | None = None,
) -> Path:
    """REPORT.md and its figures; ``suite``: the suite's records, its config and the zoo's published numbers."""
    out.mkdir(parents=True, exist_ok=True)
    plot_curves(runs, "steps", "env steps", out / "curves_steps.png")
    plot_curves(runs, "train_wall_s", "training wall-clock seconds (evaluations excluded)", out / "curves_wall.png")
    plot_curves(runs, "train_cpu_s", "training CPU seconds (evaluations excluded)", out / "curves_cpu.png")
    plot_finals(runs, out / "final_returns.png")
    rows = [summary_row(name, records) for name, records in runs.items()]
    record_sets = [records for records in (runs, studies, presets, main_runs, suite[0] if suite else None) if records]
    newest = max(
        (record for records in record_sets for group in records.values() for record in group), key=lambda r: r.get("date", "")
    )
    lines: list[str] = [
        "# Benchmark report: LunarLanderContinuous-v3 and the env suite",
        "",
        f"Produced by `{command}` from the records of `benchmarks/compare.py` (one gzip'd JSON per run).  ",
        machines_line(*record_sets) + "  ",
        "Versions of the newest record: " + ", ".join(f"{k} {v}" for k, v in newest["versions"].items()) + "  ",
        f"Solved on LunarLanderContinuous-v3 = mean return >= {SOLVED:.0f} (the suite's thresholds: its section). "
        f"Energy assumes {WATTS_PER_CORE:.0f} W per busy core (not measured).",
        "",
    ]
    if main_runs:
        lines += main_comparison_lines(main_runs, out, main_planned or {}, runs)
    if presets:
        lines += presets_lines(presets, out, presets_planned or {})
    if suite and suite[0]:
        lines += suite_lines(*suite, planned_seeds(suite[1]))
    if main_runs or presets:
        lines += [
            "## History: the side-by-side comparison before the presets (the seed report's settings, DDPG at 60k "
            "and SAC at 50k env steps, ARS)",
            "",
        ]
    lines += incomplete_lines(runs, planned or {}, "the config")
    lines += table_lines(rows)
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
    lines += [*equal_cpu_lines(runs), ""]
    if studies:
        lines += studies_lines(studies, claims or [], out, studies_planned or {})
    if notes:
        lines += [notes.strip(), ""]
    report = out / "REPORT.md"
    report.write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps(rows, indent=1) + "\n")
    return report


def planned_seeds(config: dict) -> dict[str, int]:
    """How many seeds each run of a config plans (a run may list its own)."""
    return {name: len(spec.get("seeds", config["seeds"])) for name, spec in config["runs"].items()}


def shown(path: Path) -> str:
    """A path as the reproducing command should show it: relative to the repository when inside it."""
    try:
        return str(path.resolve().relative_to(ROOT.parent))
    except ValueError:
        return str(path)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--results", type=Path, default=ROOT / "results" / "compare")
    parser.add_argument("--out", type=Path, default=ROOT / "results")
    parser.add_argument("--config", type=Path, default=ROOT / "configs" / "compare.yml", help="to list runs not done yet")
    parser.add_argument("--studies", type=Path, default=ROOT / "results" / "studies", help="records of studies.yml")
    parser.add_argument("--studies-config", type=Path, default=ROOT / "configs" / "studies.yml")
    parser.add_argument("--presets", type=Path, default=ROOT / "results" / "presets", help="records of presets.yml")
    parser.add_argument("--presets-config", type=Path, default=ROOT / "configs" / "presets.yml")
    parser.add_argument("--main", type=Path, default=ROOT / "results" / "main", help="records of main.yml")
    parser.add_argument("--main-config", type=Path, default=ROOT / "configs" / "main.yml")
    parser.add_argument("--suite", type=Path, default=ROOT / "results" / "suite", help="records of suite.yml")
    parser.add_argument("--suite-config", type=Path, default=ROOT / "configs" / "suite.yml")
    parser.add_argument("--zoo", type=Path, default=ROOT / "configs" / "zoo_ars.yml", help="the zoo's published ARS")
    parser.add_argument("--claims", type=Path, default=ROOT / "configs" / "claims.yml")
    parser.add_argument("--notes", type=Path, default=ROOT / "configs" / "report_notes.md", help="discussion, appended")
    parser.add_argument("--readme", type=Path, help="a README whose headline block to rewrite from --main's records")
    args = parser.parse_args()
    runs = load(args.results)
    if not runs:
        raise SystemExit(f"no records in {args.results}: run benchmarks/compare.py first")
    config = yaml.safe_load(args.config.read_text())
    planned = planned_seeds(config)
    runs = {name: runs[name] for name in sorted(runs, key=list(config["runs"]).index)} if set(runs) <= set(planned) else runs
    studies = load(args.studies) if args.studies.is_dir() else {}
    studies_config = yaml.safe_load(args.studies_config.read_text())
    if set(studies) <= set(studies_config["runs"]):
        studies = {name: studies[name] for name in sorted(studies, key=list(studies_config["runs"]).index)}  # config order
    studies_planned = planned_seeds(studies_config)
    presets = load(args.presets) if args.presets.is_dir() else {}
    presets_config = yaml.safe_load(args.presets_config.read_text())
    if set(presets) <= set(presets_config["runs"]):
        presets = {name: presets[name] for name in sorted(presets, key=list(presets_config["runs"]).index)}
    main_runs = load(args.main) if args.main.is_dir() else {}
    main_config = yaml.safe_load(args.main_config.read_text())
    main_runs = {name: main_runs[name] for name in main_config["runs"] if name in main_runs}  # config order
    suite_runs = load(args.suite) if args.suite.is_dir() else {}
    suite = (suite_runs, yaml.safe_load(args.suite_config.read_text()), yaml.safe_load(args.zoo.read_text()))
    claims = yaml.safe_load(args.claims.read_text())["claims"]
    notes = args.notes.read_text() if args.notes.exists() else None
    command = (
        f"python benchmarks/report.py --results {shown(args.results)} --studies {shown(args.studies)} "
        f"--presets {shown(args.presets)} --main {shown(args.main)} --suite {shown(args.suite)} --out {shown(args.out)}"
    )
    report = write_report(
        runs,
        args.out,
        command,
        planned,
        studies,
        claims,
        notes,
        studies_planned,
        presets,
        planned_seeds(presets_config),
        main_runs,
        planned_seeds(main_config),
        suite,
    )
    print(f"wrote {report}")
    if args.readme and main_runs:
        write_readme_headline(main_runs, args.readme)
        print(f"wrote the headline block of {args.readme}")


if __name__ == "__main__":
    main()
