"""The commands of the command line: ``train``, ``evaluate`` and ``record`` (their parser: :mod:`sb3_gradfree.cli`)."""

from __future__ import annotations

import argparse
import ast
import functools
import inspect
import os
import sys
import time
from collections.abc import Sequence
from typing import Any, cast

import gymnasium as gym
import numpy as np
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

from sb3_gradfree.algorithms import ALGORITHMS
from sb3_gradfree.cli.inputs import check_env_id, check_installed, installed, load_saved
from sb3_gradfree.common.callbacks import SigmaAnnealingCallback
from sb3_gradfree.common.population import PopulationBasedAlgorithm
from sb3_gradfree.hyperparams import (
    RENAMED_PRESETS,
    auto_preset,
    load_preset,
    preset_names,
    preset_timesteps,
    schedule_value,
    shipped_presets,
)

#: seed offset of the final evaluation envs, so they never replay a training seed's episodes
EVAL_SEED_OFFSET = 1_000_000
#: the SubprocVecEnv's envs of ``train --subproc`` without ``--n-envs``
SUBPROC_ENVS = 8


def parse_hyperparameters(pairs: Sequence[str], algo: type[PopulationBasedAlgorithm]) -> dict[str, Any]:
    """``["sigma=0.1", "policy_kwargs={'net_arch': [64]}"]`` -> keyword arguments of the algorithm, checked by name."""
    accepted = [name for name in inspect.signature(algo.__init__).parameters if name not in ("self", "policy", "env")]
    own_flags = ("seed", "tensorboard_log", "verbose", "evaluator", "evaluator_kwargs")
    accepted = [name for name in accepted if not name.startswith("_") and name not in own_flags]
    hyperparameters = {}
    for pair in pairs:
        name, sep, text = pair.partition("=")
        if not sep or name not in accepted:
            raise SystemExit(f"sb3-gradfree train: --hp {pair!r}: expected NAME=VALUE with NAME one of {', '.join(accepted)}")
        try:
            hyperparameters[name] = schedule_value(ast.literal_eval(text))  # "lin_X": a linear schedule, as in a preset
        except (ValueError, SyntaxError):
            must = "VALUE must be a Python literal (number, list, dict, string)"
            raise SystemExit(f"sb3-gradfree train: --hp {pair!r}: {must}") from None
    return hyperparameters


def preset_name(algo: type[PopulationBasedAlgorithm], preset: str, env_id: str) -> str | None:
    """The preset to use: ``auto`` is the env's own if one is shipped (else none, with a warning naming the shipped
    ones), ``none`` none (the constructor defaults)."""
    names = preset_names(algo.algorithm_name) if algo.algorithm_name in shipped_presets() else []
    if preset == "auto":
        return auto_preset(algo.algorithm_name, env_id) if names else None
    if preset == "none":
        return None
    if preset in RENAMED_PRESETS and RENAMED_PRESETS[preset] in names:  # an old name: it still loads, deprecated
        return preset
    if preset not in names:
        accepted = ", ".join(["auto", "none", *names])
        raise SystemExit(f"sb3-gradfree train: --preset: unknown preset {preset!r} of {algo.__name__}; accepted: {accepted}")
    return preset


def evaluate(model: PopulationBasedAlgorithm, env_id: str, n_episodes: int, seed: int) -> tuple[float, float]:
    env = Monitor(gym.make(env_id))
    env.reset(seed=seed)
    mean, std = cast(tuple[float, float], evaluate_policy(model, env, n_eval_episodes=n_episodes, deterministic=True))
    env.close()
    return float(mean), float(std)


def train(args: argparse.Namespace) -> None:
    algo = args.algo
    check_env_id(args.env, "train")  # before the preset lookup, which would warn that an unknown env has no preset
    if args.tensorboard_log is not None:
        check_installed("tensorboard", "train", "--tensorboard-log", 'pip install tensorboard (or "sb3_gradfree[extra]")')
    if args.progress_bar and not all(installed(module) for module in ("tqdm", "rich")):
        note = "no progress bar: it needs tqdm and rich (pip install tqdm rich; --no-progress-bar hides this note)"
        print(f"sb3-gradfree train: {note}", file=sys.stderr)
        args.progress_bar = False
    if args.anneal and not algo.supports_sigma_annealing:
        annealed = ", ".join(name for name, other in ALGORITHMS.items() if other.supports_sigma_annealing)
        raise SystemExit(f"sb3-gradfree train: --anneal works with {annealed}; {algo.__name__} adapts its sigma itself")
    preset = preset_name(algo, args.preset, args.env)
    hyperparameters = parse_hyperparameters(args.hp, algo)
    if args.verbose:
        settings = load_preset(algo.algorithm_name, preset) if preset else "the constructor defaults"
        print(f"{algo.__name__} on {args.env}: preset {preset}: {settings}; --hp: {hyperparameters}")
    make_model = functools.partial(algo.from_preset, preset) if preset else functools.partial(algo, "MlpPolicy")
    evaluator = "vecenv" if args.subproc else args.evaluator
    # The model's own VecEnv (for SB3's API) has one env, or the SubprocVecEnv to step through. The engine builds its
    # envs with gym.make: SB3's make_vec_env uses render_mode="rgb_array", which makes LunarLander steps much dearer.
    env, evaluator_kwargs = engine_arguments(args, evaluator)
    try:
        callbacks = [SigmaAnnealingCallback(*args.anneal)] if args.anneal else []
        model = make_model(
            env,
            evaluator=evaluator,
            evaluator_kwargs=evaluator_kwargs,
            seed=args.seed,
            tensorboard_log=args.tensorboard_log,
            verbose=args.verbose,
            **hyperparameters,
        )
    except (ValueError, TypeError) as error:
        env.close()
        raise SystemExit(f"sb3-gradfree train: {error}") from None
    timesteps = preset_timesteps(algo.algorithm_name, preset) if args.timesteps is None else args.timesteps
    start = time.perf_counter()
    model.learn(timesteps, callback=callbacks, progress_bar=args.progress_bar, log_interval=args.log_interval)
    seconds = time.perf_counter() - start
    print(
        f"trained {algo.__name__} on {args.env} for {model.num_timesteps} env steps in {seconds:.1f} s "
        f"({model.num_timesteps / seconds:.0f} steps/s, seed {args.seed})"
    )
    model.close()
    model.env.close()
    if args.output:
        model.save(args.output)
        print(f"saved the model to {args.output}")
    if args.eval_episodes:
        mean, std = evaluate(model, args.env, args.eval_episodes, EVAL_SEED_OFFSET + (args.seed or 0))
        print(f"evaluation over {args.eval_episodes} episodes: mean return {mean:.1f} +/- {std:.1f}")


