"""The evaluation protocol, the same for every algorithm: every ``every_steps`` env steps (and at the start and the
end) the current deterministic policy (for ours: the unperturbed theta) runs ``episodes`` episodes with fixed env
seeds; the final policy runs ``final_episodes`` episodes whose seeds are disjoint from all training and periodic
seeds. Wall and CPU seconds are recorded with and without the time spent in these evaluations (``train_*``: without)
and in writing checkpoints; the protocol's SB3 callback evaluates, stops at the wall / CPU budget and checkpoints at
each algorithm's safe points. SIGTERM asks a run to pause: it checkpoints at its next safe point and exits."""

from __future__ import annotations

import copy
import os
import resource
import time
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

from benchmarks.harness.checkpoints import CheckpointStore
from benchmarks.harness.models import make_env, spec_algo
from benchmarks.harness.provenance import machine_name
from benchmarks.harness.resume import callback_state, restore_callback, rng_state, write_checkpoint
from benchmarks.harness.settings import OFF_POLICY, OURS, PEERS

#: the exit status of a run that paused on SIGTERM (EX_TEMPFAIL: start it again to go on)
PAUSED_EXIT = 75


class RunPaused(Exception):
    """Raised at a run's safe point once it has written the checkpoint that a pause (SIGTERM) asked for."""


class PauseRequest:
    """Whether this process was asked to pause (SIGTERM), and whether its run can checkpoint (else it just exits)."""

    requested = False
    can_checkpoint = False

    @classmethod
    def handle(cls, signum: int, frame: Any) -> None:
        cls.requested = True
        if not cls.can_checkpoint:
            raise SystemExit(PAUSED_EXIT)


def cpu_seconds() -> float:
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def evaluate(model: Any, envs: list[gym.Env], seeds: list[int], run_seed: int) -> list[float]:
    """Return of the deterministic policy on one episode per env seed (random actions when model is None: drawn
    from the action space seeded with the run's seed, so that each seed of the random baseline differs). Our
    algorithms' and the peers' episodes run in lockstep, ``len(envs)`` at a time with one batched ``predict`` per
    step: the same episodes, about twice as fast (a batched forward pass rounds differently from one at a time, so
    returns may differ in the second decimal). SB3's run one after another, as its ``evaluate_policy`` does."""
    if model is not None and spec_algo(model) in (*OURS, *PEERS):
        chunks = [seeds[start : start + len(envs)] for start in range(0, len(seeds), len(envs))]
        return [ret for chunk in chunks for ret in lockstep_returns(model, envs, chunk)]
    env = envs[0]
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


def lockstep_returns(model: Any, envs: list[gym.Env], seeds: list[int]) -> list[float]:
    """Return of the deterministic policy on one episode per env seed, the episodes stepped side by side."""
    obs = np.stack([env.reset(seed=seed)[0] for env, seed in zip(envs, seeds)])
    totals, active = [0.0] * len(seeds), np.ones(len(seeds), dtype=bool)
    while active.any():
        playing = np.flatnonzero(active)
        actions, _ = model.predict(obs[playing], deterministic=True)
        for index, action in zip(playing, actions):
            obs[index], reward, terminated, truncated, _ = envs[index].step(action)
            totals[index] += float(reward)
            active[index] = not (terminated or truncated)
    return totals


