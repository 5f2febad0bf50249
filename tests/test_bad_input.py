"""Bad input fails early with an error that names the parameter; non-finite env data leaves theta untouched."""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces
from stable_baselines3.common.vec_env import DummyVecEnv
from torch import nn

from sb3_gradfree import NonFiniteError, PopulationES, SigmaAnnealingCallback, ZerothOrder
from tests.conftest import ENV_ID, CorruptAfter, Recorder, make_model


class SpaceEnv(gym.Env):
    """An env with the given spaces (only its spaces matter: construction must fail before any step)."""

    def __init__(self, observation_space: spaces.Space, action_space: spaces.Space) -> None:
        self.observation_space, self.action_space = observation_space, action_space

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self.observation_space.sample(), {}

    def step(self, action):
        return self.observation_space.sample(), 0.0, True, False, {}


BOX_OBS = spaces.Box(-1, 1, (3,))
BOX_ACT = spaces.Box(-1, 1, (2,))


@pytest.mark.parametrize(
    "observation_space, action_space, message",
    [
        (BOX_OBS, spaces.Tuple([BOX_ACT, BOX_ACT]), "Box and Discrete action spaces"),
        (BOX_OBS, spaces.Dict({"a": BOX_ACT}), "Box and Discrete action spaces"),
        (BOX_OBS, spaces.MultiDiscrete([2, 3]), "Box and Discrete action spaces"),
        (BOX_OBS, spaces.Box(-np.inf, np.inf, (2,)), "bounds must be finite"),
        (spaces.Box(0, 255, (36, 36, 3), dtype=np.uint8), BOX_ACT, "non-image"),
        (spaces.Discrete(4), BOX_ACT, "Box observation spaces"),
    ],
)
def test_unsupported_spaces(algo, observation_space, action_space, message):
    with pytest.raises(ValueError, match=message):
        algo("MlpPolicy", DummyVecEnv([lambda: SpaceEnv(observation_space, action_space)]))


@pytest.mark.parametrize("sigma", [0.0, -0.1, math.nan, math.inf])
def test_bad_sigma(algo, sigma):
    with pytest.raises(ValueError, match="sigma must be a finite number > 0"):
        algo("MlpPolicy", ENV_ID, sigma=sigma)


def test_bad_sigma_schedule(annealed_algo):
    with pytest.raises(ValueError, match="sigma must be a finite number > 0"):
        annealed_algo("MlpPolicy", ENV_ID, sigma=lambda progress: -1.0)


def test_bad_sigma_type(algo):
    with pytest.raises(TypeError, match="sigma must be a float or a Schedule"):
        algo("MlpPolicy", ENV_ID, sigma="0.1")


@pytest.mark.parametrize("learning_rate", [0.0, math.nan, -1.0])
def test_bad_learning_rate(learning_rate):
    with pytest.raises(ValueError, match="learning_rate must be a finite number > 0"):
        ZerothOrder("MlpPolicy", ENV_ID, learning_rate=learning_rate)


@pytest.mark.parametrize(
    "name, value", [("n_eval_episodes", 0), ("n_eval_episodes", 1.5), ("stats_window_size", 0), ("n_center_episodes", -1)]
)
def test_bad_counts(algo, name, value):
    with pytest.raises(ValueError, match=f"{name} must be an int >= "):
        algo("MlpPolicy", ENV_ID, **{name: value})


@pytest.mark.parametrize("n_perturbations", [0, -3, 2.0])
def test_bad_population_size(n_perturbations):
    with pytest.raises(ValueError, match="n_perturbations must be an int >= 1"):
        PopulationES("MlpPolicy", ENV_ID, n_perturbations=n_perturbations)


def test_bad_policy_kwargs(algo):
    with pytest.raises(ValueError, match="activation_fn must be one of"):
        algo("MlpPolicy", ENV_ID, policy_kwargs=dict(activation_fn=nn.GELU))
    with pytest.raises(ValueError, match="net_arch must be a list of positive ints"):
        algo("MlpPolicy", ENV_ID, policy_kwargs=dict(net_arch=[0]))
    with pytest.raises(ValueError, match="Policy CnnPolicy unknown"):
        algo("CnnPolicy", ENV_ID)


