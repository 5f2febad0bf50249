"""One run (one setting x one seed) under the protocol, resumed from its last checkpoint: its record."""

from __future__ import annotations

import resource
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.harness.checkpoints import CheckpointStore
from benchmarks.harness.models import build_model, extra_callbacks
from benchmarks.harness.protocol import PAUSED_EXIT, PauseRequest, Protocol, cpu_seconds, evaluate, protocol_callback
from benchmarks.harness.provenance import provenance
from benchmarks.harness.resume import checkpoint_folder, note, resume, rng_state
from benchmarks.harness.settings import (
    DEFAULT_CHECKPOINT_EVERY_SECONDS,
    OURS,
    PEERS,
    run_env,
    run_key,
    run_preset,
    torch_threads,
)


def environment() -> dict:
    import torch

    return {**provenance(), "torch_threads": torch.get_num_threads()}


def train(protocol: Protocol, model: Any, spec: dict) -> int:
    """Train to the run's budget (from where a resumed model is); the env steps the run trained for."""
    budget = spec["budget_steps"]
    if not protocol.finished and model is not None and budget > model.num_timesteps:
        callbacks = [*protocol.callbacks, protocol_callback(protocol, spec.get("budget_iterations"))]
        from stable_baselines3.common.logger import Logger

        if hasattr(model, "set_logger"):  # an SB3 model (a peer may be none); SB3's own logger makes /tmp/SB3-<time>
            model.set_logger(Logger(folder=None, output_formats=[]))
        model.learn(budget - model.num_timesteps, callback=callbacks, reset_num_timesteps=model.num_timesteps == 0)
    if model is None or budget == 0:
        return 0
    # after an iteration budget, the steps of the discarded next iteration's first lockstep step are not counted
    steps = protocol.train_curve[-1]["steps"] if protocol.iterations_done else int(model.num_timesteps)
    if protocol.curve[-1]["steps"] != steps:
        protocol.maybe_evaluate(model, steps, force=True)
    if not protocol.finished and protocol.store is not None:
        protocol.finished = True
        protocol.maybe_checkpoint(model, rng_state(model), force=True)  # a kill during the final evaluation loses nothing
    return steps


def start_protocol(
    config: dict, name: str, seed: int, checkpoints: Path | None, on_evaluation: Callable[[dict], None] | None
) -> Protocol:
    """The run's protocol, with its checkpoint store (none for the random policy and the peers)."""
    spec, env_id = config["runs"][name], run_env(config, name)
    evaluation = run_evaluation(config, name)
    store = None
    if checkpoints is not None and spec["algo"] not in ("random", *PEERS):
        store = CheckpointStore(checkpoint_folder(checkpoints, name, seed), run_key(config, name, seed), report=note)
    every = config.get("checkpoint_every_seconds", DEFAULT_CHECKPOINT_EVERY_SECONDS)
    protocol = Protocol(env_id, evaluation, seed, spec, store, every)
    PauseRequest.can_checkpoint = store is not None
    if PauseRequest.requested and store is None:
        raise SystemExit(PAUSED_EXIT)
    protocol.on_evaluation = on_evaluation
    protocol.callbacks = extra_callbacks(spec)
    return protocol


def run_evaluation(config: dict, name: str) -> dict:
    """The evaluation settings of a run: the config's, with the run's own on top (long runs evaluate less often)."""
    return {**config["evaluation"], **config["runs"][name].get("evaluation", {})}


def start_model(protocol: Protocol, spec: dict, env_id: str, name: str, seed: int) -> Any:
    """The model resumed from the run's last intact checkpoint, or a new one (evaluated at step 0)."""
    resumed = resume(protocol.store, spec, env_id) if protocol.store is not None else None
    if resumed is None:
        model = build_model(spec, env_id, seed)
        protocol.maybe_evaluate(model, 0, force=True)
        return model
    model, state = resumed
    protocol.restore(state["protocol"], int(model.num_timesteps))
    protocol.restored_callbacks = state["callbacks"]
    note(f"{name} seed {seed}: resumed at {model.num_timesteps} env steps")
    return model


def run_one(
    config: dict, name: str, seed: int, checkpoints: Path | None, on_evaluation: Callable[[dict], None] | None = None
) -> dict:
    """Train one setting with one seed under the protocol (resuming from its last checkpoint); the record of the run.
    ``on_evaluation`` is called with each periodic evaluation's entry of the curve (the preset search prunes there)."""
    import torch

    torch.set_num_threads(torch_threads(config, name, seed))
    spec, env_id, evaluation = config["runs"][name], run_env(config, name), run_evaluation(config, name)
    protocol = start_protocol(config, name, seed, checkpoints, on_evaluation)
    model = start_model(protocol, spec, env_id, name, seed)
    steps = train(protocol, model, spec)
    train_wall, train_cpu = protocol.train_clock()
    final_seeds = [evaluation["final_seed_offset"] + i for i in range(evaluation["final_episodes"])]
    final_returns = evaluate(model, protocol.envs, final_seeds, seed)
    run = {"name": name, "algo": spec["algo"], "seed": seed, "settings": spec, "evaluation": evaluation, "env": env_id}
    return {
        **run,
        "env_steps": steps,
        "train_wall_s": train_wall,
        "train_cpu_s": train_cpu,
        **run_statistics(protocol),
        "final_returns": final_returns,
        "final_mean": float(np.mean(final_returns)),
        "final_std": float(np.std(final_returns)),
        "run_key": run_key(config, name, seed),
        **({"preset_hyperparams": run_preset(config, name)} if spec["algo"] in OURS and "preset" in spec else {}),
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        **environment(),
    }


def run_statistics(protocol: Protocol) -> dict:
    """The record's clocks, memory, resumes and curves, in the record's order."""
    return {
        "total_wall_s": time.perf_counter() - protocol.start_wall,
        "total_cpu_s": cpu_seconds() - protocol.start_cpu,
        "peak_rss_mb": max(protocol.peak_rss_mb, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024),
        # of exited children only (every run here evaluates in-process; the processes/ray backends would need more)
        "peak_rss_children_mb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024,
        "resumes": len(protocol.resumed_at_steps),
        "resumed_at_steps": protocol.resumed_at_steps,
        "machines": protocol.machines,
        "checkpoints_written": protocol.checkpoints_written,
        "checkpoint_wall_s": protocol.checkpoint_wall,
        "load_1min_median": median_load(protocol.curve),
        "curve": protocol.curve,
        "train_curve": protocol.train_curve,
    }


def median_load(curve: list[dict]) -> float | None:
    """The machine's median 1-minute load average at the run's evaluations (None for a run resumed from a checkpoint
    written before evaluations recorded it)."""
    loads = [entry["load_1min"] for entry in curve if "load_1min" in entry]
    return float(np.median(loads)) if loads else None
