"""The base class of every population-based algorithm in this package: the learn loop and the SB3 glue.

Each iteration the algorithm *asks* for candidates (:mod:`sb3_gradfree.engine.candidates`), the engine evaluates them
(:mod:`sb3_gradfree.engine`), and the algorithm is *told* their returns and answers with an :class:`Update`. The base
class owns the rest: timestep accounting, callbacks, the env and evaluator life-cycle, observation statistics,
sigma, the noise seed and logging.
"""

from __future__ import annotations

import functools
import math
from abc import abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, ClassVar, TypeVar

import gymnasium as gym
import numpy as np
import torch as th
from stable_baselines3.common.base_class import BaseAlgorithm, maybe_make_env
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import GymEnv, MaybeCallback, Schedule
from stable_baselines3.common.utils import FloatSchedule, check_for_correct_spaces
from stable_baselines3.common.vec_env import VecEnv, unwrap_vec_normalize

from sb3_gradfree.common.iteration_logs import dump_logs, record_iteration
from sb3_gradfree.common.obs_statistics import (
    check_single_obs_normalization,
    obs_normalization,
    update_obs_statistics,
    vec_normalize_restored_on,
)
from sb3_gradfree.common.policies import LinearPolicy, MlpPolicy, check_spaces
from sb3_gradfree.common.timeline import init_callback, replay_steps
from sb3_gradfree.common.utils import (
    check_bool,
    check_finite_float,
    check_positive_float,
    check_positive_int,
    check_saved_algorithm,
    check_unit_interval,
)
from sb3_gradfree.engine import registry
from sb3_gradfree.engine.base import EngineSetup, Evaluator
from sb3_gradfree.engine.candidates import Candidates, GaussianCandidates
from sb3_gradfree.engine.jobs import IterationTask, JobResults, NonFiniteError
from sb3_gradfree.engine.noise import ar1_noise, draw_noise_seed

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


