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

from sb3_gradfree.common.evaluation import (
    IterationTask,
    JobResults,
    ListSource,
    collected_obs_dim,
    run_job_stream,
    run_jobs,
    run_jobs_on_vec_env,
)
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
    on_lost: Callable[[Hashable], None],
) -> JobResults:
    """Keep up to ``depth`` chunks queued at each worker until every job has exactly one result.

    ``wait_any`` returns a finished chunk (worker, chunk id, results), or results None when the worker was lost: its
    chunks then go back to the queue and ``on_lost`` decides whether to carry on without the worker or to raise.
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
            on_lost(worker)
            if not outstanding:
                raise WorkerError("every worker was lost; the iteration was not applied")
        else:
            results.put(outstanding[worker].pop(chunk_id), part)
    return results


class PipeSource:
    """A worker's jobs: chunks arrive on its pipe (also while it runs), each chunk's results go back once complete."""

    def __init__(self, conn: Connection, task_id: int, obs_dim: int | None) -> None:
        self.conn, self.task_id, self.obs_dim = conn, task_id, obs_dim
        self.queue: deque[int] = deque()
        self.chunk_of: dict[int, int] = {}
        self.chunks: dict[int, ListSource] = {}
        self.remaining: dict[int, int] = {}
        #: a message that is not a chunk of this task (a new task, or stop): handled after the current run
        self.stashed: Any = False

    def add(self, chunk_id: int, jobs: np.ndarray) -> None:
        self.chunks[chunk_id] = ListSource(jobs, self.obs_dim)
        self.remaining[chunk_id] = len(jobs)
        for job in jobs.tolist():
            self.chunk_of[job] = chunk_id
            self.queue.append(job)

    def poll(self) -> None:
        while self.stashed is False and self.conn.poll():
            message = self.conn.recv()
            if message is not None and message[0] == self.task_id:
                self.add(message[2], message[3])
            else:
                self.stashed = message

    def next_job(self) -> int | None:
        if not self.queue:
            self.poll()
        return self.queue.popleft() if self.queue else None

    def finish(
        self, job: int, episode_return: float, length: int, obs_sum: np.ndarray | None, obs_sq_sum: np.ndarray | None
    ) -> None:
        chunk_id = self.chunk_of.pop(job)
        self.chunks[chunk_id].finish(job, episode_return, length, obs_sum, obs_sq_sum)
        self.remaining[chunk_id] -= 1
        if not self.remaining[chunk_id]:
            self.conn.send(("ok", self.task_id, chunk_id, self.chunks.pop(chunk_id).results))


def _worker_main(conn: Connection, env_factory: CloudpickleWrapper, forward: BatchedMlp, n_envs: int) -> None:
    """Loop of a worker process.

    In: ``(task_id, task or None, chunk_id, jobs)`` (the task comes with a worker's first chunk of an iteration), or
    None to stop. Out: ``("ok", task_id, chunk_id, JobResults)`` per chunk, or ``("error", task_id, None, exception)``.
    """
    import torch

    torch.set_num_threads(1)
    envs = [env_factory.var() for _ in range(n_envs)]
    task: IterationTask | None = None
    source: PipeSource | None = None
    pending: Any = False
    try:
        while True:
            try:
                message = conn.recv() if pending is False else pending
            except EOFError:  # the main process is gone: never outlive it
                break
            pending = False
            if message is None:
                break
            task_id, new_task, chunk_id, jobs = message
            if source is None or task_id != source.task_id:
                assert new_task is not None, "a worker's first chunk of an iteration carries the task"
                task, source = new_task, PipeSource(conn, task_id, collected_obs_dim(new_task))
            assert task is not None
            source.add(chunk_id, jobs)
            try:
                run_job_stream(envs, forward, task, source)
            except Exception as error:  # e.g. NonFiniteError: re-raised in the main process
                conn.send(("error", task_id, None, error))
                source = None
                continue
            pending = source.stashed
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
        self.envs_per_worker = envs_per_worker
        self._task_id = 0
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
        self._task_id += 1
        task_id, sent_task = self._task_id, set()
        busy: dict[int, int] = {}  # worker -> chunks queued there

        def submit(worker: Hashable, chunk_id: int, jobs: np.ndarray) -> None:
            index = int(worker)  # type: ignore[call-overload]
            self.connections[index].send((task_id, None if index in sent_task else task, chunk_id, jobs))
            sent_task.add(index)
            busy[index] = busy.get(index, 0) + 1

        def wait_any() -> tuple[Hashable, int, JobResults | None]:
            while True:
                watched = [index for index, count in busy.items() if count]
                ready = wait([self.connections[i] for i in watched] + [self.processes[i].sentinel for i in watched])
                for index in watched:  # results first: a worker may have answered and then exited
                    if self.connections[index] in ready:
                        try:
                            status, message_task, chunk_id, payload = self.connections[index].recv()
                        except (EOFError, OSError):
                            return index, -1, None
                        if message_task != task_id:
                            continue  # left over from an iteration abandoned after an error
                        if status == "error":
                            raise payload
                        busy[index] -= 1
                        return index, chunk_id, payload
                for index in watched:
                    if self.processes[index].sentinel in ready:
                        return index, -1, None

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

        # small chunks, many queued: a worker's envs take the next job as soon as one ends, across chunks
        size = max(1, self.envs_per_worker // 4)
        depth = -(-self.envs_per_worker // size) + 1
        workers: list[Hashable] = list(range(len(self.processes)))
        return schedule_jobs(task, chunks_of(task.n_jobs, size), workers, depth, submit, wait_any, on_lost)

    def close(self) -> None:
        self._finalizer()
