"""Observation statistics of the engine: the normalisation an iteration's candidates act with, and the merge of the
observations they saw into the running statistics (the policy's own, or a VecNormalize's)."""

from __future__ import annotations

import contextlib
import copy
from collections.abc import Iterator

import numpy as np
from stable_baselines3.common.running_mean_std import RunningMeanStd
from stable_baselines3.common.vec_env import VecEnv, VecNormalize, unwrap_vec_normalize

from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.engine.forward import ObsNormalization
from sb3_gradfree.engine.jobs import IterationTask, JobResults


def obs_normalization(policy: MlpPolicy, normalizer: VecNormalize | None, uses_vec_env_steps: bool) -> ObsNormalization | None:
    """The policy's observation normalisation (``normalize_obs``), else the VecNormalize ``normalizer``'s, done by the
    engine (a backend that steps the VecEnv itself, ``uses_vec_env_steps``, gets VecNormalize's from the VecEnv)."""
    own = policy.obs_normalization(update=True)
    if own is not None:
        return own
    if normalizer is None or not normalizer.norm_obs or uses_vec_env_steps:
        return None
    obs_rms = normalizer.obs_rms
    assert isinstance(obs_rms, RunningMeanStd)  # Box observations (check_spaces); the engine works on flat ones
    mean, var = np.ravel(obs_rms.mean), np.ravel(obs_rms.var)
    return ObsNormalization(mean, var, normalizer.epsilon, normalizer.clip_obs, normalizer.training)


def update_obs_statistics(
    policy: MlpPolicy, normalizer: VecNormalize | None, task: IterationTask, results: JobResults
) -> None:
    """Merge the observations of the iteration's episodes into the running statistics (the policy's own, else
    VecNormalize's), in job order."""
    if task.obs_normalization is None or not task.obs_normalization.update:
        return
    assert results.obs_sum is not None and results.obs_sq_sum is not None
    with running_statistics(policy, normalizer) as statistics:
        shape = statistics.mean.shape
        for count, obs_sum, obs_sq_sum in zip(results.lengths, results.obs_sum, results.obs_sq_sum):
            mean, var = obs_sum / count, np.maximum(obs_sq_sum / count - (obs_sum / count) ** 2, 0.0)
            statistics.update_from_moments(mean.reshape(shape), var.reshape(shape), int(count))


@contextlib.contextmanager
def running_statistics(policy: MlpPolicy, normalizer: VecNormalize | None) -> Iterator[RunningMeanStd]:
    """The running observation statistics that the engine's observations update: the policy's own, else VecNormalize's."""
    if policy.normalize_obs:
        with policy.obs_statistics() as statistics:
            yield statistics
        return
    assert normalizer is not None and isinstance(normalizer.obs_rms, RunningMeanStd)
    yield normalizer.obs_rms


def check_single_obs_normalization(policy_normalizes: bool, env: VecEnv | None) -> None:
    """Refuse a policy that normalises observations on an env that a VecNormalize already normalises."""
    normalizer = None if env is None else unwrap_vec_normalize(env)
    if policy_normalizes and normalizer is not None and normalizer.norm_obs:
        raise ValueError(
            "observations would be normalised twice: policy_kwargs normalize_obs=True and a VecNormalize with "
            "norm_obs=True; keep one (VecNormalize(norm_obs=False) still normalises rewards)"
        )


@contextlib.contextmanager
def vec_normalize_restored_on(error: type[Exception], normalizer: VecNormalize | None) -> Iterator[None]:
    """Undo a VecNormalize's statistics updates if ``error`` is raised (it saw the NaN observation first)."""
    statistics = copy.deepcopy((normalizer.obs_rms, normalizer.ret_rms, normalizer.returns)) if normalizer else None
    try:
        yield
    except error:
        if normalizer is not None and statistics is not None:
            normalizer.obs_rms, normalizer.ret_rms, normalizer.returns = statistics
        raise
