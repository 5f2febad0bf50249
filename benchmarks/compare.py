"""Side-by-side benchmark on LunarLanderContinuous-v3: random, ZerothOrder, PopulationES, SB3 DDPG / SAC, sb3-contrib ARS.

Read top to bottom: settings (benchmarks/configs/compare.yml), envs, models, the evaluation protocol, one run, the
driver. Every run (one setting x one seed) is its own process and writes one JSON record, atomically, to
``--out`` (default benchmarks/results/compare/); finished runs are skipped, so a killed benchmark resumes where it was.

The protocol is the same for every algorithm: every ``every_steps`` env steps (and at the start and the end) the
current deterministic policy (for ours: the unperturbed theta) runs ``episodes`` episodes with fixed env seeds; the
final policy runs ``final_episodes`` episodes whose seeds are disjoint from all training and periodic seeds. Wall and
CPU seconds are recorded with and without the time spent in these evaluations (``train_*``: without).

Usage::

    python benchmarks/compare.py --jobs 2                       # everything in compare.yml, resumable
    python benchmarks/compare.py --only sac-zoo --seeds 0 1     # a subset
    python benchmarks/compare.py --quick --out /tmp/quick       # tiny budgets: the whole pipeline in about a minute
"""

from __future__ import annotations

import argparse
import fcntl
import json
import os
import resource
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import yaml
from provenance import provenance

ROOT = Path(__file__).resolve().parent
DEFAULT_CONFIG = ROOT / "configs" / "compare.yml"
DEFAULT_OUT = ROOT / "results" / "compare"


# ------------------------------------------------------------------------------------------------ settings
def load_config(path: Path, quick: bool) -> dict:
    config = yaml.safe_load(path.read_text())
    if quick:
        quick_settings = config["quick"]
        config["seeds"] = quick_settings["seeds"]
        config["evaluation"].update(quick_settings["evaluation"])
        for spec in config["runs"].values():
            spec["budget_steps"] = quick_settings["budget_steps"][spec["algo"]]
            spec.pop("evaluation", None)  # the quick evaluation settings apply to every run
            spec.pop("seeds", None)  # and the quick seeds
            if "budget_iterations" in spec:
                spec["budget_iterations"] = quick_settings["budget_iterations"]
            if "learning_starts" in spec.get("hyperparams", {}):
                spec["hyperparams"]["learning_starts"] = quick_settings["learning_starts"]
    return config


def record_path(out: Path, name: str, seed: int) -> Path:
    return out / f"{name}__seed{seed}.json"


# ------------------------------------------------------------------------------------------------ envs
def make_env(env_id: str) -> gym.Env:
    """``gym.make`` with render_mode None: SB3's id-made envs use rgb_array, which slows LunarLander (see README)."""
    return gym.make(env_id)


def make_vec_env(env_id: str, seed: int):
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    venv = DummyVecEnv([lambda: Monitor(make_env(env_id))])
    venv.seed(seed)
    return venv


# ------------------------------------------------------------------------------------------------ models
def schedule(value: Any) -> Any:
    """The zoo's ``lin_X``: a linear schedule from X to 0."""
    if isinstance(value, str) and value.startswith("lin_"):
        start = float(value.removeprefix("lin_"))
        return lambda progress_remaining: progress_remaining * start
    return value


