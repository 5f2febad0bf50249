"""The policies: LinearPolicy beside MlpPolicy, in training, in SB3's predict and in save/load."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from sb3_gradfree import LinearPolicy, MlpPolicy, PopulationES, ZerothOrder
from tests.conftest import ENV_ID, fast_kwargs


def linear_model(algo, env=ENV_ID, bias=True, **kwargs):
    kwargs = {**fast_kwargs(algo), **kwargs}
    return algo("LinearPolicy", env, policy_kwargs={"bias": bias, "normalize_obs": True}, **kwargs)


@pytest.mark.parametrize("bias", [True, False])
def test_linear_policy_trains_and_saves(algo, bias, tmp_path):
    model = linear_model(algo, bias=bias, seed=0)
    assert isinstance(model.policy, LinearPolicy)
    assert model.policy.layer_sizes == [8, 2]
    assert model.policy.n_params == 8 * 2 + 2 * bias
    theta = model.policy.parameters_vector()
    model.learn(1_500)
    assert not np.array_equal(model.policy.parameters_vector(), theta)
    model.save(tmp_path / "model.zip")
    loaded = algo.load(tmp_path / "model.zip")
    assert isinstance(loaded.policy, LinearPolicy) and loaded.policy.bias is bias
    obs = np.stack([gym.make(ENV_ID).observation_space.sample() for _ in range(10)])
    np.testing.assert_array_equal(loaded.predict(obs)[0], model.predict(obs)[0])


def test_linear_policy_is_the_mlp_without_hidden_layer():
    """Same parameters, same training: LinearPolicy is MlpPolicy with ``net_arch=[]``."""
    mlp = ZerothOrder("MlpPolicy", ENV_ID, policy_kwargs={"net_arch": []}, seed=4).learn(2_000)
    linear = ZerothOrder("LinearPolicy", ENV_ID, seed=4).learn(2_000)
    assert type(mlp.policy) is MlpPolicy
    np.testing.assert_array_equal(mlp.policy.parameters_vector(), linear.policy.parameters_vector())


def test_no_bias_on_worker_processes_equals_in_process():
    kwargs = dict(n_directions=2, top_k=None, sigma=0.1, seed=5)
    here = ZerothOrder("LinearPolicy", ENV_ID, policy_kwargs={"bias": False}, **kwargs).learn(2_000)
    workers = ZerothOrder(
        "LinearPolicy",
        ENV_ID,
        policy_kwargs={"bias": False},
        evaluator="processes",
        evaluator_kwargs={"n_workers": 2},
        **kwargs,
    ).learn(2_000)
    workers.close()
    np.testing.assert_array_equal(here.policy.parameters_vector(), workers.policy.parameters_vector())


@pytest.mark.parametrize(
    ("policy_kwargs", "match"),
    [({"net_arch": [64]}, "LinearPolicy has no hidden layer: net_arch"), ({"bias": 1}, "bias must be True or False")],
)
def test_bad_linear_policy_kwargs(policy_kwargs, match):
    with pytest.raises(ValueError, match=match):
        PopulationES("LinearPolicy", ENV_ID, policy_kwargs=policy_kwargs)


@pytest.mark.parametrize("policy", ["MlpPolicy", "LinearPolicy"])
def test_zero_output_starts_every_seed_from_the_zero_action_and_saves(algo, policy, tmp_path):
    """``zero_output``: the output layer starts at zero (the midpoint action for every observation and seed, where the
    default starts elsewhere), and a trained and saved model keeps the setting."""
    obs = np.stack([gym.make(ENV_ID).observation_space.sample() for _ in range(10)])
    kwargs = {**fast_kwargs(algo), "policy_kwargs": {"zero_output": True}}
    models = [algo(policy, ENV_ID, seed=seed, **kwargs) for seed in (0, 1)]
    for model in models:
        np.testing.assert_array_equal(model.predict(obs, deterministic=True)[0], np.zeros((10, 2), dtype=np.float32))
    assert not np.array_equal(algo(policy, ENV_ID, seed=0).predict(obs)[0], np.zeros((10, 2), dtype=np.float32))
    models[0].learn(1_500)
    models[0].save(tmp_path / "model.zip")
    loaded = algo.load(tmp_path / "model.zip")
    assert loaded.policy.zero_output is True
    np.testing.assert_array_equal(loaded.predict(obs)[0], models[0].predict(obs)[0])
    with pytest.raises(ValueError, match="zero_output must be True or False, got 1"):
        algo(policy, ENV_ID, policy_kwargs={"zero_output": 1})
