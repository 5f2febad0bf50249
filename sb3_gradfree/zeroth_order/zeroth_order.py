"""Zeroth-order optimisation: antithetic two-point random search (the seed report's Algorithm 1)."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv, Schedule

from sb3_gradfree.common.base import PopulationBasedAlgorithm, check_positive_float
from sb3_gradfree.common.policies import MlpPolicy


class ZerothOrder(PopulationBasedAlgorithm):
    """Zeroth-order optimisation with one antithetic pair of perturbations per iteration.

    Each iteration samples delta ~ N(0, sigma^2) shaped like theta, evaluates theta + delta and theta - delta on
    ``n_eval_episodes`` episodes each (mean returns R+ and R-), estimates g = 1/2 (R+ - R-) delta and sets
    theta <- theta + learning_rate * g. This is Algorithm 1 of the seed report; the same two-point estimator is the
    basis of Basic Random Search (Mania et al., 2018, https://arxiv.org/abs/1803.07055).

    The iteration reward (``train/iteration_reward``, fed to :class:`~sb3_gradfree.SigmaAnnealingCallback`) is the
    mean of R+ and R-. ``train/candidate_return_*`` log R+ and R-.

    The defaults are the seed report's reference run (learning_rate 0.01, sigma 0.5, one episode, hidden 128). They
    do not solve LunarLanderContinuous-v3; sigma 0.1 with 3 episodes per candidate learns (see README).

    :param policy: policy class or alias (``"MlpPolicy"``)
    :param env: env or env id (a VecEnv with K envs evaluates K candidate episodes in lockstep)
    :param learning_rate: alpha, the step size (float or Schedule of the progress remaining)
    :param sigma: standard deviation of the perturbation (float or Schedule)
    :param n_eval_episodes: m, episodes per candidate
    :param n_center_episodes: episodes of the unperturbed theta per iteration, logged as ``train/center_return``
    :param evaluator: where candidate episodes run: ``"auto"``, ``"batched"``, ``"processes"``, ``"ray"`` or
        ``"vecenv"`` (see :class:`~sb3_gradfree.common.base.PopulationBasedAlgorithm`); theta is bit-identical on
        ``"batched"`` (any ``n_envs``), ``"processes"`` and ``"ray"``
    :param evaluator_kwargs: evaluator options: ``n_workers``, ``envs_per_worker``, ``env_factory``, ``address``
    :param policy_kwargs: keyword arguments of the policy (``net_arch``, ``activation_fn``)
    :param stats_window_size: episodes averaged for ``rollout/ep_rew_mean`` and ``rollout/ep_len_mean``
    :param tensorboard_log: TensorBoard log directory (None: no TensorBoard)
    :param verbose: 0 silent, 1 training info, 2 debug
    :param seed: seed of the policy initialisation, the envs and the perturbation noise
    :param device: torch device of the policy
    :param _init_setup_model: whether to build the policy at construction
    """

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str,
        learning_rate: float | Schedule = 0.01,
        sigma: float | Schedule = 0.5,
        n_eval_episodes: int = 1,
        n_center_episodes: int = 0,
        evaluator: str = "auto",
        evaluator_kwargs: dict[str, Any] | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "cpu",
        _init_setup_model: bool = True,
    ) -> None:
        super().__init__(
            policy,
            env,
            learning_rate=learning_rate,
            sigma=sigma,
            n_eval_episodes=n_eval_episodes,
            n_center_episodes=n_center_episodes,
            evaluator=evaluator,
            evaluator_kwargs=evaluator_kwargs,
            policy_kwargs=policy_kwargs,
            stats_window_size=stats_window_size,
            tensorboard_log=tensorboard_log,
            verbose=verbose,
            seed=seed,
            device=device,
            _init_setup_model=_init_setup_model,
        )

    @property
    def n_perturbations(self) -> int:
        return 1

    def _candidate_layout(self) -> tuple[np.ndarray, np.ndarray]:
        return np.array([0, 0]), np.array([1.0, -1.0])  # theta + delta, theta - delta

    def _update(self, theta: np.ndarray, deltas: np.ndarray, candidate_returns: np.ndarray) -> tuple[np.ndarray, float]:
        learning_rate = self.current_learning_rate
        check_positive_float("learning_rate (schedule value at this progress)", learning_rate)
        self.logger.record("train/learning_rate", learning_rate)
        return_plus, return_minus = candidate_returns
        gradient = 0.5 * (return_plus - return_minus) * deltas[0]
        return (theta + learning_rate * gradient).astype(np.float32), float(0.5 * (return_plus + return_minus))
