"""Every algorithm of the package, by name: what the CLI, the benchmarks, the callbacks and the tests read.

Adding an algorithm is its folder (a :class:`~sb3_gradfree.common.population.PopulationBasedAlgorithm` subclass with an
``algorithm_name``), one entry here, and optionally ``sb3_gradfree/hyperparams/<algorithm_name>.yml`` for presets.
"""

from __future__ import annotations

from sb3_gradfree.cem import CEM
from sb3_gradfree.cmaes import CMAES
from sb3_gradfree.common.population import PopulationBasedAlgorithm
from sb3_gradfree.common.saved import saved_algorithm
from sb3_gradfree.pgpe import PGPE
from sb3_gradfree.population_es import PopulationES
from sb3_gradfree.zeroth_order import ZerothOrder

ALGORITHMS: dict[str, type[PopulationBasedAlgorithm]] = {
    algorithm.algorithm_name: algorithm for algorithm in (ZerothOrder, PopulationES, CEM, PGPE, CMAES)
}


def algorithm_class(name: str) -> type[PopulationBasedAlgorithm]:
    """The algorithm called ``name``: its ``algorithm_name`` (``"population_es"``) or class name (``"PopulationES"``),
    in any case."""
    by_name = {key: algorithm for key, algorithm in ALGORITHMS.items()}
    by_name.update({algorithm.__name__.lower(): algorithm for algorithm in ALGORITHMS.values()})
    key = name.lower()
    if key not in by_name:
        raise ValueError(f"unknown algorithm {name!r}; accepted: {', '.join(ALGORITHMS)}")
    return by_name[key]


def load_model(path: str, **kwargs) -> PopulationBasedAlgorithm:
    """Load a saved model with the class it was saved by (zips of versions before 0.3 do not say: name the class)."""
    name = saved_algorithm(path)
    if name is None or name not in ALGORITHMS:
        raise ValueError(f"{path} does not say which algorithm saved it (a zip of an older version): pass the algorithm")
    return ALGORITHMS[name].load(path, **kwargs)
