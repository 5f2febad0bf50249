"""Callbacks specific to the population-based algorithms."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from sb3_gradfree.checks import check_choice, check_positive_int
from sb3_gradfree.common.base_class import algorithm_classes
from sb3_gradfree.common.gaussian import GaussianAlgorithm
from sb3_gradfree.common.population import PopulationBasedAlgorithm


class SigmaAnnealingCallback(BaseCallback):
    """Rolling-average sigma annealing (the seminar report, section 2.2.2).

    After every iteration it appends the model's iteration reward (``model.last_iteration_reward``: mean of R+ and R-
    for ZerothOrder, best candidate return for PopulationES) to a window of the last ``window`` values. When the mean
    of the window reaches ``target``, sigma is multiplied by ``decay``; otherwise it is divided by ``decay``. Sigma
    stays within [min_ratio * sigma0, max_ratio * sigma0], sigma0 being the model's ``sigma`` (or its schedule's
    value). The seminar report's reference run: window 3, decay 0.95, target 100, sigma0 0.5, floor sigma0 / 20 = 0.025.

    With ``reward="center"`` the window holds the unperturbed theta's return instead (``model.last_center_return``,
    ``train/center_return``: the model needs ``n_center_episodes`` > 0, or PopulationES's ``elitism``). The report keys
    the annealing to the perturbed candidates' reward, which a lucky perturbation inflates (best of n) and a noisy
    one deflates (ZerothOrder's mean of R+ and R-); the centre's return measures the policy being trained.

    The factor lives on the model (``model.sigma_factor``), so it is saved and restored with it; the window is the
    callback's and starts empty in each ``learn``.

    :param window: l, number of iteration rewards averaged
    :param decay: d in (0, 1)
    :param target: the rolling mean at or above which sigma shrinks
    :param min_ratio: lower bound of sigma / sigma0, > 0
    :param max_ratio: upper bound of sigma / sigma0, >= min_ratio
    :param reward: ``"iteration"`` (the report's: ``model.last_iteration_reward``), ``"center"``, or ``"best"``: the best
        candidate's mean return of the iteration (``model.last_best_return``; for ZerothOrder with one direction
        max(R+, R-), the other reading of the report's "evaluation reward")
    :param verbose: 1 prints every change of sigma
    """

    def __init__(
        self,
        window: int = 3,
        decay: float = 0.95,
        target: float = 100.0,
        min_ratio: float = 0.05,
        max_ratio: float = 1.0,
        reward: str = "iteration",
        verbose: int = 0,
    ) -> None:
        super().__init__(verbose)
        check_positive_int("window", window)
        if not (isinstance(decay, (int, float)) and 0.0 < decay < 1.0):
            raise ValueError(f"decay must be a float in the open interval (0, 1), got {decay!r}")
        if not (isinstance(target, (int, float)) and math.isfinite(target)):
            raise ValueError(f"target must be a finite number, got {target!r}")
        for name, value in (("min_ratio", min_ratio), ("max_ratio", max_ratio)):
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
        if min_ratio > max_ratio:
            raise ValueError(f"the bounds are reversed: min_ratio={min_ratio} must be <= max_ratio={max_ratio}")
        check_choice("reward", reward, ("iteration", "center", "best"))
        self.window, self.decay, self.target, self.reward = window, decay, target, reward
        self.min_ratio, self.max_ratio = min_ratio, max_ratio
        self.rewards: deque[float] = deque(maxlen=window)

    def _init_callback(self) -> None:
        if not (isinstance(self.model, GaussianAlgorithm) and self.model.supports_sigma_annealing):
            annealed = [algo for algo in algorithm_classes(PopulationBasedAlgorithm) if algo.supports_sigma_annealing]
            names = ", ".join(algo.__name__ for algo in annealed)
            adapts = isinstance(self.model, PopulationBasedAlgorithm)
            reason = " (it adapts its search distribution itself)" if adapts else ""
            raise TypeError(f"SigmaAnnealingCallback works with {names} models, got {type(self.model).__name__}{reason}")
        if self.reward == "center" and not self.model.evaluates_center:
            raise ValueError(
                'SigmaAnnealingCallback(reward="center") needs a model that evaluates the unperturbed theta every '
                "iteration: n_center_episodes > 0 (or PopulationES elitism=True)"
            )
        self.rewards.clear()

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        model = self.model
        assert isinstance(model, GaussianAlgorithm)
        rewards = {
            "iteration": model.last_iteration_reward,
            "center": model.last_center_return,
            "best": model.last_best_return,
        }
        self.rewards.append(rewards[self.reward])
        rolling_mean = float(np.mean(self.rewards))
        factor = model.sigma_factor * self.decay if rolling_mean >= self.target else model.sigma_factor / self.decay
        factor = float(np.clip(factor, self.min_ratio, self.max_ratio))
        if self.verbose >= 1 and factor != model.sigma_factor:
            print(f"sigma annealing: rolling mean {rolling_mean:.1f}, sigma factor {model.sigma_factor:.4f} -> {factor:.4f}")
        model.sigma_factor = factor
        self.logger.record("train/sigma_rolling_reward", rolling_mean)
