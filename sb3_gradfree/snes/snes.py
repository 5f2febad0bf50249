"""SNES: separable natural evolution strategies, a diagonal Gaussian moved along its natural gradient."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv, Schedule

from sb3_gradfree.checks import check_bool, check_constant_positive_float, check_finite_state, check_positive_int
from sb3_gradfree.common.gaussian import GaussianAlgorithm
from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.common.population import Update
from sb3_gradfree.engine.candidates import Candidates, GaussianCandidates


def nes_utilities(n: int) -> np.ndarray:
    """The rank-based utilities of NES for ``n`` candidates, best first: max(0, ln(n/2 + 1) - ln k), normalised to sum
    to one, minus 1/n (Wierstra et al., 2014, eq. 22), so that they sum to zero and the worse half weigh equally."""
    raw = np.maximum(0.0, math.log(n / 2 + 1) - np.log(np.arange(1, n + 1)))
    return raw / raw.sum() - 1.0 / n


class SNES(GaussianAlgorithm):
    """Separable natural evolution strategies (Schaul, Glasmachers & Schmidhuber, 2011,
    https://doi.org/10.1145/2001576.2001692; Wierstra et al., 2014, https://jmlr.org/papers/v15/wierstra14a.html).

    The search distribution is a diagonal Gaussian N(theta, diag(s^2)). Each iteration samples ``n_perturbations``
    candidates theta + s * z_k (z_k standard normal; with ``antithetic``, in mirrored pairs z, -z), evaluates them on
    ``n_eval_episodes`` episodes each, ranks them, and gives the k-th best the utility u_k (``nes_utilities``). The
    natural gradient then moves the mean and the log standard deviations:
    theta <- theta + learning_rate * s * sum_k u_k z_k and s <- s * exp(sigma_learning_rate / 2 * sum_k u_k (z_k^2 - 1)).
    Linear cost in the number of parameters, like sep-CMA-ES; the ranks make it invariant to any increasing
    transformation of the returns.

    The iteration reward (``train/iteration_reward``) is the best candidate's return; ``train/sigma`` is the mean of
    s. The distribution adapts itself, so SigmaAnnealingCallback does not apply.

    The other parameters are those of ``GaussianAlgorithm``.

    :param n_perturbations: lambda, candidates per iteration (None: the paper's 4 + 3 ln(n_params), made even with
        ``antithetic``)
    :param sigma: the initial s of every parameter (a float)
    :param learning_rate: eta_mu, the step size of the mean (float or Schedule; the paper's 1)
    :param sigma_learning_rate: eta_sigma, the step size of the log standard deviations (None: the paper's
        (3 + ln n_params) / (5 sqrt(n_params)))
    :param antithetic: sample the candidates in mirrored pairs (Brockhoff et al., 2010,
        https://doi.org/10.1007/978-3-642-15844-5_2)
    :param n_eval_episodes: m, episodes per candidate
    """

    algorithm_name = "snes"
    supports_sigma_annealing = False
    #: a linear policy (on normalised observations)
    default_policy_kwargs = {"net_arch": []}

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str,
        n_perturbations: int | None = 24,
        sigma: float = 0.5,
        learning_rate: float | Schedule = 1.0,
        sigma_learning_rate: float | None = None,
        antithetic: bool = True,
        n_eval_episodes: int = 4,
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
        if n_perturbations is not None:
            check_positive_int("n_perturbations", n_perturbations, minimum=2)
            if antithetic and n_perturbations % 2:
                raise ValueError(f"n_perturbations must be even with antithetic=True (mirrored pairs), got {n_perturbations}")
        check_constant_positive_float("sigma", sigma)
        if sigma_learning_rate is not None:
            check_constant_positive_float("sigma_learning_rate", sigma_learning_rate)
        check_bool("antithetic", antithetic)
        self.n_perturbations, self.antithetic = n_perturbations, bool(antithetic)
        self.sigma_learning_rate = sigma_learning_rate
        #: the per-parameter standard deviation s of the search distribution, saved with the model
        self.search_std: np.ndarray | None = None
        super().__init__(
            policy, env, sigma, learning_rate, n_eval_episodes, n_center_episodes, common_random_numbers,
            noise_correlation, weight_decay, reward_offset, evaluator, evaluator_kwargs, policy_kwargs, stats_window_size,
            tensorboard_log, verbose, seed, device, _init_setup_model,
        )  # fmt: skip

    @property
    def n_candidates(self) -> int:
        if self.n_perturbations is not None:
            return self.n_perturbations
        default = 4 + int(3 * math.log(self.policy.n_params))
        return default + default % 2 if self.antithetic else default

    @property
    def current_sigma_learning_rate(self) -> float:
        if self.sigma_learning_rate is not None:
            return self.sigma_learning_rate
        n_params = self.policy.n_params
        return (3 + math.log(n_params)) / (5 * math.sqrt(n_params))

    def _setup_model(self) -> None:
        super()._setup_model()
        if self.search_std is None or self.search_std.shape != (self.policy.n_params,):  # not loaded: start at sigma
            self.search_std = self._initial_search_std()

    def _ask(self, theta: np.ndarray) -> GaussianCandidates:
        assert self.search_std is not None
        n = self.n_candidates
        if self.antithetic:  # z_k and -z_k from one noise row
            rows, signs = np.repeat(np.arange(n // 2), 2), np.tile([1.0, -1.0], n // 2)
            return self._gaussian_candidates(theta, self.search_std, n // 2, rows, signs)
        return self._gaussian_candidates(theta, self.search_std, n, np.arange(n), np.ones(n))

    def _tell(self, candidates: Candidates, candidate_returns: np.ndarray) -> Update:
        assert isinstance(candidates, GaussianCandidates) and self.search_std is not None
        noise = candidates.standard_noise()[candidates.rows] * candidates.signs[:, None]  # z_k of each candidate
        utilities = np.empty(len(candidate_returns))
        utilities[np.argsort(-candidate_returns, kind="stable")] = nes_utilities(len(candidate_returns))
        mean_gradient = utilities @ noise
        std_gradient = utilities @ (np.square(noise, dtype=np.float64) - 1.0)
        theta = candidates.center + self.current_learning_rate * self.search_std * mean_gradient
        search_std = self.search_std * np.exp(self.current_sigma_learning_rate / 2 * std_gradient)
        check_finite_state("SNES's search distribution", np.append(search_std, theta))
        self.search_std = search_std
        logs = {"sigma": float(search_std.mean())}
        return Update(theta.astype(np.float32), float(candidate_returns.max()), logs)
