"""The ``"envpool"`` simulator and backend: the engine steps EnvPool's C++ batched envs (https://github.com/sail-sg/envpool)
instead of gymnasium's Python ones, for the env ids EnvPool provides (e.g. ``LunarLanderContinuous-v3``,
``BipedalWalker-v3``, the MuJoCo tasks).

EnvPool fixes each env's seed when the pool is made (``reset(seed=...)`` is ignored), so a pool is made for each batch
of jobs, with one env per job seeded by that job's episode seed (reduced to EnvPool's int32 range). The package's
episode-seed semantics therefore hold as on every backend: a job's episode depends only on
``(noise_seed, iteration, candidate, episode)``, and with common random numbers every candidate plays the same starts.
Making a pool costs about 0.06 ms per env here, against several ms for an episode.

EnvPool's dynamics are the same task as gymnasium's but not the same floating-point trajectory, so theta differs from
the gymnasium backends' (it is the same on every EnvPool backend and worker count). ``predict``, ``evaluate_policy`` and
``EvalCallback`` use the model's own gymnasium env. Install with ``pip install "sb3_gradfree[envpool]"``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

from sb3_gradfree.engine.base import Backend, EngineSetup, Evaluator, VecEnv
from sb3_gradfree.engine.forward import BatchedMlp
from sb3_gradfree.engine.jobs import (
    NON_FINITE_MESSAGE,
    IterationTask,
    JobResults,
    JobSource,
    ListSource,
    NonFiniteError,
    collected_obs_dim,
)

#: the pool's own settings, which the engine sets: not env kwargs
POOL_SETTINGS = (
    "num_envs",
    "batch_size",
    "num_threads",
    "seed",
    "env_seed",
    "base_path",
    "gym_reset_return_info",
    "max_num_players",
    "thread_affinity_offset",
)
INT32_SEEDS = 2**31 - 1


def import_envpool() -> Any:
    try:
        import envpool
    except ImportError as error:
        raise ImportError('the "envpool" simulator needs EnvPool: pip install "sb3_gradfree[envpool]"') from error
    return envpool


def check_pool_options(options: dict[str, Any], env_id: str | None) -> None:
    """Raise a ``ValueError`` naming the option if EnvPool cannot make this env with these settings."""
    check_envpool_env(env_id, options.get("env_kwargs", {}))
    threads = options.get("pool_threads", 1)
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"evaluator_kwargs['pool_threads'] must be an integer >= 1, got {threads!r}")


def check_envpool_env(env_id: str | None, env_kwargs: Any) -> None:
    """Raise a ``ValueError`` naming the setting if EnvPool cannot make this env (an ``ImportError`` if EnvPool is
    missing)."""
    envpool = import_envpool()
    if env_id is None:
        raise ValueError('the "envpool" simulator makes its envs from an env id: pass env as an env id (str)')
    ids = envpool.list_all_envs()
    if env_id not in ids:
        shown = sorted(i for i in ids if "/" not in i)
        raise ValueError(f"EnvPool has no env {env_id!r}; its env ids: {', '.join(shown)}")
    if not isinstance(env_kwargs, dict):
        raise ValueError(f"evaluator_kwargs['env_kwargs'] must be a dict of EnvPool env settings, got {env_kwargs!r}")
    accepted = [key for key in envpool.make_spec(env_id).config._fields if key not in POOL_SETTINGS]
    unknown = sorted(set(env_kwargs) - set(accepted))
    if unknown:
        raise ValueError(
            f"evaluator_kwargs['env_kwargs'] {unknown} cannot be honoured by EnvPool's {env_id} "
            f"(its settings: {', '.join(accepted)}); render_mode and other gym.make kwargs outside them are not supported"
        )


def pool_kwargs(env_id: str, env_kwargs: dict[str, Any]) -> dict[str, Any]:
    """EnvPool settings for ``env_id``: gymnasium's time limit (the same task as ``gym.make(env_id)``), then the
    user's ``env_kwargs``."""
    limit = gym.spec(env_id).max_episode_steps if env_id in gym.registry else None
    return {**({"max_episode_steps": limit} if limit is not None else {}), **env_kwargs}


