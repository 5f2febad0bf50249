"""Gradient-free reinforcement learning as a Stable-Baselines3 plugin."""

import os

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
