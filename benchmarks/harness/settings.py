"""A benchmark config (benchmarks/configs/*.yml) read into runs: each run's env, budget, preset, torch threads,
seeds, and the key that names its settings (records and checkpoints of another key are not this run's)."""

from __future__ import annotations

import hashlib
import inspect
import json
from pathlib import Path

import yaml

from sb3_gradfree import ALGORITHMS
from sb3_gradfree.hyperparams import load_preset, preset_names

#: the benchmarks folder
ROOT = Path(__file__).resolve().parents[1]


DEFAULT_CONFIG = ROOT / "configs" / "compare.yml"


DEFAULT_OUT = ROOT / "results" / "compare"


#: the algorithms that learn from a replay buffer (SB3's off-policy ones)
OFF_POLICY = ("ddpg", "sac")


OURS = tuple(ALGORITHMS)


def with_defaults_of(algo: str, made: dict, reference: dict) -> dict:
    """``made`` (the settings a run or a search trained) with the constructor default of each parameter that
    ``reference`` spells and ``made`` leaves out: a parameter added to the algorithm since trained what its default
    does."""
    defaults = {name: p.default for name, p in inspect.signature(ALGORITHMS[algo].__init__).parameters.items()}
    return {**{key: defaults[key] for key in reference if key not in made and key in defaults}, **made}


#: other libraries' implementations (benchmarks/harness/peers.py), run under the same protocol; without checkpoints
PEERS = ("evotorch_pgpe",)


DEFAULT_CHECKPOINT_EVERY_SECONDS = 600


def load_config(path: Path, quick: bool) -> dict:
    config = yaml.safe_load(path.read_text())
    if quick:
        quick_settings = config["quick"]
        config["seeds"] = quick_settings["seeds"]
        config["evaluation"].update(quick_settings["evaluation"])
        config["checkpoint_every_seconds"] = quick_settings.get("checkpoint_every_seconds", 1)
        for spec in config["runs"].values():
            spec["budget_steps"] = quick_settings["budget_steps"][spec["algo"]]
            spec.pop("evaluation", None)  # the quick evaluation settings apply to every run
            spec.pop("seeds", None)  # and the quick seeds
            if "budget_iterations" in spec:
                spec["budget_iterations"] = quick_settings["budget_iterations"]
            if "learning_starts" in spec.get("hyperparams", {}):
                spec["hyperparams"]["learning_starts"] = quick_settings["learning_starts"]
    for name, spec in config["runs"].items():
        if "budget_steps" not in spec:
            spec["budget_steps"] = run_preset(config, name)["n_timesteps"]
    return config


def run_preset(config: dict, name: str) -> dict:
    """The package preset a run of ours trains with (``preset: auto``: the one named after the run's env; a
    benchmark never falls back to the defaults)."""
    spec = config["runs"][name]
    preset = spec.get("preset")
    if spec["algo"] not in OURS or preset is None:
        raise SystemExit(f"run {name}: budget_steps is missing (only a run of ours with a preset may take its n_timesteps)")
    if preset == "auto":
        preset = run_env(config, name)
        if preset not in preset_names(spec["algo"]):
            raise SystemExit(f"run {name}: {spec['algo']} has no preset for {preset}")
    return load_preset(spec["algo"], preset)


def run_env(config: dict, name: str) -> str:
    """The env id of a run: its own ``env``, else the config's."""
    return config["runs"][name].get("env", config.get("env"))


def torch_threads(config: dict, name: str, seed: int) -> int:
    """The torch threads of a run's seed: the config's ``threads`` (1), or the run's ``threads_by_seed`` entry (a seed
    that would take too long on one thread; its seconds then compare with no seed of one thread)."""
    return int(config["runs"][name].get("threads_by_seed", {}).get(seed, config.get("threads", 1)))


def run_key(config: dict, name: str, seed: int, seeds: list[int] | None = None) -> str:
    """What makes a run this run: a checkpoint of other settings is never resumed. The run's list of seeds is not
    one of its settings: adding seeds to a run keeps the checkpoints of the seeds it had (``seeds``: the key as it was
    computed before, with that list)."""
    spec = {key: value for key, value in config["runs"][name].items() if key not in ("seeds", "threads_by_seed")}
    if seeds is not None:
        spec["seeds"] = seeds
    settings = {
        "spec": spec,
        "evaluation": config["evaluation"],
        "env": run_env(config, name),
        "seed": seed,
        "threads": torch_threads(config, name, seed),
    }
    if spec["algo"] in OURS and "preset" in spec:  # a changed preset makes another run
        settings["preset"] = run_preset(config, name)
    return hashlib.sha256(json.dumps(settings, sort_keys=True, default=str).encode()).hexdigest()[:20]


def planned_runs(config: dict, only: list[str] | None, seeds: list[int] | None) -> list[tuple[str, int]]:
    names = only or list(config["runs"])
    unknown = sorted(set(names) - set(config["runs"]))
    if unknown:
        raise SystemExit(f"--only: unknown runs {unknown}; accepted: {', '.join(config['runs'])}")
    # a run may have its own seeds (e.g. ablations on fewer seeds than the main runs); --seeds picks among them, in
    # its order
    planned = []
    for name in names:
        own = config["runs"][name].get("seeds", config["seeds"])
        picked = own if seeds is None else [seed for seed in dict.fromkeys(seeds) if seed in own]
        planned += [(name, seed) for seed in picked]
    return planned