class PoolStep:
    """One step of some envs of a pool: ``(actions, env_ids) -> (obs, rewards, ended)``.

    EnvPool's public ``step`` converts its arguments and builds gymnasium's tuple and info dict on every call, about
    55 us here, more than a LunarLander step costs in C++; the raw ``_send`` / ``_recv`` underneath take flat arrays
    (about 30 us for one env). The raw path is used where the pool has the layout it expects (EnvPool 1.2: actions
    ``env_id, players.env_id, action``; state with ``obs``, ``reward``, ``done``), the public one otherwise."""

    RAW_ACTIONS = ["env_id", "players.env_id", "action"]

    def __init__(self, pool: Any) -> None:
        self.pool = pool
        spec, keys = getattr(pool, "_spec", None), list(getattr(pool, "_state_keys", []))
        self.raw = (
            getattr(spec, "_action_keys", None) == self.RAW_ACTIONS
            and {"obs", "reward", "done"} <= set(keys)
            and hasattr(pool, "_send")
            and hasattr(pool, "_recv")
        )
        if self.raw:
            assert spec is not None
            self.action_dtype = spec._action_spec[-1][0]
            self.obs_at, self.reward_at, self.done_at = keys.index("obs"), keys.index("reward"), keys.index("done")

    def __call__(self, actions: np.ndarray, env_ids: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if not self.raw:
            obs, rewards, terminated, truncated, _ = self.pool.step(actions, env_id=env_ids)
            return obs, rewards, terminated | truncated
        self.pool._send([env_ids, env_ids, actions.astype(self.action_dtype, order="C", copy=False)])
        state = self.pool._recv()
        return state[self.obs_at], state[self.reward_at], state[self.done_at]


class PoolRunner:
    """Runs jobs on EnvPool pools, one per batch of jobs, one env per job, stepped together (see the module).

    :param env_id: an env id EnvPool provides
    :param env_kwargs: EnvPool env settings (its spec's, e.g. ``max_episode_steps``)
    :param forward: the batched forward pass of the policy
    :param threads: EnvPool's C++ threads per pool, which step its envs in parallel (results do not depend on it)
    """

    def __init__(self, env_id: str, env_kwargs: dict[str, Any], forward: BatchedMlp, threads: int = 1) -> None:
        check_envpool_env(env_id, env_kwargs)
        self.envpool = import_envpool()
        self.env_id, self.kwargs, self.forward, self.threads = env_id, pool_kwargs(env_id, env_kwargs), forward, threads

    def run(self, task: IterationTask, source: JobSource) -> None:
        """Run every job ``source`` has now, in one pool; again while more arrive."""
        while True:
            jobs = []
            while (job := source.next_job()) is not None:
                jobs.append(job)
            if not jobs:
                return
            self.run_batch(task, np.array(jobs), source)

    def run_batch(self, task: IterationTask, jobs: np.ndarray, source: JobSource) -> None:
        """Run ``jobs`` in one pool, one env each, stepped together until every episode has ended."""
        seeds = (task.seeds_of(jobs).astype(np.int64) % INT32_SEEDS).tolist()
        n_jobs = len(jobs)
        pool = self.envpool.make(
            self.env_id, env_type="gymnasium", num_envs=n_jobs, batch_size=n_jobs, num_threads=min(self.threads, n_jobs),
            env_seed=seeds,
            **self.kwargs,
        )  # fmt: skip
        try:
            self.step_pool(pool, task, jobs, source)
        finally:
            pool.close()

    def step_pool(self, pool: Any, task: IterationTask, jobs: np.ndarray, source: JobSource) -> None:
        """Step every env of ``pool`` (env i plays job ``jobs[i]``) until its episode ends. The arrays hold the running
        envs only, compacted when episodes end, so that each step is a few whole-array operations; every episode
        starts at step 0, so its length is the step at which it ends."""
        normalization, collect = task.obs_normalization, collected_obs_dim(task) is not None
        running = np.arange(len(jobs), dtype=np.int32)
        params = task.candidates.params(task.job_candidates[jobs])
        layers = self.forward.bind(params)
        obs = pool.reset()[0].reshape(len(jobs), -1).astype(np.float32)
        step = PoolStep(pool)
        returns = np.zeros(len(jobs))
        obs_sum, obs_sq_sum = np.zeros(obs.shape), np.zeros(obs.shape)
        scratch, normalized = np.zeros(obs.shape), np.zeros_like(obs)
        length = 0
        while len(running):
            if not np.isfinite(obs).all():
                raise NonFiniteError(NON_FINITE_MESSAGE)
            if collect:
                obs_sum += obs
                obs_sq_sum += np.square(obs, dtype=np.float64)
            actions = self.forward(obs if normalization is None else normalization.into(obs, scratch, normalized), layers)
            new_obs, rewards, ended = step(actions, running)
            returns += rewards
            length += 1
            obs = new_obs.reshape(len(running), -1).astype(np.float32, copy=False)
            if ended.any():
                for index in np.flatnonzero(ended).tolist():
                    if not math.isfinite(returns[index]):
                        raise NonFiniteError(NON_FINITE_MESSAGE)
                    moments = (obs_sum[index].copy(), obs_sq_sum[index].copy()) if collect else (None, None)
                    source.finish(int(jobs[running[index]]), float(returns[index]), length, *moments)
                keep = ~ended
                running, obs, params, returns = running[keep], obs[keep], params[keep], returns[keep]
                obs_sum, obs_sq_sum, scratch, normalized = obs_sum[keep], obs_sq_sum[keep], scratch[keep], normalized[keep]
                layers = self.forward.bind(params)

    def close(self) -> None:
        """Nothing to release: pools live for one batch."""


class EnvPoolEvaluator(Evaluator):
    """The engine on EnvPool in this process: each iteration's jobs in one pool."""

    def __init__(self, runner: PoolRunner) -> None:
        self.runner = runner

    def evaluate(self, task: IterationTask) -> JobResults:
        source = ListSource(np.arange(task.n_jobs), collected_obs_dim(task))
        self.runner.run(task, source)
        return source.results


def build(setup: EngineSetup) -> EnvPoolEvaluator:
    return EnvPoolEvaluator(pool_runner_factory(setup)())


def pool_runner_factory(setup: EngineSetup) -> Callable[[], PoolRunner]:
    """A picklable callable that builds the setup's ``PoolRunner`` (in this process or in a worker)."""
    assert setup.env_id is not None  # the checks made sure
    options = setup.options
    return functools.partial(
        PoolRunner, setup.env_id, options.get("env_kwargs", {}), setup.forward, options.get("pool_threads", 1)
    )


def same_actions(pool_space: gym.Space, space: gym.Space) -> bool:
    """Whether EnvPool's action space is the model's, up to its dtype (EnvPool's MuJoCo actions are float64,
    gymnasium's float32; the pool's steps cast the actions)."""
    if isinstance(pool_space, gym.spaces.Box) and isinstance(space, gym.spaces.Box):
        return (
            pool_space.shape == space.shape
            and np.array_equal(pool_space.low, space.low)
            and np.array_equal(pool_space.high, space.high)
        )
    return pool_space == space


def fits(env_id: str | None, env: VecEnv) -> None:
    """Raise a ``ValueError`` if EnvPool's env has other spaces than the model's env."""
    check_envpool_env(env_id, {})
    spec = import_envpool().make_spec(env_id)
    if spec.observation_space.shape != env.observation_space.shape or not same_actions(spec.action_space, env.action_space):
        raise ValueError(
            f"EnvPool's {env_id} has observation space {spec.observation_space} and action space {spec.action_space}; "
            f"the model's env has {env.observation_space} and {env.action_space}"
        )


BACKEND = Backend(
    "envpool",
    ("env_kwargs", "pool_threads"),
    build,
    check=check_pool_options,
    fits=lambda factory, env, env_id, raw_envs: fits(env_id, env),
)
