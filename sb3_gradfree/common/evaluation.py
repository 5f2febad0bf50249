"""Candidate evaluation: the one place where perturbed policies are run in the environment.

All episodes of an iteration (``sum(n_episodes)`` jobs) are spread over the K envs of the VecEnv, which are
stepped in lockstep. The actions of the K envs come from one batched numpy forward pass with one parameter vector per
env (no ``predict`` call per step). An env whose episode ends takes the next pending job; an env with no job left
keeps stepping (a VecEnv steps all its envs) but its transitions are neither counted nor reported.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, cast

import numpy as np
from stable_baselines3.common.vec_env import VecEnv

from sb3_gradfree.common.policies import BatchedMlp

#: ``on_step(n_counted, dones, infos, rewards) -> continue``: called once per VecEnv step with the number of env steps
#: that belong to candidate episodes, the done flags of the envs (False for idle envs, whose episodes do not count) and
#: the VecEnv's infos and rewards (one per env, as SB3 callbacks expect; empty / 0 for idle envs).
StepHook = Callable[[int, np.ndarray, list[dict[str, Any]], np.ndarray], bool]


class NonFiniteError(FloatingPointError):
    """An observation or reward from the environment was NaN or infinite."""


@dataclass
class EvaluationResult:
    """Return and length of every episode, shape (n_candidates, max(n_episodes)), NaN / 0 where a candidate has fewer
    episodes; ``completed`` is False if a callback stopped the evaluation."""

    returns: np.ndarray
    lengths: np.ndarray
    completed: bool


def evaluate_candidates(
    env: VecEnv,
    obs: np.ndarray,
    forward: BatchedMlp,
    candidates: np.ndarray,
    n_episodes: np.ndarray,
    on_step: StepHook,
) -> EvaluationResult:
    """Run ``n_episodes[c]`` episodes of each candidate parameter vector ``candidates[c]`` on ``env``.

    ``obs`` must be the first observation of a fresh episode in every env (as returned by ``env.reset()``).

    The return of an episode is the Monitor's ``info["episode"]["r"]`` (the raw return, also what SB3 logs as
    ``rollout/ep_rew_mean``) when the env is Monitor-wrapped, otherwise the sum of the rewards the VecEnv returned.
    """
    n_envs = env.num_envs
    job_candidate = np.repeat(np.arange(len(candidates)), n_episodes)
    job_episode = np.concatenate([np.arange(count) for count in n_episodes])
    n_jobs = len(job_candidate)
    returns = np.full((len(candidates), int(n_episodes.max())), np.nan)
    lengths = np.zeros(returns.shape, dtype=np.int64)
    slot_job = np.full(n_envs, -1)
    slot_params = np.zeros((n_envs, candidates.shape[1]), dtype=np.float32)
    layers = forward.bind(slot_params)
    episode_return = np.zeros(n_envs)
    episode_length = np.zeros(n_envs, dtype=np.int64)

    def assign(slot: int, job: int) -> None:
        slot_job[slot] = job if job < n_jobs else -1
        if job < n_jobs:
            slot_params[slot] = candidates[job_candidate[job]]
        episode_return[slot] = 0.0
        episode_length[slot] = 0

    if not np.isfinite(obs).all():
        raise NonFiniteError("the environment returned a NaN or infinite observation at reset")
    for slot in range(n_envs):
        assign(slot, slot)
    next_job = n_envs
    while (slot_job >= 0).any():
        active = slot_job >= 0
        new_obs, rewards, dones, infos = env.step(forward(obs, layers))
        obs = cast(np.ndarray, new_obs)
        if not (np.isfinite(rewards).all() and np.isfinite(obs).all()):
            raise NonFiniteError(
                "the environment returned a NaN or infinite reward or observation; "
                "the iteration was abandoned and the parameters were left unchanged"
            )
        episode_return += rewards
        episode_length += 1
        counted_dones = dones & active
        if not active.all():  # idle envs' transitions are not part of training: callbacks must not see them
            infos = [info if is_active else {} for info, is_active in zip(infos, active)]
            rewards = np.where(active, rewards, 0.0)
        if not on_step(int(active.sum()), counted_dones, infos, rewards):
            return EvaluationResult(returns, lengths, completed=False)
        for done_slot in np.flatnonzero(counted_dones).tolist():
            job = int(slot_job[done_slot])
            candidate, episode = job_candidate[job], job_episode[job]
            monitor_episode = infos[done_slot].get("episode")
            returns[candidate, episode] = monitor_episode["r"] if monitor_episode else episode_return[done_slot]
            lengths[candidate, episode] = episode_length[done_slot]
            assign(done_slot, next_job)
            next_job += 1
    return EvaluationResult(returns, lengths, completed=True)
