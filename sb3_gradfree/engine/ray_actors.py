"""The ``"ray"`` backend: the job protocol of ``sb3_gradfree.engine.processes`` on Ray actors.

Per iteration the task (theta, noise seed, sigma, ...) is put into Ray's object store once; each call asks an actor
for one chunk of jobs (run in lockstep on the actor's envs; two calls are kept queued per actor) and returns only
their returns and lengths. An actor that is lost (its process was killed, its node died) is restarted by Ray (on
any node with a free CPU) and its lost chunks are run again; one that cannot be restarted in time, or beyond the
restart budget, is dropped and the others run its chunks. Either way a loss changes neither the result nor the count
of any job. Install with ``pip install "sb3_gradfree[ray]"``.
"""

from __future__ import annotations

import contextlib
import sys
import time
import warnings
from collections.abc import Callable, Hashable
from typing import Any

import numpy as np

from sb3_gradfree.checks import check_positive_float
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


def import_ray() -> Any:
    try:
        import ray
    except ImportError as error:
        raise ImportError('evaluator="ray" needs Ray: pip install "sb3_gradfree[ray]"') from error
    return ray


class _RayWorker:
    """Body of a Ray actor: its own envs and the engine loop."""

    def __init__(self, make_runner: Callable[[], JobRunner]) -> None:
        self.runner = make_runner()
        torch = sys.modules.get("torch")  # loaded only if the env needs it; an actor has one CPU
        if torch is not None:
            torch.set_num_threads(1)

    def run(self, task: IterationTask, jobs: np.ndarray) -> JobResults:
        source = ListSource(jobs, collected_obs_dim(task))
        self.runner.run(task, source)
        return source.results

    def node_id(self) -> str:
        return import_ray().get_runtime_context().get_node_id()


