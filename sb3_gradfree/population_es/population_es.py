"""Population method: keep the best of n random perturbations (the seed report's Algorithm 2)."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv, Schedule

from sb3_gradfree.common.base import PopulationBasedAlgorithm, check_positive_int
from sb3_gradfree.common.policies import MlpPolicy


class PopulationES(PopulationBasedAlgorithm):
    """Population-based random search: theta moves to the best of n perturbed candidates.

    Each iteration samples n perturbations delta_j ~ N(0, sigma^2), evaluates theta + delta_j on ``n_eval_episodes``
    episodes each (mean return R_j) and sets theta <- theta + delta_{argmax_j R_j}. This is Algorithm 2 of the seed
    report: a (1, n) evolution strategy (Beyer & Schwefel, 2002, https://doi.org/10.1023/A:1015059928466) without
    elitism, so theta always moves, even when every candidate is worse than theta.

    The iteration reward (``train/iteration_reward``, fed to :class:`~sb3_gradfree.SigmaAnnealingCallback`) is the best
    candidate's mean return max_j R_j. ``train/candidate_return_*`` log the best, mean and std of the R_j.

    :param policy: policy class or alias (``"MlpPolicy"``)
    :param env: env or env id (a VecEnv with K envs evaluates K candidate episodes in lockstep)
    :param n_perturbations: n, candidates per iteration
    :param sigma: standard deviation of the perturbations (float or Schedule)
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
        n_perturbations: int = 10,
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
        check_positive_int("n_perturbations", n_perturbations)
        self._n_perturbations = n_perturbations
        super().__init__(
            policy,
            env,
            learning_rate=1.0,  # unused: the step is the winning perturbation itself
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
        return self._n_perturbations

    def _candidate_layout(self) -> tuple[np.ndarray, np.ndarray]:
        return np.arange(self.n_perturbations), np.ones(self.n_perturbations)  # theta + delta_j

    def _update(self, theta: np.ndarray, deltas: np.ndarray, candidate_returns: np.ndarray) -> tuple[np.ndarray, float]:
        best = int(np.argmax(candidate_returns))
        return theta + deltas[best], float(candidate_returns[best])
