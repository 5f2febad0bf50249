"""The ``"processes"`` backend: persistent worker processes on this machine, each running the engine loop on its own
envs.

Workers receive the iteration's task once per iteration (with their first chunk of jobs) and regenerate the
candidates from it; they send back only returns, lengths (and observation moments when normalising).

A worker is a fresh interpreter that imports only the engine (``worker_process``), so it
starts in a fraction of a second. It gets its job runner cloudpickled over a socket pair.
"""

from __future__ import annotations

import contextlib
import functools
import os
import time
import warnings
import weakref
from collections.abc import Callable, Hashable
from multiprocessing.connection import Connection, wait
from typing import Any

import cloudpickle
import numpy as np

from sb3_gradfree.engine import simulators
from sb3_gradfree.engine.base import (
    DEFAULT_ENVS_PER_WORKER,
    DEFAULT_MAX_WORKER_RESTARTS,
    Backend,
    EngineSetup,
    Evaluator,
    WorkerError,
    WorkerRestartWarning,
    chunks_of,
    schedule_jobs,
)
from sb3_gradfree.engine.jobs import IterationTask, JobResults, JobRunner
from sb3_gradfree.engine.worker_process import start_worker


def gym_chunking(n_jobs: int, n_workers: int, envs_per_worker: int) -> tuple[int, int]:
    return simulators.chunking({}, n_jobs, n_workers, envs_per_worker)


def _stop_workers(processes: list[Any], connections: list[Connection], graceful: bool = True) -> None:
    """Stop the workers: ask them to finish (graceful) or terminate them at once; one shared deadline for all."""
    for connection in connections:
        with contextlib.suppress(OSError, ValueError):
            connection.send(None)
    deadline = time.monotonic() + (2.0 if graceful else 0.0)
    for process in processes:
        process.join(timeout=max(0.0, deadline - time.monotonic()))
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(timeout=2)
    for connection in connections:
        connection.close()