class RayEvaluator(Evaluator):
    """Ray actors, one CPU each, spread over the cluster's nodes.

    :param make_runner: builds an actor's envs and engine loop (serialised with cloudpickle; see
        ``runner_factory``)
    :param n_workers: number of actors (None: one per CPU of the cluster)
    :param envs_per_worker: env copies each actor steps in lockstep; a call carries at most that many jobs
    :param address: Ray cluster address (None: ``RAY_ADDRESS`` if set, else a new local cluster); ignored when Ray is
        already initialised in this process
    :param start_timeout: seconds to wait for the actors to start (an actor start raises errors such as a failing
        ``env_factory``; an actor the cluster cannot place raises ``WorkerError`` after this time), and for a lost
        actor to be restarted
    :param max_worker_restarts: lost actors restarted per ``learn`` call; a loss beyond it drops the actor (the
        others carry on; ``WorkerError`` when none is left)
    :param simulator_options: the ``evaluator_kwargs`` that choose the simulator (chunks are sized for it)
    """

    def __init__(
        self,
        make_runner: Callable[[], JobRunner],
        n_workers: int | None = None,
        envs_per_worker: int = 1,
        address: str | None = None,
        start_timeout: float = 60.0,
        max_worker_restarts: int = DEFAULT_MAX_WORKER_RESTARTS,
        simulator_options: dict[str, Any] | None = None,
    ) -> None:
        ray = import_ray()
        if not ray.is_initialized():
            ray.init(address=address, include_dashboard=False, configure_logging=False)
        if n_workers is None:
            n_workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        # Ray restarts a lost actor as often as asked; the budget per learn call is ours (_restarted)
        actor_class = ray.remote(num_cpus=1, max_restarts=-1, max_task_retries=0)(_RayWorker)
        self.actors = [actor_class.options(scheduling_strategy="SPREAD").remote(make_runner) for _ in range(n_workers)]
        # an actor the cluster has no CPU for would wait forever: fail now, with the reason
        started = [actor.node_id.remote() for actor in self.actors]
        _, not_started = ray.wait(started, num_returns=n_workers, timeout=start_timeout)
        if not not_started:
            try:
                ray.get(started)
            except ray.exceptions.RayError as error:  # e.g. env_factory raised in the actor
                self.close()
                raise WorkerError(f"a Ray actor could not start: {error}") from error
        if not_started:
            self.close()
            raise WorkerError(
                f"{len(not_started)} of {n_workers} Ray actors (1 CPU each) did not start within {start_timeout:.0f} s; "
                f"the cluster has {ray.cluster_resources().get('CPU', 0):.0f} CPUs: lower evaluator_kwargs['n_workers']"
            )
        self.envs_per_worker, self.start_timeout, self.simulator_options = envs_per_worker, start_timeout, simulator_options
        self.max_worker_restarts = max_worker_restarts
        self.lost = 0
        self.last_loss: BaseException | None = None

    @property
    def healthy(self) -> bool:
        """False once an actor was lost: training goes on with the others, and the model starts a full set of actors
        on its next ``learn``."""
        return self.lost == 0

    def evaluate(self, task: IterationTask) -> JobResults:
        ray = import_ray()
        if not self.actors:
            raise WorkerError("every Ray actor of this evaluator was lost")
        task_ref = ray.put(task)  # theta is sent once per iteration, whatever the number of calls
        refs: dict[Any, tuple[int, int]] = {}

        def submit(worker: Hashable, chunk_id: int, jobs: np.ndarray) -> None:
            index = int(worker)  # type: ignore[call-overload]
            refs[self.actors[index].run.remote(task_ref, jobs)] = (index, chunk_id)

        def wait_any() -> tuple[Hashable, int, JobResults | None]:
            [ref], _ = ray.wait(list(refs), num_returns=1)
            worker, chunk_id = refs.pop(ref)
            try:
                return worker, chunk_id, ray.get(ref)
            except ray.exceptions.RayTaskError as error:  # raised by our code in the actor: re-raise it here
                raise error.as_instanceof_cause() from None
            except ray.exceptions.RayError as error:  # actor or node lost
                self.last_loss = error
                for other in [other for other, (index, _) in refs.items() if index == worker]:
                    del refs[other]  # its other queued calls are re-run elsewhere too
                return worker, chunk_id, None

        lost_workers: list[int] = []

        def on_lost(worker: Hashable) -> Hashable | None:
            index = int(worker)  # type: ignore[call-overload]
            if self._restarted(index, task.iteration):
                return index
            lost_workers.append(index)
            return None

        # each call runs its chunk in lockstep on the actor's envs; two calls queued per actor hide the round trip
        options = self.simulator_options or {}
        if simulators.uses_envpool(options):  # an actor's share in one call, run as one pool
            size = simulators.chunking(options, task.n_jobs, len(self.actors), self.envs_per_worker)[0]
        else:
            size = max(1, min(self.envs_per_worker, task.n_jobs // (2 * len(self.actors))))
        workers: list[Hashable] = list(range(len(self.actors)))
        try:
            return schedule_jobs(task, chunks_of(task.n_jobs, size), workers, 2, submit, wait_any, on_lost)
        except WorkerError as error:
            raise WorkerError(f"{error}; last loss: {self.last_loss!r}") from self.last_loss
        finally:
            for index in sorted(lost_workers, reverse=True):
                with contextlib.suppress(Exception):
                    ray.kill(self.actors[index], no_restart=True)
                self.actors.pop(index)
                self.lost += 1

    def _restarted(self, index: int, iteration: int) -> bool:
        """Whether lost actor ``index`` is back (restarted by Ray within ``start_timeout``) and the budget allows it."""
        if self.worker_restarts >= self.max_worker_restarts or not self._back(self.actors[index]):
            return False
        self.worker_restarts += 1
        warnings.warn(
            f"Ray actor {index} was lost during iteration {iteration} ({self.last_loss!r}); Ray restarted it and "
            f"its unfinished jobs are run again (restart {self.worker_restarts} of at most "
            f"{self.max_worker_restarts} in this learn call)",
            WorkerRestartWarning,
            stacklevel=2,
        )
        return True

    def _back(self, actor: Any) -> bool:
        """Whether ``actor`` answers within ``start_timeout`` (a restarting actor refuses calls for a while)."""
        ray = import_ray()
        deadline = time.monotonic() + self.start_timeout
        while time.monotonic() < deadline:
            try:
                ray.get(actor.node_id.remote(), timeout=max(0.0, deadline - time.monotonic()))
                return True
            except ray.exceptions.ActorUnavailableError:  # still restarting
                time.sleep(0.1)
            except (ray.exceptions.RayError, TimeoutError):  # dead for good, or not placed in time
                return False
        return False

    def close(self) -> None:
        ray = import_ray()
        if ray.is_initialized():
            for actor in self.actors:
                ray.kill(actor, no_restart=True)
        self.actors = []


def build(setup: EngineSetup) -> RayEvaluator:
    options = setup.options
    envs_per_worker = options.get("envs_per_worker", DEFAULT_ENVS_PER_WORKER)
    return RayEvaluator(
        simulators.runner_factory(setup, envs_per_worker),
        options.get("n_workers"),
        envs_per_worker,
        options.get("address"),
        options.get("start_timeout", 60.0),
        options.get("max_worker_restarts", DEFAULT_MAX_WORKER_RESTARTS),
        options,
    )


def check(options: dict[str, Any], env_id: str | None) -> None:
    simulators.check_worker_backend(options, env_id)
    if "start_timeout" in options:
        check_positive_float("evaluator_kwargs['start_timeout']", options["start_timeout"])
    address = options.get("address")
    if not (address is None or isinstance(address, str)):
        raise ValueError(f"evaluator_kwargs['address'] must be a Ray address string or None, got {address!r}")
    import_ray()


BACKEND = Backend(
    "ray",
    (
        "n_workers",
        "envs_per_worker",
        "env_factory",
        "address",
        "start_timeout",
        "max_worker_restarts",
        "simulator",
        "env_kwargs",
        "pool_threads",
    ),
    build,
    workers_build_envs=True,
    check=check,
)
