"""The ``"batched"`` backend: the engine loop in this process, on K env copies stepped in lockstep."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecEnvWrapper, VecNormalize

from sb3_gradfree.engine.base import DEFAULT_BATCHED_ENVS, Backend, EngineSetup, EnvFactory, Evaluator
from sb3_gradfree.engine.forward import BatchedMlp
from sb3_gradfree.engine.jobs import IterationTask, JobResults, run_jobs


def raw_envs(env: VecEnv | None) -> list[gym.Env] | None:
    """The raw envs the engine can step in place of ``env``: those of a DummyVecEnv, optionally under VecNormalize
    (whose observation normalisation the engine reproduces); None for any other VecEnv."""
    while isinstance(env, VecEnvWrapper):
        if not isinstance(env, VecNormalize):
            return None
        env = env.venv
    return list(env.envs) if isinstance(env, DummyVecEnv) else None


class BatchedEvaluator(Evaluator):
    """The engine loop in the main process, on the given raw envs (e.g. the envs of a DummyVecEnv)."""

    def __init__(self, envs: list[gym.Env], forward: BatchedMlp) -> None:
        self.envs, self.forward = envs, forward

    def evaluate(self, task: IterationTask) -> JobResults:
        return run_jobs(self.envs, self.forward, task, np.arange(task.n_jobs))


def build(setup: EngineSetup) -> BatchedEvaluator:
    if setup.env_factory is not None:
        count = setup.options.get("envs_per_worker", DEFAULT_BATCHED_ENVS)
        return BatchedEvaluator([setup.env_factory() for _ in range(count)], setup.forward)
    envs = raw_envs(setup.vec_env)
    assert envs is not None  # fits() made sure
    return BatchedEvaluator(envs, setup.forward)


def fits(env_factory: EnvFactory | None, env: VecEnv, env_id: str | None) -> None:
    if env_factory is None and raw_envs(env) is None:
        raise ValueError(
            'evaluator="batched" steps the envs of a DummyVecEnv (optionally wrapped in VecNormalize), '
            f"got {type(env).__name__}: pass evaluator_kwargs={{'env_factory': ...}}, or use evaluator=\"vecenv\" "
            '(or "auto") for this VecEnv'
        )


BACKEND = Backend("batched", ("envs_per_worker", "env_factory"), build, fits=fits)
