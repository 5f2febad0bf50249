"""Zeroth-order optimisation: antithetic two-point random search (the seminar report's Algorithm 1)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv, Schedule

from sb3_gradfree.checks import check_bool, check_positive_float, check_positive_int
from sb3_gradfree.common.fitness import best_indices, check_fitness_shaping, shape_fitness
from sb3_gradfree.common.gaussian import GaussianAlgorithm
from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.common.population import Update
from sb3_gradfree.engine.candidates import Candidates, GaussianCandidates


class ZerothOrder(GaussianAlgorithm):
    """Zeroth-order optimisation with antithetic pairs of perturbations: Basic and Augmented Random Search.

    Each iteration samples delta ~ N(0, sigma^2) shaped like theta, evaluates theta + delta and theta - delta on
    ``n_eval_episodes`` episodes each (mean returns R+ and R-), estimates g = 1/2 (R+ - R-) delta and sets
    theta <- theta + learning_rate * g. This is Algorithm 1 of the seminar report; the same two-point estimator is the
    basis of Basic Random Search (Mania et al., 2018, https://arxiv.org/abs/1803.07055).

    With ``n_directions`` = N > 1 an iteration samples N perturbations and averages their two-point estimates,
    g = 1/(2N) sum_k (R+_k - R-_k) delta_k: Basic Random Search. The options of Augmented Random Search (ARS, Mania et
    al., 2018, https://arxiv.org/abs/1803.07055; sb3-contrib's ``ARS``) are each a setting here: ``top_k`` b
    keeps the b directions with the largest max(R+_k, R-_k) (ARS V1-t/V2-t), ``normalize_step`` divides g by the
    standard deviation of the 2b returns used (ARS's sigma_R), and the policy's ``normalize_obs`` is ARS V2's state
    normalisation. ``fitness_shaping="centered_ranks"`` replaces every return by its centred rank in [-0.5, 0.5] before
    the estimate (Salimans et al., 2017, https://arxiv.org/abs/1703.03864; Wierstra et al., 2014).

    The iteration reward (``train/iteration_reward``, fed to ``SigmaAnnealingCallback``) is the
    mean of all R+ and R- (the raw returns, before shaping). ``train/candidate_return_*`` log them.

    The defaults are the ``LunarLanderContinuous-v3`` preset (``sb3_gradfree.hyperparams``), found by
    the benchmarks' search. The seminar report's Algorithm 1 is ``ZerothOrder.from_preset("seminar-report", env)``:
    learning_rate 0.01, sigma 0.5, one direction, one episode, no other option.

    The other parameters are those of ``GaussianAlgorithm``.

    :param learning_rate: alpha, the step size (float or Schedule of the progress remaining)
    :param sigma: standard deviation of the perturbation (float or Schedule)
    :param n_eval_episodes: m, episodes per candidate
    :param n_directions: N, antithetic pairs per iteration (1: the seminar report's algorithm)
    :param top_k: b, how many of the N directions the step uses, those with the best max(R+, R-) (None: all N;
        formerly ``top_directions``, still accepted with a DeprecationWarning)
    :param normalize_step: divide the step by the standard deviation of the returns it uses (ARS)
    :param fitness_shaping: ``"none"`` (raw returns), ``"centered_ranks"``, or a function of the returns
    """

    algorithm_name = "zeroth_order"
    renamed_parameters = {"top_directions": ("top_k", lambda value, arguments: value)}

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str,
        learning_rate: float | Schedule = 1.0,
        sigma: float | Schedule = 0.05,
        n_eval_episodes: int = 2,
        n_directions: int = 8,
        top_k: int | None = 4,
        normalize_step: bool = True,
        fitness_shaping: str | Callable[[np.ndarray], np.ndarray] = "none",
        n_center_episodes: int = 0,
        common_random_numbers: bool = True,
        noise_correlation: float = 0.0,
        weight_decay: float = 0.0,
        reward_offset: float = 0.0,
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
        check_positive_int("n_directions", n_directions)
        if top_k is not None:
            check_positive_int("top_k", top_k)
            if top_k > n_directions:
                raise ValueError(f"top_k must be <= n_directions={n_directions} (or None), got {top_k}")
        check_bool("normalize_step", normalize_step)
        check_fitness_shaping(fitness_shaping)
        self.n_directions, self.top_k = n_directions, top_k
        self.normalize_step, self.fitness_shaping = bool(normalize_step), fitness_shaping
        check_positive_float("learning_rate", learning_rate)
        super().__init__(
            policy,
            env,
            sigma=sigma,
            learning_rate=learning_rate,
            n_eval_episodes=n_eval_episodes,
            n_center_episodes=n_center_episodes,
            common_random_numbers=common_random_numbers,
            noise_correlation=noise_correlation,
            weight_decay=weight_decay,
            reward_offset=reward_offset,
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
    def n_candidates(self) -> int:
        return 2 * self.n_directions

    def _ask(self, theta: np.ndarray) -> GaussianCandidates:
        # theta + delta_k, theta - delta_k for each direction k
        rows, signs = np.repeat(np.arange(self.n_directions), 2), np.tile([1.0, -1.0], self.n_directions)
        return self._gaussian_candidates(theta, self._iteration_sigma(), self.n_directions, rows, signs)

    def _tell(self, candidates: Candidates, candidate_returns: np.ndarray) -> Update:
        assert isinstance(candidates, GaussianCandidates)
        learning_rate = self.current_learning_rate
        check_positive_float("learning_rate (schedule value at this progress)", learning_rate)
        returns = shape_fitness(candidate_returns, self.fitness_shaping).reshape(self.n_directions, 2)
        used = np.arange(self.n_directions)
        if self.top_k is not None:
            used = np.sort(best_indices(candidate_returns.reshape(-1, 2).max(axis=1), self.top_k))
        differences = returns[used, 0] - returns[used, 1]
        if self.normalize_step:
            spread = float(returns[used].std())
            differences = differences / spread if spread > 0 else np.zeros_like(differences)
        gradient = (0.5 / len(used)) * (differences @ candidates.deltas()[used].astype(np.float64))
        theta = (candidates.center + learning_rate * gradient).astype(np.float32)
        logs = {"sigma": float(candidates.sigma), "learning_rate": learning_rate}
        return Update(theta, float(candidate_returns.mean()), logs)
