"""Fitness shaping and selection: what the algorithms make of the candidates' returns."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from sb3_gradfree.checks import check_choice


def centered_ranks(returns: np.ndarray) -> np.ndarray:
    """Each return's rank scaled to [-0.5, 0.5] (ties: stable order). Invariant to any increasing transformation of
    the returns (Salimans et al., 2017, https://arxiv.org/abs/1703.03864)."""
    if len(returns) < 2:
        return returns
    ranks = np.empty(len(returns))
    ranks[np.argsort(returns, kind="stable")] = np.arange(len(returns))
    return ranks / (len(returns) - 1) - 0.5


#: fitness shaping by name: what the update sees instead of the raw returns
FITNESS_SHAPINGS: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "none": lambda returns: returns,
    "centered_ranks": centered_ranks,
}


def shape_fitness(returns: np.ndarray, shaping: str | Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
    """The returns as the update sees them: ``shaping`` is a name of ``FITNESS_SHAPINGS`` or a function of the
    returns (same shape out, finite)."""
    function = FITNESS_SHAPINGS[shaping] if isinstance(shaping, str) else shaping
    shaped = np.asarray(function(returns), dtype=np.float64)
    if shaped.shape != returns.shape or not np.isfinite(shaped).all():
        raise ValueError(
            f"fitness_shaping must return finite values of the returns' shape {returns.shape}, got {shaped!r} "
            f"for the returns {returns!r}; theta was left unchanged"
        )
    return shaped


def check_fitness_shaping(shaping: str | Callable[[np.ndarray], np.ndarray]) -> None:
    if not callable(shaping):
        check_choice("fitness_shaping", shaping, tuple(FITNESS_SHAPINGS))


def best_indices(returns: np.ndarray, count: int) -> np.ndarray:
    """The indices of the ``count`` largest returns, best first; ties go to the lower index (stable), as np.argmax."""
    return np.argsort(-returns, kind="stable")[:count]


#: how the elites' ranks weigh in a refit: "equal" (the mean of the elites) or "log" (CMA-ES's recombination weights)
ELITE_WEIGHTS = ("equal", "log")


def elite_weights(count: int, kind: str) -> np.ndarray:
    """Weights of ``count`` elites, best first, summing to 1: ``"equal"`` 1/count each; ``"log"`` proportional to
    ln(count + 1/2) - ln(i) for rank i = 1..count, CMA-ES's default recombination weights (Hansen, 2016,
    https://arxiv.org/abs/1604.00772, eq. 49), which put more weight on the best."""
    check_choice("elite_weights", kind, ELITE_WEIGHTS)
    if kind == "equal":
        return np.full(count, 1.0 / count)
    weights = np.log(count + 0.5) - np.log(np.arange(1, count + 1))
    return weights / weights.sum()
