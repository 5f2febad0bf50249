"""Env steps per second of our training on every backend, against the simulator's ceiling and sb3-contrib's ARS.

Read top to bottom: settings, the measurements (each one runs in a fresh child process so that its peak memory is its
own), then the driver that repeats every measurement ``--repeats`` times in interleaved rounds, takes medians and
writes ``benchmarks/results/throughput.{json,md}`` with the command, versions and machine.

Run it inside a loopback-only network namespace (the Ray measurements start a local Ray cluster)::

    bash benchmarks/studies/throughput.sh    # = ip netns exec <ns> python -m benchmarks.studies.throughput

Measurements (all on gymnasium's ``gym.make("LunarLanderContinuous-v3")``, render_mode None):

- ``ceiling-1`` / ``ceiling-2``: the env stepped with a constant action (engines off), no policy; 1 and 2 processes.
- ``workload-1``: the same env replaying the exact episodes (seeds and actions) of our training run, no policy:
  the simulator's own cost for the training workload (a firing engine makes a step dearer than the ceiling's).
- ``batched-1`` / ``batched-8``: ``learn`` with the in-process engine loop, 1 or 8 env copies in lockstep.
- ``processes-1`` / ``processes-2``: ``learn`` with 1 or 2 persistent worker processes (8 env copies each).
- ``ray-2``: ``learn`` with 2 Ray actors on a local Ray cluster.
- each ``learn`` measurement also ``+eval``: with an SB3 ``EvalCallback`` (every 25k steps, 5 episodes).
- ``ars-seq`` / ``ars-async-2``: sb3-contrib ARS (its defaults), same env and 128-unit network, sequential and with
  ``AsyncEval`` (2 workers); ``ars-seq-sb3-env``: ARS given the env id, as a user writes it: SB3 then builds the env
  with ``render_mode="rgb_array"``, which turns on LunarLander's particle bodies and makes each step much dearer.
- ``memory-batched`` / ``memory-processes-2``: RSS over 1,000 iterations.

``--suite presets`` measures what a user gets, the shipped presets of PopulationES and ZerothOrder (their constructor
defaults), and writes ``benchmarks/results/throughput_presets.{json,md}``:

- ``share-<algo>``: ``learn`` on the default engine (1 process), each env wrapped in a timer around its ``reset`` and
  ``step`` (gym.make's wrappers included): the share of training wall time spent inside the simulator;
  ``share-<algo>-envs8``: the same with 8 env copies in lockstep instead of the default 32;
  ``share-<algo>-envpool``: ``evaluator="envpool"`` (1 process) with a timer around each step of the pool: the share
  inside EnvPool's C++ step, which bounds what any cut of the engine's own work could gain there.
- ``preset-<algo>-<backend>``: ``learn`` env steps/s on gymnasium's env (``batched``: the default engine;
  ``processes-1`` / ``-2``) and on EnvPool's (``envpool``: this process; ``envpool-processes-1`` / ``-2``: a pool in
  each worker process).
- ``soak-iterations``: 10,000 iterations in one ``learn``; ``soak-cycles``: 100 ``learn`` / ``close`` cycles with two
  worker processes (both on Pendulum-v1, see ``SOAK_ENV``); ``soak-box2d-env``: gymnasium's LunarLander alone,
  10,000 resets. RSS, open file descriptors and live child processes, sampled along the way.
"""

from __future__ import annotations

import argparse
import functools
import json
import multiprocessing as mp
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path
from time import perf_counter
from typing import TYPE_CHECKING, Any, cast

import gymnasium as gym
import numpy as np

from benchmarks.harness.provenance import provenance
from benchmarks.report.machines import machine_text

if TYPE_CHECKING:
    from sb3_gradfree.common.population import PopulationBasedAlgorithm

