"""README's results table: per env, the recommended algorithm's final return over its benchmark seeds at its longest
budget, beside the reference it is compared with (SB3's SAC on LunarLanderContinuous-v3, RL Zoo's published ARS
elsewhere). Written between README's results markers, never by hand.

The recommendation rule: the algorithm with the best mean final over the benchmark seeds among those with at least
:data:`CANDIDATE_SEEDS` seeds at their preset's budget (:func:`recommended_by_records`); suite.yml's ``recommended``
must agree (a results test checks it).
"""

from __future__ import annotations

import json
from collections import defaultdict
from functools import cache
from pathlib import Path

import numpy as np

from benchmarks.harness.settings import with_defaults_of
from benchmarks.report.evidence import FOOTNOTE, MARK, mark
from benchmarks.report.statistics import threshold

RESULTS_START = "<!-- results: written by python -m benchmarks.report; do not edit by hand -->"
RESULTS_END = "<!-- /results -->"
#: seeds a run needs to be a candidate of the recommendation rule
CANDIDATE_SEEDS = 5
#: the class names of the algorithms, for the table
CLASS_NAMES = {
    "zeroth_order": "ZerothOrder",
    "population_es": "PopulationES",
    "cem": "CEM",
    "pgpe": "PGPE",
    "cmaes": "CMAES",
    "snes": "SNES",
}


def steps_text(steps: float) -> str:
    """Env steps as README writes budgets: 2M, 12.5M, 500k."""
    if steps >= 1e6:
        return f"{steps / 1e6:.3g}M"
    return f"{steps / 1e3:.3g}k"


def predates_stored_presets(record: dict) -> bool:
    """Whether a record of a run with a preset was made before records stored the preset they trained."""
    return "preset_hyperparams" not in record and "preset" in record["settings"]


def at_preset_budget(records: list[dict]) -> bool:
    """Whether a suite run trains for its preset's budget, neither longer (a run at a reference budget) nor shorter (a
    preset whose budget has grown since): the preset's ``n_timesteps`` (``DEFAULT_TIMESTEPS`` where it names none) as
    shipped now, else as the run recorded it. A record from before records stored their preset ran its budget then; a
    run that names no preset is at its env's preset budget where its algorithm ships one (see :func:`shipped_preset`)."""
    from sb3_gradfree.hyperparams import DEFAULT_TIMESTEPS

    record = records[0]
    if predates_stored_presets(record):
        return True
    preset = shipped_preset(records) or record.get("preset_hyperparams")
    if preset is None:  # a run of ours that names no preset, on an env the algorithm ships none for
        return False
    return record["settings"]["budget_steps"] == preset.get("n_timesteps", DEFAULT_TIMESTEPS)


#: hyperparameters a suite run may set and still be its preset as shipped: where training steps its envs
SHIPPED_OVERRIDES = {"evaluator"}


@cache
def preset_text(algo: str, name: str) -> str | None:
    """The shipped preset as JSON (cached; a fresh dict per caller), None where the algorithm ships none by that name."""
    from sb3_gradfree.hyperparams import load_preset

    try:
        return json.dumps(load_preset(algo, name))
    except ValueError:  # load_preset's unknown preset name
        return None


def shipped_preset(records: list[dict]) -> dict | None:
    """The preset a suite run of ours trained, as the package ships it now (None: no preset, or not ours). A run that
    names no preset trained the constructor's defaults with its own hyperparameters, as ``from_preset`` trains the
    defaults with the preset's: its reference is the preset of its env, and it is that preset where the two agree."""
    record = records[0]
    if record["algo"] not in CLASS_NAMES:
        return None
    if predates_stored_presets(record):
        return None
    name = record["settings"].get("preset", "auto")
    text = preset_text(record["algo"], record["env"] if name == "auto" else name)
    return None if text is None else json.loads(text)


def changes(records: list[dict]) -> dict:
    """What a suite run trained differently from its preset as shipped now: its own hyperparameters (``evaluator``
    aside), and the values it was made with where the shipped preset has changed since (the budget aside), under the
    parameters' current names."""
    from sb3_gradfree.algorithms import registered

    overrides = {k: v for k, v in records[0]["settings"].get("hyperparams", {}).items() if k not in SHIPPED_OVERRIDES}
    shipped = shipped_preset(records)
    if shipped is None:
        return overrides
    current = registered()[records[0]["algo"]].with_current_names  # presets may spell a renamed parameter either way
    made = flat(json.loads(json.dumps({**current(records[0].get("preset_hyperparams", {})), **current(overrides)})))
    shipped = flat(json.loads(json.dumps(current(shipped))))  # through JSON: tuples as lists
    made = with_defaults_of(records[0]["algo"], made, shipped)
    keys = sorted((set(made) | set(shipped)) - {"n_timesteps"})
    return {key: made.get(key) for key in keys if made.get(key) != shipped.get(key)}


def flat(hyperparams: dict, prefix: str = "") -> dict:
    """A preset's values with those of a nested dict (``policy_kwargs``) under dotted names, so that a change names
    the entries that differ."""
    entries: dict = {}
    for key, value in hyperparams.items():
        if isinstance(value, dict):
            entries.update(flat(value, f"{prefix}{key}."))
        else:
            entries[f"{prefix}{key}"] = value
    return entries


