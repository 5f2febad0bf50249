"""PGPE: parameter-exploring policy gradients with per-parameter sigma and the ClipUp optimiser."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv, Schedule
from stable_baselines3.common.utils import LinearSchedule

from sb3_gradfree.checks import (
    check_constant_positive_float,
    check_finite_state,
    check_positive_float,
    check_positive_int,
    check_unit_interval,
)
from sb3_gradfree.common.fitness import check_fitness_shaping, shape_fitness
from sb3_gradfree.common.gaussian import GaussianAlgorithm
from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.common.population import Update
from sb3_gradfree.engine.candidates import Candidates, GaussianCandidates

#: the preset's ClipUp step size: 0.15 at the start of ``learn``, decaying linearly to 0 at its end
DEFAULT_LEARNING_RATE = LinearSchedule(0.15, 0.0, 1.0)


def clipup_velocity(
    velocity: np.ndarray, gradient: np.ndarray, step_size: float, momentum: float, max_speed: float
) -> np.ndarray:
    """ClipUp (Toklu et al., 2020, https://arxiv.org/abs/2008.02387): the normalised gradient, scaled to
    ``step_size``, added to the decayed velocity, whose norm is clipped at ``max_speed``."""
    norm = float(np.linalg.norm(gradient))
    step = gradient * (step_size / norm) if norm > 0 else np.zeros_like(gradient)
    velocity = momentum * velocity + step
    speed = float(np.linalg.norm(velocity))
    return velocity * (max_speed / speed) if speed > max_speed else velocity


class PGPE(GaussianAlgorithm):
    """Policy gradients with parameter-based exploration (Sehnke et al., 2010,
    https://doi.org/10.1016/j.neunet.2009.12.004), with symmetric sampling, per-parameter sigma learning, centred-rank
    fitness shaping and the ClipUp optimiser (Toklu et al., 2020, https://arxiv.org/abs/2008.02387), as EvoTorch's
    and pgpelib's PGPE.

    The search distribution is N(theta, diag(s^2)). Each iteration samples ``n_directions`` perturbations eps_k and
    evaluates theta + eps_k and theta - eps_k; with f the shaped returns and b their mean,

    - theta moves along g_theta = mean_k (f+_k - f-_k) / 2 * eps_k, through ClipUp: the velocity
      v <- momentum * v + learning_rate * g / |g|, clipped to norm ``max_speed``, then theta <- theta + v;
    - s moves along g_s = mean_k ((f+_k + f-_k) / 2 - b) * (eps_k^2 - s^2) / s, by ``stdev_learning_rate``, each
      component changing by at most ``stdev_max_change`` of its value per iteration.

    The defaults are the ``LunarLanderContinuous-v3`` preset: EvoTorch's recipe for that env (a linear policy on raw
    observations, s = 4.5 / sqrt(n_params), ClipUp's step size 0.15 and max speed 0.3) with 50 candidates instead of
    200, common random numbers, and the step size decaying linearly to 0 over ``learn`` (the max speed, twice the step
    size, with it), from ``benchmarks/configs/search-strategies-{2,3}.yml``.

    The iteration reward (``train/iteration_reward``) is the mean of the raw returns; ``train/sigma`` the mean of s,
    ``train/speed`` the norm of v. The distribution adapts itself, so SigmaAnnealingCallback does not apply.

    The other parameters are those of ``GaussianAlgorithm``.

    :param learning_rate: ClipUp's step size (float or Schedule of the progress remaining)
    :param sigma: the initial s of every parameter (a float)
    :param n_directions: symmetric pairs per iteration (the population is twice as large)
    :param max_speed: ClipUp's largest velocity norm (None: twice the current ``learning_rate``, the ClipUp paper's
        advice; the default 0.3 is the preset's)
    :param momentum: ClipUp's momentum, in [0, 1)
    :param stdev_learning_rate: step size of the s update (a fraction: the gradient is relative to s)
    :param stdev_max_change: the largest relative change of a component of s per iteration (None: no limit)
    :param fitness_shaping: ``"centered_ranks"`` (default), ``"none"``, or a function of the returns
    :param n_eval_episodes: m, episodes per candidate
    """

    algorithm_name = "pgpe"
    supports_sigma_annealing = False
    #: EvoTorch's LunarLanderContinuous recipe: a linear policy on raw observations
    default_policy_kwargs = {"net_arch": [], "normalize_obs": False}

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str,
        learning_rate: float | Schedule = DEFAULT_LEARNING_RATE,
        sigma: float = 1.06,
        n_directions: int = 25,
        max_speed: float | None = None,
        momentum: float = 0.9,
        stdev_learning_rate: float = 0.1,
        stdev_max_change: float | None = 0.2,
        fitness_shaping: str | Callable[[np.ndarray], np.ndarray] = "centered_ranks",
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
        check_positive_float("learning_rate", learning_rate)
        check_constant_positive_float("sigma", sigma)
        check_positive_int("n_directions", n_directions)
        if max_speed is not None:
            check_constant_positive_float("max_speed", max_speed)
        check_unit_interval("momentum", momentum)
        check_constant_positive_float("stdev_learning_rate", stdev_learning_rate)
        if stdev_max_change is not None:
            check_constant_positive_float("stdev_max_change", stdev_max_change)
        check_fitness_shaping(fitness_shaping)
        self.n_directions, self.max_speed, self.momentum = n_directions, max_speed, float(momentum)
        self.stdev_learning_rate, self.stdev_max_change = float(stdev_learning_rate), stdev_max_change
        self.fitness_shaping = fitness_shaping
        #: the per-parameter standard deviation s and ClipUp's velocity, saved with the model
        self.search_std: np.ndarray | None = None
        self.velocity: np.ndarray | None = None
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

    def _setup_model(self) -> None:
        super()._setup_model()
        n_params = self.policy.n_params
        if self.search_std is None or self.search_std.shape != (n_params,):  # not loaded: start at sigma, at rest
            self.search_std, self.velocity = self._initial_search_std(), np.zeros(n_params)

    def _ask(self, theta: np.ndarray) -> GaussianCandidates:
        assert self.search_std is not None
        rows, signs = np.repeat(np.arange(self.n_directions), 2), np.tile([1.0, -1.0], self.n_directions)
        return self._gaussian_candidates(theta, self.search_std, self.n_directions, rows, signs)

    def _tell(self, candidates: Candidates, candidate_returns: np.ndarray) -> Update:
        assert isinstance(candidates, GaussianCandidates) and self.search_std is not None and self.velocity is not None
        fitness = shape_fitness(candidate_returns, self.fitness_shaping).reshape(self.n_directions, 2)
        eps = candidates.deltas().astype(np.float64)
        center_gradient = ((fitness[:, 0] - fitness[:, 1]) / 2) @ eps / self.n_directions
        std = self.search_std
        std_gradient = ((fitness.mean(axis=1) - fitness.mean()) @ ((eps**2 - std**2) / std)) / self.n_directions
        step_size = self.current_learning_rate
        check_positive_float("learning_rate (schedule value at this progress)", step_size)
        max_speed = self.max_speed if self.max_speed is not None else 2.0 * step_size
        velocity = clipup_velocity(self.velocity, center_gradient, step_size, self.momentum, max_speed)
        change = self.stdev_learning_rate * std_gradient
        if self.stdev_max_change is not None:
            limit = self.stdev_max_change * std
            change = np.clip(change, -limit, limit)
        search_std = np.maximum(std + change, np.finfo(np.float32).tiny)  # s stays a standard deviation
        theta = (candidates.center + velocity).astype(np.float32)
        check_finite_state("PGPE's search distribution", np.concatenate([search_std, velocity, theta]))
        self.search_std, self.velocity = search_std, velocity
        logs = {"sigma": float(search_std.mean()), "speed": float(np.linalg.norm(velocity)), "learning_rate": step_size}
        return Update(theta, float(candidate_returns.mean()), logs)
