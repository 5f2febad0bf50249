# Presets of PopulationES (see sb3_gradfree/hyperparams/__init__.py). Every option is spelled out, so that a preset
# does not change when a constructor default does.

# The seminar report's Algorithm 2: the best of 10 perturbations, sigma 0.5, one episode per candidate, hidden 128,
# no elitism.
seminar-report:
  n_perturbations: 10
  sigma: 0.5
  n_eval_episodes: 1
  elitism: false
  top_k: 1
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  policy_kwargs: {net_arch: [128], normalize_obs: false}

# LunarLanderContinuous-v3: the constructor defaults (tests/test_presets.py keeps them equal). Chosen by the preset
# search (benchmarks/search.py, benchmarks/results/search/), measured on 10 other seeds in benchmarks/results/REPORT.md.
LunarLanderContinuous-v3:
  n_perturbations: 16
  sigma: 0.05
  n_eval_episodes: 3
  elitism: true
  top_k: 4
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  policy_kwargs: {net_arch: [128], normalize_obs: true}

# CartPole-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 50,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 7, finals 500.0, 493.4, 500.0;
# benchmarks/results/tune/CartPole-v1/population_es.md). n_timesteps: the zoo's ARS budget for the env.
CartPole-v1:
  n_timesteps: 50000
  policy: MlpPolicy
  n_perturbations: 64
  sigma: 0.418
  n_eval_episodes: 2
  elitism: false
  top_k: 2
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: true

# Acrobot-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 200,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 20, finals -79.3, -75.7, -77.2;
# benchmarks/results/tune/Acrobot-v1/population_es.md). n_timesteps: the zoo's ARS budget for the env.
Acrobot-v1:
  n_timesteps: 500000
  policy: MlpPolicy
  n_perturbations: 32
  sigma: 0.234
  n_eval_episodes: 1
  elitism: false
  top_k: 2
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: false

# LunarLander-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 1,000,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 20, finals 261.4, 261.4, 276.6;
# benchmarks/results/tune/LunarLander-v3/population_es.md). n_timesteps: the zoo's ARS budget for the env.
LunarLander-v3:
  n_timesteps: 2000000
  policy: LinearPolicy
  n_perturbations: 16
  sigma: 0.196
  n_eval_episodes: 3
  elitism: false
  top_k: 4
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true}

# Pendulum-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 2,000,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 9, finals -227.9, -256.4, -310.0;
# benchmarks/results/tune/Pendulum-v1/population_es-2000000steps.md). n_timesteps: the zoo's ARS budget for the env.
Pendulum-v1:
  n_timesteps: 2000000
  policy: MlpPolicy
  n_perturbations: 8
  sigma: 0.456
  n_eval_episodes: 1
  elitism: false
  top_k: 4
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: true

# MountainCarContinuous-v0: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 41 Optuna trials of
# 500,000 env steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102,
# 103, 104, 105, 106, 107]; trial 30, finals 99.1, -0.0, 89.1, -0.2, 99.0, -0.3, 99.0, 89.2;
# benchmarks/results/tune/MountainCarContinuous-v0/population_es.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
MountainCarContinuous-v0:
  n_timesteps: 500000
  policy: LinearPolicy
  n_perturbations: 16
  sigma: 0.0406
  n_eval_episodes: 1
  elitism: true
  top_k: 4
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true}

# Swimmer-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 9,
# finals 352.9, 258.0, 351.0; benchmarks/results/tune/Swimmer-v5/population_es.md). n_timesteps: the env's preset
# budget in configs/tune.yml.
Swimmer-v5:
  n_timesteps: 1000000
  policy: LinearPolicy
  n_perturbations: 8
  sigma: 0.174
  n_eval_episodes: 1
  elitism: false
  top_k: 4
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: true, normalize_obs: false, zero_output: true}

# HalfCheetah-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0,
# finals 2473.6, 3440.4, 1991.7; benchmarks/results/tune/HalfCheetah-v5/population_es.md). n_timesteps: the env's
# preset budget in configs/tune.yml.
HalfCheetah-v5:
  n_timesteps: 5000000
  policy: LinearPolicy
  n_perturbations: 64
  sigma: 0.03
  n_eval_episodes: 1
  elitism: false
  top_k: 4
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}

# Hopper-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 2,
# finals 2381.7, 2712.0, 2236.9; benchmarks/results/tune/Hopper-v5/population_es.md). n_timesteps: the env's preset
# budget in configs/tune.yml.
Hopper-v5:
  n_timesteps: 3000000
  policy: MlpPolicy
  n_perturbations: 64
  sigma: 0.114
  n_eval_episodes: 3
  elitism: true
  top_k: 4
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: true
    zero_output: true

# Walker2d-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 10 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 2,
# finals 1119.7, 1474.2, 1670.6; benchmarks/results/tune/Walker2d-v5/population_es.md). n_timesteps: the env's preset
# budget in configs/tune.yml.
Walker2d-v5:
  n_timesteps: 5000000
  policy: MlpPolicy
  n_perturbations: 64
  sigma: 0.114
  n_eval_episodes: 3
  elitism: true
  top_k: 4
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: true
    zero_output: true

# BipedalWalker-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 11 Optuna trials of 1,000,000
# env steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial
# 5, finals -89.0, -77.2, -88.5; benchmarks/results/tune/BipedalWalker-v3/population_es.md). n_timesteps: the env's
# preset budget in configs/tune.yml.
BipedalWalker-v3:
  n_timesteps: 5000000
  policy: MlpPolicy
  n_perturbations: 32
  sigma: 0.0489
  n_eval_episodes: 1
  elitism: false
  top_k: 8
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -0.1
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true
    zero_output: true
