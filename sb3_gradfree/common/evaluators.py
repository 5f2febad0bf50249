"""Evaluation backends: where the jobs of an iteration run.

Every backend takes an :class:`~sb3_gradfree.common.evaluation.IterationTask` and returns the
:class:`~sb3_gradfree.common.evaluation.JobResults` of all its jobs, computed by the same engine
(:func:`~sb3_gradfree.common.evaluation.run_jobs`), so theta after N iterations is bit-identical on every backend:

- ``"batched"``: the main process steps the envs of a DummyVecEnv (K = ``n_envs``) in lockstep;
- ``"processes"``: persistent worker processes on this machine, each with its own envs;
- ``"ray"``: Ray actors on a Ray cluster (:mod:`sb3_gradfree.common.ray_evaluator`);
- ``"vecenv"``: any other VecEnv (SubprocVecEnv, VecEnv wrappers), stepped through its own API (own env seeding).

Workers receive theta once per iteration with the noise seed and regenerate the perturbations; they send back only
returns, lengths (and observation moments when normalising).
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import weakref
from abc import ABC, abstractmethod
from collections import deque
from collections.abc import Callable, Hashable
from multiprocessing.connection import Connection, wait
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import VecEnv
from stable_baselines3.common.vec_env.base_vec_env import CloudpickleWrapper

from sb3_gradfree.common.evaluation import IterationTask, JobResults, run_jobs, run_jobs_on_vec_env
from sb3_gradfree.common.policies import BatchedMlp

EnvFactory = Callable[[], gym.Env]

#: environment variables that make BLAS / OpenMP single-threaded in worker processes
SINGLE_THREAD_ENV = {name: "1" for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


class WorkerError(RuntimeError):
    """A worker process or Ray actor died or could not be reached; the iteration was not applied."""


class Evaluator(ABC):
    """Evaluates all jobs of an iteration."""

    @abstractmethod
    def evaluate(self, task: IterationTask) -> JobResults:
        """The results of every job of ``task``, in job order."""

    def close(self) -> None:  # noqa: B027 (optional: in-process backends hold nothing to release)
        """Release workers (nothing to do for in-process backends)."""

    @property
    def healthy(self) -> bool:
        """False once a worker was lost: the model then builds a fresh evaluator on its next ``learn``."""
        return True


class BatchedEvaluator(Evaluator):
    """The lean engine in the main process, on the given raw envs (e.g. the envs of a DummyVecEnv)."""

    def __init__(self, envs: list[gym.Env], forward: BatchedMlp) -> None:
        self.envs, self.forward = envs, forward

    def evaluate(self, task: IterationTask) -> JobResults:
        return run_jobs(self.envs, self.forward, task, np.arange(task.n_jobs))


class VecEnvEvaluator(Evaluator):
    """Compatibility path: the jobs run through the VecEnv's own ``step`` (works with any VecEnv and wrapper)."""

    def __init__(self, venv: VecEnv, forward: BatchedMlp) -> None:
        self.venv, self.forward = venv, forward

    def evaluate(self, task: IterationTask) -> JobResults:
        return run_jobs_on_vec_env(self.venv, self.forward, task)