ENV_ID = "LunarLanderContinuous-v3"
SEED = 0
#: the training run every learn measurement times (hidden 128 = the seminar report's network)
TRAIN_KWARGS = dict(n_perturbations=10, sigma=0.1, n_eval_episodes=3, seed=SEED, policy_kwargs={"net_arch": [128]})
WARMUP_STEPS = 3_000  # workers started, envs built, first iterations done before the clock starts
EVAL_FREQ, EVAL_EPISODES = 25_000, 5
LEARN_BACKENDS = {
    "batched-1": ("batched", {"envs_per_worker": 1}),
    "batched-8": ("batched", {"envs_per_worker": 8}),
    "processes-1": ("processes", {"n_workers": 1}),
    "processes-2": ("processes", {"n_workers": 2}),
    "ray-2": ("ray", {"n_workers": 2}),
}
RESULTS = Path(__file__).resolve().parents[1] / "results"
#: the presets suite: both algorithms with their shipped defaults, on each backend
PRESET_ALGOS = ("population_es", "zeroth_order")
PRESET_BACKENDS: dict[str, tuple[str, dict[str, Any]]] = {
    "batched": ("auto", {}),
    "processes-1": ("processes", {"n_workers": 1}),
    "processes-2": ("processes", {"n_workers": 2}),
    "envpool": ("envpool", {}),
    "envpool-processes-1": ("processes", {"n_workers": 1, "simulator": "envpool"}),
    "envpool-processes-2": ("processes", {"n_workers": 2, "simulator": "envpool"}),
}


# ------------------------------------------------------------------------------------------------ memory helpers
def peak_rss_mb(pid: int | None = None) -> float:
    """Peak resident memory (VmHWM) of a process, MiB."""
    if pid is None:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    with open(f"/proc/{pid}/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmHWM")) / 1024


def rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmRSS")) / 1024


