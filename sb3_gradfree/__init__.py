"""Gradient-free reinforcement learning as a Stable-Baselines3 plugin.

The names below load on first use (PEP 562), so that importing the engine alone (as a worker process does) does not
import torch and SB3.
"""

from __future__ import annotations

import importlib
import os
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from sb3_gradfree.algorithms import ALGORITHMS
    from sb3_gradfree.cem import CEM
    from sb3_gradfree.cmaes import CMAES
    from sb3_gradfree.common.callbacks import SigmaAnnealingCallback
    from sb3_gradfree.common.policies import LinearPolicy, MlpPolicy
    from sb3_gradfree.engine import NonFiniteError, WorkerError, WorkerRestartWarning
    from sb3_gradfree.pgpe import PGPE
    from sb3_gradfree.population_es import PopulationES
    from sb3_gradfree.zeroth_order import ZerothOrder

with open(os.path.join(os.path.dirname(__file__), "version.txt")) as file_handler:
    __version__ = file_handler.read().strip()

#: public name -> the module that defines it
_MODULES = {
    "ALGORITHMS": "sb3_gradfree.algorithms",
    "CEM": "sb3_gradfree.cem",
    "CMAES": "sb3_gradfree.cmaes",
    "PGPE": "sb3_gradfree.pgpe",
    "LinearPolicy": "sb3_gradfree.common.policies",
    "MlpPolicy": "sb3_gradfree.common.policies",
    "NonFiniteError": "sb3_gradfree.engine",
    "PopulationES": "sb3_gradfree.population_es",
    "SigmaAnnealingCallback": "sb3_gradfree.common.callbacks",
    "WorkerError": "sb3_gradfree.engine",
    "WorkerRestartWarning": "sb3_gradfree.engine",
    "ZerothOrder": "sb3_gradfree.zeroth_order",
}

__all__ = [
    "ALGORITHMS",
    "CEM",
    "CMAES",
    "PGPE",
    "LinearPolicy",
    "MlpPolicy",
    "NonFiniteError",
    "PopulationES",
    "SigmaAnnealingCallback",
    "WorkerError",
    "WorkerRestartWarning",
    "ZerothOrder",
    "__version__",
]


def __getattr__(name: str) -> Any:
    if name not in _MODULES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_MODULES[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_MODULES])
