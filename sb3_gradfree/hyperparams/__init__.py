"""Presets: named hyperparameter sets of each algorithm, shipped as YAML next to this file (as rl-baselines3-zoo's).

``<algorithm>.yml`` maps a preset name to keyword arguments of the algorithm, and optionally its ``policy`` and its
env-step budget ``n_timesteps`` (rl-baselines3-zoo's keys). A preset named after an env id holds the settings tuned
for that env (by the benchmarks' searches, ``python -m benchmarks.tune``; the file says how they were chosen and
measured); ``seminar-report`` is the exact algorithm of the seminar report that ZerothOrder and PopulationES come
from (a reinforcement-learning seminar's project report on gradient-free methods for LunarLander; its old name
``seed-report`` still loads, with a DeprecationWarning). Load one with ``load_preset``, or build a model
from it with ``PopulationES.from_preset(name, env)``; ``from_preset("auto", env_id)`` and ``sb3-gradfree train``
use the env's preset when there is one.
"""

from __future__ import annotations

import copy
import functools
import warnings
from collections.abc import Callable
from importlib import resources
from typing import Any

import gymnasium as gym
import yaml
from stable_baselines3.common.utils import LinearSchedule

__all__ = [
    "DEFAULT_TIMESTEPS",
    "NoPresetWarning",
    "auto_preset",
    "env_presets",
    "load_preset",
    "preset_kwargs",
    "preset_names",
    "preset_timesteps",
    "schedule_value",
    "shipped_presets",
]


def shipped_presets() -> list[str]:
    """The algorithms with a presets file."""
    return sorted(
        path.name.removesuffix(".yml") for path in resources.files(__package__).iterdir() if path.name.endswith(".yml")
    )


@functools.cache
def _presets(algorithm: str) -> dict[str, dict[str, Any]]:
    name = f"{algorithm}.yml"
    files = resources.files(__package__)
    if not files.joinpath(name).is_file():  # presets are optional: an algorithm may ship none
        return {}
    presets = yaml.safe_load(files.joinpath(name).read_text())
    return dict(presets)


def preset_names(algorithm: str) -> list[str]:
    """Names of the presets of ``algorithm`` (its ``algorithm_name``, e.g. ``"population_es"``)."""
    return list(_presets(algorithm))


#: presets by their old names: old -> current (the old name still loads, with a DeprecationWarning)
RENAMED_PRESETS = {"seed-report": "seminar-report"}


def load_preset(algorithm: str, name: str) -> dict[str, Any]:
    """The keyword arguments of preset ``name`` of ``algorithm`` (a fresh copy: change it freely)."""
    presets = _presets(algorithm)
    if name not in presets and RENAMED_PRESETS.get(name) in presets:
        warnings.warn(f"the preset {name!r} is now {RENAMED_PRESETS[name]!r}", DeprecationWarning, stacklevel=3)
        name = RENAMED_PRESETS[name]
    if name not in presets:
        raise ValueError(
            f"unknown preset {name!r} of {algorithm}; accepted: {', '.join(presets) or 'none (it ships no presets)'}"
        )
    return copy.deepcopy(presets[name])


#: the env-step budget of a preset without ``n_timesteps`` (and of the constructor defaults): the LunarLanderContinuous-v3
#: presets' benchmark budget
DEFAULT_TIMESTEPS = 2_000_000


def preset_timesteps(algorithm: str, name: str | None) -> int:
    """The env-step budget preset ``name`` was chosen and benchmarked at (its ``n_timesteps``; ``DEFAULT_TIMESTEPS``
    without one, or for ``name=None``, the constructor defaults): pass it to ``learn``, over which a ``lin_X``
    schedule runs."""
    if name is None:
        return DEFAULT_TIMESTEPS
    return int(load_preset(algorithm, name).get("n_timesteps", DEFAULT_TIMESTEPS))


def schedule_value(value: Any) -> Any:
    """A hyperparameter as written in a presets file: rl-baselines3-zoo's ``"lin_X"`` is a linear schedule from X (at
    the start of ``learn``) to 0 (at its end), SB3's ``LinearSchedule``; any other value is itself."""
    if isinstance(value, str) and value.startswith("lin_"):
        try:
            start = float(value.removeprefix("lin_"))
        except ValueError:
            raise ValueError(f"a schedule is written lin_X with X a number, got {value!r}") from None
        return LinearSchedule(start, 0.0, 1.0)
    return value


class NoPresetWarning(UserWarning):
    """``from_preset("auto", env_id)`` found no preset of the algorithm for the env: the constructor defaults are used."""


def env_presets(algorithm: str) -> list[str]:
    """The env ids that ``algorithm`` has a preset for (the presets named after an env id)."""
    return [name for name in preset_names(algorithm) if name in gym.registry]


def auto_preset(algorithm: str, env_id: str) -> str | None:
    """The preset of ``algorithm`` named after ``env_id``, or None with a ``NoPresetWarning`` naming the shipped
    ones."""
    if env_id in preset_names(algorithm):
        return env_id
    shipped = ", ".join(env_presets(algorithm))
    tuned = " (tuned for LunarLanderContinuous-v3)" if "LunarLanderContinuous-v3" in shipped else ""
    warnings.warn(
        f"{algorithm} has no preset for {env_id}: using the constructor defaults{tuned}; "
        f"presets are shipped for: {shipped or 'no env'}",
        NoPresetWarning,
        stacklevel=4,
    )
    return None


def preset_kwargs(
    algorithm: str,
    name: str,
    env: Any,
    overrides: dict[str, Any],
    translate: Callable[[dict[str, Any]], dict[str, Any]] = dict,
) -> dict[str, Any]:
    """The constructor keyword arguments of preset ``name`` with ``overrides`` on top (given ``policy_kwargs`` update
    the preset's; a preset's ``policy`` is returned under that key); ``name="auto"``: the preset named after ``env``,
    an env id, or none (the constructor defaults, with a ``NoPresetWarning``). ``translate`` maps the preset's
    keys to the constructor's current parameter names (a preset keeps the names its search ran with)."""
    if name == "auto":
        if not isinstance(env, str):
            raise ValueError('from_preset("auto", env) needs env as an env id (str) to pick the preset by')
        found = auto_preset(algorithm, env)
        if found is None:
            return {key: schedule_value(value) for key, value in overrides.items()}
        name = found
    hyperparameters = load_preset(algorithm, name)
    hyperparameters.pop("n_timesteps", None)  # the preset's budget (rl-baselines3-zoo's key), not a constructor argument
    hyperparameters = translate(hyperparameters)
    overrides = dict(overrides)
    policy_kwargs = {**hyperparameters.get("policy_kwargs", {}), **(overrides.pop("policy_kwargs", None) or {})}
    kwargs = {**hyperparameters, **overrides}
    return {**{key: schedule_value(value) for key, value in kwargs.items()}, "policy_kwargs": policy_kwargs}
