# Presets of ZerothOrder (see sb3_gradfree/hyperparams/__init__.py). Every option is spelled out, so that a preset
# does not change when a constructor default does.

# The seminar report's Algorithm 1 and reference run: one antithetic pair, sigma 0.5, alpha 0.01, one episode per
# candidate, hidden 128 (its rolling-average annealing is SigmaAnnealingCallback(3, 0.95, 100), a callback).
seminar-report:
  learning_rate: 0.01
  sigma: 0.5
  n_eval_episodes: 1
  n_directions: 1
  top_directions: null
  normalize_step: false
  fitness_shaping: none
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  policy_kwargs: {net_arch: [128], normalize_obs: false}

# LunarLanderContinuous-v3: the constructor defaults (tests/test_presets.py keeps them equal). Chosen by the preset
# search (benchmarks/search.py, benchmarks/results/search/), measured on 10 other seeds in benchmarks/results/REPORT.md.
LunarLanderContinuous-v3:
  learning_rate: 1.0
  sigma: 0.05
  n_eval_episodes: 2
  n_directions: 8
  top_directions: 4
  normalize_step: true
  fitness_shaping: none
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  policy_kwargs: {net_arch: [128], normalize_obs: true}

# CartPole-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 50,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 12, finals 500.0, 500.0, 500.0;
# benchmarks/results/tune/CartPole-v1/zeroth_order.md). n_timesteps: the zoo's ARS budget for the env.
CartPole-v1:
  n_timesteps: 50000
  policy: LinearPolicy
  learning_rate: 1.01
  sigma: 0.157
  n_eval_episodes: 1
  n_directions: 4
  top_directions: null
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true}

# Acrobot-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 200,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 20, finals -82.3, -81.8, -80.8;
# benchmarks/results/tune/Acrobot-v1/zeroth_order.md). n_timesteps: the zoo's ARS budget for the env.
Acrobot-v1:
  n_timesteps: 500000
  policy: LinearPolicy
  learning_rate: 0.788
  sigma: 0.326
  n_eval_episodes: 1
  n_directions: 4
  top_directions: null
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: true, normalize_obs: true}

# LunarLander-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 1,000,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 18, finals 266.1, 266.5, 265.8;
# benchmarks/results/tune/LunarLander-v3/zeroth_order.md). n_timesteps: the zoo's ARS budget for the env.
LunarLander-v3:
  n_timesteps: 2000000
  policy: LinearPolicy
  learning_rate: 1.61
  sigma: 0.974
  n_eval_episodes: 1
  n_directions: 16
  top_directions: null
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true}

# Pendulum-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 26 Optuna trials of 2,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 10,
# finals -166.4, -208.1, -169.7; benchmarks/results/tune/Pendulum-v1/zeroth_order-2000000steps.md), with sigma
# decaying linearly from the search's 0.711 to 0 over the run: on search seeds 100-104 it ended -192.3 +/- 12.4 (every
# seed above -211) against the constant sigma's -198.6 +/- 50.4 (configs/pendulum_schedules.yml,
# benchmarks/results/pendulum_schedules/SUMMARY.md). n_timesteps: the env's preset budget in configs/tune.yml.
Pendulum-v1:
  n_timesteps: 2000000
  policy: MlpPolicy
  learning_rate: 0.242
  sigma: lin_0.711
  n_eval_episodes: 1
  n_directions: 16
  top_directions: 4
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: true

# MountainCarContinuous-v0: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 66 Optuna trials of
# 500,000 env steps, each on one of search seeds [100, 101, 102, 103, 106, 107], the best rerun on every search seed
# [100, 101, 102, 103, 104, 105, 106, 107]; trial 64, finals 98.7, 98.6, 98.5, 98.1, 98.2, 98.5, 97.8, 98.5;
# benchmarks/results/tune/MountainCarContinuous-v0/zeroth_order.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
MountainCarContinuous-v0:
  n_timesteps: 500000
  policy: MlpPolicy
  learning_rate: 0.151
  sigma: 0.0858
  n_eval_episodes: 1
  n_directions: 4
  top_directions: 1
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true
    zero_output: true

