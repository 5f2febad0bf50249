"""The job protocol and the engine loop: the one place where candidate policies are run in an environment.

An iteration is described by an ``IterationTask``: its candidates (``sb3_gradfree.engine.candidates``, which
any worker turns into parameter vectors), how many episodes each candidate gets, and the noise seed and iteration
index. Its *jobs* are the (candidate, episode) pairs in a fixed order; each job's env seed comes from
``episode_seeds``, so the return of a job does not depend on who runs it.

``run_job_stream`` is the engine loop every backend but ``"vecenv"`` runs (in the main process, in worker
processes, in Ray actors): K raw gymnasium envs stepped in lockstep, their actions computed by one batched numpy
forward pass with one parameter vector per env; an env whose episode ends takes the next pending job; no SB3 VecEnv
or ``predict`` per step (and no Monitor, unless the envs of a given DummyVecEnv carry one).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from sb3_gradfree.engine.candidates import Candidates
from sb3_gradfree.engine.forward import BatchedMlp, ObsNormalization
from sb3_gradfree.engine.noise import episode_seeds


class NonFiniteError(FloatingPointError):
    """An observation or reward from the environment was NaN or infinite."""


NON_FINITE_MESSAGE = (
    "the environment returned a NaN or infinite reward or observation; "
    "the iteration was abandoned and the parameters were left unchanged"
)


@dataclass(frozen=True)
class IterationTask:
    """Everything needed to evaluate one iteration's candidates; sent once per iteration to each worker.

    ``candidates`` forms the parameter vectors; candidate c plays ``n_episodes[c]`` episodes. The env seed of each
    episode comes from ``(noise_seed, iteration, candidate, episode)``; with ``common_random_numbers`` every candidate
    plays the same episode seeds.
    """

    candidates: Candidates
    n_episodes: np.ndarray
    noise_seed: int
    iteration: int
    obs_normalization: ObsNormalization | None = None
    common_random_numbers: bool = False

    @property
    def n_candidates(self) -> int:
        return len(self.n_episodes)

    @property
    def n_params(self) -> int:
        return self.candidates.n_params

    @functools.cached_property
    def job_candidates(self) -> np.ndarray:
        return np.repeat(np.arange(self.n_candidates), self.n_episodes)

    @functools.cached_property
    def job_episodes(self) -> np.ndarray:
        return np.concatenate([np.arange(count) for count in self.n_episodes])

    @functools.cached_property
    def candidate_params(self) -> np.ndarray:
        """Every candidate's parameter vector, (n_candidates, n_params) float32: formed once per iteration (a worker
        keeps its copy of the task for all its chunks)."""
        return self.candidates.params(np.arange(self.n_candidates))

    @property
    def n_jobs(self) -> int:
        return int(self.n_episodes.sum())

    def seeds_of(self, jobs: np.ndarray) -> np.ndarray:
        """The env seed (``env.reset(seed=...)``) of each of the given jobs, as uint32."""
        return np.array([self.seed_of(int(job)) for job in jobs], dtype=np.uint32)

    def seed_of(self, job: int) -> int:
        """The env seed of one job, from ``(noise_seed, iteration, candidate, episode)`` (with common random numbers
        every candidate plays candidate 0's); each distinct one is computed once per iteration."""
        key = (0 if self.common_random_numbers else int(self.job_candidates[job]), int(self.job_episodes[job]))
        if key not in self._seed_cache:
            candidates, episodes = np.array([key[0]]), np.array([key[1]])
            self._seed_cache[key] = int(episode_seeds(self.noise_seed, self.iteration, candidates, episodes)[0])
        return self._seed_cache[key]

    @functools.cached_property
    def _seed_cache(self) -> dict[tuple[int, int], int]:
        return {}


@dataclass
class JobResults:
    """Return and length of each job; with observation statistics, count / sum / sum of squares of its observations."""

    returns: np.ndarray
    lengths: np.ndarray
    obs_sum: np.ndarray | None = None
    obs_sq_sum: np.ndarray | None = None

    @classmethod
    def empty(cls, n_jobs: int, obs_dim: int | None) -> JobResults:
        if obs_dim is None:
            return cls(np.zeros(n_jobs), np.zeros(n_jobs, dtype=np.int64))
        moments = (np.zeros((n_jobs, obs_dim)), np.zeros((n_jobs, obs_dim)))
        return cls(np.zeros(n_jobs), np.zeros(n_jobs, dtype=np.int64), *moments)

    def put(self, jobs: np.ndarray | int, part: JobResults) -> None:
        """Store the results of a subset of the jobs (``jobs`` are their indices)."""
        self.put_one(jobs, part.returns, part.lengths, part.obs_sum, part.obs_sq_sum)

    def put_one(self, jobs: np.ndarray | int, returns: Any, lengths: Any, obs_sum: Any, obs_sq_sum: Any) -> None:
        """Store results at index (or indices) ``jobs``."""
        self.returns[jobs], self.lengths[jobs] = returns, lengths
        if self.obs_sum is not None and self.obs_sq_sum is not None:
            assert obs_sum is not None and obs_sq_sum is not None
            self.obs_sum[jobs], self.obs_sq_sum[jobs] = obs_sum, obs_sq_sum

    def per_candidate(self, task: IterationTask, reward_offset: float = 0.0) -> np.ndarray:
        """Returns as (n_candidates, max(n_episodes)), NaN where a candidate has fewer episodes; ``reward_offset`` is
        added to each step's reward (to each return, ``reward_offset`` times its length)."""
        table = np.full((task.n_candidates, int(task.n_episodes.max())), np.nan)
        table[task.job_candidates, task.job_episodes] = self.returns + reward_offset * self.lengths
        return table


class JobSource(Protocol):
    """Where the engine takes its next job and puts finished ones (lets a worker refill its envs across chunks)."""

    def next_job(self) -> int | None:
        """The index of the next job to start, or None if none is pending now."""

    def finish(
        self, job: int, episode_return: float, length: int, obs_sum: np.ndarray | None, obs_sq_sum: np.ndarray | None
    ) -> None:
        """Record a finished job."""


class ListSource:
    """A fixed list of jobs; their results in a ``JobResults`` (in the list's order)."""

    def __init__(self, jobs: np.ndarray, obs_dim: int | None) -> None:
        self.jobs = jobs.tolist()
        self.position = {job: index for index, job in enumerate(self.jobs)}
        self.results = JobResults.empty(len(self.jobs), obs_dim)
        self.next_index = 0

    def next_job(self) -> int | None:
        if self.next_index == len(self.jobs):
            return None
        self.next_index += 1
        return self.jobs[self.next_index - 1]

    def finish(
        self, job: int, episode_return: float, length: int, obs_sum: np.ndarray | None, obs_sq_sum: np.ndarray | None
    ) -> None:
        self.results.put_one(self.position[job], episode_return, length, obs_sum, obs_sq_sum)


class JobRunner(Protocol):
    """What a worker runs its jobs on: ``GymRunner``, or EnvPool's
    ``PoolRunner``."""

    def run(self, task: IterationTask, source: JobSource) -> None:
        """Run jobs of ``task`` from ``source`` until it has none pending."""

    def close(self) -> None:
        """Release the envs."""


class GymRunner:
    """K raw gymnasium envs and the engine loop (``run_job_stream``)."""

    def __init__(self, envs: list[gym.Env], forward: BatchedMlp) -> None:
        self.envs, self.forward = envs, forward

    @classmethod
    def build(cls, env_factory: Callable[[], gym.Env], forward: BatchedMlp, n_envs: int) -> GymRunner:
        return cls([env_factory() for _ in range(n_envs)], forward)

    def run(self, task: IterationTask, source: JobSource) -> None:
        run_job_stream(self.envs, self.forward, task, source)

    def close(self) -> None:
        for env in self.envs:
            env.close()


def run_jobs(envs: list[gym.Env], forward: BatchedMlp, task: IterationTask, jobs: np.ndarray) -> JobResults:
    """Run the given jobs of ``task`` on the raw envs ``envs`` (see ``run_job_stream``); results in ``jobs`` order."""
    source = ListSource(jobs, collected_obs_dim(task))
    run_job_stream(envs, forward, task, source)
    return source.results


def collected_obs_dim(task: IterationTask) -> int | None:
    """Size of the observation moments the engine returns (None when observations are not normalised/updated)."""
    normalization = task.obs_normalization
    return int(normalization.mean.size) if normalization is not None and normalization.update else None


@dataclass(frozen=True)
class _Rows:
    """The engine's per-step arrays, or views of their first rows (those that run an episode)."""

    obs: np.ndarray
    flat_obs: np.ndarray
    scratch: np.ndarray
    squares: np.ndarray
    normalized: np.ndarray
    obs_sum: np.ndarray
    obs_sq_sum: np.ndarray

    def observe(self, normalization: ObsNormalization | None, collect: bool) -> np.ndarray:
        """Check this step's observations (in ``obs``), add them to the moments, and return the policy's input."""
        if not np.isfinite(self.obs).all():
            raise NonFiniteError(NON_FINITE_MESSAGE)
        if collect:
            np.add(self.obs_sum, self.obs, out=self.obs_sum)
            np.square(self.obs, out=self.squares, dtype=np.float64)
            np.add(self.obs_sq_sum, self.squares, out=self.obs_sq_sum)
        return self.obs if normalization is None else normalization.into(self.obs, self.scratch, self.normalized)


def run_job_stream(envs: list[gym.Env], forward: BatchedMlp, task: IterationTask, source: JobSource) -> None:
    """The engine loop: run jobs of ``task`` from ``source`` on the raw envs ``envs``, stepped in lockstep, until no
    env has an episode left; an env whose episode ends takes the source's next job.

    Each job's env is reset with its own seed; the return is the sum of the env's rewards (what SB3's Monitor reports,
    unrounded). Raises ``NonFiniteError`` on a NaN or infinite observation or reward.
    """
    normalization = task.obs_normalization
    collect = collected_obs_dim(task) is not None
    obs_dim = gym.spaces.flatdim(envs[0].observation_space)
    flat_space = len(envs[0].observation_space.shape or ()) == 1
    n_slots = len(envs)
    # Rows [0, n_active) run an episode: a row whose env has no next job swaps places with the last running row, so
    # that the per-step array work (finiteness check, moments, normalisation, forward pass) runs on that prefix only.
    # Any env can run any job (each reset takes the job's seed), so the rows' order does not change any result.
    envs = list(envs)
    row_params = np.zeros((n_slots, task.n_params), dtype=np.float32)
    obs = np.zeros((n_slots, obs_dim), dtype=np.float32)
    scratch, squares, normalized = np.zeros(obs.shape), np.zeros(obs.shape), np.zeros_like(obs)
    obs_sum, obs_sq_sum = np.zeros((n_slots, obs_dim)), np.zeros((n_slots, obs_dim))
    # the views of each prefix length, made once (slicing on every step would cost more than some of the steps)
    prefixes = [
        _Rows(obs[:n], obs[:n].reshape(-1), scratch[:n], squares[:n], normalized[:n], obs_sum[:n], obs_sq_sum[:n])
        for n in range(n_slots + 1)
    ]
    prefix_layers = [forward.bind(row_params[:n]) for n in range(n_slots + 1)]
    # plain Python per-row state: numpy scalar indexing would cost more than the bookkeeping itself
    row_obs: list[Any] = [None] * n_slots
    row_job, row_return, row_length = [-1] * n_slots, [0.0] * n_slots, [0] * n_slots

    def start_next(row: int) -> bool:
        job = source.next_job()
        if job is None:
            return False
        row_job[row], row_return[row], row_length[row] = job, 0.0, 0
        row_params[row] = task.candidate_params[task.job_candidates[job]]
        row_obs[row] = np.reshape(envs[row].reset(seed=task.seed_of(job))[0], -1)
        obs_sum[row], obs_sq_sum[row] = 0.0, 0.0
        return True

    def finish(row: int) -> None:
        if not math.isfinite(row_return[row]):
            raise NonFiniteError(NON_FINITE_MESSAGE)
        moments = (obs_sum[row].copy(), obs_sq_sum[row].copy()) if collect else (None, None)
        source.finish(row_job[row], row_return[row], row_length[row], *moments)

    def move(source_row: int, row: int) -> None:
        """Row ``source_row``'s running episode continues in row ``row`` (whose env takes the other's place)."""
        envs[row], envs[source_row] = envs[source_row], envs[row]
        row_params[row], obs_sum[row], obs_sq_sum[row] = row_params[source_row], obs_sum[source_row], obs_sq_sum[source_row]
        row_obs[row], row_job[row] = row_obs[source_row], row_job[source_row]
        row_return[row], row_length[row] = row_return[source_row], row_length[source_row]

    n_active = 0
    while n_active < n_slots and start_next(n_active):
        n_active += 1
    while n_active:
        batch = prefixes[n_active]
        np.concatenate(row_obs[:n_active], out=batch.flat_obs, casting="unsafe")
        actions = forward(batch.observe(normalization, collect), prefix_layers[n_active])
        ended: list[int] = []
        for row in range(n_active):
            new_obs, reward, terminated, truncated, _ = envs[row].step(actions[row])
            row_return[row] += float(reward)
            row_length[row] += 1
            if not (terminated or truncated):
                row_obs[row] = new_obs if flat_space else np.reshape(new_obs, -1)
                continue
            finish(row)
            if not start_next(row):
                ended.append(row)
        for row in reversed(ended):  # descending: the last running row is never one that ended
            n_active -= 1
            if row != n_active:
                move(n_active, row)
        while n_active < n_slots and start_next(n_active):  # jobs may have arrived since (a worker's pipe)
            n_active += 1
