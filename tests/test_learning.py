"""Learning regression: with a fixed seed and a fixed env-step budget, each algorithm clearly improves its policy.

Deterministic (fixed seeds for the policy, the noise, the training envs and the evaluation envs), so it cannot flake;
a change that breaks learning makes it fail.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor

from sb3_gradfree import PopulationES, ZerothOrder
from tests.conftest import ENV_ID

#: settings seen to learn on this env (the seed's defaults do not: sigma 0.5 is too large). Measured here with seed 0:
#: ZerothOrder -124.7 -> 66.0 after 150,052 steps; PopulationES -124.7 -> 44.4 after 162,989 steps.
LEARNING_RUNS = {
    ZerothOrder: (dict(sigma=0.1, n_eval_episodes=3), 150_000),
    PopulationES: (dict(sigma=0.1, n_eval_episodes=3), 160_000),
}
MIN_IMPROVEMENT = 75.0
EVAL_SEED = 2_000_000
N_EVAL_EPISODES = 20


def held_out_return(model) -> float:
    env = Monitor(gym.make(ENV_ID))
    env.reset(seed=EVAL_SEED)
    mean, _ = evaluate_policy(model, env, n_eval_episodes=N_EVAL_EPISODES)
    return float(mean)


@pytest.mark.slow
@pytest.mark.parametrize("algo", list(LEARNING_RUNS), ids=lambda algo: algo.__name__)
def test_improves_clearly(algo):
    kwargs, budget = LEARNING_RUNS[algo]
    model = algo("MlpPolicy", ENV_ID, seed=0, **kwargs)
    before = held_out_return(model)
    model.learn(budget)
    after = held_out_return(model)
    print(f"{algo.__name__}: held-out return {before:.1f} -> {after:.1f} after {model.num_timesteps} steps")
    assert np.isfinite(after)
    assert after >= before + MIN_IMPROVEMENT