def build_model(spec: dict, env_id: str, seed: int) -> Any:
    """The model of one run (None for the random policy)."""
    hyperparams = {key: schedule(value) for key, value in spec.get("hyperparams", {}).items()}
    algo = spec["algo"]
    if algo == "random":
        return None
    if algo in ("zeroth_order", "population_es"):
        from sb3_gradfree import PopulationES, ZerothOrder

        algo_class = ZerothOrder if algo == "zeroth_order" else PopulationES
        if "preset" in spec:  # the package's preset, with the run's hyperparams on top
            return algo_class.from_preset(spec["preset"], env_id, seed=seed, **hyperparams)
        return algo_class("MlpPolicy", env_id, seed=seed, **hyperparams)
    venv = make_vec_env(env_id, seed)
    if algo in ("ddpg", "sac"):
        from stable_baselines3 import DDPG, SAC
        from stable_baselines3.common.noise import NormalActionNoise

        if "action_noise_std" in hyperparams:
            std = hyperparams.pop("action_noise_std")
            n_actions = venv.action_space.shape[0]
            hyperparams["action_noise"] = NormalActionNoise(np.zeros(n_actions), std * np.ones(n_actions))
        if isinstance(hyperparams.get("train_freq"), list):
            hyperparams["train_freq"] = tuple(hyperparams["train_freq"])
        return (DDPG if algo == "ddpg" else SAC)("MlpPolicy", venv, seed=seed, **hyperparams)
    if algo == "ars":
        from sb3_contrib import ARS
        from stable_baselines3.common.vec_env import VecNormalize

        if spec.get("normalize_obs"):
            venv = VecNormalize(venv, norm_obs=True, norm_reward=False)
        return ARS("MlpPolicy", venv, seed=seed, **hyperparams)
    raise ValueError(f"unknown algo {algo!r} (accepted: random, zeroth_order, population_es, ddpg, sac, ars)")


def extra_callbacks(spec: dict) -> list:
    """The run's own callbacks: ``sigma_annealing`` (the seed's rolling-average annealing) with its keyword arguments."""
    if "sigma_annealing" not in spec:
        return []
    from sb3_gradfree import SigmaAnnealingCallback

    return [SigmaAnnealingCallback(**spec["sigma_annealing"])]


# ------------------------------------------------------------------------------------------------ protocol
def cpu_seconds() -> float:
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def evaluate(model: Any, env: gym.Env, seeds: list[int], run_seed: int) -> list[float]:
    """Return of the deterministic policy on one episode per env seed (random actions when model is None: drawn
    from the action space seeded with the run's seed, so that each seed of the random baseline differs)."""
    normalizer = model.get_vec_normalize_env() if model is not None else None
    env.action_space.seed(run_seed)
    returns = []
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        done, total = False, 0.0
        while not done:
            if model is None:
                action = env.action_space.sample()
            else:
                policy_obs = normalizer.normalize_obs(obs) if normalizer is not None else obs
                action, _ = model.predict(policy_obs, deterministic=True)
            obs, reward, terminated, truncated, _ = env.step(action)
            total += float(reward)
            done = terminated or truncated
        returns.append(total)
    return returns