class PopulationBasedAlgorithm(BaseAlgorithm):
    """Base class: each iteration samples candidates around theta, evaluates them, and updates theta.

    Every env step of every candidate episode counts in ``num_timesteps``; callbacks are called once per VecEnv step
    (so ``callback.n_calls == num_timesteps`` with one env), ``on_rollout_start``/``on_rollout_end`` once per iteration.
    The evaluation backend runs whole episodes; the per-step callbacks are then called along the iteration's lockstep
    timeline (:mod:`sb3_gradfree.common.timeline`), identical on every backend. A callback returning False abandons
    the current iteration: theta stays as it was before it.

    These parameters are shared by every algorithm (each algorithm's docstring lists only its own):

    :param policy: policy class or alias (``"MlpPolicy"``, ``"LinearPolicy"``)
    :param env: env or env id (a VecEnv with K envs evaluates K candidate episodes in lockstep)
    :param sigma: standard deviation of the perturbations (float, or Schedule where the algorithm does not adapt it
        itself); an annealing callback scales it by ``sigma_factor``
    :param learning_rate: step size (float or Schedule of the progress remaining), for the algorithms that take steps
    :param n_eval_episodes: episodes per candidate (m); a candidate's return is the mean over them
    :param n_center_episodes: episodes of the unperturbed policy theta per iteration, logged as ``train/center_return``
        (0: none). Their steps count in ``num_timesteps``.
    :param common_random_numbers: every candidate of an iteration plays the same env seeds (episode i of each candidate
        starts from the same initial state), so candidates differ by their parameters only: common random numbers, the
        classic variance reduction for comparing simulated systems (e.g. Kleinman et al., 1999,
        https://doi.org/10.1287/mnsc.45.4.563); False: each candidate episode has its own seed (the seed report)
    :param noise_correlation: rho of autocorrelated AR(1) perturbation noise, the seed report's future-work idea:
        noise_t = rho * noise_(t-1) + sqrt(1 - rho^2) * eps_t (each row keeps unit variance); 0: independent noise
    :param weight_decay: lambda of decoupled weight decay, theta <- (1 - lambda) * theta after each update (Loshchilov
        & Hutter, 2019, https://arxiv.org/abs/1711.05101; OpenAI ES uses an L2 penalty, Salimans et al., 2017); 0: none
    :param reward_offset: added to every env step's reward in the candidates' returns, the training objective only
        (ARS's survival-bonus offset, Mania et al., 2018, https://arxiv.org/abs/1803.07055: -1 removes Hopper's and
        Walker2d's alive bonus of 1 per step); ``predict``, evaluations, Monitor and the callbacks' episodes see the
        env's own rewards
    :param evaluator: where candidate episodes run (:mod:`sb3_gradfree.engine.registry`): ``"batched"`` (the engine
        loop in this process: K env copies stepped in lockstep, either built by ``env_factory`` or the K envs of the
        given DummyVecEnv), ``"processes"`` (persistent worker processes), ``"ray"`` (Ray actors), ``"vecenv"`` (any
        VecEnv through its own ``step``, e.g. SubprocVecEnv), or ``"auto"``: ``"batched"`` when possible, else
        ``"vecenv"``. Theta is bit-identical on every backend but ``"vecenv"``, whatever the number of workers or envs
    :param evaluator_kwargs: options of the evaluator: ``env_factory`` (a picklable callable that builds one env;
        default ``gym.make(env)`` when env is an id), ``envs_per_worker`` (env copies per process built from
        ``env_factory``: default 32 in this process, 8 per worker), ``n_workers`` (processes: default the CPUs this
        process may use; ray: default one per cluster CPU), ``address`` (ray: cluster address; default
        ``RAY_ADDRESS`` or a new local cluster), ``start_timeout`` (ray: seconds to wait for the actors to start,
        default 60)
    :param policy_kwargs: keyword arguments of the policy (``net_arch``, ``activation_fn``, ``normalize_obs``, ``clip_obs``).
        Without ``normalize_obs``, the policy normalises observations itself unless the env is a VecNormalize that
        already does (``norm_obs=True``)
    :param stats_window_size: episodes averaged for ``rollout/ep_rew_mean`` and ``rollout/ep_len_mean``
    :param tensorboard_log: TensorBoard log directory (None: no TensorBoard)
    :param verbose: 0 silent, 1 training info, 2 debug
    :param seed: seed of the policy initialisation and of the perturbation noise and episode seeds
    :param device: torch device of the policy (the algorithm itself runs in numpy on the CPU)
    :param _init_setup_model: whether to build the policy at construction
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": MlpPolicy, "LinearPolicy": LinearPolicy}
    policy: MlpPolicy
    #: the algorithm's name in :data:`sb3_gradfree.ALGORITHMS`, in saved zips and for its presets
    #: (``sb3_gradfree/hyperparams/<name>.yml``)
    algorithm_name: ClassVar[str]
    #: whether SigmaAnnealingCallback may scale sigma (not where the algorithm adapts its distribution itself)
    supports_sigma_annealing: ClassVar[bool] = True
    #: the algorithm's default ``policy_kwargs`` (the given ones update them), e.g. a linear policy
    default_policy_kwargs: ClassVar[dict[str, Any]] = {}

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str | None,
        sigma: float | Schedule,
        learning_rate: float | Schedule | None = None,
        n_eval_episodes: int = 1,
        n_center_episodes: int = 0,
        common_random_numbers: bool = False,
        noise_correlation: float = 0.0,
        weight_decay: float = 0.0,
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
        if learning_rate is not None:
            check_positive_float("learning_rate", learning_rate)
        check_positive_float("sigma", sigma)
        check_positive_int("n_eval_episodes", n_eval_episodes)
        check_positive_int("n_center_episodes", n_center_episodes, minimum=0)
        check_positive_int("stats_window_size", stats_window_size)
        check_bool("common_random_numbers", common_random_numbers)
        check_unit_interval("noise_correlation", noise_correlation)
        check_unit_interval("weight_decay", weight_decay)
        check_finite_float("reward_offset", reward_offset)
        self.evaluator = evaluator
        self.evaluator_kwargs = dict(evaluator_kwargs or {})
        #: the env id the model was made with (its envs are rebuilt from it); None when it was given an env object
        self.env_id = env if isinstance(env, str) else None
        registry.check_evaluator(evaluator, self.evaluator_kwargs, self.env_id)
        self._evaluator: Evaluator | None = None
        if env is not None:
            # check the spaces before SB3 does, so that the error names what this algorithm accepts
            env = maybe_make_env(env, verbose)
            check_spaces(env.observation_space, env.action_space, type(self).__name__)
            env = self._wrap_env(env, verbose)
            registry.check_fits(evaluator, self.env_factory, env, self.env_id)
        super().__init__(
            policy,
            env,
            learning_rate if learning_rate is not None else 0.0,  # SB3 keeps a learning-rate schedule in any case
            policy_kwargs={**self.default_policy_kwargs, **(policy_kwargs or {})},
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
        self.common_random_numbers = bool(common_random_numbers)
        self.noise_correlation = float(noise_correlation)
        self.weight_decay = float(weight_decay)
        self.reward_offset = float(reward_offset)
        #: the last iteration's standard-normal noise (AR(1) state, with noise_correlation > 0), saved with the model
        self.noise_state: np.ndarray | None = None
        #: multiplies the sigma schedule; changed by SigmaAnnealingCallback, saved with the model
        self.sigma_factor = 1.0
        #: completed iterations (theta updates); also the index of the next iteration's noise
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

    @classmethod
    def from_preset(
        cls: type[SelfPopulationBasedAlgorithm],
        name: str,
        env: GymEnv | str,
        policy: str | type[MlpPolicy] | None = None,
        **kwargs: Any,
    ) -> SelfPopulationBasedAlgorithm:
        """A model with the hyperparameters of preset ``name`` (see :mod:`sb3_gradfree.hyperparams`), ``kwargs``
        overriding them (a given ``policy_kwargs`` updates the preset's; ``policy`` defaults to the preset's, else
        ``"MlpPolicy"``). ``name="auto"``: the preset named after ``env`` (an env id), or the constructor defaults with
        a warning where none is shipped; e.g. ``PopulationES.from_preset("seed-report", "LunarLanderContinuous-v3")``."""
        from sb3_gradfree.hyperparams import preset_kwargs

        kwargs = preset_kwargs(cls.algorithm_name, name, env, kwargs)
        preset_policy = kwargs.pop("policy", "MlpPolicy")
        return cls(preset_policy if policy is None else policy, env, **kwargs)

    # ----------------------------------------------------------------------------------------------- set-up
    def _setup_model(self) -> None:
        self._setup_lr_schedule()
        self.sigma_schedule = FloatSchedule(self.sigma)
        # not self.set_random_seed: on load, that would overwrite the saved noise_seed
        super().set_random_seed(self.seed)
        if "normalize_obs" not in self.policy_kwargs:
            normalizer = None if self.env is None else unwrap_vec_normalize(self.env)
            normalize_obs = not (normalizer is not None and normalizer.norm_obs)
            self.policy_kwargs = {**self.policy_kwargs, "normalize_obs": normalize_obs}  # not the caller's dict
        self.policy = self.policy_class(  # type: ignore[assignment]
            self.observation_space, self.action_space, **self.policy_kwargs
        )
        self.policy = self.policy.to(self.device)
        self.policy.set_training_mode(False)
        check_single_obs_normalization(self.policy.normalize_obs, self.env)

    @property
    def env_factory(self) -> Callable[[], gym.Env] | None:
        """What builds the engine's envs: ``evaluator_kwargs["env_factory"]``, else ``gym.make(env_id)`` for a model made
        from an env id (not SB3's envs: SB3 makes them with ``render_mode="rgb_array"``, which for LunarLander adds
        decorative particle bodies to the physics world and makes every step several times dearer), else None."""
        factory = self.evaluator_kwargs.get("env_factory")
        if factory is None and self.env_id is not None and self.evaluator != "vecenv":
            return functools.partial(gym.make, self.env_id)
        return factory

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "_evaluator", "last_update"]

    def set_env(self, env: GymEnv, force_reset: bool = True) -> None:
        """As SB3's; the evaluator is rebuilt for the new env on the next ``learn`` (an env id is remembered as such)."""
        vec_env = self._wrap_env(maybe_make_env(env, self.verbose), self.verbose)
        check_for_correct_spaces(vec_env, self.observation_space, self.action_space)  # before anything changes
        self._adopt_env(env if isinstance(env, str) else None, vec_env)
        super().set_env(vec_env, force_reset)

    def _adopt_env(self, env_id: str | None, env: VecEnv | None) -> None:
        """Check the evaluator settings against a new env (or env id) before it is used; stop the old workers."""
        registry.check_evaluator(self.evaluator, self.evaluator_kwargs, env_id)
        previous_id, self.env_id = self.env_id, env_id
        try:
            if env is not None:
                registry.check_fits(self.evaluator, self.env_factory, env, env_id)
                check_single_obs_normalization(self.policy.normalize_obs, env)
        except ValueError:
            self.env_id = previous_id
            raise
        self.close()

    @classmethod
    def load(  # type: ignore[override]
        cls: type[SelfPopulationBasedAlgorithm], path: Any, env: GymEnv | str | None = None, **kwargs: Any
    ) -> SelfPopulationBasedAlgorithm:
        """SB3's ``load``; refuses a zip saved by another algorithm; a given ``env`` replaces the saved env id, and the
        saved evaluator settings are checked."""
        check_saved_algorithm(path, cls)
        env_object = maybe_make_env(env, kwargs.get("verbose", 0)) if isinstance(env, str) else env
        model = super().load(path, env=env_object, **kwargs)
        env_id = env if isinstance(env, str) else (model.env_id if env is None else None)
        model._adopt_env(env_id, model.env)
        return model

    def save(self, path: Any, exclude: Any = None, include: Any = None) -> None:
        """SB3's ``save``; the zip records ``algorithm_name`` (so ``sb3-gradfree evaluate`` finds the class)."""
        self.__dict__["algorithm_name"] = self.algorithm_name  # an instance attribute: SB3 saves __dict__
        super().save(path, exclude, include)

    def close(self) -> None:
        """Stop the evaluator's workers (processes or Ray actors), if any; the next ``learn`` starts new ones."""
        if self._evaluator is not None:
            self._evaluator.close()
            self._evaluator = None

    def _get_evaluator(self) -> Evaluator:
        """The evaluator, built on first use and kept (workers persist across iterations and ``learn`` calls)."""
        if self._evaluator is None:
            setup = EngineSetup(self.policy.batched_forward(), self.evaluator_kwargs, self.env_factory, self.env, self.env_id)
            self._evaluator = registry.make_evaluator(self.evaluator, setup)
        return self._evaluator

    @property
    def uses_vec_env_steps(self) -> bool:
        """Whether candidates run through the VecEnv's own ``step`` (then a VecNormalize normalises by itself)."""
        return registry.resolve(self.evaluator, self.env_factory, self.env).steps_vec_env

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

    # ----------------------------------------------------------------------------------- helpers for subclasses
    def _iteration_sigma(self) -> float:
        """``current_sigma``, checked (a Schedule may reach a bad value at some progress)."""
        sigma = self.current_sigma
        check_positive_float("sigma (schedule value at this progress)", sigma)
        return sigma

    def _initial_search_std(self) -> np.ndarray:
        """A per-parameter standard deviation of ``sigma`` everywhere (the start of an adapted diagonal Gaussian)."""
        return np.full(self.policy.n_params, self.sigma_schedule(1.0))

    def _gaussian_candidates(
        self, theta: np.ndarray, sigma: float | np.ndarray, n_perturbations: int, rows: np.ndarray, signs: np.ndarray
    ) -> GaussianCandidates:
        """Gaussian candidates ``theta + signs[c] * sigma * noise[rows[c]]`` of this iteration (AR(1) noise with
        ``noise_correlation``, from the saved state; otherwise regenerated by every worker from the noise seed and
        iteration)."""
        noise = None
        if self.noise_correlation:
            n_params, rho = self.policy.n_params, self.noise_correlation
            noise = ar1_noise(self.noise_seed, self.iteration, n_perturbations, n_params, rho, self.noise_state)
        rows, signs = rows.astype(np.int64), signs.astype(np.float32)
        return GaussianCandidates(theta, sigma, self.noise_seed, self.iteration, n_perturbations, rows, signs, noise)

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
        if not replay_steps(self, results, callback):
            return False
        update_obs_statistics(self, task, results)
        returns = results.per_candidate(task, self.reward_offset)
        candidate_returns = returns[: candidates.n_candidates, : self.n_eval_episodes].mean(axis=1)
        update = self._tell(candidates, candidate_returns)
        new_theta = update.theta
        if self.weight_decay:
            new_theta = ((1.0 - self.weight_decay) * new_theta).astype(np.float32)
        if not np.isfinite(new_theta).all():
            raise FloatingPointError(f"iteration {self.iteration} produced non-finite parameters; theta was left unchanged")
        self.last_iteration_reward, self.last_update = update.reward, update
        self.last_best_return = float(candidate_returns.max())
        self.last_center_return = self._center_return(candidates, returns, candidate_returns)
        # count the iteration first: an interrupt between the two lines then only skips one noise index
        self.iteration += 1
        self.noise_state = candidates.noise if isinstance(candidates, GaussianCandidates) else None
        self.policy.load_parameters_vector(new_theta)
        record_iteration(self, update.logs, candidate_returns, theta, new_theta)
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
            obs_normalization=obs_normalization(self),
            common_random_numbers=self.common_random_numbers,
        )

    def _init_callback(self, callback: MaybeCallback, progress_bar: bool = False) -> BaseCallback:
        """As SB3's, but with a progress bar that follows ``num_timesteps`` (SB3's adds num_envs per VecEnv step)."""
        return init_callback(self, callback, progress_bar)

    def _evaluate(self, task: IterationTask) -> JobResults:
        """Run all jobs of the iteration on the evaluator (a VecNormalize's statistics are restored on NaN)."""
        with vec_normalize_restored_on(NonFiniteError, self.get_vec_normalize_env()):
            return self._get_evaluator().evaluate(task)

    # ------------------------------------------------------------------------------------------------ logging
    def dump_logs(self) -> None:
        """Write the logs of the last iteration (stdout / TensorBoard / CSV, as the logger is configured)."""
        dump_logs(self)
