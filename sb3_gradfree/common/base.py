"""The base class of every population-based algorithm in this package.

It owns everything the algorithms share: the learn loop, timestep accounting, callbacks, sigma, the noise seed,
candidate evaluation and logging. A subclass only says which candidates to evaluate and how to update theta.
"""

from __future__ import annotations

import copy
import functools
import math
import os
import sys
import time
from abc import abstractmethod
from collections.abc import Callable
from typing import Any, ClassVar, TypeVar

import gymnasium as gym
import numpy as np
import torch as th
from stable_baselines3.common.base_class import BaseAlgorithm, maybe_make_env
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, ConvertCallback, ProgressBarCallback
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.running_mean_std import RunningMeanStd
from stable_baselines3.common.type_aliases import GymEnv, MaybeCallback, Schedule
from stable_baselines3.common.utils import FloatSchedule, check_for_correct_spaces, safe_mean
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecEnvWrapper, VecNormalize, unwrap_vec_normalize

from sb3_gradfree.common.evaluation import IterationTask, JobResults, NonFiniteError, ObsNormalization
from sb3_gradfree.common.evaluators import BatchedEvaluator, Evaluator, ProcessEvaluator, VecEnvEvaluator
from sb3_gradfree.common.noise import draw_noise_seed, iteration_noise
from sb3_gradfree.common.policies import MlpPolicy, check_spaces
from sb3_gradfree.common.timeline import lockstep_timeline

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


def check_bool(name: str, value: bool) -> None:
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {value!r}")


def check_choice(name: str, value: str, accepted: tuple[str, ...]) -> None:
    if value not in accepted:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, accepted))}, got {value!r}")


#: the accepted values of ``fitness_shaping``
FITNESS_SHAPINGS = ("none", "centered_ranks")


def shape_fitness(returns: np.ndarray, shaping: str) -> np.ndarray:
    """The returns as the update sees them: unchanged (``"none"``) or centred ranks in [-0.5, 0.5] (ties: stable order).

    Centred ranks make the update invariant to any increasing transformation of the returns (OpenAI ES).
    """
    if shaping == "none" or len(returns) < 2:
        return returns
    ranks = np.empty(len(returns))
    ranks[np.argsort(returns, kind="stable")] = np.arange(len(returns))
    return ranks / (len(returns) - 1) - 0.5