def chunks_of(n_jobs: int, max_chunk: int, n_workers: int) -> deque[np.ndarray]:
    """Consecutive job ranges: at most ``max_chunk`` jobs (a worker's env copies), and at least two chunks per worker
    when there are enough jobs, so that no worker idles while another finishes a long tail."""
    size = int(np.clip(n_jobs // (2 * n_workers), 1, max_chunk))
    return deque(np.arange(start, min(start + size, n_jobs)) for start in range(0, n_jobs, size))


def schedule_jobs(
    task: IterationTask,
    obs_dim: int | None,
    chunk_size: int,
    workers: list[Hashable],
    submit: Callable[[Hashable, np.ndarray], None],
    wait_any: Callable[[], tuple[Hashable, JobResults | None]],
    on_lost: Callable[[Hashable], None],
) -> JobResults:
    """Hand chunks of the task's jobs to whichever worker is free until every job has exactly one result.

    ``wait_any`` returns a worker whose chunk finished and its results, or None when the worker was lost; its chunk
    then goes back to the queue (``on_lost`` decides whether to carry on without the worker or to raise).
    """
    results = JobResults.empty(task.n_jobs, obs_dim)
    pending = chunks_of(task.n_jobs, chunk_size, len(workers))
    idle, in_flight = list(workers), dict[Hashable, np.ndarray]()
    while pending or in_flight:
        while pending and idle:
            worker, chunk = idle.pop(0), pending.popleft()
            submit(worker, chunk)
            in_flight[worker] = chunk
        worker, part = wait_any()
        chunk = in_flight.pop(worker)
        if part is None:
            pending.appendleft(chunk)
            on_lost(worker)
            if not idle and not in_flight:
                raise WorkerError("every worker was lost; the iteration was not applied")
        else:
            results.put(chunk, part)
            idle.append(worker)
    return results


def _worker_main(conn: Connection, env_factory: CloudpickleWrapper, forward: BatchedMlp, n_envs: int) -> None:
    """Loop of a worker process: ``(task or None, jobs)`` in, ``("ok", JobResults)`` or ``("error", exception)`` out."""
    import torch

    torch.set_num_threads(1)
    envs = [env_factory.var() for _ in range(n_envs)]
    task: IterationTask | None = None
    try:
        while True:
            try:
                message = conn.recv()
            except EOFError:  # the main process is gone: never outlive it
                break
            if message is None:
                break
            new_task, jobs = message
            task = new_task if new_task is not None else task
            assert task is not None
            try:
                conn.send(("ok", run_jobs(envs, forward, task, jobs)))
            except Exception as error:  # e.g. NonFiniteError: re-raised in the main process
                conn.send(("error", error))
    finally:
        for env in envs:
            env.close()


def _stop_workers(processes: list[Any], connections: list[Connection]) -> None:
    for connection in connections:
        with contextlib.suppress(OSError, ValueError):
            connection.send(None)
    for process in processes:
        process.join(timeout=2)
        if process.is_alive():
            process.terminate()
            process.join(timeout=2)
    for connection in connections:
        connection.close()


class ProcessEvaluator(Evaluator):
    """Persistent worker processes on this machine, each running the lean engine on its own envs.

    Workers start once (here) and stop on :meth:`close`, on garbage collection or at interpreter exit; a worker whose
    main process disappears exits on its own (its pipe closes). A worker that dies raises :class:`WorkerError` in the
    main process as soon as its process ends.

    :param env_factory: builds one env (picklable with cloudpickle, e.g. ``functools.partial(gym.make, env_id)``)
    :param forward: the batched forward pass of the policy
    :param n_workers: number of worker processes
    :param envs_per_worker: env copies each worker steps in lockstep (also the number of jobs sent at a time)
    """

    def __init__(self, env_factory: EnvFactory, forward: BatchedMlp, n_workers: int, envs_per_worker: int = 1) -> None:
        self.chunk_size = envs_per_worker
        context = mp.get_context("spawn")
        self.processes, self.connections = [], []
        saved = {name: os.environ.get(name) for name in SINGLE_THREAD_ENV}
        os.environ.update(SINGLE_THREAD_ENV)  # inherited by the spawned workers: single-threaded BLAS
        try:
            for _ in range(n_workers):
                parent_end, child_end = context.Pipe()
                arguments = (child_end, CloudpickleWrapper(env_factory), forward, envs_per_worker)
                process = context.Process(target=_worker_main, args=arguments, daemon=True)
                process.start()
                child_end.close()
                self.processes.append(process)
                self.connections.append(parent_end)
        finally:
            for name, value in saved.items():
                if value is None:
                    os.environ.pop(name, None)
                else:
                    os.environ[name] = value
        self._healthy = True
        self._finalizer = weakref.finalize(self, _stop_workers, self.processes, self.connections)

    @property
    def pids(self) -> list[int]:
        return [process.pid for process in self.processes if process.pid is not None]

    @property
    def healthy(self) -> bool:
        return self._healthy

    def evaluate(self, task: IterationTask) -> JobResults:
        if not self._healthy:
            raise WorkerError("a worker process was lost earlier: this evaluator is closed")
        sent_task: set[int] = set()
        sentinels = {process.sentinel: index for index, process in enumerate(self.processes)}
        in_flight: set[int] = set()

        def submit(worker: Hashable, jobs: np.ndarray) -> None:
            index = int(worker)  # type: ignore[call-overload]
            self.connections[index].send((None if index in sent_task else task, jobs))
            sent_task.add(index)
            in_flight.add(index)

        def wait_any() -> tuple[Hashable, JobResults | None]:
            ready = wait([self.connections[i] for i in in_flight] + [self.processes[i].sentinel for i in in_flight])
            for handle in ready:  # results first: a worker may have answered and then exited
                if isinstance(handle, Connection):
                    index = self.connections.index(handle)
                    try:
                        status, payload = handle.recv()
                    except (EOFError, OSError):
                        return index, None
                    in_flight.discard(index)
                    if status == "error":
                        raise payload
                    return index, payload
            index = sentinels[ready[0]]  # type: ignore[index]
            return index, None

        def on_lost(worker: Hashable) -> None:
            index = int(worker)  # type: ignore[call-overload]
            process = self.processes[index]
            self._healthy = False
            self.close()
            raise WorkerError(
                f"worker process {index} (pid {process.pid}) died during iteration {task.iteration} "
                f"(exit code {process.exitcode}); the model keeps theta of the last completed iteration: "
                "call learn() again to resume with fresh workers"
            )

        workers: list[Hashable] = list(range(len(self.processes)))
        return schedule_jobs(task, _obs_dim_of(task), self.chunk_size, workers, submit, wait_any, on_lost)

    def close(self) -> None:
        self._finalizer()


def _obs_dim_of(task: IterationTask) -> int | None:
    """Size of the observation moments the workers return (None when observations are not normalised/updated)."""
    normalization = task.obs_normalization
    return int(normalization.mean.size) if normalization is not None and normalization.update else None
