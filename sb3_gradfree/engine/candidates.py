"""The candidates of an iteration: how a search distribution forms the parameter vectors the engine evaluates.

The engine never knows the formula: it asks ``Candidates.params`` for the rows it needs. A distribution that can
regenerate its samples from a few integers (the Gaussians here: ``(noise_seed, iteration)``) is sent to the workers
as such, so messages stay seed-sized and every backend evaluates exactly the same vectors; one that cannot (CMA-ES's
samples come from pycma's own RNG) is sent as the sample matrix itself.
"""

from __future__ import annotations

import functools
from abc import ABC, abstractmethod
from dataclasses import dataclass, field

import numpy as np

from sb3_gradfree.engine.noise import iteration_noise


class Candidates(ABC):
    """The parameter vectors of an iteration's candidates (float32, one row per candidate)."""

    #: the centre of the distribution (theta), float32
    center: np.ndarray

    @property
    @abstractmethod
    def n_candidates(self) -> int:
        """How many candidates."""

    @property
    def n_params(self) -> int:
        return int(self.center.size)

    @abstractmethod
    def params(self, candidates: np.ndarray) -> np.ndarray:
        """The parameter vectors of the given candidates, one per row."""

    @abstractmethod
    def with_center(self) -> Candidates:
        """The same candidates and the centre itself as one more, last."""

    @abstractmethod
    def center_candidates(self) -> np.ndarray:
        """The indices of the candidates that are the centre itself."""


@dataclass(frozen=True, eq=False)
class GaussianCandidates(Candidates):
    """Candidate c is ``center + signs[c] * sigma * noise[rows[c]]`` (``rows[c] == -1``: the centre itself).

    ``sigma`` is one number (isotropic) or one per parameter (a diagonal Gaussian). The standard-normal ``noise`` of
    shape (n_perturbations, n_params) is regenerated from ``(noise_seed, iteration)`` unless the task carries it
    (autocorrelated noise depends on the iterations before).
    """

    center: np.ndarray
    sigma: float | np.ndarray
    noise_seed: int
    iteration: int
    n_perturbations: int
    rows: np.ndarray
    signs: np.ndarray
    noise: np.ndarray | None = field(default=None)

    @property
    def n_candidates(self) -> int:
        return len(self.rows)

    def standard_noise(self) -> np.ndarray:
        """The standard-normal noise of the iteration, (n_perturbations, n_params) float32."""
        if self.noise is not None:
            return self.noise
        return iteration_noise(self.noise_seed, self.iteration, self.n_perturbations, self.n_params)

    def deltas(self) -> np.ndarray:
        """The perturbations delta_j = sigma * noise_j, (n_perturbations, n_params) float32 (a copy)."""
        return self._deltas.copy()

    @functools.cached_property
    def _deltas(self) -> np.ndarray:
        return (self.sigma * self.standard_noise()).astype(np.float32, copy=False)

    def params(self, candidates: np.ndarray) -> np.ndarray:
        params = np.repeat(self.center[None], len(candidates), axis=0)
        for row, candidate in enumerate(candidates):
            noise_row = self.rows[candidate]
            if noise_row >= 0:
                params[row] = self.center + self.signs[candidate] * self._deltas[noise_row]
        return params

    def with_center(self) -> GaussianCandidates:
        rows, signs = np.append(self.rows, -1), np.append(self.signs, np.float32(0.0))
        return GaussianCandidates(
            self.center, self.sigma, self.noise_seed, self.iteration, self.n_perturbations, rows, signs, self.noise
        )

    def center_candidates(self) -> np.ndarray:
        return np.flatnonzero(self.rows < 0)

    def __getstate__(self) -> dict:
        """What a worker receives: never the (large) cached perturbations, which it regenerates."""
        state = dict(self.__dict__)
        state.pop("_deltas", None)
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)


@dataclass(frozen=True, eq=False)
class ExplicitCandidates(Candidates):
    """Candidates given as a matrix, (n_candidates, n_params) float32, sent as such: n_candidates * n_params * 4
    bytes per iteration to each worker (e.g. CMA-ES's samples)."""

    center: np.ndarray
    matrix: np.ndarray

    @property
    def n_candidates(self) -> int:
        return len(self.matrix)

    def params(self, candidates: np.ndarray) -> np.ndarray:
        return self.matrix[candidates]

    def with_center(self) -> ExplicitCandidates:
        return ExplicitCandidates(self.center, np.vstack([self.matrix, self.center[None]]))

    def center_candidates(self) -> np.ndarray:
        return np.flatnonzero((self.matrix == self.center).all(axis=1))