class Protocol:
    """The learning curve: evaluations every ``every_steps`` env steps, with the clock of training alone."""

    def __init__(self, env_id: str, evaluation: dict, seed: int, spec: dict) -> None:
        self.env = make_env(env_id)
        self.every, self.episodes = evaluation["every_steps"], evaluation["episodes"]
        self.seeds = [evaluation["periodic_seed_offset"] + 1000 * seed + i for i in range(self.episodes)]
        self.run_seed = seed
        self.budget_wall, self.budget_cpu = spec.get("budget_seconds"), spec.get("budget_cpu_seconds")
        self.curve: list[dict] = []
        self.train_curve: list[dict] = []  # ours: one entry per iteration
        self.iterations_done = False
        self.eval_wall = self.eval_cpu = 0.0
        self.start_wall, self.start_cpu = time.perf_counter(), cpu_seconds()
        self.next_eval = 0

    def train_clock(self) -> tuple[float, float]:
        """Wall and CPU seconds of training so far, without the evaluations."""
        return time.perf_counter() - self.start_wall - self.eval_wall, cpu_seconds() - self.start_cpu - self.eval_cpu

    def maybe_evaluate(self, model: Any, steps: int, force: bool = False) -> None:
        if steps < self.next_eval and not force:
            return
        wall, cpu = self.train_clock()
        start_wall, start_cpu = time.perf_counter(), cpu_seconds()
        returns = evaluate(model, self.env, self.seeds, self.run_seed)
        self.eval_wall += time.perf_counter() - start_wall
        self.eval_cpu += cpu_seconds() - start_cpu
        self.curve.append({"steps": steps, "train_wall_s": wall, "train_cpu_s": cpu, "mean": float(np.mean(returns)),
                           "std": float(np.std(returns)), "returns": returns})
        self.next_eval = (steps // self.every + 1) * self.every

    def out_of_time(self) -> bool:
        wall, cpu = self.train_clock()
        over_wall = self.budget_wall is not None and wall >= self.budget_wall
        return over_wall or (self.budget_cpu is not None and cpu >= self.budget_cpu)


def protocol_callback(protocol: Protocol, budget_iterations: int | None):
    """An SB3 callback that evaluates at the protocol's steps and stops at the wall-clock / CPU budget. For ours it also
    records every iteration's training reward (the seed report's curves) and stops after ``budget_iterations``."""
    from stable_baselines3.common.callbacks import BaseCallback

    class ProtocolCallback(BaseCallback):
        def _on_step(self) -> bool:
            if protocol.iterations_done:
                return False  # the iteration that has just been evaluated is discarded: theta stays as it was
            protocol.maybe_evaluate(self.model, self.model.num_timesteps)
            return not protocol.out_of_time()

        def _on_rollout_end(self) -> None:
            if not hasattr(self.model, "last_iteration_reward"):
                return
            protocol.train_curve.append({"iteration": self.model.iteration, "steps": self.model.num_timesteps,
                                         "reward": self.model.last_iteration_reward, "sigma": self.locals["sigma"]})
            protocol.iterations_done = budget_iterations is not None and self.model.iteration >= budget_iterations

    return ProtocolCallback()


# ------------------------------------------------------------------------------------------------ one run
def environment() -> dict:
    import torch

    return {**provenance(), "torch_threads": torch.get_num_threads()}


def run_one(config: dict, name: str, seed: int) -> dict:
    """Train one setting with one seed under the protocol; the record of the run."""
    import torch

    torch.set_num_threads(config.get("threads", 1))
    spec, env_id = config["runs"][name], config["env"]
    evaluation = {**config["evaluation"], **spec.get("evaluation", {})}  # a run may evaluate less often (long runs)
    protocol = Protocol(env_id, evaluation, seed, spec)
    model = build_model(spec, env_id, seed)
    protocol.maybe_evaluate(model, 0, force=True)
    steps = 0
    if model is not None and spec["budget_steps"] > 0:
        callbacks = [protocol_callback(protocol, spec.get("budget_iterations")), *extra_callbacks(spec)]
        model.learn(spec["budget_steps"], callback=callbacks)
        # after an iteration budget, the steps of the discarded next iteration's first lockstep step are not counted
        steps = protocol.train_curve[-1]["steps"] if protocol.iterations_done else int(model.num_timesteps)
        if protocol.curve[-1]["steps"] != steps:
            protocol.maybe_evaluate(model, steps, force=True)
    train_wall, train_cpu = protocol.train_clock()
    final_seeds = [evaluation["final_seed_offset"] + i for i in range(evaluation["final_episodes"])]
    final_returns = evaluate(model, protocol.env, final_seeds, seed)
    return {
        "name": name, "algo": spec["algo"], "seed": seed, "settings": spec, "evaluation": evaluation, "env": env_id,
        "env_steps": steps, "train_wall_s": train_wall, "train_cpu_s": train_cpu,
        "total_wall_s": time.perf_counter() - protocol.start_wall, "total_cpu_s": cpu_seconds() - protocol.start_cpu,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        # of exited children only (every run here evaluates in-process; the processes/ray backends would need more)
        "peak_rss_children_mb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024,
        "curve": protocol.curve, "train_curve": protocol.train_curve, "final_returns": final_returns,
        "final_mean": float(np.mean(final_returns)), "final_std": float(np.std(final_returns)),
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        **environment(),
    }


def write_atomically(path: Path, record: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_suffix(f".tmp{os.getpid()}")
    temporary.write_text(json.dumps(record, indent=1) + "\n")
    os.replace(temporary, path)  # a killed run leaves no half-written record


# ------------------------------------------------------------------------------------------------ driver
def planned_runs(config: dict, only: list[str] | None, seeds: list[int] | None) -> list[tuple[str, int]]:
    names = only or list(config["runs"])
    unknown = sorted(set(names) - set(config["runs"]))
    if unknown:
        raise SystemExit(f"--only: unknown runs {unknown}; accepted: {', '.join(config['runs'])}")
    # a run may have its own seeds (e.g. ablations on fewer seeds than the main runs); --seeds picks among them
    planned = []
    for name in names:
        own = config["runs"][name].get("seeds", config["seeds"])
        planned += [(name, seed) for seed in own if seeds is None or seed in seeds]
    return planned


def claim(out: Path, name: str, seed: int) -> int | None:
    """An open descriptor of the run's claim file, exclusively locked, or None when another driver holds it. The lock
    lasts while any process holds the descriptor (this driver and the run's child inherit it), so two drivers on one
    folder never run the same run twice, and a run whose processes have all died is free again."""
    out.mkdir(parents=True, exist_ok=True)
    descriptor = os.open(record_path(out, name, seed).with_suffix(".claim"), os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(descriptor)
        return None
    return descriptor


def launch(args: argparse.Namespace, name: str, seed: int) -> str:
    """Run one (name, seed) in a child process (its own CPU and memory accounting)."""
    descriptor = claim(args.out, name, seed)
    if descriptor is None:
        return f"skipped {name} seed {seed}: running in another driver"
    try:
        if record_path(args.out, name, seed).exists():
            return f"skipped {name} seed {seed}: finished by another driver"
        return run_child(args, name, seed, descriptor)
    finally:
        os.close(descriptor)


def run_child(args: argparse.Namespace, name: str, seed: int, claim_descriptor: int) -> str:
    command = [sys.executable, __file__, "--config", str(args.config), "--out", str(args.out), "--single", name, str(seed)]
    if args.quick:
        command.append("--quick")
    completed = subprocess.run(command, capture_output=True, text=True, check=False, pass_fds=(claim_descriptor,))
    if completed.returncode != 0:
        return f"FAILED {name} seed {seed}:\n{completed.stderr[-3000:]}"
    record = json.loads(record_path(args.out, name, seed).read_text())
    return f"done {name} seed {seed}: final {record['final_mean']:.1f} +/- {record['final_std']:.1f}, " \
           f"{record['env_steps']} steps, {record['train_wall_s']:.0f} s"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", type=Path, default=DEFAULT_CONFIG)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--only", nargs="*", help="names of runs in the config (default: all)")
    parser.add_argument("--seeds", nargs="*", type=int, help="seeds (default: the config's)")
    parser.add_argument("--jobs", type=int, default=1, help="runs in parallel processes")
    parser.add_argument("--quick", action="store_true", help="tiny budgets (the config's quick section)")
    parser.add_argument("--single", nargs=2, metavar=("NAME", "SEED"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    config = load_config(args.config, args.quick)
    if args.single:
        name, seed = args.single[0], int(args.single[1])
        write_atomically(record_path(args.out, name, seed), run_one(config, name, seed))
        return
    todo = [(name, seed) for name, seed in planned_runs(config, args.only, args.seeds)
            if not record_path(args.out, name, seed).exists()]
    print(f"{len(todo)} runs to do (finished ones in {args.out} are skipped)", flush=True)
    failed = False
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for message in pool.map(lambda run: launch(args, *run), todo):
            print(message, flush=True)
            failed |= message.startswith("FAILED")
    if failed:
        raise SystemExit(1)


if __name__ == "__main__":
    main()
