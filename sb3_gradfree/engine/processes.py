"""The ``"processes"`` backend: persistent worker processes on this machine, each running the engine loop on its own
envs.

Workers receive the iteration's task once per iteration (with their first chunk of jobs) and regenerate the
candidates from it; they send back only returns, lengths (and observation moments when normalising).

A worker is a fresh interpreter (``python -c``, as multiprocessing's spawn) that imports only the engine: numpy and
gymnasium, not torch and SB3, and not the main script either (which multiprocessing's spawn would import again), so it
starts in a fraction of a second. It gets its job runner cloudpickled over a socket pair.
"""

from __future__ import annotations

import contextlib
import functools
import os
import pickle
import signal
import socket
import subprocess
import sys
import time
import traceback
import warnings
import weakref
from collections import deque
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
from sb3_gradfree.engine.jobs import IterationTask, JobResults, JobRunner, ListSource, collected_obs_dim

#: environment variables that make BLAS / OpenMP single-threaded in worker processes
SINGLE_THREAD_ENV = {name: "1" for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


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


def portable(error: Exception) -> Exception:
    """The error itself if it survives pickling (so the main process re-raises it as is), else a WorkerError that
    carries its type, message and traceback."""
    try:
        pickle.loads(pickle.dumps(error))
        return error
    except Exception:
        trace = "".join(traceback.format_exception(error))
        return WorkerError(f"{type(error).__name__}: {error} (raised in a worker)\n{trace}")


#: what a worker process runs: its end of the socket pair is file descriptor argv[1]
WORKER_BOOTSTRAP = "import sys; from sb3_gradfree.engine.processes import _worker_main; _worker_main(int(sys.argv[1]))"


def _worker_main(fd: int) -> None:
    """Loop of a worker process.

    First in: the cloudpickled ``make_runner``. Then in: ``(task_id, task or None, chunk_id, jobs)`` (the task comes
    with a worker's first chunk of an iteration), or None to stop. Out: ``("ok", task_id, chunk_id, JobResults)`` per
    chunk, ``("error", task_id, None, exception)`` when running a task failed (its later chunks are dropped),
    ``("start-error", ...)`` when the envs cannot be built.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the main process's to handle; workers stay usable
    os.set_inheritable(fd, False)  # processes the envs may start must not keep the pipe open
    conn = Connection(fd)
    try:
        runner: JobRunner = pickle.loads(conn.recv_bytes())()
    except EOFError:
        return
    except Exception as error:
        conn.send(("start-error", None, None, portable(error)))
        return
    task: IterationTask | None = None
    source: PipeSource | None = None
    pending: Any = False
    failed_task = None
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
            if task_id == failed_task:
                continue  # the main process abandons a task that failed: skip the chunks it had already sent
            if source is None or task_id != source.task_id:
                if new_task is None:
                    conn.send(("error", task_id, None, WorkerError("protocol error: a chunk arrived without its task")))
                    failed_task = task_id
                    continue
                task, source = new_task, PipeSource(conn, task_id, collected_obs_dim(new_task))
            assert task is not None
            source.add(chunk_id, jobs)
            try:
                runner.run(task, source)
            except Exception as error:  # e.g. NonFiniteError: re-raised in the main process
                conn.send(("error", task_id, None, portable(error)))
                failed_task = task_id
            pending, source = source.stashed, (None if failed_task == task_id else source)
    finally:
        runner.close()


def gym_chunking(n_jobs: int, n_workers: int, envs_per_worker: int) -> tuple[int, int]:
    return simulators.chunking({}, n_jobs, n_workers, envs_per_worker)


class WorkerProcess:
    """A worker's interpreter, with the few methods of ``multiprocessing.Process`` that the evaluator uses."""

    def __init__(self, popen: subprocess.Popen) -> None:
        self.popen = popen

    @property
    def pid(self) -> int:
        return self.popen.pid

    @property
    def exitcode(self) -> int | None:
        """None while it runs; else its exit status, negative for the signal that killed it."""
        return self.popen.poll()

    def is_alive(self) -> bool:
        return self.popen.poll() is None

    def join(self, timeout: float | None = None) -> None:
        with contextlib.suppress(subprocess.TimeoutExpired):
            self.popen.wait(timeout)

    def terminate(self) -> None:
        with contextlib.suppress(ProcessLookupError):
            self.popen.terminate()


def start_worker(payload: bytes) -> tuple[WorkerProcess, Connection]:
    """Start a worker interpreter (single-threaded BLAS, the main process's ``sys.path``) and send it ``payload``,
    its cloudpickled job runner factory."""
    parent_end, child_end = socket.socketpair()
    environment = {
        **os.environ,
        **SINGLE_THREAD_ENV,
        "PYTHONPATH": os.pathsep.join(path or os.getcwd() for path in sys.path),
    }
    with child_end:
        popen = subprocess.Popen(
            [sys.executable, "-c", WORKER_BOOTSTRAP, str(child_end.fileno())],
            pass_fds=(child_end.fileno(),),
            env=environment,
        )
    connection = Connection(parent_end.detach())
    with contextlib.suppress(OSError):  # it died before reading it: seen, as any lost worker, when its end closes
        connection.send_bytes(payload)
    return WorkerProcess(popen), connection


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

    Workers start once (here) and stop on :meth:`close`, on garbage collection or at interpreter exit; a worker whose
    main process disappears exits on its own (its pipe closes). A worker that dies (at any point: during an iteration
    or between two) is noticed at once and replaced by a fresh one, which runs its unfinished jobs again, so theta and
    ``num_timesteps`` end as without the loss (a :class:`WorkerRestartWarning` says so). After ``max_worker_restarts``
    replacements in one ``learn`` call the next loss raises :class:`WorkerError`: all workers are then stopped and the
    model builds fresh ones on its next ``learn``.

    :param make_runner: builds a worker's envs and engine loop (picklable with cloudpickle; see
        :func:`~sb3_gradfree.engine.simulators.runner_factory`)
    :param n_workers: number of worker processes
    :param envs_per_worker: env copies each worker steps in lockstep
    :param chunking: ``(n_jobs, n_workers, envs_per_worker) -> (chunk size, chunks queued per worker)``
    :param max_worker_restarts: lost workers replaced per ``learn`` call before a loss raises :class:`WorkerError`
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
        raise :class:`WorkerError`."""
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
