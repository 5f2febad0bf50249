"""Turn the records of benchmarks/compare.py into REPORT.md with PNG figures.

Usage::

    python benchmarks/report.py                                   # benchmarks/results/compare -> benchmarks/results/
    python benchmarks/report.py --results /tmp/quick --out /tmp/quick-report

Statistics, per run setting (one record per seed):

- final return: mean +/- std over seeds of each seed's 100-episode mean; IQM (interquartile mean over seeds) with a
  95 % percentile-bootstrap CI (2,000 resamples of the seeds, as rliable's IQM on one task);
- success rate: share of the final episodes with return >= 200, pooled over seeds; solved: seeds whose final mean
  is >= 200;
- time to first solve: the first periodic evaluation (10 episodes) with mean >= 200, in env steps and in training
  wall / CPU seconds (evaluation time excluded); median over the seeds that got there;
- energy: training CPU seconds x WATTS_PER_CORE (an assumption, stated in the report; no power was measured).
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import yaml

ROOT = Path(__file__).resolve().parent
SOLVED = 200.0
WATTS_PER_CORE = 10.0  # assumption: a busy server core draws about 10 W (no measurement)
BOOTSTRAP = 2_000


def load(results: Path) -> dict[str, list[dict]]:
    runs: dict[str, list[dict]] = defaultdict(list)
    for path in sorted(results.glob("*.json")):
        record = json.loads(path.read_text())
        runs[record["name"]].append(record)
    return dict(runs)


def iqm(values: np.ndarray) -> float:
    low, high = np.percentile(values, [25, 75])
    middle = values[(values >= low) & (values <= high)]
    return float(middle.mean())


def bootstrap_ci(values: np.ndarray, statistic, seed: int = 0) -> tuple[float, float]:
    if len(values) < 2:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    samples = [statistic(rng.choice(values, size=len(values), replace=True)) for _ in range(BOOTSTRAP)]
    low, high = np.percentile(samples, [2.5, 97.5])
    return float(low), float(high)


def first_solve(record: dict) -> dict | None:
    return next((point for point in record["curve"] if point["mean"] >= SOLVED), None)


def summary_row(name: str, records: list[dict]) -> dict:
    finals = np.array([record["final_mean"] for record in records])
    episodes = np.concatenate([record["final_returns"] for record in records])
    solves = [point for point in map(first_solve, records) if point is not None]
    cpu = np.array([record["train_cpu_s"] for record in records])
    return {
        "name": name,
        "seeds": len(records),
        "env_steps": int(np.median([record["env_steps"] for record in records])),
        "final_mean": float(finals.mean()),
        "final_std": float(finals.std()),
        "iqm": iqm(finals),
        "iqm_ci": bootstrap_ci(finals, iqm),
        "success_rate": float((episodes >= SOLVED).mean()),
        "solved": int((finals >= SOLVED).sum()),
        "solve_steps": float(np.median([p["steps"] for p in solves])) if solves else None,
        "solve_wall_s": float(np.median([p["train_wall_s"] for p in solves])) if solves else None,
        "solve_cpu_s": float(np.median([p["train_cpu_s"] for p in solves])) if solves else None,
        "train_wall_s": float(np.median([record["train_wall_s"] for record in records])),
        "train_cpu_s": float(np.median(cpu)),
        "energy_wh": float(np.median(cpu)) * WATTS_PER_CORE / 3600,
    }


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
    bands = [bootstrap_ci(column[~np.isnan(column)], np.mean) if (~np.isnan(column)).sum() > 1 else (np.nan, np.nan)
             for column in table.T]
    return mean, np.array([band[0] for band in bands]), np.array([band[1] for band in bands])


def plot_curves(runs: dict[str, list[dict]], x_key: str, label: str, path: Path) -> None:
    figure, axis = plt.subplots(figsize=(8, 5))
    for name, records in runs.items():
        if all(len(record["curve"]) < 2 for record in records):
            continue
        end = min(record["curve"][-1][x_key] for record in records)  # the range every seed covers
        grid = np.linspace(0, end, 100)
        mean, low, high = curve_band(records, x_key, grid)
        axis.plot(grid, mean, label=f"{name} ({len(records)} seeds)")
        axis.fill_between(grid, low, high, alpha=0.2)
    axis.axhline(SOLVED, color="grey", linestyle="--", linewidth=1)
    axis.set_xlabel(label)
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


def write_report(runs: dict[str, list[dict]], out: Path, command: str, planned: dict[str, int] | None = None) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    plot_curves(runs, "steps", "env steps", out / "curves_steps.png")
    plot_curves(runs, "train_wall_s", "training wall-clock seconds (evaluations excluded)", out / "curves_wall.png")
    plot_curves(runs, "train_cpu_s", "training CPU seconds (evaluations excluded)", out / "curves_cpu.png")
    plot_finals(runs, out / "final_returns.png")
    rows = [summary_row(name, records) for name, records in runs.items()]
    some = next(iter(runs.values()))[0]
    lines: list[str] = [
        "# Benchmark report: LunarLanderContinuous-v3",
        "",
        f"Produced by `{command}` from the records of `benchmarks/compare.py` (one JSON per run).  ",
        f"Machine: {some['machine']}; versions: " + ", ".join(f"{k} {v}" for k, v in some["versions"].items()) + "  ",
        f"Solved = mean return >= {SOLVED:.0f}. Energy assumes {WATTS_PER_CORE:.0f} W per busy core (not measured).",
        "",
    ]
    missing = [f"{name} ({count - len(runs.get(name, []))} of {count} seeds)" for name, count in (planned or {}).items()
               if len(runs.get(name, [])) < count]
    if missing:
        lines += [f"**Incomplete: runs of the config without records yet:** {', '.join(missing)}.", ""]
    lines += [
        "| run | seeds | env steps | final mean ± std | IQM [95% CI] | success rate | solved | steps / wall s / CPU s "
        "to first solve | train wall s | train CPU s | energy Wh |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for row in rows:
        low, high = row["iqm_ci"]
        lines.append(
            f"| {row['name']} | {row['seeds']} | {row['env_steps']:,} | {row['final_mean']:.1f} ± {row['final_std']:.1f} "
            f"| {row['iqm']:.1f} [{low:.1f}, {high:.1f}] | {row['success_rate']:.0%} | {row['solved']}/{row['seeds']} "
            f"| {fmt(row['solve_steps'])} / {fmt(row['solve_wall_s'])} / {fmt(row['solve_cpu_s'])} "
            f"| {row['train_wall_s']:,.0f} | {row['train_cpu_s']:,.0f} | {row['energy_wh']:.2f} |"
        )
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
        per_seed = ", ".join(f"seed {r['seed']}: {r['final_mean']:.1f}" for r in sorted(records, key=lambda r: r["seed"]))
        lines.append(f"- {name}: {per_seed}")
    report = out / "REPORT.md"
    report.write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps(rows, indent=1) + "\n")
    return report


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
    args = parser.parse_args()
    runs = load(args.results)
    if not runs:
        raise SystemExit(f"no records in {args.results}: run benchmarks/compare.py first")
    config = yaml.safe_load(args.config.read_text())
    planned = {name: len(config["seeds"]) for name in config["runs"]}
    command = f"python benchmarks/report.py --results {shown(args.results)} --out {shown(args.out)}"
    print(f"wrote {write_report(runs, args.out, command, planned)}")


if __name__ == "__main__":
    main()
