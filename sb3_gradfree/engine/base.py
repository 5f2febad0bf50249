"""What every evaluation backend shares: the ``Evaluator`` interface, its errors, the chunk scheduler of the
worker backends, and the ``Backend`` record by which a backend is registered (``sb3_gradfree.engine.registry``).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections import deque
from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from sb3_gradfree.engine.forward import BatchedMlp
from sb3_gradfree.engine.jobs import IterationTask, JobResults, collected_obs_dim

EnvFactory = Callable[[], gym.Env]


class VecEnv(Protocol):
    """What the engine uses of an SB3 VecEnv (the engine does not import SB3, which imports torch: worker processes
    and Ray actors start without either)."""

    num_envs: int
    observation_space: gym.Space
    action_space: gym.Space

    def reset(self) -> Any: ...

    def step(self, actions: np.ndarray) -> tuple[Any, np.ndarray, np.ndarray, list[dict]]: ...

    def seed(self, seed: int | None = None) -> Any: ...


#: lost workers (processes or Ray actors) replaced per ``learn`` call before a loss raises ``WorkerError``
DEFAULT_MAX_WORKER_RESTARTS = 3
#: env copies a worker process or actor steps in lockstep when it builds them itself (batching the forward pass
#: over them); few, so that the small chunks of jobs it takes keep the workers evenly loaded
DEFAULT_ENVS_PER_WORKER = 8
#: env copies the in-process engine steps in lockstep: more than a worker's, as every step's array work (forward pass,
#: observation normalisation and moments) is shared by all of them
DEFAULT_BATCHED_ENVS = 32


class WorkerError(RuntimeError):
    """A worker process or Ray actor died or could not be reached; the iteration was not applied."""


class WorkerRestartWarning(RuntimeWarning):
    """A lost worker was replaced and its unfinished jobs are run again (the results do not change)."""


class Evaluator(ABC):
    """Evaluates all jobs of an iteration."""

    #: workers replaced since the last ``start_learn`` (``engine/worker_restarts`` in the logs)
    worker_restarts: int = 0

    def start_learn(self) -> None:
        """A ``learn`` call begins: the worker restart budget (``max_worker_restarts``) starts afresh."""
        self.worker_restarts = 0

    @abstractmethod
    def evaluate(self, task: IterationTask) -> JobResults:
        """The results of every job of ``task``, in job order."""

    def close(self) -> None:  # noqa: B027 (optional: in-process backends hold nothing to release)
        """Release workers (nothing to do for in-process backends)."""

    @property
    def healthy(self) -> bool:
        """False once a worker was lost: the model then builds a fresh evaluator on its next ``learn``."""
        return True


def chunks_of(n_jobs: int, size: int) -> deque[tuple[int, np.ndarray]]:
    """Consecutive job ranges of ``size`` jobs (the last may be shorter), numbered."""
    return deque(enumerate(np.arange(start, min(start + size, n_jobs)) for start in range(0, n_jobs, size)))


def schedule_jobs(
    task: IterationTask,
    chunks: deque[tuple[int, np.ndarray]],
    workers: list[Hashable],
    depth: int,
    submit: Callable[[Hashable, int, np.ndarray], None],
    wait_any: Callable[[], tuple[Hashable, int, JobResults | None]],
    on_lost: Callable[[Hashable], Hashable | None],
) -> JobResults:
    """Keep up to ``depth`` chunks queued at each worker until every job has exactly one result.

    ``wait_any`` returns a finished chunk (worker, chunk id, results), or results None when the worker was lost: its
    chunks then go back to the queue, and ``on_lost`` returns the worker that replaces it, None to carry on without it,
    or raises. A job's result does not depend on who runs it, so re-run chunks change nothing.
    """
    results = JobResults.empty(task.n_jobs, collected_obs_dim(task))
    outstanding: dict[Hashable, dict[int, np.ndarray]] = {worker: {} for worker in workers}
    while chunks or any(outstanding.values()):
        for level in range(depth):  # round robin: every worker gets its first chunk before any gets a second
            for worker, queued in outstanding.items():
                if chunks and len(queued) <= level:
                    chunk_id, jobs = chunks.popleft()
                    submit(worker, chunk_id, jobs)
                    queued[chunk_id] = jobs
        worker, chunk_id, part = wait_any()
        if part is None:
            chunks.extendleft(reversed(outstanding.pop(worker).items()))
            replacement = on_lost(worker)
            if replacement is not None:
                outstanding[replacement] = {}
            if not outstanding:
                raise WorkerError("every worker was lost; the iteration was not applied")
        else:
            results.put(outstanding[worker].pop(chunk_id), part)
    return results


@dataclass(frozen=True)
class EngineSetup:
    """What a backend is built from.

    :param forward: the batched forward pass of the policy
    :param options: the ``evaluator_kwargs``
    :param env_factory: builds one env (None: the backend steps the envs of ``vec_env``)
    :param vec_env: the model's training VecEnv
    :param env_id: the env id the model was given (None: it was given an env object)
    :param raw_envs: the raw envs the engine may step in place of ``vec_env`` (those of a DummyVecEnv, optionally
        under VecNormalize, whose observation normalisation the engine reproduces); None when there are none
    """

    forward: BatchedMlp
    options: dict[str, Any]
    env_factory: EnvFactory | None
    vec_env: VecEnv | None
    env_id: str | None = None
    raw_envs: list[gym.Env] | None = None


def no_check(options: dict[str, Any], env_id: str | None) -> None:
    """A backend without checks of its own."""


def fits_any(env_factory: EnvFactory | None, env: VecEnv, env_id: str | None, raw_envs: list[gym.Env] | None) -> None:
    """A backend that serves any env."""


@dataclass(frozen=True)
class Backend:
    """An evaluation backend as the registry knows it.

    :param name: the ``evaluator`` value that selects it
    :param options: the ``evaluator_kwargs`` keys it accepts
    :param build: makes its ``Evaluator``
    :param workers_build_envs: its workers build their own envs, so it needs ``env_factory`` or an env id
    :param steps_vec_env: it steps the model's VecEnv through the VecEnv API (a VecNormalize then normalises itself)
    :param check: checks of its own options and the env id (None: the env is not an id); raise ``ValueError`` naming
        the option; run at construction
    :param fits: checks that it can serve the given env factory, VecEnv, env id and raw envs (raise ``ValueError``
        saying what to change)
    """

    name: str
    options: tuple[str, ...]
    build: Callable[[EngineSetup], Evaluator]
    workers_build_envs: bool = False
    steps_vec_env: bool = False
    check: Callable[[dict[str, Any], str | None], None] = field(default=no_check)
    fits: Callable[[EnvFactory | None, VecEnv, str | None, list[gym.Env] | None], None] = field(default=fits_any)