# Swimmer-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 9,
# finals 359.3, 354.8, 356.7; benchmarks/results/tune/Swimmer-v5/zeroth_order.md), with twice its directions (8, the
# best 2 in the step) for RL Zoo's ARS budget of 2M env steps: on search seeds 100-104 it ended 356.1 +/- 2.5 against
# the search's 4 directions' 355.8 +/- 4.0 (configs/swimmer_schedules.yml, benchmarks/results/swimmer_schedules/
# SUMMARY.md), on the benchmark seeds 358.9 +/- 1.5 against 354.5 +/- 4.6; its worst seed of the ten 353.7, theirs
# 348.3. n_timesteps: the study's budget.
Swimmer-v5:
  n_timesteps: 2000000
  policy: LinearPolicy
  learning_rate: 0.442
  sigma: 0.349
  n_eval_episodes: 1
  n_directions: 8
  top_k: 2
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}

# HalfCheetah-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0,
# finals 1559.9, 3743.7, 2003.1; benchmarks/results/tune/HalfCheetah-v5/zeroth_order.md). n_timesteps: the env's
# preset budget in configs/tune.yml.
HalfCheetah-v5:
  n_timesteps: 5000000
  policy: LinearPolicy
  learning_rate: 1.33
  sigma: 0.03
  n_eval_episodes: 1
  n_directions: 32
  top_directions: 8
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}

# Hopper-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 3,
# finals 2995.6, 2510.9, 2909.3; benchmarks/results/tune/Hopper-v5/zeroth_order.md). n_timesteps: the env's preset
# budget in configs/tune.yml.
Hopper-v5:
  n_timesteps: 3000000
  policy: LinearPolicy
  learning_rate: 0.672
  sigma: 0.02
  n_eval_episodes: 1
  n_directions: 8
  top_directions: 4
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}

# Walker2d-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0,
# finals 578.2, 446.8, 376.3; benchmarks/results/tune/Walker2d-v5/zeroth_order.md). n_timesteps: the env's preset
# budget in configs/tune.yml.
Walker2d-v5:
  n_timesteps: 5000000
  policy: LinearPolicy
  learning_rate: 2.4
  sigma: 0.025
  n_eval_episodes: 1
  n_directions: 32
  top_directions: null
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}

# BipedalWalker-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000
# env steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial
# 2, finals -79.4, -43.5, 169.9; benchmarks/results/tune/BipedalWalker-v3/zeroth_order.md). n_timesteps: the env's
# preset budget in configs/tune.yml.
BipedalWalker-v3:
  n_timesteps: 5000000
  policy: LinearPolicy
  learning_rate: 0.343
  sigma: 0.202
  n_eval_episodes: 1
  n_directions: 4
  top_directions: 2
  normalize_step: true
  fitness_shaping: none
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -0.1
  policy_kwargs: {bias: false, normalize_obs: false, zero_output: true}

# Ant-v5: RL Zoo's ARS settings for Ant-v4 (hyperparams/ars.yml: linear policy on normalised observations from zero,
# 60 directions, the best 20, delta_std 0.025, step 0.015, which is learning_rate 2 * 0.015 / 0.025 = 1.2 here; the
# alive bonus removed in training), for 20M of the zoo's 75M env steps. No search chose them: search seed 100 reached
# 3473.6 after 10M, still rising (benchmarks/configs/ant_probe.yml); on the 5 benchmark seeds 2 of 5 reach the ARS
# paper's 3580 after 15M, 4 of 5 after 20M (benchmarks/configs/suite.yml's Ant-v5 runs).
Ant-v5:
  n_timesteps: 20000000
  policy: LinearPolicy
  n_directions: 60
  top_k: 20
  learning_rate: 1.2
  sigma: 0.025
  normalize_step: true
  fitness_shaping: none
  n_eval_episodes: 1
  reward_offset: -1.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}
