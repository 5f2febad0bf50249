"""The algorithms run on the real envs, with SB3's VecEnvs, and count every env step exactly."""

from __future__ import annotations

from collections import deque
from itertools import pairwise

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize

from sb3_gradfree import MlpPolicy, PopulationES, ZerothOrder
from tests.conftest import ENV_ID, Recorder, make_model


def test_run(algo):
    model = make_model(algo, seed=0).learn(2_000)
    assert model.num_timesteps >= 2_000
    assert model.iteration >= 1
    mean, _ = evaluate_policy(model, model.get_env(), n_eval_episodes=2)
    assert np.isfinite(mean)


def test_default_network(algo):
    """The seed's 8 -> 128 -> 2 MLP, or the algorithm's own default (a linear policy: 8 * 2 weights and 2 biases)."""
    model = algo("MlpPolicy", ENV_ID)
    linear = algo.default_policy_kwargs.get("net_arch") == []
    assert model.policy.layer_sizes == ([8, 2] if linear else [8, 128, 2])
    assert model.policy.n_params == (18 if linear else 1_410)
    assert isinstance(model.policy, MlpPolicy)
    assert algo("MlpPolicy", ENV_ID, policy_kwargs={"net_arch": [128]}).policy.n_params == 1_410


@pytest.mark.parametrize("env_id", ["LunarLander-v3", "Pendulum-v1"])
def test_other_action_spaces(algo, env_id):
    """Discrete actions (argmax of the outputs) and a Box that is not [-1, 1] (Pendulum: [-2, 2])."""
    model = make_model(algo, env=env_id, seed=1).learn(1_000)
    env = gym.make(env_id)
    obs, _ = env.reset(seed=0)
    action, _ = model.predict(obs)
    assert env.action_space.contains(action)


@pytest.mark.parametrize("env_id", ["LunarLanderContinuous-v3", "LunarLander-v3", "Pendulum-v1", "CartPole-v1"])
@pytest.mark.parametrize(
    ("policy", "policy_kwargs"),
    [("MlpPolicy", {}), ("MlpPolicy", {"bias": False}), ("LinearPolicy", {}), ("LinearPolicy", {"bias": False})],
)
def test_batched_forward_matches_predict(env_id, policy, policy_kwargs):
    """The numpy forward pass used in training computes the same actions as SB3's ``predict``."""
    model = PopulationES(policy, env_id, policy_kwargs=policy_kwargs, seed=3)
    theta = np.random.default_rng(0).standard_normal(model.policy.n_params).astype(np.float32)
    model.policy.load_parameters_vector(theta)  # nonzero biases (torch initialises them near zero)
    env = gym.make(env_id)
    env.observation_space.seed(0)  # the same observations every run
    obs = np.stack([env.observation_space.sample() for _ in range(64)])
    forward = model.policy.batched_forward()
    params = np.repeat(theta[None], len(obs), axis=0)
    batched = forward(obs, forward.bind(params))
    predicted, _ = model.predict(obs, deterministic=True)
    if isinstance(env.action_space, gym.spaces.Discrete):
        np.testing.assert_array_equal(batched, predicted)
    else:
        np.testing.assert_allclose(batched, predicted, rtol=1e-5, atol=1e-5)


def test_batched_forward_uses_one_parameter_vector_per_row():
    model = PopulationES("MlpPolicy", ENV_ID, seed=3)
    forward = model.policy.batched_forward()
    obs = np.random.default_rng(0).standard_normal((2, 8)).astype(np.float32)
    theta = model.policy.parameters_vector()
    params = np.stack([theta, theta + 0.5])
    both = forward(obs, forward.bind(params))
    alone = forward(obs[1:], forward.bind(params[1:]))
    np.testing.assert_array_equal(both[1:], alone)
    assert not np.allclose(both[0], alone[0])


@pytest.mark.parametrize("vec_env_cls", [DummyVecEnv, SubprocVecEnv])
def test_exact_timestep_accounting_with_several_envs(algo, vec_env_cls):
    """With K envs, only steps of candidate episodes count: num_timesteps == sum of the episode lengths."""
    env = make_vec_env(ENV_ID, n_envs=3, seed=0, vec_env_cls=vec_env_cls)
    model = make_model(algo, env=env, seed=0, n_eval_episodes=2, stats_window_size=10_000)
    model.learn(3_000)
    assert len(model.ep_info_buffer) == model.iteration * model.n_candidates * 2
    assert model.num_timesteps == sum(episode["l"] for episode in model.ep_info_buffer)
    env.close()


def test_single_env_callback_calls_equal_timesteps(algo):
    from stable_baselines3.common.callbacks import BaseCallback

    class Count(BaseCallback):
        def _on_step(self) -> bool:
            return True

    callback = Count()
    model = make_model(algo, seed=0).learn(2_000, callback=callback)
    assert callback.n_calls == model.num_timesteps


def test_stats_window_size(algo):
    model = make_model(algo, seed=0, stats_window_size=3).learn(2_000)
    assert isinstance(model.ep_info_buffer, deque)
    assert model.ep_info_buffer.maxlen == 3
    assert len(model.ep_info_buffer) == 3


def test_center_episodes_are_evaluated_and_counted(algo):
    model = make_model(algo, seed=0, n_center_episodes=2, stats_window_size=10_000).learn(1_000)
    assert len(model.ep_info_buffer) == model.iteration * (model.n_candidates * model.n_eval_episodes + 2)
    assert model.num_timesteps == sum(episode["l"] for episode in model.ep_info_buffer)


def test_vec_normalize(algo):
    env = VecNormalize(make_vec_env(ENV_ID, n_envs=2, seed=0))
    model = make_model(algo, env=env, seed=0).learn(2_000)
    assert env.obs_rms.count > 1_000
    env.training = False
    mean, _ = evaluate_policy(model, env, n_eval_episodes=2)
    assert np.isfinite(mean)


def test_set_env_and_seed(algo):
    model = make_model(algo, seed=0).learn(1_000)
    new_env = make_vec_env(ENV_ID, n_envs=1, seed=5)
    model.set_env(new_env)
    model.set_random_seed(7)
    assert model.noise_seed == 7
    model.learn(1_000, reset_num_timesteps=False)
    assert model.get_env() is new_env
    assert model.num_timesteps >= 2_000


def test_schedules(annealed_algo):
    """``sigma`` and (ZerothOrder) ``learning_rate`` take SB3 schedules of the progress remaining."""
    algo = annealed_algo
    kwargs = dict(sigma=lambda progress: 0.05 + 0.1 * progress)
    if algo is ZerothOrder:
        kwargs["learning_rate"] = lambda progress: 0.001 * progress
    model = make_model(algo, seed=0, **kwargs)
    record = Recorder()
    model.learn(3_000, callback=record)
    sigmas = record.sigmas
    assert sigmas[0] == pytest.approx(0.15)
    assert all(later < earlier for earlier, later in pairwise(sigmas))
    assert sigmas[-1] >= 0.05


def test_public_names_load_on_first_use():
    import sb3_gradfree

    assert {name: getattr(sb3_gradfree, name).__name__ for name in ("PopulationES", "MlpPolicy")} == {
        "PopulationES": "PopulationES",
        "MlpPolicy": "MlpPolicy",
    }
    assert all(hasattr(sb3_gradfree, name) for name in sb3_gradfree.__all__) and set(sb3_gradfree.__all__) <= set(
        dir(sb3_gradfree)
    )
    with pytest.raises(AttributeError, match="has no attribute 'Nope'"):
        sb3_gradfree.Nope  # noqa: B018
