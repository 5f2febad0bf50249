"""The bottom layer: checks of arguments, each raising an error that names the parameter and what it accepts.

It imports neither torch nor SB3, so that the engine, its worker processes and Ray actors can use it.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np


def check_positive_float(name: str, value: float | Callable[[float], float]) -> None:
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


def check_finite_state(name: str, value: np.ndarray) -> None:
    """Refuse an update that would make an algorithm's state non-finite (before anything is changed)."""
    if not np.isfinite(value).all():
        raise FloatingPointError(f"the update made {name} non-finite; theta and the search distribution were left unchanged")