class ProcessEvaluator(Evaluator):
    """Persistent worker processes on this machine, each running the engine loop on its own envs.

    Workers start once (here) and stop on ``close``, on garbage collection or at interpreter exit; a worker whose
    main process disappears exits on its own (its pipe closes). A worker that dies (at any point: during an iteration
    or between two) is noticed at once and replaced by a fresh one, which runs its unfinished jobs again, so theta and
    ``num_timesteps`` end as without the loss (a ``WorkerRestartWarning`` says so). After ``max_worker_restarts``
    replacements in one ``learn`` call the next loss raises ``WorkerError``: all workers are then stopped and the
    model builds fresh ones on its next ``learn``.

    :param make_runner: builds a worker's envs and engine loop (picklable with cloudpickle; see
        ``runner_factory``)
    :param n_workers: number of worker processes
    :param envs_per_worker: env copies each worker steps in lockstep
    :param chunking: ``(n_jobs, n_workers, envs_per_worker) -> (chunk size, chunks queued per worker)``
    :param max_worker_restarts: lost workers replaced per ``learn`` call before a loss raises ``WorkerError``
    """

    def __init__(
        self,
        make_runner: Callable[[], JobRunner],
        n_workers: int,
        envs_per_worker: int = 1,
        max_worker_restarts: int = DEFAULT_MAX_WORKER_RESTARTS,
        chunking: Callable[[int, int, int], tuple[int, int]] = gym_chunking,
    ) -> None:
        self.envs_per_worker, self.max_worker_restarts, self.chunking = envs_per_worker, max_worker_restarts, chunking
        self._payload = cloudpickle.dumps(make_runner)
        self._task_id = 0
        self._sent_task: set[int] = set()
        self._queued = [0] * n_workers
        self.processes: list[Any] = [None] * n_workers
        self.connections: list[Connection] = [None] * n_workers  # type: ignore[list-item]
        for index in range(n_workers):
            self._spawn(index)
        self._healthy = True
        self._finalizer = weakref.finalize(self, _stop_workers, self.processes, self.connections)

    def _spawn(self, index: int) -> None:
        """Start worker ``index``, in place of any earlier one."""
        self.processes[index], self.connections[index] = start_worker(self._payload)

    def _replace(self, index: int, during: str) -> int:
        """Replace lost worker ``index`` by a fresh one while the restart budget lasts, else stop every worker and
        raise ``WorkerError``."""
        if self.worker_restarts >= self.max_worker_restarts:
            raise self._lost(index, during)
        process, connection = self.processes[index], self.connections[index]
        process.join(timeout=0.5)
        connection.close()
        self.worker_restarts += 1
        warnings.warn(
            f"worker process {index} (pid {process.pid}) {during} (exit code {process.exitcode}); replaced by a fresh "
            f"one, its unfinished jobs are run again (restart {self.worker_restarts} of at most "
            f"{self.max_worker_restarts} in this learn call)",
            WorkerRestartWarning,
            stacklevel=2,
        )
        self._spawn(index)
        self._sent_task.discard(index)
        self._queued[index] = 0
        return index

    @property
    def pids(self) -> list[int]:
        return [process.pid for process in self.processes if process.pid is not None]

    @property
    def healthy(self) -> bool:
        return self._healthy

    def _lost(self, index: int, during: str, cause: BaseException | None = None) -> WorkerError:
        """Stop every worker at once and describe the loss of worker ``index``."""
        process = self.processes[index]
        process.join(timeout=0.5)  # its own exit code, before the others are terminated
        self._halt()
        return WorkerError(
            f"worker process {index} (pid {process.pid}) {during} (exit code {process.exitcode}"
            f"{f', {cause!r}' if cause is not None else ''}); the model keeps theta of the last completed iteration: "
            "call learn() again to resume with fresh workers"
        )

    def _halt(self) -> None:
        """Terminate every worker at once; the evaluator is unusable afterwards (the model builds a new one)."""
        self._healthy = False
        self._finalizer.detach()
        _stop_workers(self.processes, self.connections, graceful=False)

    def evaluate(self, task: IterationTask) -> JobResults:
        if not self._healthy:
            raise WorkerError("a worker process was lost earlier: this evaluator is closed")
        self._task_id += 1
        self._sent_task = set()
        self._queued = [0] * len(self.processes)
        for index, process in enumerate(self.processes):
            if not process.is_alive():
                self._replace(index, f"died before iteration {task.iteration}")

        def submit(worker: Hashable, chunk_id: int, jobs: np.ndarray) -> None:
            index = int(worker)  # type: ignore[call-overload]
            try:
                self.connections[index].send((self._task_id, None if index in self._sent_task else task, chunk_id, jobs))
            except OSError:  # its pipe broke: the process died, and _wait_any will see its pipe close
                pass
            except BaseException:  # e.g. Ctrl-C in the middle of a message: that pipe can no longer be trusted
                self._halt()
                raise
            self._sent_task.add(index)
            self._queued[index] += 1

        def on_lost(worker: Hashable) -> Hashable:
            return self._replace(int(worker), f"died during iteration {task.iteration}")  # type: ignore[call-overload]

        size, depth = self.chunking(task.n_jobs, len(self.processes), self.envs_per_worker)
        workers: list[Hashable] = list(range(len(self.processes)))
        return schedule_jobs(task, chunks_of(task.n_jobs, size), workers, depth, submit, self._wait_any, on_lost)

    def _wait_any(self) -> tuple[Hashable, int, JobResults | None]:
        """The next finished chunk of the current task (or a lost worker, results None)."""
        while True:
            watched = [index for index, count in enumerate(self._queued) if count]
            ready = wait([self.connections[i] for i in watched])  # a dead worker's end closes: its pipe is ready too
            for index in watched:
                if self.connections[index] in ready:
                    answer = self._receive(index)  # its results first, if it answered and then died
                    if answer is not None:
                        return answer

    def _receive(self, index: int) -> tuple[Hashable, int, JobResults | None] | None:
        """Read one message of worker ``index``: a chunk of the current task, None for a stale one; raise errors."""
        try:
            status, task_id, chunk_id, payload = self.connections[index].recv()
        except (EOFError, OSError):
            return index, -1, None
        if status == "start-error":
            raise self._lost(index, "could not build its envs", payload) from payload
        if task_id != self._task_id:
            return None  # left over from an iteration abandoned after an error or an interrupt
        if status == "error":
            raise payload
        self._queued[index] -= 1
        return index, chunk_id, payload

    def close(self) -> None:
        self._finalizer()


def build(setup: EngineSetup) -> ProcessEvaluator:
    options = setup.options
    n_workers = options.get("n_workers") or len(os.sched_getaffinity(0))
    envs_per_worker = options.get("envs_per_worker", DEFAULT_ENVS_PER_WORKER)
    restarts = options.get("max_worker_restarts", DEFAULT_MAX_WORKER_RESTARTS)
    make_runner = simulators.runner_factory(setup, envs_per_worker)
    chunking = functools.partial(simulators.chunking, options)
    return ProcessEvaluator(make_runner, n_workers, envs_per_worker, restarts, chunking)


BACKEND = Backend(
    "processes",
    ("n_workers", "envs_per_worker", "env_factory", "max_worker_restarts", "simulator", "env_kwargs", "pool_threads"),
    build,
    workers_build_envs=True,
    check=simulators.check_worker_backend,
)
