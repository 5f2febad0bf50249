"""The envs and models of one run: ours, SB3's DDPG / SAC, sb3-contrib's ARS, the peers and the random policy."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from benchmarks.harness.settings import OFF_POLICY, OURS, PEERS
from sb3_gradfree import ALGORITHMS
from sb3_gradfree.hyperparams import schedule_value


def make_env(env_id: str) -> gym.Env:
    """``gym.make`` with render_mode None: SB3's id-made envs use rgb_array, which slows LunarLander (see README)."""
    return gym.make(env_id)


def held_out_returns(model: Any, env_id: str, episodes: int, seed_offset: int) -> list[float]:
    """The returns of ``model``'s deterministic policy over ``episodes`` episodes of a fresh env, seeded
    ``seed_offset + i``: the held-out episodes of the studies."""
    env = make_env(env_id)
    returns = []
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed_offset + episode)
        done, total = False, 0.0
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, reward, terminated, truncated, _ = env.step(action)
            total, done = total + float(reward), terminated or truncated
        returns.append(total)
    env.close()
    return returns


class ReplayableReset(gym.Wrapper):
    """Remembers the env's RNG state before its last reset, so that a resumed run can redo that reset and go on with
    the same stream of episodes (a Box2D world cannot be pickled, its RNG can)."""

    rng_before_reset: Any = None  # the bit generator's state (a mapping)

    def reset(self, **kwargs: Any) -> Any:
        self.rng_before_reset = copy.deepcopy(self.unwrapped.np_random.bit_generator.state)
        return super().reset(**kwargs)


def make_vec_env(env_id: str, seed: int | None):
    """The training VecEnv of SB3's algorithms (seed None: a resumed run, whose env RNG state is restored instead)."""
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    venv = DummyVecEnv([lambda: Monitor(ReplayableReset(make_env(env_id)))])
    if seed is not None:
        venv.seed(seed)
    return venv


def training_env(spec: dict, env_id: str, seed: int | None, vec_normalize: Path | None = None):
    """The VecEnv of an SB3 / sb3-contrib run: with VecNormalize for ``normalize_obs`` (its saved statistics when
    resuming)."""
    venv = make_vec_env(env_id, seed)
    if not spec.get("normalize_obs"):
        return venv
    from stable_baselines3.common.vec_env import VecNormalize

    if vec_normalize is not None:
        return VecNormalize.load(str(vec_normalize), venv)
    return VecNormalize(venv, norm_obs=True, norm_reward=False)


def first_env(model: Any) -> gym.Env:
    """The (only) gymnasium env under a model's training VecEnv."""
    from stable_baselines3.common.vec_env import VecEnvWrapper

    venv = model.get_env()
    while isinstance(venv, VecEnvWrapper):
        venv = venv.venv
    return venv.envs[0]


def algorithm_class(algo: str) -> Any:
    if algo in OURS:
        return ALGORITHMS[algo]
    if algo in OFF_POLICY:
        from stable_baselines3 import DDPG, SAC

        return DDPG if algo == "ddpg" else SAC
    if algo == "ars":
        from sb3_contrib import ARS

        return ARS
    raise ValueError(f"unknown algo {algo!r} (accepted: random, {', '.join((*OURS, *OFF_POLICY, 'ars'))})")


def build_model(spec: dict, env_id: str, seed: int) -> Any:
    """The model of one run (None for the random policy)."""
    hyperparams = {key: schedule_value(value) for key, value in spec.get("hyperparams", {}).items()}
    algo = spec["algo"]
    if algo == "random":
        return None
    if algo in PEERS:
        from benchmarks.harness.peers import EvoTorchPGPE

        return EvoTorchPGPE(env_id, seed, spec.get("problem", {}), hyperparams)
    algo_class = algorithm_class(algo)
    if algo in OURS:
        if "preset" in spec:  # the package's preset, with the run's hyperparams on top
            return algo_class.from_preset(spec["preset"], env_id, seed=seed, **hyperparams)
        return algo_class(hyperparams.pop("policy", "MlpPolicy"), env_id, seed=seed, **hyperparams)
    venv = training_env(spec, env_id, seed)
    if "action_noise_std" in hyperparams:
        from stable_baselines3.common.noise import NormalActionNoise

        std = hyperparams.pop("action_noise_std")
        n_actions = venv.action_space.shape[0]
        hyperparams["action_noise"] = NormalActionNoise(np.zeros(n_actions), std * np.ones(n_actions))
    if isinstance(hyperparams.get("train_freq"), list):
        hyperparams["train_freq"] = tuple(hyperparams["train_freq"])
    return algo_class(hyperparams.pop("policy", "MlpPolicy"), venv, seed=seed, **hyperparams)


def extra_callbacks(spec: dict) -> list:
    """The run's own callbacks: ``sigma_annealing`` (the seminar report's rolling-average annealing) with its keyword
    arguments."""
    if "sigma_annealing" not in spec:
        return []
    from sb3_gradfree import SigmaAnnealingCallback

    return [SigmaAnnealingCallback(**spec["sigma_annealing"])]


def spec_algo(model: Any) -> str:
    """The compare.yml ``algo`` of a model."""
    return getattr(model, "algorithm_name", None) or {"DDPG": "ddpg", "SAC": "sac", "ARS": "ars"}[type(model).__name__]
