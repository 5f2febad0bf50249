"""The report's PNG figures: learning curves with 95 % bootstrap bands over seeds, final returns, the seminar report's
training curves."""

from __future__ import annotations

import itertools
import warnings
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from benchmarks.report.machines import (
    machine_of,
    on_machine,
)
from benchmarks.report.results_table import as_shipped
from benchmarks.report.statistics import (
    SOLVED,
    bootstrap_bands,
)


def curve_band(records: list[dict], x_key: str, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean and 95 % bootstrap CI over seeds of the evaluation curves, interpolated (step-wise) on ``grid``."""
    curves = []
    for record in records:
        xs = np.array([point[x_key] for point in record["curve"]])
        ys = np.array([point["mean"] for point in record["curve"]])
        index = np.clip(np.searchsorted(xs, grid, side="right") - 1, 0, len(ys) - 1)
        curves.append(np.where(grid <= xs[-1], ys[index], np.nan))
    table = np.array(curves)
    with warnings.catch_warnings():  # a column without values (no seed got there) has no mean: NaN, not a warning
        warnings.simplefilter("ignore", RuntimeWarning)
        mean = np.nanmean(table, axis=0)
        if len(records) < 2:
            return mean, np.full_like(mean, np.nan), np.full_like(mean, np.nan)
        low, high = bootstrap_bands(table, lambda scores: np.nanmean(scores, axis=0))
    few = (~np.isnan(table)).sum(axis=0) < 2
    return mean, np.where(few, np.nan, low), np.where(few, np.nan, high)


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


def plot_training_curves(runs: dict[str, list[dict]], title: str, names: list[str], path: Path) -> None:
    """The seminar report's figures: iteration reward against iteration, mean and 95 % bootstrap CI over seeds."""
    figure, axis = plt.subplots(figsize=(7, 4))
    for name in names:
        records = [r for r in runs.get(name, []) if r.get("train_curve")]
        if not records:
            continue
        length = min(len(r["train_curve"]) for r in records)
        table = np.array([[p["reward"] for p in r["train_curve"][:length]] for r in records])
        bands = np.array(bootstrap_bands(table)).T if len(records) > 1 else None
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


def plot_main(runs: dict[str, list[dict]], names: tuple[str, ...], path: Path) -> None:
    """Two panels (a curve per run of ``names``, in that order): evaluation return against training CPU seconds (log
    x; a curve per machine, dashed for all but the first) and against env steps (all seeds), with CI bands."""
    figure, axes = plt.subplots(1, 2, figsize=(13, 5))
    for index, name in enumerate(name for name in names if name in runs):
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


def curve_runs(runs: dict[str, list[dict]]) -> dict[str, list[dict]]:
    """An env panel's runs: per algorithm of ours, its longest run of the preset as shipped with at least 5 seeds."""
    longest: dict[str, list[dict]] = {}
    for records in runs.values():
        algo = records[0]["algo"]
        if algo == "ars" or len(records) < 5 or not as_shipped(records):
            continue
        if algo not in longest or records[0]["settings"]["budget_steps"] > longest[algo][0]["settings"]["budget_steps"]:
            longest[algo] = records
    return longest


def plot_suite_curves(grouped: dict[str, dict[str, list[dict]]], zoo: dict, path: Path) -> None:
    """One panel per env: each algorithm's run of its preset as shipped with at least 5 seeds (its longest budget),
    mean and 95 % bootstrap band over seeds against env steps, with RL Zoo's published ARS final (solid) and the
    threshold (dashed). A run that changes its preset measures a variant: the suite tables show it, not the panel."""
    from benchmarks.report.statistics import threshold

    envs = list(grouped)
    columns = 3
    rows = -(-len(envs) // columns)
    figure, axes = plt.subplots(rows, columns, figsize=(5 * columns, 3.4 * rows), squeeze=False)
    for axis, env_id in zip(axes.flat, envs):
        for algo, records in sorted(curve_runs(grouped[env_id]).items()):
            end = min(record["curve"][-1]["steps"] for record in records)
            grid = np.linspace(0, end, 200)
            mean, low, high = curve_band(records, "steps", grid)
            axis.plot(grid, mean, label=f"{algo} ({len(records)} seeds)")
            axis.fill_between(grid, low, high, alpha=0.2)
        if env_id in zoo["envs"]:
            axis.axhline(zoo["envs"][env_id]["mean"], color="black", linewidth=1, label="RL Zoo's ARS (published)")
        if (solved := threshold(env_id)) is not None:
            axis.axhline(solved, color="grey", linestyle="--", linewidth=1, label="threshold")
        axis.set_title(env_id, fontsize=9)
        axis.set_xlabel("env steps", fontsize=8)
        axis.tick_params(labelsize=7)
        axis.legend(fontsize=6)
    for axis in axes.flat[len(envs) :]:
        axis.axis("off")
    figure.tight_layout()
    figure.savefig(path, dpi=80)
    plt.close(figure)