def engine_arguments(args: argparse.Namespace, evaluator: str) -> tuple[Any, dict[str, Any]]:
    """The env to give the model and its ``evaluator_kwargs``: the engine's own defaults (32 env copies in this
    process, 8 per worker) unless ``--n-envs`` is given."""
    env: Any = make_vec_env(
        args.env,
        n_envs=(args.n_envs or SUBPROC_ENVS) if args.subproc else 1,
        seed=args.seed,
        vec_env_cls=SubprocVecEnv if args.subproc else DummyVecEnv,
    )
    evaluator_kwargs: dict[str, Any] = {}
    if evaluator == "envpool" or args.simulator == "envpool":
        env.close()
        env = args.env  # EnvPool makes its envs from the id
        evaluator_kwargs = {"simulator": "envpool"} if evaluator != "envpool" else {}
    elif evaluator != "vecenv":
        evaluator_kwargs = {"env_factory": functools.partial(gym.make, args.env)}
        if args.n_envs is not None:
            evaluator_kwargs["envs_per_worker"] = args.n_envs
    if args.n_workers is not None:
        evaluator_kwargs["n_workers"] = args.n_workers
    if args.ray_address is not None:
        evaluator_kwargs["address"] = args.ray_address
    return env, evaluator_kwargs


def evaluate_command(args: argparse.Namespace) -> None:
    check_env_id(args.env, "evaluate")
    model = load_saved(args.path, args.algo, "evaluate")
    mean, std = evaluate(model, args.env, args.episodes, args.seed)
    print(f"evaluation over {args.episodes} episodes: mean return {mean:.1f} +/- {std:.1f}")


def record_command(args: argparse.Namespace) -> None:
    """Play the saved model's deterministic policy and write the frames as an animated GIF."""
    if not args.scale > 0:
        raise SystemExit(f"sb3-gradfree record: --scale must be > 0, not {args.scale}")
    check_installed("PIL", "record", "writing a GIF", 'pip install pillow (or "sb3_gradfree[extra]")')
    check_env_id(args.env, "record")
    model = load_saved(args.path, args.algo, "record")
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")  # rgb_array opens no window: no display needed (nor its warnings)

    from PIL import Image

    env = gym.make(args.env, render_mode="rgb_array")
    frames: list[Image.Image] = []
    returns: list[float] = []

    def frame() -> Image.Image:
        image = Image.fromarray(cast(np.ndarray, env.render()))
        size = (round(image.width * args.scale), round(image.height * args.scale))
        return image.resize(size, Image.Resampling.LANCZOS).convert("P", palette=Image.Palette.ADAPTIVE)

    for episode in range(args.episodes):
        obs, _ = env.reset(seed=args.seed + episode)
        done, total, step = False, 0.0, 0
        while not done:
            if step % args.frame_skip == 0:
                frames.append(frame())
            step += 1
            action, _ = model.predict(obs, deterministic=True)
            obs, reward, terminated, truncated, _ = env.step(action)
            total += float(reward)
            done = terminated or truncated
        frames.append(frame())
        returns.append(total)
    env.close()
    fps = env.metadata.get("render_fps", 50) / args.frame_skip
    os.makedirs(os.path.dirname(args.output) or ".", exist_ok=True)  # as SB3's save makes the folder of a model
    frames[0].save(args.output, save_all=True, append_images=frames[1:], duration=round(1000 / fps), loop=0, optimize=True)
    seeds = ", ".join(f"seed {args.seed + i}: {r:.1f}" for i, r in enumerate(returns))
    print(f"wrote {len(frames)} frames to {args.output}; returns {seeds}")
