"""The ``"batched"`` backend: the engine loop in this process, on K env copies stepped in lockstep."""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from sb3_gradfree.engine.base import DEFAULT_BATCHED_ENVS, Backend, EngineSetup, EnvFactory, Evaluator, VecEnv
from sb3_gradfree.engine.forward import BatchedMlp
from sb3_gradfree.engine.jobs import IterationTask, JobResults, run_jobs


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
    assert setup.raw_envs is not None  # fits() made sure
    return BatchedEvaluator(setup.raw_envs, setup.forward)


def fits(env_factory: EnvFactory | None, env: VecEnv, env_id: str | None, raw_envs: list[gym.Env] | None) -> None:
    if env_factory is None and raw_envs is None:
        raise ValueError(
            'evaluator="batched" steps the envs of a DummyVecEnv (optionally wrapped in VecNormalize), '
            f"got {type(env).__name__}: pass evaluator_kwargs={{'env_factory': ...}}, or use evaluator=\"vecenv\" "
            '(or "auto") for this VecEnv'
        )


BACKEND = Backend("batched", ("envs_per_worker", "env_factory"), build, fits=fits)
