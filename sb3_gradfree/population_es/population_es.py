"""Population method: keep the best of n random perturbations (the seminar report's Algorithm 2)."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv, Schedule

from sb3_gradfree.checks import check_bool, check_positive_int
from sb3_gradfree.common.fitness import best_indices
from sb3_gradfree.common.gaussian import GaussianAlgorithm
from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.common.population import Update
from sb3_gradfree.engine.candidates import Candidates, GaussianCandidates


class PopulationES(GaussianAlgorithm):
    """Population-based random search: theta moves to the best of n perturbed candidates.

    Each iteration samples n perturbations delta_j ~ N(0, sigma^2), evaluates theta + delta_j on ``n_eval_episodes``
    episodes each (mean return R_j) and sets theta <- theta + delta_{argmax_j R_j}. This is Algorithm 2 of the seminar
    report: a (1, n) evolution strategy (Beyer & Schwefel, 2002, https://doi.org/10.1023/A:1015059928466) without
    elitism, so theta always moves, even when every candidate is worse than theta.

    Options: ``elitism`` makes theta itself a candidate, re-evaluated every iteration on ``n_eval_episodes`` fresh
    episodes, and theta stays where it is when no perturbed candidate beats it: the "plus" selection of a (1 + n)
    evolution strategy, with re-evaluation so that one lucky evaluation cannot hold theta forever (Beyer & Schwefel,
    2002). ``top_k`` = k > 1 moves theta by the mean of the k best perturbations, the (mu/mu_I, lambda) recombination of
    the same survey (and the truncation selection of Conti et al.'s and Such et al.'s population methods). With
    ``common_random_numbers`` all candidates, theta included, play the same episode seeds.

    The iteration reward (``train/iteration_reward``, fed to ``SigmaAnnealingCallback``) is the best
    candidate's mean return max_j R_j (theta included with ``elitism``); theta's own return is
    ``train/center_return``. ``train/candidate_return_*`` log the best, mean and std of the R_j.

    The defaults are the ``LunarLanderContinuous-v3`` preset (``sb3_gradfree.hyperparams``), found by
    the benchmarks' search. The seminar report's Algorithm 2 is ``PopulationES.from_preset("seminar-report", env)``:
    n 10, sigma 0.5, one episode, no other option.

    The other parameters are those of ``GaussianAlgorithm``.

    :param n_perturbations: n, candidates per iteration
    :param sigma: standard deviation of the perturbations (float or Schedule)
    :param n_eval_episodes: m, episodes per candidate
    :param elitism: theta competes with the candidates, re-evaluated each iteration, and stays if none beats it
    :param top_k: k, the step is the mean of the k best perturbations (1: the best one, the seminar report)
    """

    algorithm_name = "population_es"

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str,
        n_perturbations: int = 16,
        sigma: float | Schedule = 0.05,
        n_eval_episodes: int = 3,
        elitism: bool = True,
        top_k: int = 4,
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
        check_positive_int("n_perturbations", n_perturbations)
        check_bool("elitism", elitism)
        check_positive_int("top_k", top_k)
        if top_k > n_perturbations:
            raise ValueError(f"top_k must be <= n_perturbations={n_perturbations}, got {top_k}")
        self._n_perturbations, self.elitism, self.top_k = n_perturbations, bool(elitism), top_k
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
    def n_perturbations(self) -> int:
        return self._n_perturbations

    @property
    def n_candidates(self) -> int:
        return self.n_perturbations + int(self.elitism)

    @property
    def evaluates_center(self) -> bool:
        return self.elitism or super().evaluates_center

    def _ask(self, theta: np.ndarray) -> GaussianCandidates:
        rows, signs = np.arange(self.n_perturbations), np.ones(self.n_perturbations)  # theta + delta_j
        if self.elitism:  # theta itself, last
            rows, signs = np.append(rows, -1), np.append(signs, 0.0)
        return self._gaussian_candidates(theta, self._iteration_sigma(), self.n_perturbations, rows, signs)

    def _tell(self, candidates: Candidates, candidate_returns: np.ndarray) -> Update:
        assert isinstance(candidates, GaussianCandidates)
        theta, logs = candidates.center, {"sigma": float(candidates.sigma)}
        perturbed = candidate_returns[: self.n_perturbations]
        best_reward = float(candidate_returns.max())
        if self.elitism:
            logs["kept_theta"] = float(candidate_returns[-1] >= perturbed.max())
            if logs["kept_theta"]:
                return Update(theta.copy(), best_reward, logs)
        best = best_indices(perturbed, self.top_k)
        deltas = candidates.deltas()
        step = deltas[best[0]] if self.top_k == 1 else deltas[best].mean(axis=0)
        return Update(theta + step, best_reward, logs)