# ------------------------------------------------------------------------------------------------ measurements
def step_constant(n_steps: int) -> float:
    """Seconds to step the env ``n_steps`` times with a constant action (resets included)."""
    env = gym.make(ENV_ID)
    action = np.zeros(cast(gym.spaces.Box, env.action_space).shape, dtype=np.float32)
    env.reset(seed=SEED)
    start = time.perf_counter()
    for _ in range(n_steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return time.perf_counter() - start


def _step_constant_worker(n_steps: int, barrier, queue) -> None:
    barrier.wait()  # all processes started and imported: the clocks start together
    start = time.monotonic()
    step_constant(n_steps)
    queue.put((start, time.monotonic()))


def measure_ceiling(n_steps: int, n_processes: int) -> dict:
    if n_processes == 1:
        return {"steps": n_steps, "seconds": step_constant(n_steps)}
    context = mp.get_context("spawn")
    barrier, queue = context.Barrier(n_processes), context.Queue()
    processes = [context.Process(target=_step_constant_worker, args=(n_steps, barrier, queue)) for _ in range(n_processes)]
    for process in processes:
        process.start()
    spans = [queue.get() for _ in processes]
    for process in processes:
        process.join()
    # wall time from the first start to the last end (CLOCK_MONOTONIC is shared by all processes)
    return {"steps": n_steps * n_processes, "seconds": max(end for _, end in spans) - min(start for start, _ in spans)}


def make_model(evaluator: str, evaluator_kwargs: dict):
    from sb3_gradfree import PopulationES

    return PopulationES.from_preset(
        "seminar-report", ENV_ID, evaluator=evaluator, evaluator_kwargs=evaluator_kwargs, **TRAIN_KWARGS
    )


def worker_pids(model) -> list[int]:
    return list(getattr(model._evaluator, "pids", []))


def measure_learn(backend: str, n_steps: int, with_eval: bool) -> dict:
    from stable_baselines3.common.callbacks import EvalCallback
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    evaluator, kwargs = LEARN_BACKENDS[backend]
    if backend.startswith("ray"):
        import ray

        ray.init(include_dashboard=False, num_cpus=2, configure_logging=False, log_to_driver=False)
    model = make_model(evaluator, kwargs).learn(WARMUP_STEPS)
    callback = None
    if with_eval:
        eval_env = DummyVecEnv([lambda: Monitor(gym.make(ENV_ID))])
        callback = EvalCallback(eval_env, eval_freq=EVAL_FREQ, n_eval_episodes=EVAL_EPISODES, warn=False, verbose=0)
    start_steps, start = model.num_timesteps, time.perf_counter()
    model.learn(n_steps, callback=callback, reset_num_timesteps=False)
    seconds = time.perf_counter() - start
    workers = [peak_rss_mb(pid) for pid in worker_pids(model)]
    model.close()
    return {
        "steps": model.num_timesteps - start_steps,
        "seconds": seconds,
        "iterations": model.iteration,
        "worker_peak_rss_mb": workers,
    }


class RecordEpisodes(gym.Wrapper):
    """Records each episode's reset seed and actions (to replay the training workload without a policy)."""

    def __init__(self, env: gym.Env, log: list) -> None:
        super().__init__(env)
        self.log = log

    def reset(self, *, seed=None, options=None):
        self.log.append((seed, []))
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        self.log[-1][1].append(np.array(action))
        return self.env.step(action)


def measure_workload(n_steps: int) -> dict:
    """Record the episodes of the ``batched-8`` training run, then time replaying them on a plain env."""
    from sb3_gradfree import PopulationES

    log: list = []
    factory = lambda: RecordEpisodes(gym.make(ENV_ID), log)  # noqa: E731 (in-process only: never pickled)
    model = PopulationES.from_preset("seminar-report", ENV_ID, evaluator_kwargs={"env_factory": factory}, **TRAIN_KWARGS)
    model.learn(WARMUP_STEPS)
    log.clear()
    model.learn(n_steps, reset_num_timesteps=False)
    env = gym.make(ENV_ID)
    start = time.perf_counter()
    steps = 0
    for seed, actions in log:
        env.reset(seed=seed)
        for action in actions:
            env.step(action)
        steps += len(actions)
    return {"steps": steps, "seconds": time.perf_counter() - start}


def measure_ars(n_steps: int, n_workers: int, sb3_env: bool = False) -> dict:
    """sb3-contrib ARS (its defaults, hidden 128) on the plain env, or on the env SB3 builds from the id."""
    from sb3_contrib import ARS
    from sb3_contrib.common.vec_env import AsyncEval
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    def make_vec_env():
        return DummyVecEnv([lambda: Monitor(gym.make(ENV_ID))])

    env = ENV_ID if sb3_env else make_vec_env()  # SB3 makes an id's env with render_mode="rgb_array"
    model = ARS("MlpPolicy", env, policy_kwargs={"net_arch": [128]}, seed=SEED)
    model.learn(2_000)  # warm-up
    async_eval = None
    if n_workers:  # ARS.learn closes its AsyncEval at the end: start one for the timed call, and wait for its workers
        async_eval = AsyncEval([make_vec_env] * n_workers, model.policy)
        async_eval.get_obs_rms()
    start_steps, start = model.num_timesteps, time.perf_counter()
    model.learn(n_steps, reset_num_timesteps=False, async_eval=async_eval)
    seconds = time.perf_counter() - start
    return {"steps": model.num_timesteps - start_steps, "seconds": seconds}


def measure_memory(backend: str, n_iterations: int) -> dict:
    """RSS (main + workers) every 100 iterations of a small PopulationES (2 candidates, 1 episode each)."""
    from stable_baselines3.common.callbacks import BaseCallback

    from sb3_gradfree import PopulationES

    evaluator, kwargs = LEARN_BACKENDS[backend]
    model = PopulationES.from_preset(
        "seminar-report", ENV_ID, n_perturbations=2, sigma=0.1, seed=SEED, evaluator=evaluator, evaluator_kwargs=kwargs
    )
    samples: list[tuple[int, float]] = []

    class SampleMemory(BaseCallback):
        def _on_rollout_end(self) -> None:
            model = cast("PopulationBasedAlgorithm", self.model)
            if model.iteration % 100 == 0:
                pids = [os.getpid(), *worker_pids(model)]
                samples.append((model.iteration, sum(rss_mb(pid) for pid in pids)))

        def _on_step(self) -> bool:
            return cast("PopulationBasedAlgorithm", self.model).iteration < n_iterations

    model.learn(10**9, callback=SampleMemory())
    model.close()
    return {"samples": samples, "growth_mb_100_to_1000": samples[-1][1] - samples[0][1]}


class TimedEnv(gym.Wrapper):
    """Adds the wall time of every ``reset`` and ``step`` to ``TimedEnv.seconds`` (one process: a class counter). The
    clock is bound at import (no attribute lookup per call), so that the timer itself costs as little as it can outside
    the interval it measures."""

    seconds = 0.0

    def reset(self, **kwargs):
        start = perf_counter()
        result = self.env.reset(**kwargs)
        TimedEnv.seconds += perf_counter() - start
        return result

    def step(self, action):
        start = perf_counter()
        result = self.env.step(action)
        TimedEnv.seconds += perf_counter() - start
        return result


def make_timed_env() -> gym.Env:
    return TimedEnv(gym.make(ENV_ID))


def make_preset_model(algo: str, evaluator: str, evaluator_kwargs: dict):
    from sb3_gradfree import ALGORITHMS

    return ALGORITHMS[algo]("MlpPolicy", ENV_ID, seed=SEED, evaluator=evaluator, evaluator_kwargs=evaluator_kwargs)


def time_pool_steps() -> None:
    """Adds the wall time of every EnvPool step the engine makes to ``TimedEnv.seconds`` (this process)."""
    from sb3_gradfree.engine.envpool_batch import PoolStep

    untimed = PoolStep.__call__

    def timed_call(self, actions, env_ids):
        start = perf_counter()
        result = untimed(self, actions, env_ids)
        TimedEnv.seconds += perf_counter() - start
        return result

    PoolStep.__call__ = timed_call  # type: ignore[method-assign]


def measure_preset(algo: str, backend: str, n_steps: int, timed: bool = False, envs: int | None = None) -> dict:
    """``learn`` steps/s of a shipped preset on one backend; with ``timed``, the share of wall time inside the env
    (``envs``: env copies in lockstep, default the engine's; backend ``envpool``: inside EnvPool's steps)."""
    if timed and backend == "envpool":
        time_pool_steps()
        evaluator, kwargs = PRESET_BACKENDS[backend]
    elif timed:
        evaluator, kwargs = "batched", {"env_factory": make_timed_env, **({"envs_per_worker": envs} if envs else {})}
    else:
        evaluator, kwargs = PRESET_BACKENDS[backend]
    model = make_preset_model(algo, evaluator, kwargs).learn(WARMUP_STEPS)
    TimedEnv.seconds = 0.0
    start_steps, start = model.num_timesteps, time.perf_counter()
    model.learn(n_steps, reset_num_timesteps=False)
    seconds = time.perf_counter() - start
    model.close()
    result = {"steps": model.num_timesteps - start_steps, "seconds": seconds}
    if timed:
        result |= {"env_seconds": TimedEnv.seconds, "simulator_share": TimedEnv.seconds / seconds}
    return result


def open_fds() -> int:
    return len(os.listdir("/proc/self/fd"))


def live_children() -> int:
    """Child processes of this one that have not exited (zombies excluded)."""
    count = 0
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            count += int(fields[1]) == os.getpid() and fields[0] != "Z"
    return count


def soak_sample(label: int) -> dict:
    return {"at": label, "rss_mb": rss_mb(os.getpid()), "open_fds": open_fds(), "children": live_children()}


#: the soaks run on Pendulum-v1 with 20-step episodes: many iterations in little time, and a simulator whose own
#: memory stays flat (gymnasium's Box2D LunarLander grows by about 1.6 KiB per reset by itself: ``soak-box2d-env``)
SOAK_ENV = functools.partial(gym.make, "Pendulum-v1", max_episode_steps=20)


def measure_soak_iterations(n_iterations: int) -> dict:
    """RSS, fds and children every 10 % of ``n_iterations`` iterations of a small PopulationES in one ``learn``."""
    from stable_baselines3.common.callbacks import BaseCallback

    from sb3_gradfree import PopulationES

    kwargs = {"env_factory": SOAK_ENV}
    model = PopulationES(
        "MlpPolicy", "Pendulum-v1", n_perturbations=2, top_k=1, n_eval_episodes=1, seed=SEED, evaluator_kwargs=kwargs
    )
    samples: list[dict] = []

    class Sample(BaseCallback):
        def _on_rollout_end(self) -> None:
            iteration = cast("PopulationBasedAlgorithm", self.model).iteration
            if iteration % (n_iterations // 10) == 0:
                samples.append(soak_sample(iteration))

        def _on_step(self) -> bool:
            return cast("PopulationBasedAlgorithm", self.model).iteration < n_iterations

    model.learn(10**9, callback=Sample())
    return {"samples": samples, "iterations": model.iteration}


def measure_soak_cycles(n_cycles: int) -> dict:
    """RSS, fds and children after every 10 % of ``n_cycles`` learn / close cycles with two worker processes."""
    from sb3_gradfree import PopulationES

    kwargs = {"env_factory": SOAK_ENV, "n_workers": 2}
    model = PopulationES("MlpPolicy", "Pendulum-v1", seed=SEED, evaluator="processes", evaluator_kwargs=kwargs)
    samples = []
    for cycle in range(1, n_cycles + 1):
        model.learn(500, reset_num_timesteps=False)
        model.close()
        if cycle % (n_cycles // 10) == 0:
            samples.append(soak_sample(cycle))
    return {"samples": samples, "cycles": n_cycles}


def measure_box2d_env(n_resets: int) -> dict:
    """The simulator alone: gymnasium's LunarLanderContinuous-v3, ``n_resets`` short episodes, RSS every 10 %."""
    env, action, samples = gym.make(ENV_ID), np.zeros(2, dtype=np.float32), []
    for episode in range(1, n_resets + 1):
        env.reset(seed=episode)
        for _ in range(60):
            if any(env.step(action)[2:4]):
                break
        if episode % (n_resets // 10) == 0:
            samples.append(soak_sample(episode))
    return {"samples": samples, "resets": n_resets}


def run_measurement(name: str, args: argparse.Namespace) -> dict:
    if name.startswith("share-"):
        algo, _, variant = name.removeprefix("share-").partition("-")
        backend, envs = ("envpool", None) if variant == "envpool" else ("batched", variant.removeprefix("envs") or None)
        result = measure_preset(algo, backend, args.preset_steps, timed=True, envs=int(envs) if envs else None)
    elif name.startswith("preset-"):
        algo, backend = next((a, name.removeprefix(f"preset-{a}-")) for a in PRESET_ALGOS if name.startswith(f"preset-{a}-"))
        result = measure_preset(algo, backend, args.preset_steps)
    elif name == "soak-iterations":
        result = measure_soak_iterations(args.soak_iterations)
    elif name == "soak-cycles":
        result = measure_soak_cycles(args.soak_cycles)
    elif name == "soak-box2d-env":
        result = measure_box2d_env(args.soak_iterations)
    elif name.startswith("ceiling-"):
        result = measure_ceiling(args.steps, int(name.split("-")[1]))
    elif name == "workload-1":
        result = measure_workload(args.steps)
    elif name.startswith("ars-"):
        result = measure_ars(args.ars_steps, 2 if name == "ars-async-2" else 0, sb3_env=name == "ars-seq-sb3-env")
    elif name.startswith("memory-"):
        result = measure_memory(name.removeprefix("memory-"), args.memory_iterations)
    else:
        backend = name.removesuffix("+eval")
        result = measure_learn(backend, args.steps, with_eval=name.endswith("+eval"))
    result["main_peak_rss_mb"] = peak_rss_mb()
    if "seconds" in result:
        result["steps_per_s"] = result["steps"] / result["seconds"]
    return result


# ------------------------------------------------------------------------------------------------ driver
def measurement_names() -> list[str]:
    learn = [name + suffix for name in LEARN_BACKENDS for suffix in ("", "+eval")]
    return ["ceiling-1", "ceiling-2", "workload-1", *learn, "ars-seq", "ars-async-2", "ars-seq-sb3-env"]


def preset_measurement_names() -> list[str]:
    shares = [f"share-{algo}{variant}" for algo in PRESET_ALGOS for variant in ("", "-envs8", "-envpool")]
    return [*shares, *(f"preset-{algo}-{backend}" for algo in PRESET_ALGOS for backend in PRESET_BACKENDS)]


def run_child(name: str, args: argparse.Namespace) -> dict:
    command = [sys.executable, "-m", "benchmarks.studies.throughput", "--measure", name]
    for option in ("steps", "ars_steps", "memory_iterations", "preset_steps", "soak_iterations", "soak_cycles"):
        command += [f"--{option.replace('_', '-')}", str(getattr(args, option))]
    completed = subprocess.run(command, capture_output=True, text=True, check=False, env={**os.environ, "RAY_ADDRESS": ""})
    if completed.returncode != 0:
        raise RuntimeError(f"{name} failed:\n{completed.stderr[-4000:]}")
    return json.loads(completed.stdout.strip().splitlines()[-1])


def environment() -> dict:
    return {"date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), **provenance()}


def summarise(runs: dict[str, list[dict]], memory: dict[str, dict]) -> dict:
    medians = {name: statistics.median(run["steps_per_s"] for run in results) for name, results in runs.items()}
    ceiling = medians["ceiling-1"]
    rows = {
        name: {
            "steps_per_s_median": medians[name],
            "steps_per_s_all": [round(run["steps_per_s"]) for run in results],
            "ratio_to_ceiling_1": medians[name] / ceiling,
            "main_peak_rss_mb_max": max(run["main_peak_rss_mb"] for run in results),
            "worker_peak_rss_mb_max": max(max(run.get("worker_peak_rss_mb") or [0]) for run in results),
        }
        for name, results in runs.items()
    }
    return {
        "rows": rows,
        "targets": {
            "batched-8 / ceiling-1 (>= 0.8)": medians["batched-8"] / ceiling,
            "batched-8 / workload-1": medians["batched-8"] / medians["workload-1"],
            "processes-2 / processes-1 (>= 1.7)": medians["processes-2"] / medians["processes-1"],
            "processes-2 / batched-8": medians["processes-2"] / medians["batched-8"],
            "ceiling-2 / ceiling-1": medians["ceiling-2"] / ceiling,
            "processes-2 / ceiling-2": medians["processes-2"] / medians["ceiling-2"],
            "batched-8 / ars-seq (>= 10)": medians["batched-8"] / medians["ars-seq"],
            "batched-8 / ars-seq-sb3-env": medians["batched-8"] / medians["ars-seq-sb3-env"],
            "processes-2 / ars-async-2": medians["processes-2"] / medians["ars-async-2"],
        },
        "memory": memory,
    }


def write_markdown(record: dict, path: Path) -> None:
    lines = [
        "# Throughput: env steps per second on LunarLanderContinuous-v3",
        "",
        f"Command: `{record['command']}`  ",
        f"Date: {record['environment']['date']}, commit {record['environment']['git_commit'][:10]}  ",
        f"Machine: {machine_text(record['environment']['machine'])}  ",
        "Versions: " + ", ".join(f"{k} {v}" for k, v in record["environment"]["versions"].items()) + "  ",
        f"Settings: {json.dumps(record['settings'])}",
        "",
        "| measurement | steps/s (median) | all repeats | ratio to ceiling-1 | peak RSS main / worker (MiB) |",
        "|---|---:|---|---:|---:|",
    ]
    for name, row in record["summary"]["rows"].items():
        worker = f"{row['worker_peak_rss_mb_max']:.0f}" if row["worker_peak_rss_mb_max"] else "-"
        lines.append(
            f"| {name} | {row['steps_per_s_median']:,.0f} | {row['steps_per_s_all']} | {row['ratio_to_ceiling_1']:.2f} "
            f"| {row['main_peak_rss_mb_max']:.0f} / {worker} |"
        )
    lines += ["", "| ratio | value |", "|---|---:|"]
    lines += [f"| {name} | {value:.2f} |" for name, value in record["summary"]["targets"].items()]
    lines += ["", "Memory over 1,000 iterations (RSS of main + workers, MiB, every 100 iterations):", ""]
    for name, result in record["summary"]["memory"].items():
        samples = ", ".join(f"{iteration}: {mb:.0f}" for iteration, mb in result["samples"])
        lines.append(f"- {name}: {samples} (growth 100 -> 1000: {result['growth_mb_100_to_1000']:+.1f} MiB)")
    path.write_text("\n".join(lines) + "\n")


def summarise_presets(runs: dict[str, list[dict]], soak: dict[str, dict]) -> dict:
    medians = {name: statistics.median(run["steps_per_s"] for run in results) for name, results in runs.items()}
    rows = {
        name: {
            "steps_per_s_median": medians[name],
            "steps_per_s_all": [round(run["steps_per_s"]) for run in results],
            **(
                {"simulator_share_median": statistics.median(run["simulator_share"] for run in results)}
                if name.startswith("share-")
                else {}
            ),
        }
        for name, results in runs.items()
    }
    targets: dict[str, Any] = {}
    for algo in PRESET_ALGOS:
        speed = {backend: medians[f"preset-{algo}-{backend}"] for backend in PRESET_BACKENDS}
        targets |= {
            f"{algo}: simulator share, default engine (>= 0.9)": rows[f"share-{algo}"]["simulator_share_median"],
            f"{algo}: envpool / batched (>= 2.0)": speed["envpool"] / speed["batched"],
            f"{algo}: share inside EnvPool's steps, envpool engine": rows[f"share-{algo}-envpool"]["simulator_share_median"],
            f"{algo}: envpool-processes-2 / envpool (>= 1.7)": speed["envpool-processes-2"] / speed["envpool"],
            f"{algo}: envpool-processes-2 / envpool-processes-1": speed["envpool-processes-2"] / speed["envpool-processes-1"],
            f"{algo}: processes-2 / batched": speed["processes-2"] / speed["batched"],
            f"{algo}: processes-2 / processes-1": speed["processes-2"] / speed["processes-1"],
            f"{algo}: processes-1 / batched": speed["processes-1"] / speed["batched"],
        }
    return {"rows": rows, "targets": targets, "soak": soak}


def write_presets_markdown(record: dict, path: Path) -> None:
    environment = record["environment"]
    lines = [
        "# Throughput of the shipped presets on LunarLanderContinuous-v3: simulator share, EnvPool, scaling, soak",
        "",
        f"Command: `{record['command']}`  ",
        f"Date: {environment['date']}, commit {environment['git_commit'][:10]}  ",
        f"Machine: {machine_text(environment['machine'])}  ",
        "Versions: " + ", ".join(f"{k} {v}" for k, v in environment["versions"].items()) + "  ",
        f"Settings: {json.dumps(record['settings'])}",
        "",
        "| measurement | env steps/s (median) | all repeats | simulator share (median) |",
        "|---|---:|---|---:|",
    ]
    for name, row in record["summary"]["rows"].items():
        share = f"{row['simulator_share_median']:.3f}" if "simulator_share_median" in row else "-"
        lines.append(f"| {name} | {row['steps_per_s_median']:,.0f} | {row['steps_per_s_all']} | {share} |")
    lines += ["", "| ratio | value |", "|---|---:|"]
    lines += [f"| {name} | {value:.2f} |" for name, value in record["summary"]["targets"].items()]
    lines += ["", "Soak (RSS MiB / open fds / live child processes):", ""]
    for name, result in record["summary"]["soak"].items():
        samples = ", ".join(f"{s['at']}: {s['rss_mb']:.0f} / {s['open_fds']} / {s['children']}" for s in result["samples"])
        lines.append(f"- {name}: {samples}")
    path.write_text("\n".join(lines) + "\n")


def run_rounds(names: list[str], args: argparse.Namespace) -> dict[str, list[dict]]:
    """Every measurement ``args.repeats`` times, in interleaved rounds (each in a fresh child process)."""
    runs: dict[str, list[dict]] = {name: [] for name in names}
    for round_index in range(args.repeats):
        for name in names:
            runs[name].append(run_child(name, args))
            latest = runs[name][-1]
            share = f", simulator share {latest['simulator_share']:.3f}" if "simulator_share" in latest else ""
            print(f"round {round_index + 1}/{args.repeats} {name}: {latest['steps_per_s']:,.0f} steps/s{share}", flush=True)
    return runs


def main_presets(args: argparse.Namespace) -> None:
    runs = run_rounds(args.only or preset_measurement_names(), args)
    if args.only:
        return
    soak = {name: run_child(name, args) for name in ("soak-iterations", "soak-cycles", "soak-box2d-env")}
    record = {
        "command": "bash benchmarks/studies/throughput.sh " + " ".join(sys.argv[1:]),
        "environment": environment(),
        "settings": {
            "env": ENV_ID,
            "algorithms": "the shipped presets (constructor defaults), seed 0",
            "steps": args.preset_steps,
            "warmup_steps": WARMUP_STEPS,
            "repeats": args.repeats,
            "backends": PRESET_BACKENDS,
            "soak_iterations": args.soak_iterations,
            "soak_cycles": args.soak_cycles,
        },
        "runs": runs,
        "summary": summarise_presets(runs, soak),
    }
    (RESULTS / "throughput_presets.json").write_text(json.dumps(record, indent=1) + "\n")
    write_presets_markdown(record, RESULTS / "throughput_presets.md")
    print((RESULTS / "throughput_presets.md").read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=60_000, help="env steps per measurement (per process for ceiling-2)")
    parser.add_argument("--ars-steps", type=int, default=20_000)
    parser.add_argument("--memory-iterations", type=int, default=1_000)
    parser.add_argument("--only", nargs="*", help="run only these measurements (no files written)")
    parser.add_argument("--suite", choices=["setting", "presets"], default="setting", help="seed setting or presets")
    parser.add_argument("--preset-steps", type=int, default=300_000, help="env steps per presets-suite measurement")
    parser.add_argument("--soak-iterations", type=int, default=10_000)
    parser.add_argument("--soak-cycles", type=int, default=100)
    parser.add_argument("--measure", help=argparse.SUPPRESS)  # internal: one measurement in this (child) process
    args = parser.parse_args()
    if args.measure:
        print(json.dumps(run_measurement(args.measure, args)))
        return
    if args.suite == "presets":
        main_presets(args)
        return
    runs = run_rounds(args.only or measurement_names(), args)
    if args.only:
        return
    memory = {name: run_child(name, args) for name in ("memory-batched-8", "memory-processes-2")}
    record = {
        "command": "bash benchmarks/studies/throughput.sh " + " ".join(sys.argv[1:]),
        "environment": environment(),
        "settings": {
            "env": ENV_ID,
            "train": TRAIN_KWARGS,
            "steps": args.steps,
            "ars_steps": args.ars_steps,
            "warmup_steps": WARMUP_STEPS,
            "eval": {"freq": EVAL_FREQ, "episodes": EVAL_EPISODES},
            "repeats": args.repeats,
            "memory_iterations": args.memory_iterations,
        },
        "runs": runs,
        "summary": summarise(runs, memory),
    }
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "throughput.json").write_text(json.dumps(record, indent=1) + "\n")
    write_markdown(record, RESULTS / "throughput.md")
    print((RESULTS / "throughput.md").read_text())


if __name__ == "__main__":
    main()
