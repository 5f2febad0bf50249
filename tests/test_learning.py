"""Learning regression: with a fixed seed and a fixed env-step budget, the shipped presets (the constructor defaults)
solve LunarLanderContinuous-v3, the seminar report's plain algorithms still clearly improve, and a linear policy learns
CartPole-v1 and MuJoCo's Swimmer-v5. All but CartPole-v1's take minutes: marked slow (CI runs them, `pytest -m slow`).

Deterministic (fixed seeds for the policy, the noise, the training envs and the evaluation envs), so it cannot flake;
a change that breaks solving or learning makes it fail.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.monitor import Monitor

from sb3_gradfree import ALGORITHMS, PopulationES, ZerothOrder
from tests.conftest import ENV_ID

SOLVED = 200.0
EVAL_SEED = 2_000_000
N_EVAL_EPISODES = 20
#: the benchmark's held-out protocol, for the presets' runs
N_HELD_OUT_EPISODES = 100

#: (seed, env-step budget) of each preset's run: the presets' own budget (2M env steps), at which every one of the
#: benchmark's 50 runs (benchmarks/results/main/, seeds 0-24, on four machines) ends with a held-out return >= 218
#: (the lowest: PopulationES's seed 21, 218.6, on the EPYC-4df9 machine).
#: Not a shorter budget: the runs are bit-identical on one machine, but numpy picks its float32 tanh (and OpenBLAS its
#: kernels) by the CPU's instruction set, so a seed's trajectory on one CPU model is not its trajectory on another
#: (README, "Reproducibility across machines"); at 500k env steps
#: ZerothOrder's seed 6 reached 262.6 on an Intel Xeon and 148.9 on an AMD EPYC, at 1M PopulationES's seed 5 259.4 and
#: 115.1 (this test's printouts). Measured on the AMD EPYC (100 held-out episodes): PopulationES 222.9, ZerothOrder 287.5.
PRESET_RUNS = {PopulationES: (5, 2_000_000), ZerothOrder: (6, 2_000_000)}
#: every other algorithm of the registry: its defaults, seed 0, 2M env steps (the budget of the benchmark's runs)
DEFAULT_RUN = (0, 2_000_000)

#: the seminar-report presets (every option off) with sigma 0.1 and 3 episodes, settings seen to learn (the report's
#: sigma 0.5 is too large). Measured here with seed 0: ZerothOrder -124.7 -> 66.0 after 150,052 steps; PopulationES
#: -124.7 -> 44.4 after 162,989 steps.
PLAIN_RUNS = {ZerothOrder: 150_000, PopulationES: 160_000}
MIN_IMPROVEMENT = 75.0


def held_out_return(model, env_id: str = ENV_ID, n_episodes: int = N_EVAL_EPISODES) -> float:
    env = Monitor(gym.make(env_id))
    env.reset(seed=EVAL_SEED)
    mean, _ = evaluate_policy(model, env, n_eval_episodes=n_episodes)
    return float(mean)


@pytest.mark.slow
@pytest.mark.timeout(1200)  # 2M env steps: 2.5 minutes on a fast machine here, 6 on a slow one
@pytest.mark.parametrize("algo", list(ALGORITHMS.values()), ids=lambda algo: algo.__name__)
def test_preset_solves(algo):
    seed, budget = PRESET_RUNS.get(algo, DEFAULT_RUN)
    model = algo("MlpPolicy", ENV_ID, seed=seed)
    model.learn(budget)
    after = held_out_return(model, n_episodes=N_HELD_OUT_EPISODES)
    print(f"{algo.__name__} preset: held-out return {after:.1f} after {model.num_timesteps} steps")
    assert after >= SOLVED


@pytest.mark.slow
@pytest.mark.parametrize("algo", list(PLAIN_RUNS), ids=lambda algo: algo.__name__)
def test_seed_algorithm_improves_clearly(algo):
    model = algo.from_preset("seminar-report", ENV_ID, seed=0, sigma=0.1, n_eval_episodes=3)
    before = held_out_return(model)
    model.learn(PLAIN_RUNS[algo])
    after = held_out_return(model)
    print(f"{algo.__name__}: held-out return {before:.1f} -> {after:.1f} after {model.num_timesteps} steps")
    assert np.isfinite(after)
    assert after >= before + MIN_IMPROVEMENT


#: beyond LunarLander, the general path: LinearPolicy with the constructor defaults on a classic-control task and on a
#: MuJoCo task, (algorithm, seed, env-step budget, held-out return it must reach). Measured here (20 held-out episodes
#: before -> after): CartPole-v1 48.6 -> 472.4 after 57,568 steps; Swimmer-v5 0.8 -> 34.5 after 160,000 steps.
OTHER_ENV_RUNS = {"CartPole-v1": (ZerothOrder, 0, 50_000, 400.0), "Swimmer-v5": (ZerothOrder, 0, 150_000, 25.0)}


@pytest.mark.parametrize("env_id", ["CartPole-v1", pytest.param("Swimmer-v5", marks=pytest.mark.slow)])  # CartPole: seconds
def test_other_envs_learn(env_id):
    algo, seed, budget, target = OTHER_ENV_RUNS[env_id]
    model = algo("LinearPolicy", env_id, seed=seed)
    before = held_out_return(model, env_id)
    model.learn(budget)
    after = held_out_return(model, env_id)
    print(f"{algo.__name__} on {env_id}: held-out return {before:.1f} -> {after:.1f} after {model.num_timesteps} steps")
    assert before < target <= after