def check_unit_interval(name: str, value: float) -> None:
    """Reject a value outside [0, 1) (a fraction that must stay below one)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) or not 0.0 <= value < 1.0:
        raise ValueError(f"{name} must be a number in [0, 1), got {value!r}")


#: evaluator name -> the ``evaluator_kwargs`` it accepts
EVALUATOR_KWARGS: dict[str, tuple[str, ...]] = {
    "auto": ("envs_per_worker", "env_factory"),
    "batched": ("envs_per_worker", "env_factory"),
    "vecenv": (),
    "processes": ("n_workers", "envs_per_worker", "env_factory"),
    "ray": ("n_workers", "envs_per_worker", "env_factory", "address", "start_timeout"),
}


#: env copies one process steps in lockstep when it builds them itself (batching the forward pass over them)
DEFAULT_ENVS_PER_WORKER = 8


def lean_envs(env: VecEnv | None) -> list[gym.Env] | None:
    """The raw envs the lean engine can step in place of ``env``: those of a DummyVecEnv, optionally under
    VecNormalize (whose observation normalisation the engine reproduces); None for any other VecEnv."""
    while isinstance(env, VecEnvWrapper):
        if not isinstance(env, VecNormalize):
            return None
        env = env.venv
    return list(env.envs) if isinstance(env, DummyVecEnv) else None


def check_evaluator(evaluator: str, evaluator_kwargs: dict[str, Any], env_id: str | None) -> None:
    """Raise a ``ValueError`` naming the setting if the evaluator settings are invalid (``env_id``: env given as an id)."""
    if evaluator not in EVALUATOR_KWARGS:
        raise ValueError(f"evaluator must be one of {', '.join(map(repr, EVALUATOR_KWARGS))}, got {evaluator!r}")
    accepted = EVALUATOR_KWARGS[evaluator]
    unknown = sorted(set(evaluator_kwargs) - set(accepted))
    if unknown:
        raise ValueError(
            f"evaluator_kwargs {unknown} are not accepted by evaluator={evaluator!r} (accepted: {list(accepted) or 'none'})"
        )
    kwargs = evaluator_kwargs
    if "n_workers" in kwargs and not (evaluator == "ray" and kwargs["n_workers"] is None):
        check_positive_int("evaluator_kwargs['n_workers']", kwargs["n_workers"])
    if "envs_per_worker" in kwargs:
        check_positive_int("evaluator_kwargs['envs_per_worker']", kwargs["envs_per_worker"])
    if "start_timeout" in kwargs:
        check_positive_float("evaluator_kwargs['start_timeout']", kwargs["start_timeout"])
    if "address" in kwargs and not (kwargs["address"] is None or isinstance(kwargs["address"], str)):
        raise ValueError(f"evaluator_kwargs['address'] must be a Ray address string or None, got {kwargs['address']!r}")
    factory = kwargs.get("env_factory")
    if factory is not None and not callable(factory):
        raise ValueError(f"evaluator_kwargs['env_factory'] must be a callable returning an env, got {factory!r}")
    if evaluator in ("processes", "ray") and factory is None and env_id is None:
        raise ValueError(
            f"evaluator={evaluator!r} builds the envs in its workers: pass env as an env id (str) or "
            "evaluator_kwargs={'env_factory': <picklable callable returning a gymnasium env>}"
        )
    if evaluator in ("auto", "batched") and "envs_per_worker" in kwargs and factory is None and env_id is None:
        raise ValueError(
            "evaluator_kwargs['envs_per_worker'] needs env_factory (or env as an env id): "
            "without it the engine steps the envs of the given VecEnv"
        )
    if evaluator == "ray":
        from sb3_gradfree.common.ray_evaluator import import_ray

        import_ray()


def is_noop_callback(callback: BaseCallback) -> bool:
    """Whether calling the callback per step does nothing (what ``learn(callback=None)`` builds)."""
    if isinstance(callback, CallbackList):
        return all(is_noop_callback(child) for child in callback.callbacks)
    return isinstance(callback, ConvertCallback) and callback.callback is None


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
    The evaluation backend runs whole episodes; the per-step callbacks are then called along the iteration's lockstep
    timeline (:mod:`sb3_gradfree.common.timeline`), identical on every backend. A callback returning False abandons
    the current iteration: theta stays as it was before it.

    :param policy: policy class or alias (``"MlpPolicy"``)
    :param env: env or env id (a VecEnv with K envs evaluates K candidate episodes in lockstep)
    :param learning_rate: step size (float or Schedule of the progress remaining)
    :param sigma: standard deviation of the perturbations (float or Schedule); an annealing callback scales it by
        ``sigma_factor``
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
    :param evaluator: where candidate episodes run (:mod:`sb3_gradfree.common.evaluators`): ``"batched"`` (the lean
        engine in this process: K env copies stepped in lockstep, either built by ``env_factory`` or the K envs of the
        given DummyVecEnv), ``"processes"`` (persistent worker processes), ``"ray"`` (Ray actors), ``"vecenv"`` (any
        VecEnv through its own ``step``, e.g. SubprocVecEnv), or ``"auto"``: ``"batched"`` when possible, else
        ``"vecenv"``
    :param evaluator_kwargs: options of the evaluator: ``env_factory`` (a picklable callable that builds one env;
        default ``gym.make(env)`` when env is an id), ``envs_per_worker`` (env copies per process built from
        ``env_factory``, default 8), ``n_workers`` (processes: default the CPUs this process may use; ray:
        default one per cluster CPU), ``address`` (ray: cluster address; default ``RAY_ADDRESS`` or a new local cluster),
        ``start_timeout`` (ray: seconds to wait for the actors to start, default 60)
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

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": MlpPolicy}
    policy: MlpPolicy
    #: the name of the algorithm's presets (``sb3_gradfree/hyperparams/<name>.yml``)
    preset_algorithm: ClassVar[str]

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str | None,
        learning_rate: float | Schedule,
        sigma: float | Schedule,
        n_eval_episodes: int = 1,
        n_center_episodes: int = 0,
        common_random_numbers: bool = False,
        noise_correlation: float = 0.0,
        weight_decay: float = 0.0,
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
        check_positive_float("learning_rate", learning_rate)
        check_positive_float("sigma", sigma)
        check_positive_int("n_eval_episodes", n_eval_episodes)
        check_positive_int("n_center_episodes", n_center_episodes, minimum=0)
        check_positive_int("stats_window_size", stats_window_size)
        check_bool("common_random_numbers", common_random_numbers)
        check_unit_interval("noise_correlation", noise_correlation)
        check_unit_interval("weight_decay", weight_decay)
        self.evaluator = evaluator
        self.evaluator_kwargs = dict(evaluator_kwargs or {})
        #: the env id the model was made with (its envs are rebuilt from it); None when it was given an env object
        self.env_id = env if isinstance(env, str) else None
        check_evaluator(evaluator, self.evaluator_kwargs, self.env_id)
        self._evaluator: Evaluator | None = None
        if env is not None:
            # check the spaces before SB3 does, so that the error names what this algorithm accepts
            env = maybe_make_env(env, verbose)
            check_spaces(env.observation_space, env.action_space, type(self).__name__)
            env = self._wrap_env(env, verbose)
            self._check_env_fits_evaluator(env)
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
        self.common_random_numbers = bool(common_random_numbers)
        self.noise_correlation = float(noise_correlation)
        self.weight_decay = float(weight_decay)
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
        self.noise_seed = seed if seed is not None else draw_noise_seed()
        if _init_setup_model:
            self._setup_model()

    @classmethod
    def from_preset(
        cls: type[SelfPopulationBasedAlgorithm], name: str, env: GymEnv | str, policy: str = "MlpPolicy", **kwargs: Any
    ) -> SelfPopulationBasedAlgorithm:
        """A model with the hyperparameters of preset ``name`` (see :mod:`sb3_gradfree.hyperparams`), ``kwargs``
        overriding them (a given ``policy_kwargs`` updates the preset's). ``name="auto"``: the preset named after
        ``env`` (an env id), e.g. ``PopulationES.from_preset("seed-report", "LunarLanderContinuous-v3", seed=0)``."""
        from sb3_gradfree.hyperparams import load_preset

        if name == "auto":
            if not isinstance(env, str):
                raise ValueError('from_preset("auto", env) needs env as an env id (str) to pick the preset by')
            name = env
        hyperparameters = load_preset(cls.preset_algorithm, name)
        policy_kwargs = {**hyperparameters.get("policy_kwargs", {}), **(kwargs.pop("policy_kwargs", None) or {})}
        return cls(policy, env, **{**hyperparameters, **kwargs, "policy_kwargs": policy_kwargs})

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
        self._check_single_obs_normalization(self.env)

    def _check_single_obs_normalization(self, env: VecEnv | None) -> None:
        normalizer = None if env is None else unwrap_vec_normalize(env)
        if self.policy.normalize_obs and normalizer is not None and normalizer.norm_obs:
            raise ValueError(
                "observations would be normalised twice: policy_kwargs normalize_obs=True and a VecNormalize with "
                "norm_obs=True; keep one (VecNormalize(norm_obs=False) still normalises rewards)"
            )

    def _check_env_fits_evaluator(self, env: VecEnv) -> None:
        if self.evaluator == "batched" and self.env_factory is None and lean_envs(env) is None:
            raise ValueError(
                'evaluator="batched" steps the envs of a DummyVecEnv (optionally wrapped in VecNormalize), '
                f"got {type(env).__name__}: pass evaluator_kwargs={{'env_factory': ...}}, or use evaluator=\"vecenv\" "
                '(or "auto") for this VecEnv'
            )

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
        return [*super()._excluded_save_params(), "_evaluator"]

    def set_env(self, env: GymEnv, force_reset: bool = True) -> None:
        """As SB3's; the evaluator is rebuilt for the new env on the next ``learn`` (an env id is remembered as such)."""
        vec_env = self._wrap_env(maybe_make_env(env, self.verbose), self.verbose)
        check_for_correct_spaces(vec_env, self.observation_space, self.action_space)  # before anything changes
        self._adopt_env(env if isinstance(env, str) else None, vec_env)
        super().set_env(vec_env, force_reset)

    def _adopt_env(self, env_id: str | None, env: VecEnv | None) -> None:
        """Check the evaluator settings against a new env (or env id) before it is used; stop the old workers."""
        check_evaluator(self.evaluator, self.evaluator_kwargs, env_id)
        previous_id, self.env_id = self.env_id, env_id
        try:
            if env is not None:
                self._check_env_fits_evaluator(env)
                self._check_single_obs_normalization(env)
        except ValueError:
            self.env_id = previous_id
            raise
        self.close()

    @classmethod
    def load(  # type: ignore[override]
        cls: type[SelfPopulationBasedAlgorithm], path: Any, env: GymEnv | str | None = None, **kwargs: Any
    ) -> SelfPopulationBasedAlgorithm:
        """SB3's ``load``; a given ``env`` replaces the saved env id, and the saved evaluator settings are checked."""
        env_object = maybe_make_env(env, kwargs.get("verbose", 0)) if isinstance(env, str) else env
        model = super().load(path, env=env_object, **kwargs)
        env_id = env if isinstance(env, str) else (model.env_id if env is None else None)
        model._adopt_env(env_id, model.env)
        return model

    def close(self) -> None:
        """Stop the evaluator's workers (processes or Ray actors), if any; the next ``learn`` starts new ones."""
        if self._evaluator is not None:
            self._evaluator.close()
            self._evaluator = None

    def _get_evaluator(self) -> Evaluator:
        """The evaluator, built on first use and kept (workers persist across iterations and ``learn`` calls)."""
        if self._evaluator is None:
            self._evaluator = self._make_evaluator()
        return self._evaluator

    def _make_evaluator(self) -> Evaluator:
        assert self.env is not None
        forward = self.policy.batched_forward()
        kwargs = self.evaluator_kwargs
        factory, envs_per_worker = self.env_factory, kwargs.get("envs_per_worker", DEFAULT_ENVS_PER_WORKER)
        if self.evaluator == "processes":
            assert factory is not None  # check_evaluator made sure
            n_workers = kwargs.get("n_workers") or len(os.sched_getaffinity(0))
            return ProcessEvaluator(factory, forward, n_workers, envs_per_worker)
        if self.evaluator == "ray":
            from sb3_gradfree.common.ray_evaluator import RayEvaluator

            assert factory is not None
            return RayEvaluator(
                factory,
                forward,
                kwargs.get("n_workers"),
                envs_per_worker,
                kwargs.get("address"),
                kwargs.get("start_timeout", 60.0),
            )
        if self.uses_vec_env_steps:
            return VecEnvEvaluator(self.env, forward)
        envs = [factory() for _ in range(envs_per_worker)] if factory is not None else lean_envs(self.env)
        assert envs is not None
        return BatchedEvaluator(envs, forward)

    @property
    def uses_vec_env_steps(self) -> bool:
        """Whether candidates run through the VecEnv's own ``step`` (then a VecNormalize normalises by itself)."""
        if self.evaluator == "vecenv":
            return True
        lean = self.env_factory is not None or lean_envs(self.env) is not None
        return self.evaluator == "auto" and not lean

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
    def _candidate_layout(self) -> tuple[np.ndarray, np.ndarray]:
        """The candidates of an iteration: for each, the row of the noise it adds (int) and its sign (+1 / -1)."""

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
        if self.env is None:
            raise ValueError(f"{type(self).__name__} has no env to learn on: pass env to load() or call set_env(env)")
        if self._evaluator is not None and not self._evaluator.healthy:
            self.close()  # a worker was lost: start afresh (within a learn call, Ray goes on with the other actors)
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
        task = self._iteration_task(theta, sigma)
        callback.on_rollout_start()
        results = self._evaluate(task)
        if not self._replay_steps(task, results, callback):
            return False
        self._update_obs_statistics(task, results)
        returns = results.per_candidate(task)
        candidate_returns = returns[: self.n_candidates, : self.n_eval_episodes].mean(axis=1)
        new_theta, self.last_iteration_reward = self._update(theta, task.deltas(), candidate_returns)
        self.last_center_return = self._center_return(returns, candidate_returns)
        if self.weight_decay:
            new_theta = ((1.0 - self.weight_decay) * new_theta).astype(np.float32)
        if not np.isfinite(new_theta).all():
            raise FloatingPointError(f"iteration {self.iteration} produced non-finite parameters; theta was left unchanged")
        # count the iteration first: an interrupt between the two lines then only skips one noise index
        self.iteration += 1
        self.noise_state = task.noise
        self.policy.load_parameters_vector(new_theta)
        self._record_iteration(sigma, candidate_returns, returns, theta, new_theta)
        callback.update_locals(locals())
        callback.on_rollout_end()
        return True

    @property
    def n_candidates(self) -> int:
        """Perturbed candidates per iteration (without the unperturbed theta of ``n_center_episodes``)."""
        return len(self._candidate_layout()[0])

    def _center_return(self, returns: np.ndarray, candidate_returns: np.ndarray) -> float:
        """The unperturbed theta's mean return this iteration: its ``n_center_episodes``, else a candidate that is theta."""
        if self.n_center_episodes:
            return float(returns[-1, : self.n_center_episodes].mean())
        center = np.flatnonzero(self._candidate_layout()[0] < 0)
        return float(candidate_returns[center[0]]) if len(center) else math.nan

    @property
    def evaluates_center(self) -> bool:
        """Whether every iteration evaluates the unperturbed theta (``last_center_return`` is then a number)."""
        return bool(self.n_center_episodes) or bool((self._candidate_layout()[0] < 0).any())

    def _noise(self) -> np.ndarray | None:
        """This iteration's AR(1) noise from the saved state (None: independent noise, regenerated by every worker)."""
        if not self.noise_correlation:
            return None
        fresh = iteration_noise(self.noise_seed, self.iteration, self.n_perturbations, self.policy.n_params)
        if self.noise_state is None or self.noise_state.shape != fresh.shape:
            return fresh
        rho = self.noise_correlation
        return (rho * self.noise_state + math.sqrt(1.0 - rho * rho) * fresh).astype(np.float32)

    def _iteration_task(self, theta: np.ndarray, sigma: float) -> IterationTask:
        noise_rows, signs = self._candidate_layout()
        n_episodes = np.full(len(noise_rows), self.n_eval_episodes)
        if self.n_center_episodes:
            noise_rows, signs = np.append(noise_rows, -1), np.append(signs, 0.0)
            n_episodes = np.append(n_episodes, self.n_center_episodes)
        return IterationTask(
            theta=theta,
            noise_seed=self.noise_seed,
            iteration=self.iteration,
            sigma=sigma,
            n_perturbations=self.n_perturbations,
            noise_rows=noise_rows.astype(np.int64),
            signs=signs.astype(np.float32),
            n_episodes=n_episodes,
            obs_normalization=self._obs_normalization(),
            noise=self._noise(),
            common_random_numbers=self.common_random_numbers,
        )

    def _obs_normalization(self) -> ObsNormalization | None:
        """The policy's observation normalisation (``normalize_obs``), else VecNormalize's, done by the lean engine (a
        VecEnv path applies VecNormalize's by itself)."""
        own = self.policy.obs_normalization(update=True)
        if own is not None:
            return own
        normalizer = self.get_vec_normalize_env()
        if normalizer is None or not normalizer.norm_obs or self.uses_vec_env_steps:
            return None
        obs_rms = normalizer.obs_rms
        assert isinstance(obs_rms, RunningMeanStd)  # Box observations (check_spaces); the engine works on flat ones
        mean, var = np.ravel(obs_rms.mean), np.ravel(obs_rms.var)
        return ObsNormalization(mean, var, normalizer.epsilon, normalizer.clip_obs, normalizer.training)

    def _update_obs_statistics(self, task: IterationTask, results: JobResults) -> None:
        """Merge the observations of the iteration's episodes into the running statistics (the policy's own, else
        VecNormalize's), in job order."""
        if task.obs_normalization is None or not task.obs_normalization.update:
            return
        assert results.obs_sum is not None and results.obs_sq_sum is not None
        normalizer = None if self.policy.normalize_obs else self.get_vec_normalize_env()
        for count, obs_sum, obs_sq_sum in zip(results.lengths, results.obs_sum, results.obs_sq_sum):
            mean, var = obs_sum / count, np.maximum(obs_sq_sum / count - (obs_sum / count) ** 2, 0.0)
            if normalizer is None:
                self.policy.update_obs_statistics(int(count), mean, var)
                continue
            assert isinstance(normalizer.obs_rms, RunningMeanStd)
            shape = normalizer.obs_rms.mean.shape
            normalizer.obs_rms.update_from_moments(mean.reshape(shape), var.reshape(shape), int(count))

    def _evaluate(self, task: IterationTask) -> JobResults:
        """Run all jobs of the iteration on the evaluator (a VecNormalize's statistics are restored on NaN)."""
        normalizer = self.get_vec_normalize_env()
        statistics = copy.deepcopy((normalizer.obs_rms, normalizer.ret_rms, normalizer.returns)) if normalizer else None
        try:
            return self._get_evaluator().evaluate(task)
        except NonFiniteError:
            if normalizer is not None and statistics is not None:  # VecNormalize saw the NaN first: undo its update
                normalizer.obs_rms, normalizer.ret_rms, normalizer.returns = statistics
            raise

    def _replay_steps(self, task: IterationTask, results: JobResults, callback: BaseCallback) -> bool:
        """Count the iteration's steps and episodes and call the callback at each step of the lockstep timeline.

        Callbacks see ``dones`` and ``infos`` (``info["episode"]`` with return ``r``, length ``l``, time ``t``, as from
        SB3's Monitor, at the step an episode ends); ``rewards`` are zeros: per-step rewards are not sent back by the
        workers. Returns False as soon as the callback does.
        """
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
        position = 0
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
            callback.update_locals({"dones": dones, "infos": infos, "rewards": zero_rewards})
            if not callback.on_step():
                return False
        return True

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
        self, sigma: float, candidate_returns: np.ndarray, returns: np.ndarray, theta: np.ndarray, new_theta: np.ndarray
    ) -> None:
        self.logger.record("train/iterations", self.iteration)
        self.logger.record("train/sigma", sigma)
        self.logger.record("train/iteration_reward", self.last_iteration_reward)
        self.logger.record("train/candidate_return_best", float(candidate_returns.max()))
        self.logger.record("train/candidate_return_mean", float(candidate_returns.mean()))
        self.logger.record("train/candidate_return_std", float(candidate_returns.std()))
        self.logger.record("train/param_norm", float(np.linalg.norm(new_theta)))
        self.logger.record("train/step_norm", float(np.linalg.norm(new_theta - theta)))
        if self.evaluates_center:
            self.logger.record("train/center_return", self.last_center_return)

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
