"""The SB3 glue of every algorithm here: env checks and wrapping, the policy, presets, save/load/close and the
evaluator's life-cycle. The learn loop is ``PopulationBasedAlgorithm``'s."""

from __future__ import annotations

import functools
import inspect
import warnings
from collections.abc import Callable
from typing import Any, ClassVar, TypeVar

import gymnasium as gym
import torch as th
from stable_baselines3.common.base_class import BaseAlgorithm, maybe_make_env
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import GymEnv, Schedule
from stable_baselines3.common.utils import check_for_correct_spaces
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecEnvWrapper, VecNormalize, unwrap_vec_normalize

from sb3_gradfree.checks import check_positive_float, check_positive_int
from sb3_gradfree.common.obs_statistics import check_single_obs_normalization
from sb3_gradfree.common.policies import LinearPolicy, MlpPolicy, check_spaces
from sb3_gradfree.common.saved import check_saved_algorithm
from sb3_gradfree.engine import registry
from sb3_gradfree.engine.base import EngineSetup, Evaluator

SelfGradientFreeAlgorithm = TypeVar("SelfGradientFreeAlgorithm", bound="GradientFreeAlgorithm")
#: a renamed constructor parameter: its current name, and its value from the old value and the other arguments
Renamed = tuple[str, Callable[[Any, dict[str, Any]], Any]]


def raw_envs(env: VecEnv | None) -> list[gym.Env] | None:
    """The raw envs the engine can step in place of ``env``: those of a DummyVecEnv, optionally under VecNormalize
    (whose observation normalisation the engine reproduces); None for any other VecEnv."""
    while isinstance(env, VecEnvWrapper):
        if not isinstance(env, VecNormalize):
            return None
        env = env.venv
    return list(env.envs) if isinstance(env, DummyVecEnv) else None


def accepting_renamed(init: Callable[..., None]) -> Callable[..., None]:
    """``init`` that also takes the class's renamed parameters under their old names, with a DeprecationWarning."""

    @functools.wraps(init)
    def init_with_renamed(self: GradientFreeAlgorithm, *args: Any, **kwargs: Any) -> None:
        renamed = {old: new for old, (new, _) in type(self).renamed_parameters.items() if old in kwargs}
        if renamed:
            names = ", ".join(f"{old} -> {new}" for old, new in renamed.items())
            warnings.warn(f"{type(self).__name__}: renamed parameters {names}", DeprecationWarning, stacklevel=2)
            kwargs = type(self).with_current_names(kwargs)
        init(self, *args, **kwargs)

    return init_with_renamed


def algorithm_classes(root: type) -> list[Any]:
    """The imported subclasses of ``root`` that name an algorithm (``algorithm_name``), sorted by that name."""
    found: list[Any] = []
    pending = [root]
    while pending:
        cls = pending.pop()
        pending += cls.__subclasses__()
        if "algorithm_name" in vars(cls):
            found.append(cls)
    return sorted(found, key=lambda cls: cls.algorithm_name)


