"""Optuna search spaces of each algorithm's hyperparameters: what ``benchmarks/tune.py`` searches for the presets and
what rl_zoo3's ``--optimize`` samples (``sb3_gradfree.zoo``).

A search space is a function of an ``optuna.Trial`` that returns constructor keyword arguments (with ``policy`` and
``policy_kwargs``), in the preset files' format. Replayed on a finished trial's parameters (``trial_kwargs``,
which adds those an older trial ran without) it rebuilds its keyword arguments, so that the same function samples
and converts.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

#: the policy choices: LinearPolicy (with or without a bias) or an MLP with one hidden layer
NETWORKS: dict[str, dict[str, Any]] = {
    "linear": {"policy": "LinearPolicy", "policy_kwargs": {"bias": True}},
    "linear-nobias": {"policy": "LinearPolicy", "policy_kwargs": {"bias": False}},
    "mlp32": {"policy": "MlpPolicy", "policy_kwargs": {"net_arch": [32]}},
    "mlp64": {"policy": "MlpPolicy", "policy_kwargs": {"net_arch": [64]}},
}


#: parameters a space gained after some searches had run, with the value their trials ran with (so that an older
#: trial still replays): before zero_output, every policy started from its random output layer
ADDED_PARAMS: dict[str, Any] = {"zero_output": False}


def common(trial: Any, episodes: tuple[int, ...] = (1, 2, 3)) -> dict[str, Any]:
    """The settings every algorithm shares: the network, observation normalisation, a zero or random output layer at
    the start, episodes per candidate, CRN."""
    network = NETWORKS[trial.suggest_categorical("network", list(NETWORKS))]
    normalize_obs = trial.suggest_categorical("normalize_obs", [True, False])
    zero_output = trial.suggest_categorical("zero_output", [False, True])
    return {
        "policy": network["policy"],
        "policy_kwargs": {
            **network["policy_kwargs"],
            "normalize_obs": normalize_obs,
            **({"zero_output": True} if zero_output else {}),
        },
        "n_eval_episodes": trial.suggest_categorical("n_eval_episodes", list(episodes)),
        "common_random_numbers": trial.suggest_categorical("common_random_numbers", [True, False]),
    }


#: sigma of ZerothOrder and PopulationES up to 2.0 (up to 0.5 for the CartPole-v1 and Acrobot-v1 searches and the
#: first 20 trials on MountainCarContinuous-v0): there only large perturbations find the flag, smaller ones settle on
#: standing still. ZerothOrder's n_directions from 1 and learning_rate up to 5.0 (from 4 and up to 2.0 before the
#: Swimmer-v5 search), so that the zoo's ARS on Swimmer (one direction, step 0.02 over delta_std 0.01) lies inside
#: the space
def zeroth_order(trial: Any) -> dict[str, Any]:
    n_directions = trial.suggest_categorical("n_directions", [1, 2, 4, 8, 16, 32, 64])
    top_fraction = trial.suggest_categorical("top_fraction", [0.25, 0.5, 1.0])
    return {
        "n_directions": n_directions,
        "top_k": None if top_fraction == 1.0 else max(1, int(n_directions * top_fraction)),
        "sigma": trial.suggest_float("sigma", 0.005, 2.0, log=True),
        "learning_rate": trial.suggest_float("learning_rate", 0.005, 5.0, log=True),
        "normalize_step": True,
        **common(trial),
    }


def population_es(trial: Any) -> dict[str, Any]:
    n_perturbations = trial.suggest_categorical("n_perturbations", [8, 16, 32, 64])
    return {
        "n_perturbations": n_perturbations,
        "sigma": trial.suggest_float("sigma", 0.005, 2.0, log=True),
        "top_k": min(n_perturbations, trial.suggest_categorical("top_k", [1, 2, 4, 8])),
        "elitism": trial.suggest_categorical("elitism", [True, False]),
        **common(trial),
    }


def cem(trial: Any) -> dict[str, Any]:
    n_perturbations = trial.suggest_categorical("n_perturbations", [16, 32, 64, 128])
    return {
        "n_perturbations": n_perturbations,
        "top_k": round(trial.suggest_float("elite_fraction", 0.1, 0.5) * n_perturbations),  # the elites: a fraction
        "sigma": trial.suggest_float("sigma", 0.05, 2.0, log=True),
        "extra_noise": trial.suggest_float("extra_noise", 0.001, 0.1, log=True),
        **common(trial),
    }


def pgpe(trial: Any) -> dict[str, Any]:
    return {
        "n_directions": trial.suggest_categorical("n_directions", [8, 16, 25, 50, 100]),
        "learning_rate": trial.suggest_float("learning_rate", 0.01, 0.5, log=True),
        "sigma": trial.suggest_float("sigma", 0.05, 2.0, log=True),
        "stdev_learning_rate": trial.suggest_float("stdev_learning_rate", 0.02, 0.3, log=True),
        **common(trial),
    }


def cmaes(trial: Any) -> dict[str, Any]:
    return {
        "n_perturbations": trial.suggest_categorical("n_perturbations", [8, 12, 16, 24, 48]),
        "sigma": trial.suggest_float("sigma", 0.05, 2.0, log=True),
        "separable": trial.suggest_categorical("separable", [False, True]),
        **common(trial, episodes=(1, 2, 4, 8)),
    }


#: algorithm name (``ALGORITHMS``' keys) -> its own search space (an algorithm without one searches the shared
#: settings only: ``search_space``)
SEARCH_SPACES: dict[str, Callable[[Any], dict[str, Any]]] = {
    "zeroth_order": zeroth_order,
    "population_es": population_es,
    "cem": cem,
    "pgpe": pgpe,
    "cmaes": cmaes,
}


def search_space(algorithm: str) -> Callable[[Any], dict[str, Any]]:
    """The search space of ``algorithm``: its own, else the settings every algorithm shares (``common``)."""
    return SEARCH_SPACES.get(algorithm, common)


def with_added_params(params: dict[str, Any]) -> dict[str, Any]:
    """A trial's parameters with those it ran without (``ADDED_PARAMS``)."""
    return {**params, **{name: value for name, value in ADDED_PARAMS.items() if name not in params}}


def trial_kwargs(algorithm: str, params: dict[str, Any]) -> dict[str, Any]:
    """The keyword arguments of a finished trial from its ``trial.params``."""
    import optuna

    return search_space(algorithm)(optuna.trial.FixedTrial(with_added_params(params)))
