"""The noisy cross-entropy method: a diagonal Gaussian refitted to the elite candidates each iteration."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv, Schedule
from stable_baselines3.common.utils import FloatSchedule

from sb3_gradfree.checks import check_choice, check_constant_positive_float, check_finite_state, check_positive_int
from sb3_gradfree.common.fitness import ELITE_WEIGHTS, best_indices, elite_weights
from sb3_gradfree.common.gaussian import GaussianAlgorithm
from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.common.population import Update
from sb3_gradfree.engine.candidates import Candidates, GaussianCandidates


def check_extra_noise(value: float | Schedule, name: str = "extra_noise") -> None:
    constant = value(1.0) if callable(value) else value
    if isinstance(constant, bool) or not isinstance(constant, (int, float, np.floating)) or not 0 <= constant < np.inf:
        raise ValueError(f"{name} must be a finite number >= 0 or a Schedule of such numbers, got {constant!r}")


class CEM(GaussianAlgorithm):
    """Noisy cross-entropy method (Szita & Lőrincz, 2006, https://doi.org/10.1162/neco.2006.18.12.2936).

    The search distribution is a diagonal Gaussian N(theta, diag(s^2)). Each iteration samples ``n_perturbations``
    candidates theta + s * eps_j, evaluates them on ``n_eval_episodes`` episodes each, and refits the distribution to
    ``top_k`` best (the elites): theta <- the elites' mean, s^2 <- the elites' variance + ``extra_noise``; with
    ``elite_weights="log"`` both are weighted by rank, CMA-ES's recombination weights, so theta moves further toward the
    best elites (the variance is taken about the new theta, as CEM refits). The extra
    noise keeps the distribution from collapsing early, the paper's "noisy" CEM; it may be a Schedule of the progress
    remaining (the paper decreases it linearly, e.g. ``stable_baselines3.common.utils.get_linear_fn``). This is the
    method that sb3-contrib's long-open "Noisy Cross Entropy Method" pull request proposes.

    The defaults are the ``LunarLanderContinuous-v3`` preset, from ``benchmarks/configs/search-strategies-3.yml``:
    a linear policy on normalised observations, 64 candidates, 16 elites, extra noise 0.01, one episode per candidate
    (10 of 10 benchmark seeds solved, in benchmarks/results/REPORT.md).

    The iteration reward (``train/iteration_reward``) is the elites' mean return; ``train/sigma`` is the mean of s,
    ``train/extra_noise`` the variance added. The distribution adapts itself, so SigmaAnnealingCallback does not apply.

    The other parameters are those of ``GaussianAlgorithm``.

    :param n_perturbations: candidates per iteration (the population size)
    :param sigma: the initial s of every parameter (a float)
    :param top_k: the number of elites, the best candidates the distribution is refitted to (at least 2; formerly
        ``elite_fraction``, a fraction of ``n_perturbations``, still accepted with a DeprecationWarning)
    :param extra_noise: variance added to every parameter's refitted variance (float or Schedule, >= 0)
    :param elite_weights: how the elites weigh in the refit: ``"equal"`` (their mean and variance) or ``"log"``
        (weights proportional to ln(top_k + 1/2) - ln(rank), best first: CMA-ES's)
    :param n_eval_episodes: m, episodes per candidate
    """

    algorithm_name = "cem"
    renamed_parameters = {"elite_fraction": ("top_k", lambda value, arguments: round(value * arguments["n_perturbations"]))}
    supports_sigma_annealing = False
    #: a linear policy (on normalised observations)
    default_policy_kwargs = {"net_arch": []}

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str,
        n_perturbations: int = 64,
        sigma: float = 0.5,
        top_k: int = 16,
        extra_noise: float | Schedule = 0.01,
        elite_weights: str = "equal",
        n_eval_episodes: int = 1,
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
        check_positive_int("n_perturbations", n_perturbations, minimum=2)
        check_constant_positive_float("sigma", sigma)
        check_positive_int("top_k", top_k, minimum=2)  # a variance needs two elites
        if top_k > n_perturbations:
            raise ValueError(f"top_k must be <= n_perturbations={n_perturbations}, got {top_k}")
        check_extra_noise(extra_noise)
        check_choice("elite_weights", elite_weights, ELITE_WEIGHTS)
        self.n_perturbations, self.top_k, self.extra_noise = n_perturbations, top_k, extra_noise
        self.elite_weights = elite_weights
        #: the per-parameter standard deviation s of the search distribution, saved with the model
        self.search_std: np.ndarray | None = None
        super().__init__(
            policy,
            env,
            sigma=sigma,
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
        return self.n_perturbations

    def _setup_model(self) -> None:
        super()._setup_model()
        self.extra_noise_schedule = FloatSchedule(self.extra_noise)
        if self.search_std is None or self.search_std.shape != (self.policy.n_params,):  # not loaded: start at sigma
            self.search_std = self._initial_search_std()

    def _ask(self, theta: np.ndarray) -> GaussianCandidates:
        assert self.search_std is not None
        rows, signs = np.arange(self.n_perturbations), np.ones(self.n_perturbations)
        return self._gaussian_candidates(theta, self.search_std, self.n_perturbations, rows, signs)

    def _tell(self, candidates: Candidates, candidate_returns: np.ndarray) -> Update:
        elites = best_indices(candidate_returns, self.top_k)
        params = candidates.params(elites).astype(np.float64)
        extra_noise = self.extra_noise_schedule(self._current_progress_remaining)
        check_extra_noise(extra_noise, "extra_noise (schedule value at this progress)")
        if self.elite_weights == "equal":
            mean, var = params.mean(axis=0), params.var(axis=0)
        else:
            weights = elite_weights(self.top_k, self.elite_weights)
            mean = weights @ params
            var = weights @ (params - mean) ** 2
        search_std, theta = np.sqrt(var + extra_noise), mean.astype(np.float32)
        check_finite_state("CEM's search distribution", np.append(search_std, theta))
        self.search_std = search_std
        logs = {"sigma": float(search_std.mean()), "extra_noise": extra_noise}
        return Update(theta, float(candidate_returns[elites].mean()), logs)
