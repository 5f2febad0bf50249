"""The bottom layer: checks of constructor arguments (each error names the parameter and what it accepts), fitness
shaping and selection helpers shared by the algorithms and the engine."""

from __future__ import annotations

import json
import math
import os
import zipfile
from collections.abc import Callable
from typing import Any

import numpy as np
from stable_baselines3.common.type_aliases import Schedule


def check_positive_float(name: str, value: float | Schedule) -> None:
    """Reject a constant that is not a finite number > 0 (a Schedule is checked at progress 1)."""
    constant = value(1.0) if callable(value) else value
    if isinstance(constant, bool) or not isinstance(constant, (int, float, np.floating)):
        raise TypeError(f"{name} must be a float or a Schedule (callable), got {value!r}")
    if not math.isfinite(constant) or constant <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {constant!r}")


def check_constant_positive_float(name: str, value: float) -> None:
    """Reject anything but a finite number > 0 (no Schedule: a value the algorithm adapts by itself)."""
    if callable(value):
        raise TypeError(f"{name} must be a float (this algorithm adapts it itself: no Schedule), got {value!r}")
    check_positive_float(name, value)


def check_positive_int(name: str, value: int, minimum: int = 1) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an int >= {minimum}, got {value!r}")


def check_bool(name: str, value: bool) -> None:
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")


def check_choice(name: str, value: str, accepted: tuple[str, ...]) -> None:
    if value not in accepted:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, accepted))}, got {value!r}")


def check_unit_interval(name: str, value: float) -> None:
    """Reject a value outside [0, 1) (a fraction that must stay below one)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) or not 0.0 <= value < 1.0:
        raise ValueError(f"{name} must be a number in [0, 1), got {value!r}")


def check_finite_float(name: str, value: float) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")


def check_open_unit_interval(name: str, value: float) -> None:
    """Reject a value outside (0, 1]."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) or not 0.0 < value <= 1.0:
        raise ValueError(f"{name} must be a number in (0, 1], got {value!r}")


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
    """The returns as the update sees them: ``shaping`` is a name of :data:`FITNESS_SHAPINGS` or a function of the
    returns (same shape out, finite)."""
    function = FITNESS_SHAPINGS[shaping] if isinstance(shaping, str) else shaping
    shaped = np.asarray(function(returns), dtype=np.float64)
    if shaped.shape != returns.shape or not np.isfinite(shaped).all():
        raise ValueError(
            f"fitness_shaping must return finite values of the returns' shape {returns.shape}, got {shaped!r} "
            f"for the returns {returns!r}; theta was left unchanged"
        )
    return shaped


def check_finite_state(name: str, value: np.ndarray) -> None:
    """Refuse an update that would make an algorithm's state non-finite (before anything is changed)."""
    if not np.isfinite(value).all():
        raise FloatingPointError(f"the update made {name} non-finite; theta and the search distribution were left unchanged")


def check_fitness_shaping(shaping: str | Callable[[np.ndarray], np.ndarray]) -> None:
    if not callable(shaping):
        check_choice("fitness_shaping", shaping, tuple(FITNESS_SHAPINGS))


def best_indices(returns: np.ndarray, count: int) -> np.ndarray:
    """The indices of the ``count`` largest returns, best first; ties go to the lower index (stable), as np.argmax."""
    return np.argsort(-returns, kind="stable")[:count]


def saved_algorithm(path: Any) -> str | None:
    """The ``algorithm_name`` a model zip was saved by (None: a zip of an older version, which did not record it, a
    file object, or no readable zip, which SB3's ``load`` then reports)."""
    if not isinstance(path, (str, os.PathLike)):
        return None  # a file object: not read twice
    for candidate in (path, f"{os.fspath(path)}.zip"):  # SB3 adds the suffix when it is missing
        try:
            with zipfile.ZipFile(candidate) as archive:
                return json.loads(archive.read("data")).get("algorithm_name")
        except (OSError, KeyError, ValueError, zipfile.BadZipFile):
            continue
    return None


def check_saved_algorithm(path: Any, cls: type) -> None:
    """Refuse a zip that another algorithm saved (``cls.algorithm_name`` differs from the one it records)."""
    saved = saved_algorithm(path)
    if saved is not None and saved != cls.algorithm_name:  # type: ignore[attr-defined]
        from sb3_gradfree.algorithms import ALGORITHMS

        other = ALGORITHMS[saved].__name__ if saved in ALGORITHMS else saved
        raise ValueError(f"{path} holds a {other} model, not a {cls.__name__} one: load it with {other}.load")
