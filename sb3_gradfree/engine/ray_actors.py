"""The ``"ray"`` backend: the job protocol of :mod:`sb3_gradfree.engine.processes` on Ray actors.

Per iteration the task (theta, noise seed, sigma, ...) is put into Ray's object store once; each call asks an actor
for one chunk of jobs (run in lockstep on the actor's envs; two calls are kept queued per actor) and returns only
their returns and lengths. An actor that is lost (its node died, its process
was killed) is dropped and its chunk is run again by the others, so a node failure changes neither the result nor
the count of any job. Install with ``pip install "sb3_gradfree[ray]"``.
"""

from __future__ import annotations

import contextlib
from collections.abc import Hashable
from typing import Any

import numpy as np

from sb3_gradfree.common.policies import BatchedMlp
from sb3_gradfree.common.utils import check_positive_float
from sb3_gradfree.engine.base import Backend, EngineSetup, EnvFactory, Evaluator, WorkerError, chunks_of, schedule_jobs
from sb3_gradfree.engine.batched import DEFAULT_ENVS_PER_WORKER
from sb3_gradfree.engine.jobs import IterationTask, JobResults, run_jobs


def import_ray() -> Any:
    try:
        import ray
    except ImportError as error:
        raise ImportError('evaluator="ray" needs Ray: pip install "sb3_gradfree[ray]"') from error
    return ray


class _RayWorker:
    """Body of a Ray actor: its own envs and the engine loop."""

    def __init__(self, env_factory: EnvFactory, forward: BatchedMlp, n_envs: int) -> None:
        import torch

        torch.set_num_threads(1)
        self.envs = [env_factory() for _ in range(n_envs)]
        self.forward = forward

    def run(self, task: IterationTask, jobs: np.ndarray) -> JobResults:
        return run_jobs(self.envs, self.forward, task, jobs)

    def node_id(self) -> str:
        return import_ray().get_runtime_context().get_node_id()


class RayEvaluator(Evaluator):
    """Ray actors, one CPU each, spread over the cluster's nodes.

    :param env_factory: builds one env on an actor (serialised with cloudpickle)
    :param forward: the batched forward pass of the policy
    :param n_workers: number of actors (None: one per CPU of the cluster)
    :param envs_per_worker: env copies each actor steps in lockstep; a call carries at most that many jobs
    :param address: Ray cluster address (None: ``RAY_ADDRESS`` if set, else a new local cluster); ignored when Ray is
        already initialised in this process
    :param start_timeout: seconds to wait for the actors to start (an actor start raises errors such as a failing
        ``env_factory``; an actor the cluster cannot place raises :class:`WorkerError` after this time)
    """

    def __init__(
        self,
        env_factory: EnvFactory,
        forward: BatchedMlp,
        n_workers: int | None = None,
        envs_per_worker: int = 1,
        address: str | None = None,
        start_timeout: float = 60.0,
    ) -> None:
        ray = import_ray()
        if not ray.is_initialized():
            ray.init(address=address, include_dashboard=False, configure_logging=False)
        if n_workers is None:
            n_workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        actor_class = ray.remote(num_cpus=1, max_restarts=0)(_RayWorker)
        self.actors = [
            actor_class.options(scheduling_strategy="SPREAD").remote(env_factory, forward, envs_per_worker)
            for _ in range(n_workers)
        ]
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
        self.envs_per_worker = envs_per_worker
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

        def on_lost(worker: Hashable) -> None:
            lost_workers.append(int(worker))  # type: ignore[call-overload]

        # each call runs its chunk in lockstep on the actor's envs; two calls queued per actor hide the round trip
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

    def close(self) -> None:
        ray = import_ray()
        if ray.is_initialized():
            for actor in self.actors:
                ray.kill(actor, no_restart=True)
        self.actors = []


def build(setup: EngineSetup) -> RayEvaluator:
    assert setup.env_factory is not None  # the registry made sure
    options = setup.options
    envs_per_worker = options.get("envs_per_worker", DEFAULT_ENVS_PER_WORKER)
    return RayEvaluator(
        setup.env_factory,
        setup.forward,
        options.get("n_workers"),
        envs_per_worker,
        options.get("address"),
        options.get("start_timeout", 60.0),
    )


def check(options: dict[str, Any]) -> None:
    if "start_timeout" in options:
        check_positive_float("evaluator_kwargs['start_timeout']", options["start_timeout"])
    address = options.get("address")
    if not (address is None or isinstance(address, str)):
        raise ValueError(f"evaluator_kwargs['address'] must be a Ray address string or None, got {address!r}")
    import_ray()


BACKEND = Backend(
    "ray",
    ("n_workers", "envs_per_worker", "env_factory", "address", "start_timeout"),
    build,
    workers_build_envs=True,
    check=check,
)
