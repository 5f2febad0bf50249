"""Perturbation noise: one function, used by every algorithm (and later every evaluation backend).

The noise of an iteration is a pure function of ``(noise_seed, iteration)``, so anybody holding those two integers
(e.g. a worker process) can regenerate exactly the same perturbations without receiving them.
"""

from __future__ import annotations

import numpy as np


def iteration_noise(noise_seed: int, iteration: int, n_perturbations: int, n_params: int) -> np.ndarray:
    """Standard-normal noise of shape (n_perturbations, n_params), float32, for one iteration.

    Multiply by sigma to get delta ~ N(0, sigma^2).
    """
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([noise_seed, iteration])))
    return rng.standard_normal((n_perturbations, n_params), dtype=np.float32)


def draw_noise_seed() -> int:
    """A fresh random noise seed, used when the model has no ``seed``."""
    return int(np.random.SeedSequence().generate_state(1)[0])