class Protocol:
    """The learning curve: evaluations every ``every_steps`` env steps, with the clock of training alone (evaluations
    and checkpoint writing excluded), and the run's checkpoints."""

    def __init__(
        self, env_id: str, evaluation: dict, seed: int, spec: dict, store: CheckpointStore | None, checkpoint_every: float
    ) -> None:
        self.envs = [make_env(env_id) for _ in range(evaluation["episodes"])]
        self.every, self.episodes = evaluation["every_steps"], evaluation["episodes"]
        self.seeds = [evaluation["periodic_seed_offset"] + 1000 * seed + i for i in range(self.episodes)]
        self.run_seed, self.algo = seed, spec["algo"]
        self.budget_wall, self.budget_cpu = spec.get("budget_seconds"), spec.get("budget_cpu_seconds")
        self.store, self.checkpoint_every = store, checkpoint_every
        self.curve: list[dict] = []
        self.train_curve: list[dict] = []  # ours: one entry per iteration
        self.iterations_done = False
        self.finished = False  # training is over (only the final evaluation is left)
        self.eval_wall = self.eval_cpu = self.checkpoint_wall = self.checkpoint_cpu = 0.0
        self.start_wall, self.start_cpu = time.perf_counter(), cpu_seconds()
        self.next_eval = 0
        self.resumed_at_steps: list[int] = []
        self.machines = [machine_name()]  # one more for each resume on another machine: its seconds mix machines
        self.checkpoints_written = 0
        self.peak_rss_mb = 0.0
        self.last_checkpoint_wall = 0.0
        self.callbacks: list = []  # the run's own callbacks, whose state the checkpoints keep
        self.restored_callbacks: list = []  # their state from the checkpoint resumed from
        self.on_evaluation: Callable[[dict], None] | None = None

    def train_clock(self) -> tuple[float, float]:
        """Wall and CPU seconds of training so far, without the evaluations and the checkpoints."""
        wall = time.perf_counter() - self.start_wall - self.eval_wall - self.checkpoint_wall
        return wall, cpu_seconds() - self.start_cpu - self.eval_cpu - self.checkpoint_cpu

    def maybe_evaluate(self, model: Any, steps: int, force: bool = False) -> None:
        if steps < self.next_eval and not force:
            return
        wall, cpu = self.train_clock()
        start_wall, start_cpu = time.perf_counter(), cpu_seconds()
        returns = evaluate(model, self.envs, self.seeds, self.run_seed)
        self.eval_wall += time.perf_counter() - start_wall
        self.eval_cpu += cpu_seconds() - start_cpu
        self.curve.append(
            {
                "steps": steps,
                "train_wall_s": wall,
                "train_cpu_s": cpu,
                "mean": float(np.mean(returns)),
                "std": float(np.std(returns)),
                "returns": returns,
                # more runnable processes than cores inflate CPU seconds too (caches), not only wall seconds
                "load_1min": os.getloadavg()[0],
            }
        )
        self.next_eval = (steps // self.every + 1) * self.every
        if self.on_evaluation is not None:
            self.on_evaluation(self.curve[-1])

    def out_of_time(self) -> bool:
        if self.budget_wall is None and self.budget_cpu is None:
            return False  # (the clock reads two getrusage calls: at every env step they cost ours a few per cent)
        wall, cpu = self.train_clock()
        over_wall = self.budget_wall is not None and wall >= self.budget_wall
        return over_wall or (self.budget_cpu is not None and cpu >= self.budget_cpu)

    # -------------------------------------------------------------------------------------------- checkpoints
    def maybe_checkpoint(self, model: Any, rng: dict, force: bool = False) -> None:
        """Write a checkpoint at this safe point if ``checkpoint_every`` training seconds have passed since the last, or
        if a pause was asked for (then raise :class:`RunPaused`)."""
        due = force or PauseRequest.requested or self.train_clock()[0] - self.last_checkpoint_wall >= self.checkpoint_every
        if self.store is None or not due:
            return
        start_wall, start_cpu = time.perf_counter(), cpu_seconds()
        self.last_checkpoint_wall = self.train_clock()[0]
        self.checkpoints_written += 1
        self.peak_rss_mb = max(self.peak_rss_mb, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
        state = {"protocol": self.state(), "rng": rng, "callbacks": [callback_state(cb) for cb in self.callbacks]}
        self.store.save(lambda folder: write_checkpoint(folder, model, state))
        self.checkpoint_wall += time.perf_counter() - start_wall
        self.checkpoint_cpu += cpu_seconds() - start_cpu
        if PauseRequest.requested:
            raise RunPaused(f"paused at {model.num_timesteps} env steps (checkpoint {self.checkpoints_written})")

    def state(self) -> dict:
        """What a resumed run needs to go on with this curve and these clocks."""
        train_wall, train_cpu = self.train_clock()
        names = (
            "curve",
            "train_curve",
            "iterations_done",
            "finished",
            "next_eval",
            "eval_wall",
            "eval_cpu",
            "checkpoint_wall",
            "checkpoint_cpu",
            "resumed_at_steps",
            "machines",
            "checkpoints_written",
            "peak_rss_mb",
            "last_checkpoint_wall",
        )
        return {
            **{name: copy.deepcopy(getattr(self, name)) for name in names},
            "train_wall": train_wall,
            "train_cpu": train_cpu,
        }

    def restore(self, state: dict, steps: int) -> None:
        """Go on from a checkpoint's state; the clocks go on from its training, evaluation and checkpoint seconds."""
        train_wall, train_cpu = state.pop("train_wall"), state.pop("train_cpu")
        self.__dict__.update(state)
        self.start_wall = time.perf_counter() - train_wall - self.eval_wall - self.checkpoint_wall
        self.start_cpu = cpu_seconds() - train_cpu - self.eval_cpu - self.checkpoint_cpu
        self.resumed_at_steps = [*self.resumed_at_steps, steps]
        # (a checkpoint from before machines were stored has this machine's name: checkpoints stay on their machine)
        if self.machines[-1] != machine_name():
            self.machines = [*self.machines, machine_name()]


def protocol_callback(protocol: Protocol, budget_iterations: int | None):
    """An SB3 callback that evaluates at the protocol's steps, stops at the wall-clock / CPU budget and writes the
    checkpoints at safe points: for ours after an iteration; for SB3's off-policy algorithms when an episode has just
    ended and been trained on; for ARS at the start of an iteration (with the torch RNG state from before it drew
    its perturbations, which is the one at the start of the iteration before: its evaluations draw nothing). For ours
    it also records every iteration's training reward (the seminar report's curves) and stops after
    ``budget_iterations``. It must come after the run's other callbacks, so that a checkpoint sees their update."""
    from stable_baselines3.common.callbacks import BaseCallback

    class ProtocolCallback(BaseCallback):
        episode_ended = False
        torch_state: Any = None

        def _on_training_start(self) -> None:
            for callback, state in zip(protocol.callbacks, protocol.restored_callbacks):
                restore_callback(callback, state)

        def _on_step(self) -> bool:
            if protocol.iterations_done:
                return False  # the iteration that has just been evaluated is discarded: theta stays as it was
            dones = self.locals.get("dones")
            self.episode_ended = dones is not None and bool(dones[0])
            protocol.maybe_evaluate(self.model, self.model.num_timesteps)
            return not protocol.out_of_time()

        def _on_rollout_start(self) -> None:
            import torch

            algo = spec_algo(self.model)
            if algo in OFF_POLICY and self.episode_ended:
                protocol.maybe_checkpoint(self.model, rng_state(self.model))
            elif algo == "ars":
                if self.torch_state is not None and self.model.num_timesteps > 0:
                    protocol.maybe_checkpoint(self.model, rng_state(self.model, self.torch_state))
                self.torch_state = torch.get_rng_state()

        def _on_rollout_end(self) -> None:
            model: Any = self.model  # one of ours (a PopulationBasedAlgorithm) where it has an iteration reward
            if not hasattr(model, "last_iteration_reward"):
                return
            protocol.train_curve.append(
                {
                    "iteration": model.iteration,
                    "steps": model.num_timesteps,
                    "reward": model.last_iteration_reward,
                    "sigma": model.last_update.logs.get("sigma"),
                }
            )
            protocol.iterations_done = budget_iterations is not None and model.iteration >= budget_iterations
            if not protocol.iterations_done:
                protocol.maybe_checkpoint(model, rng_state(model))

    return ProtocolCallback()
