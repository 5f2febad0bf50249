"""The base class of every population-based algorithm in this package.

It owns everything the algorithms share: the learn loop, timestep accounting, callbacks, sigma, the noise seed,
candidate evaluation and logging. A subclass only says which candidates to evaluate and how to update theta.
"""

from __future__ import annotations

import copy
import math
import sys
import time
from abc import abstractmethod
from typing import Any, ClassVar, TypeVar, cast

import numpy as np
import torch as th
from stable_baselines3.common.base_class import BaseAlgorithm, maybe_make_env
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, ConvertCallback, ProgressBarCallback
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import GymEnv, MaybeCallback, Schedule
from stable_baselines3.common.utils import FloatSchedule, safe_mean

from sb3_gradfree.common.evaluation import EvaluationResult, NonFiniteError, evaluate_candidates
from sb3_gradfree.common.noise import draw_noise_seed, iteration_noise
from sb3_gradfree.common.policies import MlpPolicy, check_spaces

SelfPopulationBasedAlgorithm = TypeVar("SelfPopulationBasedAlgorithm", bound="PopulationBasedAlgorithm")


def check_positive_float(name: str, value: float | Schedule) -> None:
    """Reject a constant that is not a finite number > 0 (a Schedule is checked at progress 1)."""
    constant = value(1.0) if callable(value) else value
    if isinstance(constant, bool) or not isinstance(constant, (int, float, np.floating)):
        raise TypeError(f"{name} must be a float or a Schedule (callable), got {value!r}")
    if not math.isfinite(constant) or constant <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {constant!r}")


def check_positive_int(name: str, value: int, minimum: int = 1) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an int >= {minimum}, got {value!r}")


class TimestepProgressBarCallback(ProgressBarCallback):
    """SB3's progress bar, advanced by the model's ``num_timesteps`` instead of ``num_envs`` per VecEnv step."""

    def _on_training_start(self) -> None:
        self.start_timesteps = self.model.num_timesteps
        super()._on_training_start()

    def _on_step(self) -> bool:
        self.pbar.update(self.model.num_timesteps - self.start_timesteps - self.pbar.n)
        return True