def as_shipped(records: list[dict]) -> bool:
    """Whether a suite run trained its preset as shipped now (a run that differs measures a variant)."""
    return not changes(records)


def by_env(suite: dict[str, list[dict]]) -> dict[str, dict[str, list[dict]]]:
    grouped: dict[str, dict[str, list[dict]]] = defaultdict(dict)
    for name, records in suite.items():
        grouped[records[0]["env"]][name] = records
    return grouped


def recommended_by_records(runs: dict[str, list[dict]]) -> str | None:
    """The algorithm of ours with the best mean final over the benchmark seeds, among the runs at their presets'
    budgets with at least :data:`CANDIDATE_SEEDS` seeds (None: no candidate). An algorithm with several such runs
    (its preset trained on another engine backend) stands by the one with the most seeds, the first of equals."""
    candidates: dict[str, list[dict]] = {}
    for records in runs.values():
        algo = records[0]["algo"]
        candidate = algo in CLASS_NAMES and at_preset_budget(records) and as_shipped(records)
        if candidate and len(records) >= max(CANDIDATE_SEEDS, len(candidates.get(algo, [])) + 1):
            candidates[algo] = records
    means = {algo: float(np.mean([record["final_mean"] for record in records])) for algo, records in candidates.items()}
    return max(means, key=means.__getitem__) if means else None


def longest_run(runs: dict[str, list[dict]], algo: str) -> list[dict]:
    """The records of ``algo``'s run of its preset as shipped with the largest budget among those with at least
    CANDIDATE_SEEDS seeds."""
    runs_of = [
        records
        for records in runs.values()
        if records[0]["algo"] == algo and len(records) >= CANDIDATE_SEEDS and as_shipped(records)
    ]
    return max(runs_of, key=lambda records: records[0]["settings"]["budget_steps"])


def row(env_id: str, algo: str, records: list[dict], reference: str) -> str:
    finals = np.array([record["final_mean"] for record in records])
    solved = threshold(env_id)
    solved_cell = "-" if solved is None else f"{int((finals >= solved).sum())}/{len(finals)}"
    budget = steps_text(records[0]["settings"]["budget_steps"])
    final = f"{finals.mean():.1f} ± {finals.std():.1f} ({len(finals)})"
    return f"| {env_id} | {CLASS_NAMES[algo]}{mark(records)} | {budget} | {final} | {solved_cell} | {reference} |"


def lander_row(main: dict[str, list[dict]]) -> list[str]:
    """LunarLanderContinuous-v3 from the main comparison: the best default by mean final, against SB3's SAC."""
    ours = {name: main[name] for name in CLASS_NAMES if name in main}
    if not ours or "sac-zoo" not in main:
        return []
    best = max(ours, key=lambda name: np.mean([record["final_mean"] for record in ours[name]]))
    sac = np.array([record["final_mean"] for record in main["sac-zoo"]])
    sac_steps = steps_text(main["sac-zoo"][0]["settings"]["budget_steps"])
    reference = f"SB3 SAC {sac.mean():.1f} ± {sac.std():.1f} ({len(sac)} seeds, {sac_steps})"
    return [row("LunarLanderContinuous-v3", best, ours[best], reference)]


def results_lines(suite: dict[str, list[dict]], config: dict, zoo: dict, main: dict[str, list[dict]]) -> list[str]:
    grouped = by_env(suite)
    lines = [
        RESULTS_START,
        "| env | recommended | env steps | final return (seeds) | seeds ≥ threshold | reference |",
        "|---|---|---:|---:|---:|---|",
        *lander_row(main),
    ]
    for env_id in config["envs"]:
        algo = config["recommended"].get(env_id)
        if algo is None or env_id not in grouped:
            continue
        published = zoo["envs"].get(env_id)
        reference = "-" if published is None else (
            f"RL Zoo's ARS {published['mean']:.1f} ({steps_text(published['n_timesteps'])}, one run)"
        )  # fmt: skip
        lines.append(row(env_id, algo, longest_run(grouped[env_id], algo), reference))
    marked = any(f" {MARK} |" in line for line in lines[3:])
    lines += [
        "",
        *([FOOTNOTE, ""] if marked else []),
        "Final return: the mean ± std over the benchmark seeds of each seed's 100 held-out episodes; threshold: "
        "gymnasium's, the ARS paper's for MuJoCo. Recommended: the best mean over at least 5 benchmark seeds at the "
        "presets' budgets; shown at its longest budget. Every row, the other algorithms and the machines: "
        "[benchmarks](docs/benchmarks.md).",
        RESULTS_END,
    ]
    return lines


def write_between(path: Path, start: str, end: str, lines: list[str]) -> None:
    """Replace the block between ``start`` and ``end`` (markers included) in ``path`` with ``lines``."""
    text = path.read_text()
    if start not in text or end not in text:
        raise SystemExit(f"{path} has no block {start!r} ... {end!r}: put the two markers where it goes")
    before, rest = text.split(start, 1)
    path.write_text(before + "\n".join(lines) + rest.split(end, 1)[1])
