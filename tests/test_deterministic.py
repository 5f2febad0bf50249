"""The same seed gives bit-identical parameters and predictions; different seeds differ."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_util import make_vec_env

from tests.conftest import ENV_ID, make_model


@pytest.mark.parametrize("n_envs", [1, 3])
def test_deterministic(algo, n_envs):
    obs = np.stack([gym.make(ENV_ID).observation_space.sample() for _ in range(10)])
    thetas, actions = [], []
    for seed in (3, 3, 4):
        model = make_model(algo, env=make_vec_env(ENV_ID, n_envs=n_envs), seed=seed).learn(3_000)
        thetas.append(model.policy.parameters_vector())
        actions.append(model.predict(obs)[0])
    assert thetas[0].tobytes() == thetas[1].tobytes()
    np.testing.assert_array_equal(actions[0], actions[1])
    assert not np.array_equal(thetas[0], thetas[2])
