"""Gradient-free reinforcement learning as a Stable-Baselines3 plugin.

The names below load on first use (PEP 562), so that importing the engine alone (as a worker process does) does not
import torch and SB3.
"""

from __future__ import annotations

import importlib
import os
from typing import Any

from sb3_gradfree.algorithms import REGISTRY

with open(os.path.join(os.path.dirname(__file__), "version.txt")) as file_handler:
    __version__ = file_handler.read().strip()

#: public name -> the module that defines it (every algorithm of the registry, and the rest)
_MODULES = {
    **REGISTRY,
    "ALGORITHMS": "sb3_gradfree.algorithms",
    "LinearPolicy": "sb3_gradfree.common.policies",
    "MlpPolicy": "sb3_gradfree.common.policies",
    "NonFiniteError": "sb3_gradfree.engine",
    "SigmaAnnealingCallback": "sb3_gradfree.common.callbacks",
    "WorkerError": "sb3_gradfree.engine",
    "WorkerRestartWarning": "sb3_gradfree.engine",
    "load_model": "sb3_gradfree.algorithms",
}

__all__ = [*sorted(_MODULES), "__version__"]


def __getattr__(name: str) -> Any:
    if name not in _MODULES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_MODULES[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_MODULES])