def test_bad_total_timesteps(algo):
    with pytest.raises(ValueError, match="total_timesteps must be an int >= 1"):
        make_model(algo).learn(0)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(decay=1.0), "decay must be a float in the open interval"),
        (dict(decay=0.0), "decay must be a float in the open interval"),
        (dict(decay=1.5), "decay must be a float in the open interval"),
        (dict(window=0), "window must be an int >= 1"),
        (dict(target=math.nan), "target must be a finite number"),
        (dict(min_ratio=0.0), "min_ratio must be a finite number > 0"),
        (dict(min_ratio=0.5, max_ratio=0.1), "the bounds are reversed"),
    ],
)
def test_bad_annealing(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SigmaAnnealingCallback(**kwargs)


@pytest.mark.parametrize("target, value", [("reward", math.nan), ("reward", math.inf), ("observation", math.nan)])
def test_non_finite_env_data_leaves_theta_unchanged(algo, target, value):
    """ARS 2.9.2 silently turns every parameter into NaN; we raise and keep theta of the iteration's start."""
    record = Recorder()
    env = DummyVecEnv([lambda: CorruptAfter(gym.make(ENV_ID), after=1_500, value=value, target=target)])
    model = make_model(algo, env=env, seed=0)
    with pytest.raises(NonFiniteError, match="NaN or infinite"):
        model.learn(100_000, callback=record)
    assert len(record.thetas) >= 2
    theta = model.policy.parameters_vector()
    assert np.isfinite(theta).all()
    np.testing.assert_array_equal(theta, record.thetas[-1])


def test_schedule_that_turns_bad_mid_training(annealed_algo):
    """A Schedule is checked at every iteration, not only at construction: the bad iteration never starts."""
    record = Recorder()
    model = make_model(annealed_algo, seed=0, sigma=lambda progress: 0.1 if progress > 0.5 else math.nan)
    with pytest.raises(ValueError, match=r"sigma \(schedule value at this progress\) must be a finite number > 0"):
        model.learn(4_000, callback=record)
    assert model.num_timesteps >= 2_000
    assert model.iteration == len(record.thetas) == len(record.factors) >= 1
    assert np.isfinite(model.policy.parameters_vector()).all()


def test_learning_rate_schedule_that_turns_negative():
    model = ZerothOrder("MlpPolicy", ENV_ID, sigma=0.1, learning_rate=lambda progress: progress - 0.5, seed=0)
    with pytest.raises(ValueError, match=r"learning_rate \(schedule value at this progress\) must be a finite number > 0"):
        model.learn(4_000)
    assert np.isfinite(model.policy.parameters_vector()).all()


def test_non_finite_reward_keeps_vec_normalize_statistics(algo):
    """VecNormalize sees the NaN before we do; its running statistics are restored with theta."""
    from stable_baselines3.common.vec_env import VecNormalize

    env = VecNormalize(DummyVecEnv([lambda: CorruptAfter(gym.make(ENV_ID), after=1_500)]))
    model = make_model(algo, env=env, seed=0)
    with pytest.raises(NonFiniteError):
        model.learn(100_000)
    assert np.isfinite(env.ret_rms.var).all() and np.isfinite(env.obs_rms.mean).all()
    assert env.obs_rms.count > 100


def test_learn_accepts_integral_float(algo):
    assert make_model(algo, seed=0).learn(1e3).num_timesteps >= 1_000


@pytest.mark.parametrize(
    "evaluator, evaluator_kwargs, message",
    [
        ("threads", {}, "evaluator must be one of 'auto', 'batched', 'vecenv', 'processes', 'ray'"),
        ("vecenv", {"n_workers": 2}, r"\['n_workers'\] are not accepted by evaluator='vecenv'"),
        ("batched", {"address": "auto"}, r"\['address'\] are not accepted by evaluator='batched'"),
        ("processes", {"n_workers": 0}, r"evaluator_kwargs\['n_workers'\] must be an int >= 1"),
        ("processes", {"envs_per_worker": 1.5}, r"evaluator_kwargs\['envs_per_worker'\] must be an int >= 1"),
        ("processes", {"env_factory": "LunarLander"}, r"evaluator_kwargs\['env_factory'\] must be a callable"),
        ("ray", {"address": 6379}, r"evaluator_kwargs\['address'\] must be a Ray address string or None"),
        ("ray", {"start_timeout": 0}, r"evaluator_kwargs\['start_timeout'\] must be a finite number > 0"),
    ],
)
def test_bad_evaluator_settings(algo, evaluator, evaluator_kwargs, message):
    with pytest.raises(ValueError, match=message):
        algo("MlpPolicy", ENV_ID, evaluator=evaluator, evaluator_kwargs=evaluator_kwargs)


def test_worker_evaluators_need_an_env_id_or_factory(algo):
    with pytest.raises(ValueError, match="pass env as an env id"):
        algo("MlpPolicy", DummyVecEnv([lambda: gym.make(ENV_ID)]), evaluator="processes")


def test_batched_evaluator_needs_reachable_envs(algo):
    from stable_baselines3.common.vec_env import SubprocVecEnv

    env = SubprocVecEnv([lambda: gym.make(ENV_ID)])
    try:
        with pytest.raises(ValueError, match='evaluator="batched" steps the envs of a DummyVecEnv'):
            algo("MlpPolicy", env, evaluator="batched")
    finally:
        env.close()
