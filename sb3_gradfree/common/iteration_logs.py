"""What an iteration logs (``train/*``, ``rollout/*``, ``time/*``), as SB3's algorithms log theirs."""

from __future__ import annotations

import sys
import time
from typing import TYPE_CHECKING

import numpy as np
from stable_baselines3.common.utils import safe_mean

if TYPE_CHECKING:
    from sb3_gradfree.common.base import PopulationBasedAlgorithm


def record_iteration(
    model: PopulationBasedAlgorithm,
    logs: dict[str, float],
    candidate_returns: np.ndarray,
    theta: np.ndarray,
    new_theta: np.ndarray,
) -> None:
    """Record the ``train/*`` values of the iteration just done (``logs``: the algorithm's own)."""
    logger = model.logger
    logger.record("train/iterations", model.iteration)
    for key, value in logs.items():
        logger.record(f"train/{key}", value)
    logger.record("train/iteration_reward", model.last_iteration_reward)
    logger.record("train/candidate_return_best", float(candidate_returns.max()))
    logger.record("train/candidate_return_mean", float(candidate_returns.mean()))
    logger.record("train/candidate_return_std", float(candidate_returns.std()))
    logger.record("train/param_norm", float(np.linalg.norm(new_theta)))
    logger.record("train/step_norm", float(np.linalg.norm(new_theta - theta)))
    if model.evaluates_center:
        logger.record("train/center_return", model.last_center_return)
    if model._evaluator is not None:
        logger.record("engine/worker_restarts", model._evaluator.worker_restarts)


def dump_logs(model: PopulationBasedAlgorithm) -> None:
    """Add the ``rollout/*`` and ``time/*`` values and write the logs."""
    elapsed = max((time.time_ns() - model.start_time) / 1e9, sys.float_info.epsilon)
    fps = int((model.num_timesteps - model._num_timesteps_at_start) / elapsed)
    logger = model.logger
    if model.ep_info_buffer:
        logger.record("rollout/ep_rew_mean", safe_mean([ep["r"] for ep in model.ep_info_buffer]))
        logger.record("rollout/ep_len_mean", safe_mean([ep["l"] for ep in model.ep_info_buffer]))
    logger.record("time/fps", fps)
    logger.record("time/time_elapsed", int(elapsed), exclude="tensorboard")
    logger.record("time/total_timesteps", model.num_timesteps, exclude="tensorboard")
    logger.dump(step=model.num_timesteps)
