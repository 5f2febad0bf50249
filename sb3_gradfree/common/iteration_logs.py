"""What an iteration logs (``train/*``, ``rollout/*``, ``time/*``), as SB3's algorithms log theirs."""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable

import numpy as np
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.utils import safe_mean


def record_iteration(
    logger: Logger,
    iteration: int,
    reward: float,
    logs: dict[str, float],
    candidate_returns: np.ndarray,
    step: tuple[np.ndarray, np.ndarray],
    center_return: float | None,
    worker_restarts: int | None,
) -> None:
    """Record the ``train/*`` values of the iteration just done: its number, the iteration ``reward``, the algorithm's
    own ``logs``, the candidates' returns, the ``step`` (theta before and after), the unperturbed theta's return (None:
    not evaluated) and the evaluator's worker restarts (None: no evaluator)."""
    theta, new_theta = step
    logger.record("train/iterations", iteration)
    for key, value in logs.items():
        logger.record(f"train/{key}", value)
    logger.record("train/iteration_reward", reward)
    logger.record("train/candidate_return_best", float(candidate_returns.max()))
    logger.record("train/candidate_return_mean", float(candidate_returns.mean()))
    logger.record("train/candidate_return_std", float(candidate_returns.std()))
    logger.record("train/param_norm", float(np.linalg.norm(new_theta)))
    logger.record("train/step_norm", float(np.linalg.norm(new_theta - theta)))
    if center_return is not None:
        logger.record("train/center_return", center_return)
    if worker_restarts is not None:
        logger.record("engine/worker_restarts", worker_restarts)


def dump_logs(
    logger: Logger, num_timesteps: int, timesteps_at_start: int, start_time_ns: float, episodes: Iterable[dict]
) -> None:
    """Add the ``rollout/*`` values of the recent ``episodes`` (SB3's ``ep_info_buffer``) and the ``time/*`` values of
    this ``learn`` call, and write the logs."""
    elapsed = max((time.time_ns() - start_time_ns) / 1e9, sys.float_info.epsilon)
    fps = int((num_timesteps - timesteps_at_start) / elapsed)
    episodes = list(episodes)
    if episodes:
        logger.record("rollout/ep_rew_mean", safe_mean([episode["r"] for episode in episodes]))
        logger.record("rollout/ep_len_mean", safe_mean([episode["l"] for episode in episodes]))
    logger.record("time/fps", fps)
    logger.record("time/time_elapsed", int(elapsed), exclude="tensorboard")
    logger.record("time/total_timesteps", num_timesteps, exclude="tensorboard")
    logger.dump(step=num_timesteps)
