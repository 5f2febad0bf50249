from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from sb3_gradfree import PopulationES, ZerothOrder

ENV_ID = "LunarLanderContinuous-v3"
ALGOS = [ZerothOrder, PopulationES]
#: small, fast settings: 2 candidates for PopulationES keep the tests short
FAST_KWARGS = {ZerothOrder: dict(sigma=0.1), PopulationES: dict(sigma=0.1, n_perturbations=2)}


def make_model(algo, env=ENV_ID, **kwargs):
    return algo("MlpPolicy", env, **{**FAST_KWARGS[algo], **kwargs})


@pytest.fixture(params=ALGOS, ids=lambda algo: algo.__name__)
def algo(request):
    return request.param


class CorruptAfter(gym.Wrapper):
    """The real env, but from its ``after``-th step on the reward (or observation) is replaced by ``value``."""

    def __init__(self, env: gym.Env, after: int, value: float = float("nan"), target: str = "reward") -> None:
        super().__init__(env)
        self.after, self.value, self.target, self.steps = after, value, target, 0

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.steps += 1
        if self.steps >= self.after:
            if self.target == "reward":
                reward = self.value
            else:
                obs = np.full_like(obs, self.value)
        return obs, reward, terminated, truncated, info
