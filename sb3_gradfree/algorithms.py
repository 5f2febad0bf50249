"""Every algorithm of the package, by name: what the public names, the CLI, the benchmarks, the callbacks and the
tests read.

Adding an algorithm is its folder (a package exporting a
``PopulationBasedAlgorithm`` subclass with an ``algorithm_name``), one line in
``REGISTRY``, and optionally ``sb3_gradfree/hyperparams/<algorithm_name>.yml`` for presets and a search space in
``sb3_gradfree.hyperparams.search_spaces``.

The classes load on first use (``ALGORITHMS`` too), so that importing the package, as a worker process does, does
not import torch and SB3.
"""

from __future__ import annotations

import functools
import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sb3_gradfree.common.population import PopulationBasedAlgorithm

    ALGORITHMS: dict[str, type[PopulationBasedAlgorithm]]

#: the registry: each algorithm's class name and the package (its folder) that exports it
REGISTRY: dict[str, str] = {
    "ZerothOrder": "sb3_gradfree.zeroth_order",
    "PopulationES": "sb3_gradfree.population_es",
    "CEM": "sb3_gradfree.cem",
    "PGPE": "sb3_gradfree.pgpe",
    "CMAES": "sb3_gradfree.cmaes",
    "SNES": "sb3_gradfree.snes",
}


@functools.cache
def registered() -> dict[str, type[PopulationBasedAlgorithm]]:
    """Every algorithm of the registry by its ``algorithm_name`` (what ``ALGORITHMS`` is), imported on first call."""
    classes = [getattr(importlib.import_module(module), class_name) for class_name, module in REGISTRY.items()]
    return {algorithm.algorithm_name: algorithm for algorithm in classes}


def __getattr__(name: str) -> Any:
    if name != "ALGORITHMS":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return registered()


def algorithm_class(name: str) -> type[PopulationBasedAlgorithm]:
    """The algorithm called ``name``: its ``algorithm_name`` (``"population_es"``) or class name (``"PopulationES"``),
    in any case."""
    algorithms = registered()
    by_name = {key: algorithm for key, algorithm in algorithms.items()}
    by_name.update({algorithm.__name__.lower(): algorithm for algorithm in algorithms.values()})
    key = name.lower()
    if key not in by_name:
        raise ValueError(f"unknown algorithm {name!r}; accepted: {', '.join(algorithms)}")
    return by_name[key]


def load_model(path: str, **kwargs: Any) -> PopulationBasedAlgorithm:
    """Load a saved model with the class it was saved by (zips of versions before 0.3 do not say: name the class)."""
    from sb3_gradfree.common.saved import saved_algorithm

    name = saved_algorithm(path)
    if name is None or name not in registered():
        raise ValueError(f"{path} does not say which algorithm saved it (a zip of an older version): pass the algorithm")
    return registered()[name].load(path, **kwargs)
