"""What the engine loop of a worker steps: gymnasium's envs (the default) or EnvPool's pools
(``evaluator_kwargs={"simulator": "envpool"}`` of the ``"processes"`` and ``"ray"`` backends)."""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

from sb3_gradfree.engine.base import DEFAULT_MAX_WORKER_RESTARTS, EngineSetup
from sb3_gradfree.engine.envpool_batch import check_pool_options, pool_runner_factory
from sb3_gradfree.engine.jobs import GymRunner, JobRunner

SIMULATORS = ("gymnasium", "envpool")


def check_simulator(options: dict[str, Any], env_id: str | None) -> None:
    """Raise a ``ValueError`` naming the option if the simulator settings are invalid."""
    simulator = options.get("simulator", "gymnasium")
    if simulator not in SIMULATORS:
        raise ValueError(f"evaluator_kwargs['simulator'] must be one of {SIMULATORS}, got {simulator!r}")
    if simulator == "envpool":
        if options.get("env_factory") is not None:
            raise ValueError(
                "evaluator_kwargs['env_factory'] builds gymnasium envs; the \"envpool\" simulator makes its envs from "
                "the env id (EnvPool settings go in evaluator_kwargs['env_kwargs'])"
            )
        check_pool_options(options, env_id)
    elif "env_kwargs" in options:
        raise ValueError(
            "evaluator_kwargs['env_kwargs'] are EnvPool settings (with simulator=\"envpool\"); for gymnasium envs pass "
            "evaluator_kwargs['env_factory'], e.g. functools.partial(gym.make, env_id, **kwargs)"
        )
    elif "pool_threads" in options:
        raise ValueError("evaluator_kwargs['pool_threads'] are EnvPool's threads (with simulator=\"envpool\")")


def check_worker_backend(options: dict[str, Any], env_id: str | None) -> None:
    """The checks that the worker backends (``"processes"``, ``"ray"``) share."""
    restarts = options.get("max_worker_restarts", DEFAULT_MAX_WORKER_RESTARTS)
    if isinstance(restarts, bool) or not isinstance(restarts, int) or restarts < 0:
        raise ValueError(f"evaluator_kwargs['max_worker_restarts'] must be an integer >= 0, got {restarts!r}")
    check_simulator(options, env_id)


def uses_envpool(options: dict[str, Any]) -> bool:
    return options.get("simulator", "gymnasium") == "envpool"


def runner_factory(setup: EngineSetup, n_envs: int) -> Callable[[], JobRunner]:
    """A picklable callable that builds a worker's job runner: ``n_envs`` gymnasium envs, or an EnvPool runner."""
    if uses_envpool(setup.options):
        return pool_runner_factory(setup)
    assert setup.env_factory is not None  # the registry made sure
    return functools.partial(GymRunner.build, setup.env_factory, setup.forward, n_envs)


def chunking(options: dict[str, Any], n_jobs: int, n_workers: int, envs_per_worker: int) -> tuple[int, int]:
    """Chunk size and chunks queued per worker. Gymnasium envs: small chunks, many queued, so that an env takes the
    next job as soon as its episode ends. EnvPool: a worker's share in one chunk, run as one pool (a pool cannot take
    new jobs, and every pool pays for its longest episode)."""
    if uses_envpool(options):
        return max(1, -(-n_jobs // n_workers)), 1
    size = max(1, envs_per_worker // 4)
    return size, -(-envs_per_worker // size) + 1
