"""A worker process of the ``"processes"`` backend: its start (a fresh interpreter that imports only the engine:
numpy and gymnasium, not torch and SB3, and not the main script either, which multiprocessing's spawn would import
again, so it starts in a fraction of a second), its loop, and the pipe its jobs arrive on."""

from __future__ import annotations

import contextlib
import os
import pickle
import signal
import socket
import subprocess
import sys
import traceback
from collections import deque
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from sb3_gradfree.engine.base import WorkerError
from sb3_gradfree.engine.jobs import IterationTask, JobRunner, ListSource, collected_obs_dim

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
WORKER_BOOTSTRAP = "import sys; from sb3_gradfree.engine.worker_process import worker_main; worker_main(int(sys.argv[1]))"


def worker_main(fd: int) -> None:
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