class GradientFreeAlgorithm(BaseAlgorithm):
    """SB3's ``BaseAlgorithm`` for algorithms whose candidates run on this package's engine.

    :param policy: policy class or alias (``"MlpPolicy"``, ``"LinearPolicy"``)
    :param env: env or env id (a VecEnv with K envs evaluates K candidate episodes in lockstep)
    :param learning_rate: step size (float or Schedule of the progress remaining), for the algorithms that take steps
    :param evaluator: where candidate episodes run (``sb3_gradfree.engine.registry``): ``"batched"`` (the engine
        loop in this process: K env copies stepped in lockstep, either built by ``env_factory`` or the K envs of the
        given DummyVecEnv), ``"processes"`` (persistent worker processes), ``"ray"`` (Ray actors), ``"envpool"``
        (EnvPool's C++ envs), ``"vecenv"`` (any VecEnv through its own ``step``, e.g. SubprocVecEnv), or ``"auto"``:
        ``"batched"`` when possible, else ``"vecenv"``. On one CPU model, theta is bit-identical on every backend but
        ``"vecenv"`` and ``"envpool"``, whatever the number of workers or envs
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
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": MlpPolicy, "LinearPolicy": LinearPolicy}
    policy: MlpPolicy
    #: the algorithm's name in ``sb3_gradfree.ALGORITHMS``, in saved zips and for its presets
    #: (``sb3_gradfree/hyperparams/<name>.yml``)
    algorithm_name: ClassVar[str]
    #: the algorithm's default ``policy_kwargs`` (the given ones update them), e.g. a linear policy
    default_policy_kwargs: ClassVar[dict[str, Any]] = {}
    #: constructor parameters by their old names: still accepted (with a DeprecationWarning), in the keys of preset
    #: files and of models saved before the rename (silently)
    renamed_parameters: ClassVar[dict[str, Renamed]] = {}

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if "renamed_parameters" in vars(cls):
            cls.__init__ = accepting_renamed(cls.__init__)  # type: ignore[method-assign]

    @classmethod
    def with_current_names(cls, kwargs: dict[str, Any]) -> dict[str, Any]:
        """``kwargs`` with each renamed parameter under its current name (the other arguments as given, else their
        defaults, decide a converted value)."""
        given = {old: new for old, (new, _) in cls.renamed_parameters.items() if old in kwargs}
        both = sorted(old for old, new in given.items() if new in kwargs)
        if both:
            raise TypeError(f"{cls.__name__}: pass {', '.join(given[old] for old in both)} only, not also {', '.join(both)}")
        defaults = {name: p.default for name, p in inspect.signature(cls.__init__).parameters.items()}
        arguments = {**defaults, **kwargs}
        current = {key: value for key, value in kwargs.items() if key not in given}
        for old, new in given.items():
            current[new] = cls.renamed_parameters[old][1](kwargs[old], arguments)
        return current

    def _rename_saved_attributes(self) -> None:
        """Give the attributes of a model saved before a rename their current names."""
        for old, (new, convert) in self.renamed_parameters.items():
            if old in self.__dict__:
                self.__dict__[new] = convert(self.__dict__.pop(old), self.__dict__)

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str | None,
        learning_rate: float | Schedule | None = None,
        evaluator: str = "auto",
        evaluator_kwargs: dict[str, Any] | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "cpu",
    ) -> None:
        if learning_rate is not None:
            check_positive_float("learning_rate", learning_rate)
        check_positive_int("stats_window_size", stats_window_size)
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
            registry.check_fits(evaluator, self.env_factory, env, self.env_id, raw_envs(env))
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

    @classmethod
    def from_preset(
        cls: type[SelfGradientFreeAlgorithm],
        name: str,
        env: GymEnv | str,
        policy: str | type[MlpPolicy] | None = None,
        **kwargs: Any,
    ) -> SelfGradientFreeAlgorithm:
        """A model with the hyperparameters of preset ``name`` (see ``sb3_gradfree.hyperparams``), ``kwargs``
        overriding them (a given ``policy_kwargs`` updates the preset's; ``policy`` defaults to the preset's, else
        ``"MlpPolicy"``). ``name="auto"``: the preset named after ``env`` (an env id), or the constructor defaults with
        a warning where none is shipped; e.g. ``PopulationES.from_preset("LunarLanderContinuous-v3", env)``."""
        from sb3_gradfree.hyperparams import preset_kwargs

        kwargs = preset_kwargs(cls.algorithm_name, name, env, kwargs, translate=cls.with_current_names)
        preset_policy = kwargs.pop("policy", "MlpPolicy")
        return cls(preset_policy if policy is None else policy, env, **kwargs)

    def _setup_policy(self) -> None:
        """Build the policy (observation normalisation by the policy unless a VecNormalize already does it)."""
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
        return [*super()._excluded_save_params(), "_evaluator"]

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
                registry.check_fits(self.evaluator, self.env_factory, env, env_id, raw_envs(env))
                check_single_obs_normalization(self.policy.normalize_obs, env)
        except ValueError:
            self.env_id = previous_id
            raise
        self.close()

    @classmethod
    def load(  # type: ignore[override]
        cls: type[SelfGradientFreeAlgorithm], path: Any, env: GymEnv | str | None = None, **kwargs: Any
    ) -> SelfGradientFreeAlgorithm:
        """SB3's ``load``; refuses a zip saved by another algorithm; a given ``env`` replaces the saved env id, and the
        saved evaluator settings are checked."""
        check_saved_algorithm(
            path, cls, {algo.algorithm_name: algo.__name__ for algo in algorithm_classes(GradientFreeAlgorithm)}
        )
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
            forward = self.policy.batched_forward()
            setup = EngineSetup(forward, self.evaluator_kwargs, self.env_factory, self.env, self.env_id, raw_envs(self.env))
            self._evaluator = registry.make_evaluator(self.evaluator, setup)
        return self._evaluator

    @property
    def uses_vec_env_steps(self) -> bool:
        """Whether candidates run through the VecEnv's own ``step`` (then a VecNormalize normalises by itself)."""
        return registry.resolve(self.evaluator, self.env_factory, raw_envs(self.env)).steps_vec_env

    @property
    def current_learning_rate(self) -> float:
        return self.lr_schedule(self._current_progress_remaining)
