"""The backends by name: what ``evaluator=`` selects. Adding a backend is one module with a ``Backend`` record
and one line here."""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from sb3_gradfree.checks import check_positive_int
from sb3_gradfree.engine import batched, envpool_batch, processes, ray_actors, vecenv
from sb3_gradfree.engine.base import Backend, EngineSetup, EnvFactory, Evaluator, VecEnv

BACKENDS: dict[str, Backend] = {
    backend.name: backend
    for backend in (batched.BACKEND, vecenv.BACKEND, processes.BACKEND, ray_actors.BACKEND, envpool_batch.BACKEND)
}
#: the default: ``"batched"`` when the engine can reach raw envs (an env id, ``env_factory``, a DummyVecEnv), else
#: ``"vecenv"``
AUTO = "auto"
EVALUATORS = (AUTO, *BACKENDS)


def accepted_options(evaluator: str) -> tuple[str, ...]:
    return BACKENDS["batched" if evaluator == AUTO else evaluator].options


def check_evaluator(evaluator: str, options: dict[str, Any], env_id: str | None) -> None:
    """Raise a ``ValueError`` naming the setting if the evaluator settings are invalid (``env_id``: the env was given as
    an id, so workers can build it)."""
    if evaluator not in EVALUATORS:
        raise ValueError(f"evaluator must be one of {', '.join(map(repr, EVALUATORS))}, got {evaluator!r}")
    accepted = accepted_options(evaluator)
    unknown = sorted(set(options) - set(accepted))
    if unknown:
        raise ValueError(
            f"evaluator_kwargs {unknown} are not accepted by evaluator={evaluator!r} (accepted: {list(accepted) or 'none'})"
        )
    if "n_workers" in options and not (evaluator == "ray" and options["n_workers"] is None):
        check_positive_int("evaluator_kwargs['n_workers']", options["n_workers"])
    if "envs_per_worker" in options:
        check_positive_int("evaluator_kwargs['envs_per_worker']", options["envs_per_worker"])
    factory = options.get("env_factory")
    if factory is not None and not callable(factory):
        raise ValueError(f"evaluator_kwargs['env_factory'] must be a callable returning an env, got {factory!r}")
    backend = BACKENDS.get(evaluator)
    if backend is not None and backend.workers_build_envs and factory is None and env_id is None:
        raise ValueError(
            f"evaluator={evaluator!r} builds the envs in its workers: pass env as an env id (str) or "
            "evaluator_kwargs={'env_factory': <picklable callable returning a gymnasium env>}"
        )
    if evaluator in (AUTO, "batched") and "envs_per_worker" in options and factory is None and env_id is None:
        raise ValueError(
            "evaluator_kwargs['envs_per_worker'] needs env_factory (or env as an env id): "
            "without it the engine steps the envs of the given VecEnv"
        )
    if backend is not None:
        backend.check(options, env_id)


def resolve(evaluator: str, env_factory: EnvFactory | None, raw_envs: list[gym.Env] | None) -> Backend:
    """The backend that ``evaluator`` selects for these envs (``raw_envs``: those the engine may step in place of
    the model's VecEnv, None when there are none)."""
    if evaluator != AUTO:
        return BACKENDS[evaluator]
    reachable = env_factory is not None or raw_envs is not None
    return BACKENDS["batched" if reachable else "vecenv"]


def check_fits(
    evaluator: str, env_factory: EnvFactory | None, env: VecEnv, env_id: str | None, raw_envs: list[gym.Env] | None
) -> None:
    """Raise a ``ValueError`` if the selected backend cannot serve this env."""
    resolve(evaluator, env_factory, raw_envs).fits(env_factory, env, env_id, raw_envs)


def make_evaluator(evaluator: str, setup: EngineSetup) -> Evaluator:
    return resolve(evaluator, setup.env_factory, setup.raw_envs).build(setup)
