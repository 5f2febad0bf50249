"""The ``"vecenv"`` backend: the jobs run through a VecEnv's own ``step`` (any VecEnv and wrapper, e.g.
SubprocVecEnv), for envs the engine loop cannot reach."""

from __future__ import annotations

from typing import cast

import numpy as np

from sb3_gradfree.engine.base import Backend, EngineSetup, Evaluator, VecEnv
from sb3_gradfree.engine.forward import BatchedMlp
from sb3_gradfree.engine.jobs import NON_FINITE_MESSAGE, IterationTask, JobResults, NonFiniteError, collected_obs_dim


def run_jobs_on_vec_env(venv: VecEnv, forward: BatchedMlp, task: IterationTask) -> JobResults:
    """All jobs of ``task`` on the K envs of an SB3 VecEnv (any VecEnv, wrappers included), stepped in lockstep.

    The VecEnv resets its envs itself when an episode ends, so episode seeds come from its own seeding (set from the
    task at the start of each iteration): results are reproducible but differ from the engine loop's
    (``run_jobs``). The return of an episode is the Monitor's ``info["episode"]["r"]``
    when there is one (the raw return even under VecNormalize's reward normalisation), otherwise the sum of the
    VecEnv's rewards.
    """
    n_envs, n_jobs = venv.num_envs, task.n_jobs
    normalization = task.obs_normalization  # the policy's own (a VecNormalize in venv normalises by itself)
    collect = collected_obs_dim(task) is not None
    results = JobResults.empty(n_jobs, collected_obs_dim(task))
    params = task.candidates.params(task.job_candidates)
    slot_params = np.zeros((n_envs, task.n_params), dtype=np.float32)
    layers = forward.bind(slot_params)
    slot_job = np.arange(n_envs)
    slot_job[slot_job >= n_jobs] = -1
    slot_params[slot_job >= 0] = params[slot_job[slot_job >= 0]]
    venv.seed(int(task.seeds_of(np.array([0]))[0]))
    obs = cast(np.ndarray, venv.reset())
    next_job = n_envs
    while (slot_job >= 0).any():
        if not np.isfinite(obs).all():
            raise NonFiniteError(NON_FINITE_MESSAGE)
        active = slot_job >= 0
        if collect:
            assert results.obs_sum is not None and results.obs_sq_sum is not None
            active_obs = obs[active].reshape(int(active.sum()), -1)
            np.add.at(results.obs_sum, slot_job[active], active_obs)
            np.add.at(results.obs_sq_sum, slot_job[active], np.square(active_obs, dtype=np.float64))
        new_obs, rewards, dones, infos = venv.step(forward(obs if normalization is None else normalization(obs), layers))
        obs = cast(np.ndarray, new_obs)
        if not np.isfinite(rewards).all():
            raise NonFiniteError(NON_FINITE_MESSAGE)
        results.returns[slot_job[active]] += rewards[active]
        results.lengths[slot_job[active]] += 1
        for slot in np.flatnonzero(dones & active).tolist():
            monitor_episode = infos[slot].get("episode")
            if monitor_episode:
                results.returns[slot_job[slot]] = monitor_episode["r"]
            slot_job[slot] = next_job if next_job < n_jobs else -1
            if next_job < n_jobs:
                slot_params[slot] = params[next_job]
            next_job += 1
    return results


class VecEnvEvaluator(Evaluator):
    """Compatibility path: the jobs run through the VecEnv's own ``step`` (works with any VecEnv and wrapper)."""

    def __init__(self, venv: VecEnv, forward: BatchedMlp) -> None:
        self.venv, self.forward = venv, forward

    def evaluate(self, task: IterationTask) -> JobResults:
        return run_jobs_on_vec_env(self.venv, self.forward, task)


def build(setup: EngineSetup) -> VecEnvEvaluator:
    assert setup.vec_env is not None
    return VecEnvEvaluator(setup.vec_env, setup.forward)


BACKEND = Backend("vecenv", (), build, steps_vec_env=True)