class PopulationBasedAlgorithm(BaseAlgorithm):
    """Base class: each iteration samples perturbations of theta, evaluates candidates, and updates theta.

    Every env step of every candidate episode counts in ``num_timesteps``; callbacks are called once per VecEnv step
    (so ``callback.n_calls == num_timesteps`` with one env), ``on_rollout_start``/``on_rollout_end`` once per iteration.
    A callback returning False abandons the current iteration: theta stays as it was before it.

    :param policy: policy class or alias (``"MlpPolicy"``)
    :param env: env or env id (a VecEnv with K envs evaluates K candidate episodes in lockstep)
    :param learning_rate: step size (float or Schedule of the progress remaining)
    :param sigma: standard deviation of the perturbations (float or Schedule); an annealing callback scales it by
        ``sigma_factor``
    :param n_eval_episodes: episodes per candidate (m); a candidate's return is the mean over them
    :param n_center_episodes: episodes of the unperturbed policy theta per iteration, logged as ``train/center_return``
        (0: none). Their steps count in ``num_timesteps``.
    :param policy_kwargs: keyword arguments of the policy (``net_arch``, ``activation_fn``)
    :param stats_window_size: episodes averaged for ``rollout/ep_rew_mean`` and ``rollout/ep_len_mean``
    :param tensorboard_log: TensorBoard log directory (None: no TensorBoard)
    :param verbose: 0 silent, 1 training info, 2 debug
    :param seed: seed of the policy initialisation, the envs and the perturbation noise
    :param device: torch device of the policy (the algorithm itself runs in numpy on the CPU)
    :param _init_setup_model: whether to build the policy at construction
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": MlpPolicy}
    policy: MlpPolicy

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str | None,
        learning_rate: float | Schedule,
        sigma: float | Schedule,
        n_eval_episodes: int = 1,
        n_center_episodes: int = 0,
        policy_kwargs: dict[str, Any] | None = None,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "cpu",
        _init_setup_model: bool = True,
    ) -> None:
        check_positive_float("learning_rate", learning_rate)
        check_positive_float("sigma", sigma)
        check_positive_int("n_eval_episodes", n_eval_episodes)
        check_positive_int("n_center_episodes", n_center_episodes, minimum=0)
        check_positive_int("stats_window_size", stats_window_size)
        if env is not None:
            # check the spaces before SB3 does, so that the error names what this algorithm accepts
            env = maybe_make_env(env, verbose)
            check_spaces(env.observation_space, env.action_space, type(self).__name__)
        super().__init__(
            policy,
            env,
            learning_rate,
            policy_kwargs=policy_kwargs,
            stats_window_size=stats_window_size,
            tensorboard_log=tensorboard_log,
            verbose=verbose,
            device=device,
            support_multi_env=True,
            seed=seed,
        )
        self.sigma = sigma
        self.n_eval_episodes = n_eval_episodes
        self.n_center_episodes = n_center_episodes
        #: multiplies the sigma schedule; changed by SigmaAnnealingCallback, saved with the model
        self.sigma_factor = 1.0
        #: completed iterations (theta updates); also the index of the next iteration's noise
        self.iteration = 0
        #: the reward of the last iteration that feeds annealing and logs (see each algorithm's docstring)
        self.last_iteration_reward = math.nan
        self.noise_seed = seed if seed is not None else draw_noise_seed()
        if _init_setup_model:
            self._setup_model()

    # ----------------------------------------------------------------------------------------------- set-up
    def _setup_model(self) -> None:
        self._setup_lr_schedule()
        self.sigma_schedule = FloatSchedule(self.sigma)
        # not self.set_random_seed: on load, that would overwrite the saved noise_seed
        super().set_random_seed(self.seed)
        self.policy = self.policy_class(  # type: ignore[assignment]
            self.observation_space, self.action_space, **self.policy_kwargs
        )
        self.policy = self.policy.to(self.device)
        self.policy.set_training_mode(False)

    def set_random_seed(self, seed: int | None = None) -> None:
        """Seed python, numpy, torch, the action space, the envs, and the perturbation noise."""
        super().set_random_seed(seed)
        if seed is not None:
            self.noise_seed = seed

    @property
    def current_sigma(self) -> float:
        """The sigma of the next iteration: schedule(progress remaining) * sigma_factor."""
        return self.sigma_schedule(self._current_progress_remaining) * self.sigma_factor

    @property
    def current_learning_rate(self) -> float:
        return self.lr_schedule(self._current_progress_remaining)

    # ------------------------------------------------------------------------------------- what subclasses define
    @property
    @abstractmethod
    def n_perturbations(self) -> int:
        """How many perturbation vectors one iteration samples."""

    @abstractmethod
    def _candidates(self, theta: np.ndarray, deltas: np.ndarray) -> np.ndarray:
        """The parameter vectors to evaluate this iteration, one per row."""

    @abstractmethod
    def _update(self, theta: np.ndarray, deltas: np.ndarray, candidate_returns: np.ndarray) -> tuple[np.ndarray, float]:
        """The new theta and the iteration reward, from the mean return of each candidate."""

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
        """Train for ``total_timesteps`` env steps (the last iteration is always completed, so it may overshoot).

        :param total_timesteps: env steps to train for
        :param callback: callback(s) called at every VecEnv step
        :param log_interval: log every ``log_interval`` iterations (0 or None: never)
        :param tb_log_name: name of the TensorBoard run (default: the algorithm's name)
        :param reset_num_timesteps: start the timestep count (and the TensorBoard run) anew
        :param progress_bar: show a tqdm/rich progress bar
        """
        if isinstance(total_timesteps, float) and float(total_timesteps).is_integer():
            total_timesteps = int(total_timesteps)  # SB3 accepts learn(1e5)
        check_positive_int("total_timesteps", total_timesteps)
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
        sigma = self.current_sigma
        check_positive_float("sigma (schedule value at this progress)", sigma)
        deltas = sigma * iteration_noise(self.noise_seed, self.iteration, self.n_perturbations, theta.size)
        candidates = self._candidates(theta, deltas)
        n_candidates = len(candidates)
        if self.n_center_episodes:
            candidates = np.concatenate([candidates, theta[None]])
        callback.on_rollout_start()
        result = self._evaluate(candidates, callback)
        if not result.completed:
            return False
        candidate_returns = result.returns[:n_candidates, : self.n_eval_episodes].mean(axis=1)
        new_theta, self.last_iteration_reward = self._update(theta, deltas, candidate_returns)
        if not np.isfinite(new_theta).all():
            raise FloatingPointError(f"iteration {self.iteration} produced non-finite parameters; theta was left unchanged")
        # count the iteration first: an interrupt between the two lines then only skips one noise index
        self.iteration += 1
        self.policy.load_parameters_vector(new_theta)
        self._record_iteration(sigma, candidate_returns, result, theta, new_theta)
        callback.update_locals(locals())
        callback.on_rollout_end()
        return True

    def _evaluate(self, candidates: np.ndarray, callback: BaseCallback) -> EvaluationResult:
        """Evaluate candidates on the training env, counting timesteps and calling the callback per VecEnv step."""
        assert self.env is not None
        n_episodes = np.full(len(candidates), self.n_eval_episodes)
        if self.n_center_episodes:
            n_episodes[-1] = self.n_center_episodes

        # SB3's _setup_learn may just have reset the envs (and consumed their seeds): start from that observation
        obs = cast(np.ndarray, self._last_obs if self._last_obs is not None else self.env.reset())
        self._last_obs = None  # from here on the envs are mid-episode: the next iteration resets them

        def on_step(n_counted: int, dones: np.ndarray, infos: list[dict[str, Any]], rewards: np.ndarray) -> bool:
            self.num_timesteps += n_counted
            self._update_info_buffer(infos, dones)
            self._episode_num += int(dones.sum())
            callback.update_locals({"dones": dones, "infos": infos, "rewards": rewards})
            return callback.on_step()

        normalizer = self.get_vec_normalize_env()
        statistics = copy.deepcopy((normalizer.obs_rms, normalizer.ret_rms, normalizer.returns)) if normalizer else None
        try:
            return evaluate_candidates(self.env, obs, self.policy.batched_forward(), candidates, n_episodes, on_step)
        except NonFiniteError:
            if normalizer is not None and statistics is not None:  # VecNormalize saw the NaN first: undo its update
                normalizer.obs_rms, normalizer.ret_rms, normalizer.returns = statistics
            raise

    def _init_callback(self, callback: MaybeCallback, progress_bar: bool = False) -> BaseCallback:
        """As SB3's, but with a progress bar that follows ``num_timesteps`` (SB3's adds num_envs per VecEnv step)."""
        if isinstance(callback, list):
            callback = CallbackList(callback)
        if not isinstance(callback, BaseCallback):
            callback = ConvertCallback(callback)
        if progress_bar:
            callback = CallbackList([callback, TimestepProgressBarCallback()])
        callback.init_callback(self)
        return callback

    # ------------------------------------------------------------------------------------------------ logging
    def _record_iteration(
        self, sigma: float, candidate_returns: np.ndarray, result: EvaluationResult, theta: np.ndarray, new_theta: np.ndarray
    ) -> None:
        self.logger.record("train/iterations", self.iteration)
        self.logger.record("train/sigma", sigma)
        self.logger.record("train/iteration_reward", self.last_iteration_reward)
        self.logger.record("train/candidate_return_best", float(candidate_returns.max()))
        self.logger.record("train/candidate_return_mean", float(candidate_returns.mean()))
        self.logger.record("train/candidate_return_std", float(candidate_returns.std()))
        self.logger.record("train/param_norm", float(np.linalg.norm(new_theta)))
        self.logger.record("train/step_norm", float(np.linalg.norm(new_theta - theta)))
        if self.n_center_episodes:
            self.logger.record("train/center_return", float(result.returns[-1, : self.n_center_episodes].mean()))

    def dump_logs(self) -> None:
        """Write the logs of the last iteration (stdout / TensorBoard / CSV, as the logger is configured)."""
        elapsed = max((time.time_ns() - self.start_time) / 1e9, sys.float_info.epsilon)
        fps = int((self.num_timesteps - self._num_timesteps_at_start) / elapsed)
        if self.ep_info_buffer:
            self.logger.record("rollout/ep_rew_mean", safe_mean([ep["r"] for ep in self.ep_info_buffer]))
            self.logger.record("rollout/ep_len_mean", safe_mean([ep["l"] for ep in self.ep_info_buffer]))
        self.logger.record("time/fps", fps)
        self.logger.record("time/time_elapsed", int(elapsed), exclude="tensorboard")
        self.logger.record("time/total_timesteps", self.num_timesteps, exclude="tensorboard")
        self.logger.dump(step=self.num_timesteps)
