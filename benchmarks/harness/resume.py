"""What a mid-run checkpoint holds (model, replay buffer, VecNormalize statistics, every RNG state, the run's own
callbacks' state) and how a run goes on from it."""

from __future__ import annotations

import copy
import pickle
import random
import sys
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.harness.checkpoints import CheckpointStore
from benchmarks.harness.models import algorithm_class, first_env, spec_algo, training_env
from benchmarks.harness.settings import OFF_POLICY, OURS


def rng_state(model: Any, torch_state: Any = None) -> dict:
    """Every RNG a run draws from: python's, numpy's and torch's global ones, and for SB3's algorithms the model's
    action space and the training env (off-policy: its state before the last reset, which the resumed run redoes;
    ARS: its present state, as ARS resets the env itself at the start of each candidate)."""
    import torch

    state = {
        "python": random.getstate(),
        "numpy": np.random.get_state(),
        "torch": torch.get_rng_state() if torch_state is None else torch_state,
    }
    if spec_algo(model) in OURS:  # the engine seeds every episode and perturbation from the model's noise seed
        return state
    env = first_env(model)
    state["action_space"] = copy.deepcopy(model.action_space.np_random.bit_generator.state)
    if spec_algo(model) in OFF_POLICY:
        state["env"] = copy.deepcopy(env.get_wrapper_attr("rng_before_reset"))
    else:
        state["env"] = copy.deepcopy(env.unwrapped.np_random.bit_generator.state)
    return state


def restore_rng(model: Any, state: dict) -> None:
    import torch

    random.setstate(state["python"])
    np.random.set_state(state["numpy"])
    torch.set_rng_state(state["torch"])
    if "env" in state:
        model.action_space.np_random.bit_generator.state = state["action_space"]
        first_env(model).unwrapped.np_random.bit_generator.state = state["env"]


def callback_state(callback: Any) -> Any:
    """The state a run's own callback carries from iteration to iteration (SigmaAnnealingCallback: its window)."""
    return list(callback.rewards) if hasattr(callback, "rewards") else None


def restore_callback(callback: Any, state: Any) -> None:
    if state is not None:
        callback.rewards.extend(state)


def write_checkpoint(folder: Path, model: Any, state: dict) -> None:
    model.save(folder / "model.zip")
    if spec_algo(model) in OFF_POLICY:
        model.save_replay_buffer(folder / "replay_buffer.pkl")
    normalizer = model.get_vec_normalize_env()
    if normalizer is not None:
        normalizer.save(str(folder / "vec_normalize.pkl"))
    (folder / "state.pkl").write_bytes(pickle.dumps(state))


def load_checkpoint(folder: Path, spec: dict, env_id: str) -> tuple[Any, dict]:
    """The model of a checkpoint, with its env, replay buffer and RNG states restored, and the checkpoint's state."""
    algo = spec["algo"]
    if algo in OURS:
        model = algorithm_class(algo).load(folder / "model.zip", env=env_id, device="cpu")
    else:  # SB3 saves no env: a fresh one, unseeded (its RNG state comes from the checkpoint)
        model = algorithm_class(algo).load(folder / "model.zip", device="cpu")
        vec_normalize = folder / "vec_normalize.pkl"
        env = training_env(spec, env_id, None, vec_normalize if vec_normalize.exists() else None)
        # off-policy: learn's first reset redoes the checkpoint's last reset; ARS resets by itself, so learn must not
        model.set_env(env, force_reset=algo in OFF_POLICY)
    if algo in OFF_POLICY:
        model.load_replay_buffer(folder / "replay_buffer.pkl")
    if algo == "ars":  # sb3-contrib's ARS.load resets its search weights to a fresh policy's: take the loaded ones
        from torch.nn.utils import parameters_to_vector

        model.weights = parameters_to_vector(model.policy.parameters()).detach()
    state = pickle.loads((folder / "state.pkl").read_bytes())
    restore_rng(model, state["rng"])
    return model, state


def resume(store: CheckpointStore, spec: dict, env_id: str) -> tuple[Any, dict] | None:
    """The newest checkpoint that loads, or None: a checkpoint that fails to load is reported, removed, and the one
    before it is tried."""
    for checkpoint in store.candidates():
        try:
            return load_checkpoint(checkpoint, spec, env_id)
        except Exception as error:  # a checkpoint of an older format, a bug: never go on from it
            note(f"checkpoint {checkpoint} skipped: it does not load ({error!r})")
            store.discard(checkpoint)
    return None


NOTE = "note: "


def note(message: str) -> None:
    """A message of the run that the driver passes on (the run's other output is shown only when it fails)."""
    print(NOTE + message, file=sys.stderr, flush=True)


def checkpoint_folder(checkpoints: Path, name: str, seed: int) -> Path:
    return checkpoints / f"{name}__seed{seed}"
