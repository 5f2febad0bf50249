"""The report's statistics over seeds: thresholds, first solves, the row of a run setting, ratios and bootstrap CIs.

Per run setting (one record per seed):

- final return: mean +/- std over seeds of each seed's 100-episode mean; IQM (interquartile mean over seeds,
  rliable's ``aggregate_iqm``: the mean after trimming a quarter of the seeds at each end) with a 95 % percentile-
  bootstrap CI (rliable's ``get_interval_estimates``, 2,000 resamples of the seeds);
- success rate: share of the final episodes with return >= the threshold, pooled over seeds; solved: seeds whose
  final mean is >= the threshold;
- time to first solve: the first periodic evaluation (10 episodes) with mean >= the threshold, in env steps and in
  training wall / CPU seconds (evaluation time excluded); median over the seeds that got there;
- energy: training CPU seconds x WATTS_PER_CORE (an assumption, stated in the report; no power was measured).
"""

from __future__ import annotations

import warnings
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from rliable import library, metrics

from benchmarks.harness.records import read_record, record_files
from benchmarks.report.machines import (
    MIXED,
    machine_conditions,
    split_by_machine,
)

SOLVED = 200.0


#: the ARS paper's thresholds for the MuJoCo tasks (Mania et al., 2018, https://arxiv.org/abs/1803.07055, Table 1)
ARS_THRESHOLDS = {
    "Swimmer-v5": 325.0,
    "Hopper-v5": 3120.0,
    "HalfCheetah-v5": 3430.0,
    "Walker2d-v5": 4390.0,
    "Ant-v5": 3580.0,
}


WATTS_PER_CORE = 10.0  # assumption: a busy server core draws about 10 W (no measurement)


BOOTSTRAP = 2_000


def load(results: Path) -> dict[str, list[dict]]:
    runs: dict[str, list[dict]] = defaultdict(list)
    for path in record_files(results):
        record = read_record(path)
        runs[record["name"]].append(record)
    return dict(runs)


def planned_seeds(config: dict) -> dict[str, int]:
    """How many seeds each run of a config plans (a run may list its own)."""
    return {name: len(spec.get("seeds", config["seeds"])) for name, spec in config["runs"].items()}


def iqm(values: np.ndarray) -> float:
    """rliable's interquartile mean: the mean of the values left after trimming a quarter at each end."""
    return float(metrics.aggregate_iqm(np.asarray(values, dtype=float)))


def bootstrap_ci(values: np.ndarray, statistic: Callable[[np.ndarray], float], seed: int = 0) -> tuple[float, float]:
    """95 % percentile-bootstrap CI of ``statistic`` over the values (the seeds), rliable's (NaN for fewer than two)."""
    if len(values) < 2:
        return float("nan"), float("nan")
    low, high = bootstrap_bands(np.asarray(values, dtype=float)[:, None], lambda scores: [statistic(scores)], seed)
    return float(low[0]), float(high[0])


def bootstrap_bands(
    table: np.ndarray, statistic: Callable[[np.ndarray], Any] = lambda scores: np.mean(scores, axis=0), seed: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """95 % percentile-bootstrap CIs of ``statistic`` per column of ``table`` (seeds x points), each column's seeds
    resampled independently (rliable's stratified bootstrap, a column being its task): a curve's band in one call."""
    # rliable 1.2's StratifiedBootstrap draws its resamples from numpy's global RNG (not from random_state): seed that,
    # and give it back as it was, so that a report is the same on every run
    state = np.random.get_state()
    np.random.seed(seed)
    try:
        with warnings.catch_warnings():  # arch warns that a RandomState is deprecated: rliable 1.2 passes one
            warnings.simplefilter("ignore", FutureWarning)
            _, intervals = library.get_interval_estimates(
                {"runs": table},
                lambda scores: np.asarray(statistic(scores), dtype=float),
                reps=BOOTSTRAP,
                random_state=np.random.RandomState(seed),
            )
    finally:
        np.random.set_state(state)
    return intervals["runs"][0], intervals["runs"][1]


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


def seed_of(record: dict) -> int:
    return record["seed"]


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
