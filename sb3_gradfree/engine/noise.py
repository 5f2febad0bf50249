"""Randomness of an iteration: one module, used by every algorithm and every evaluation backend.

The perturbation noise of an iteration is a pure function of ``(noise_seed, iteration)`` and the env seed of an
episode a pure function of ``(noise_seed, iteration, candidate, episode)``, so any process holding those integers
(e.g. a worker) regenerates exactly the same perturbations and episodes without receiving them, and the result of
an iteration never depends on which worker ran which episode.
"""

from __future__ import annotations

import math

import numpy as np

#: first entropy word of the episode seeds: keeps them apart from the noise streams (SeedSequence pads with zeros,
#: so ``[seed, iteration]`` and ``[seed, iteration, 0, 0]`` would otherwise be the same stream)
_EPISODE_SEED_TAG = 0x5EED_E915


def iteration_noise(noise_seed: int, iteration: int, n_perturbations: int, n_params: int) -> np.ndarray:
    """Standard-normal noise of shape (n_perturbations, n_params), float32, for one iteration.

    Multiply by sigma to get delta ~ N(0, sigma^2).
    """
    rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence([noise_seed, iteration])))
    return rng.standard_normal((n_perturbations, n_params), dtype=np.float32)


def ar1_noise(
    noise_seed: int, iteration: int, n_perturbations: int, n_params: int, rho: float, previous: np.ndarray | None
) -> np.ndarray:
    """AR(1) noise ``rho * previous + sqrt(1 - rho^2) * fresh`` (each row keeps unit variance); the fresh
    ``iteration_noise`` alone when there is no previous noise of that shape."""
    fresh = iteration_noise(noise_seed, iteration, n_perturbations, n_params)
    if previous is None or previous.shape != fresh.shape:
        return fresh
    return (rho * previous + math.sqrt(1.0 - rho * rho) * fresh).astype(np.float32)


def episode_seeds(noise_seed: int, iteration: int, candidates: np.ndarray, episodes: np.ndarray) -> np.ndarray:
    """The env seed (``env.reset(seed=...)``) of each (candidate, episode) pair of an iteration, as uint32."""
    return np.array(
        [
            np.random.SeedSequence([_EPISODE_SEED_TAG, noise_seed, iteration, int(c), int(e)]).generate_state(1)[0]
            for c, e in zip(candidates, episodes)
        ],
        dtype=np.uint32,
    )


def draw_noise_seed() -> int:
    """A fresh random noise seed, used when the model has no ``seed``."""
    return int(np.random.SeedSequence().generate_state(1)[0])
