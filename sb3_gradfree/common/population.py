"""The learn loop of every algorithm here: ask for candidates, evaluate them on the engine, tell the returns.

Each iteration the algorithm *asks* for candidates (``sb3_gradfree.engine.candidates``), the engine evaluates them
(``sb3_gradfree.engine``), and the algorithm is *told* their returns and answers with an ``Update``. This class
owns the rest: timestep accounting, callbacks, observation statistics, the episode seeds and logging.
"""

from __future__ import annotations

import math
import time
from abc import abstractmethod
from dataclasses import dataclass, field
from typing import Any, ClassVar, TypeVar

import numpy as np
import torch as th
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.type_aliases import GymEnv, MaybeCallback, Schedule

from sb3_gradfree.checks import check_bool, check_finite_float, check_positive_int
from sb3_gradfree.common.base_class import GradientFreeAlgorithm
from sb3_gradfree.common.iteration_logs import dump_logs, record_iteration
from sb3_gradfree.common.obs_statistics import obs_normalization, update_obs_statistics, vec_normalize_restored_on
from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.common.timeline import build_callback, is_noop_callback, lockstep_timeline
from sb3_gradfree.engine.candidates import Candidates
from sb3_gradfree.engine.jobs import IterationTask, JobResults, NonFiniteError
from sb3_gradfree.engine.noise import draw_noise_seed

SelfPopulationBasedAlgorithm = TypeVar("SelfPopulationBasedAlgorithm", bound="PopulationBasedAlgorithm")


@dataclass
class Update:
    """What an algorithm makes of an iteration's returns.

    :param theta: the new parameters (float32)
    :param reward: the iteration reward (``train/iteration_reward``; what SigmaAnnealingCallback anneals on)
    :param logs: more ``train/<key>`` values of the iteration
    """

    theta: np.ndarray
    reward: float
    logs: dict[str, float] = field(default_factory=dict)


class PopulationBasedAlgorithm(GradientFreeAlgorithm):
    """Each iteration asks for candidates around theta, evaluates them, and is told their returns.

    Every env step of every candidate episode counts in ``num_timesteps``; callbacks are called once per VecEnv step
    (so ``callback.n_calls == num_timesteps`` with one env), ``on_rollout_start``/``on_rollout_end`` once per iteration.
    The evaluation backend runs whole episodes; the per-step callbacks are then called along the iteration's lockstep
    timeline (``sb3_gradfree.common.timeline``), identical on every backend. A callback returning False abandons
    the current iteration: theta stays as it was before it.

    The other parameters are those of ``GradientFreeAlgorithm``.

    :param n_eval_episodes: episodes per candidate (m); a candidate's return is the mean over them
    :param n_center_episodes: episodes of the unperturbed policy theta per iteration, logged as ``train/center_return``
        (0: none). Their steps count in ``num_timesteps``.
    :param common_random_numbers: every candidate of an iteration plays the same env seeds (episode i of each candidate
        starts from the same initial state), so candidates differ by their parameters only: common random numbers, the
        classic variance reduction for comparing simulated systems (e.g. Kleinman et al., 1999,
        https://doi.org/10.1287/mnsc.45.4.563); False: each candidate episode has its own seed (as in the
        seminar report's algorithms)
    :param reward_offset: added to every env step's reward in the candidates' returns, the training objective only
        (ARS's survival-bonus offset, Mania et al., 2018, https://arxiv.org/abs/1803.07055: -1 removes Hopper's and
        Walker2d's alive bonus of 1 per step); ``predict``, evaluations, Monitor and the callbacks' episodes see the
        env's own rewards
    :param _init_setup_model: whether to build the policy at construction
    """

    #: whether SigmaAnnealingCallback may scale sigma (a Gaussian algorithm's that does not adapt it itself)
    supports_sigma_annealing: ClassVar[bool] = False

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str | None,
        learning_rate: float | Schedule | None = None,
        n_eval_episodes: int = 1,
        n_center_episodes: int = 0,
        common_random_numbers: bool = False,
        reward_offset: float = 0.0,
        evaluator: str = "auto",
        evaluator_kwargs: dict[str, Any] | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "cpu",
        _init_setup_model: bool = True,
    ) -> None:
        check_positive_int("n_eval_episodes", n_eval_episodes)
        check_positive_int("n_center_episodes", n_center_episodes, minimum=0)
        check_bool("common_random_numbers", common_random_numbers)
        check_finite_float("reward_offset", reward_offset)
        super().__init__(
            policy, env, learning_rate, evaluator, evaluator_kwargs, policy_kwargs, stats_window_size, tensorboard_log,
            verbose, seed, device,
        )  # fmt: skip
        self.n_eval_episodes = n_eval_episodes
        self.n_center_episodes = n_center_episodes
        self.common_random_numbers = bool(common_random_numbers)
        self.reward_offset = float(reward_offset)
        #: completed iterations (theta updates); also the index of the next iteration's noise and episode seeds
        self.iteration = 0
        #: the reward of the last iteration that feeds annealing and logs (see each algorithm's docstring)
        self.last_iteration_reward = math.nan
        #: the last iteration's mean return of the unperturbed theta (NaN if the iteration did not evaluate it)
        self.last_center_return = math.nan
        #: the last iteration's best candidate mean return
        self.last_best_return = math.nan
        #: the last iteration's update (not saved)
        self.last_update: Update | None = None
        self.noise_seed = seed if seed is not None else draw_noise_seed()
        if _init_setup_model:
            self._setup_model()

    def _setup_model(self) -> None:
        self._rename_saved_attributes()
        self._setup_lr_schedule()
        # not self.set_random_seed: on load, that would overwrite the saved noise_seed
        super().set_random_seed(self.seed)
        self._setup_policy()

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "last_update"]

    def set_random_seed(self, seed: int | None = None) -> None:
        """Seed python, numpy, torch, the action space, the envs, and the perturbation noise and episode seeds."""
        super().set_random_seed(seed)
        if seed is not None:
            self.noise_seed = seed

    @property
    def evaluates_center(self) -> bool:
        """Whether every iteration evaluates the unperturbed theta (``last_center_return`` is then a number)."""
        return bool(self.n_center_episodes)

    # ------------------------------------------------------------------------------------- what subclasses define
    @property
    @abstractmethod
    def n_candidates(self) -> int:
        """Candidates per iteration (without the unperturbed theta of ``n_center_episodes``)."""

    @abstractmethod
    def _ask(self, theta: np.ndarray) -> Candidates:
        """The candidates of this iteration around ``theta``."""

    @abstractmethod
    def _tell(self, candidates: Candidates, candidate_returns: np.ndarray) -> Update:
        """The update from the mean return of each candidate."""

    def _finish_update(self, new_theta: np.ndarray) -> np.ndarray:
        """The theta that the policy takes after ``_tell`` (a subclass may add e.g. weight decay); checked finite after."""
        return new_theta

    def _commit_iteration(self, candidates: Candidates) -> None:
        """Keep what the next iteration needs of this one's candidates (called once its update is accepted)."""

    # -------------------------------------------------------------------------------------------- learn loop
    def learn(
        self: SelfPopulationBasedAlgorithm,
        total_timesteps: int,
        callback: MaybeCallback = None,
        log_interval: int = 1,
        tb_log_name: str | None = None,
        reset_num_timesteps: bool = True,
        progress_bar: bool = False,
    ) -> SelfPopulationBasedAlgorithm:
        """Train for ``total_timesteps`` env steps, as SB3's ``learn`` (the last iteration is always completed, so it may
        overshoot; ``log_interval`` counts iterations, 0 or None: never log; ``tb_log_name`` defaults to the class name)."""
        if isinstance(total_timesteps, float) and float(total_timesteps).is_integer():
            total_timesteps = int(total_timesteps)  # SB3 accepts learn(1e5)
        check_positive_int("total_timesteps", total_timesteps)
        if self.env is None:
            raise ValueError(f"{type(self).__name__} has no env to learn on: pass env to load() or call set_env(env)")
        if self._evaluator is not None and not self._evaluator.healthy:
            self.close()  # a worker was lost: start afresh (within a learn call, Ray goes on with the other actors)
        if self._evaluator is not None:
            self._evaluator.start_learn()
        total_timesteps, callback = self._setup_learn(
            total_timesteps, callback, reset_num_timesteps, tb_log_name or type(self).__name__, progress_bar
        )
        callback.on_training_start(locals(), globals())
        while self.num_timesteps < total_timesteps:
            self._update_current_progress_remaining(self.num_timesteps, total_timesteps)
            if not self._train_iteration(callback):
                break
            if log_interval and self.iteration % log_interval == 0:
                self.dump_logs()
        callback.on_training_end()
        return self

    def _train_iteration(self, callback: BaseCallback) -> bool:
        """One iteration; False when a callback asked to stop (theta is then left unchanged)."""
        theta = self.policy.parameters_vector()
        candidates = self._ask(theta)
        task = self._iteration_task(candidates)
        callback.on_rollout_start()
        results = self._evaluate(task)
        if not self._replay_steps(results, callback):
            return False
        update_obs_statistics(self.policy, self.get_vec_normalize_env(), task, results)
        returns = results.per_candidate(task, self.reward_offset)
        candidate_returns = returns[: candidates.n_candidates, : self.n_eval_episodes].mean(axis=1)
        update = self._tell(candidates, candidate_returns)
        new_theta = self._finish_update(update.theta)
        if not np.isfinite(new_theta).all():
            raise FloatingPointError(f"iteration {self.iteration} produced non-finite parameters; theta was left unchanged")
        self.last_iteration_reward, self.last_update = update.reward, update
        self.last_best_return = float(candidate_returns.max())
        self.last_center_return = self._center_return(candidates, returns, candidate_returns)
        # count the iteration first: an interrupt between the two lines then only skips one noise index
        self.iteration += 1
        self._commit_iteration(candidates)
        self.policy.load_parameters_vector(new_theta)
        center = self.last_center_return if self.evaluates_center else None
        restarts = None if self._evaluator is None else self._evaluator.worker_restarts
        step = (theta, new_theta)
        record_iteration(self.logger, self.iteration, update.reward, update.logs, candidate_returns, step, center, restarts)
        callback.update_locals(locals())
        callback.on_rollout_end()
        return True

    def _center_return(self, candidates: Candidates, returns: np.ndarray, candidate_returns: np.ndarray) -> float:
        """The unperturbed theta's mean return this iteration: its ``n_center_episodes``, else a candidate that is theta."""
        if self.n_center_episodes:
            return float(returns[-1, : self.n_center_episodes].mean())
        center = candidates.center_candidates()
        return float(candidate_returns[center[0]]) if len(center) else math.nan

    def _iteration_task(self, candidates: Candidates) -> IterationTask:
        n_episodes = np.full(candidates.n_candidates, self.n_eval_episodes)
        if self.n_center_episodes:
            candidates = candidates.with_center()
            n_episodes = np.append(n_episodes, self.n_center_episodes)
        return IterationTask(
            candidates=candidates,
            n_episodes=n_episodes,
            noise_seed=self.noise_seed,
            iteration=self.iteration,
            obs_normalization=obs_normalization(self.policy, self.get_vec_normalize_env(), self.uses_vec_env_steps),
            common_random_numbers=self.common_random_numbers,
        )

    def _init_callback(self, callback: MaybeCallback, progress_bar: bool = False) -> BaseCallback:
        """As SB3's, but with a progress bar that follows ``num_timesteps`` (SB3's adds num_envs per VecEnv step)."""
        callback = build_callback(callback, progress_bar)
        callback.init_callback(self)
        return callback

    def _evaluate(self, task: IterationTask) -> JobResults:
        """Run all jobs of the iteration on the evaluator (a VecNormalize's statistics are restored on NaN)."""
        with vec_normalize_restored_on(NonFiniteError, self.get_vec_normalize_env()):
            return self._get_evaluator().evaluate(task)

    def _replay_steps(self, results: JobResults, callback: BaseCallback) -> bool:
        """Count an iteration's steps and episodes and call the callback at each step of the lockstep timeline
        (``sb3_gradfree.common.timeline``). Callbacks see ``dones`` and ``infos`` (``info["episode"]`` as from
        SB3's Monitor, at the step an episode ends); ``rewards`` are zeros: workers do not send per-step rewards back.
        False as soon as the callback returns False."""
        n_envs = self.n_envs
        n_active, ends, slots = lockstep_timeline(results.lengths, n_envs)
        elapsed = round(time.time() - self.start_time / 1e9, 6)
        episodes = [
            {"r": round(float(r), 6), "l": int(length), "t": elapsed} for r, length in zip(results.returns, results.lengths)
        ]
        order = np.lexsort((slots, ends)).tolist()
        if is_noop_callback(callback):  # nothing to call per step: count in one go
            self.num_timesteps += int(results.lengths.sum())
            self._update_info_buffer([{"episode": episodes[job]} for job in order], np.ones(len(order), dtype=bool))
            self._episode_num += len(order)
            return True
        no_dones, zero_rewards = np.zeros(n_envs, dtype=bool), np.zeros(n_envs)
        no_infos: list[dict[str, Any]] = [{} for _ in range(n_envs)]
        position, passed = 0, None
        for step, count in enumerate(n_active.tolist(), start=1):
            self.num_timesteps += count
            dones, infos = no_dones, no_infos
            if position < len(order) and ends[order[position]] == step:
                dones, infos = np.zeros(n_envs, dtype=bool), [{} for _ in range(n_envs)]
                while position < len(order) and ends[order[position]] == step:
                    job = order[position]
                    dones[slots[job]], infos[slots[job]] = True, {"episode": episodes[job]}
                    position += 1
                self._update_info_buffer(infos, dones)
                self._episode_num += int(dones.sum())
            if dones is not passed:  # the callbacks hold these very objects until they change (most steps end nothing)
                callback.update_locals({"dones": dones, "infos": infos, "rewards": zero_rewards})
                passed = dones
            if not callback.on_step():
                return False
        return True

    def dump_logs(self) -> None:
        """Write the logs of the last iteration (stdout / TensorBoard / CSV, as the logger is configured)."""
        dump_logs(self.logger, self.num_timesteps, self._num_timesteps_at_start, self.start_time, self.ep_info_buffer or ())
