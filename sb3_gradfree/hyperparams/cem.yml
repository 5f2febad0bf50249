# Presets of CEM (sb3_gradfree.CEM.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# The best CEM of the third search (benchmarks/configs/search-strategies-3.yml, cem-p64-en0.01: finals 270.4, 229.8
# and 232.6 after 2M env steps on search seeds 100-102). Benchmarked in benchmarks/results/REPORT.md (main
# comparison): 10 of 10 seeds end >= 200.

LunarLanderContinuous-v3:
  n_perturbations: 64
  sigma: 0.5
  elite_fraction: 0.25
  extra_noise: 0.01
  elite_weights: equal
  n_eval_episodes: 1
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: true}

# CartPole-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 50,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 0, finals 500.0, 462.8, 500.0;
# benchmarks/results/tune/CartPole-v1/cem.md). n_timesteps: the zoo's ARS budget for the env.
CartPole-v1:
  n_timesteps: 50000
  policy: LinearPolicy
  n_perturbations: 32
  sigma: 0.542
  elite_fraction: 0.269
  extra_noise: 0.0075
  elite_weights: equal
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: false}

# Acrobot-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 200,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 17, finals -83.4, -150.6, -121.2;
# benchmarks/results/tune/Acrobot-v1/cem.md). n_timesteps: the zoo's ARS budget for the env.
Acrobot-v1:
  n_timesteps: 500000
  policy: MlpPolicy
  n_perturbations: 64
  sigma: 0.0806
  elite_fraction: 0.207
  extra_noise: 0.00896
  elite_weights: equal
  n_eval_episodes: 2
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: false

# Pendulum-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 500,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 14, finals -599.7, -260.1, -1374.5;
# benchmarks/results/tune/Pendulum-v1/cem.md). n_timesteps: the zoo's ARS budget for the env.
Pendulum-v1:
  n_timesteps: 2000000
  policy: MlpPolicy
  n_perturbations: 16
  sigma: 0.201
  elite_fraction: 0.338
  extra_noise: 0.00233
  elite_weights: equal
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: false

# MountainCarContinuous-v0: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 21 Optuna trials of
# 500,000 env steps, each on one of search seeds [100, 101, 102, 104], the best rerun on every search seed [100, 101,
# 102, 103, 104, 105, 106, 107]; trial 6, finals 97.7, 98.4, 98.3, 98.5, 98.3, 98.5, 98.8, 98.4;
# benchmarks/results/tune/MountainCarContinuous-v0/cem.md). n_timesteps: the env's preset budget in configs/tune.yml.
MountainCarContinuous-v0:
  n_timesteps: 500000
  policy: MlpPolicy
  n_perturbations: 16
  sigma: 0.189
  elite_fraction: 0.188
  extra_noise: 0.00108
  elite_weights: equal
  n_eval_episodes: 2
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true

# LunarLander-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 7 Optuna trials of 1,000,000 env
# steps on search seeds [100, 101, 102], the best rerun on every search seed; trial 6, finals 198.8, 262.8, 36.8;
# benchmarks/results/tune/LunarLander-v3/cem.md). n_timesteps: the env's preset budget in configs/tune.yml.
LunarLander-v3:
  n_timesteps: 2000000
  policy: LinearPolicy
  n_perturbations: 64
  sigma: 0.5
  elite_fraction: 0.25
  extra_noise: 0.01
  elite_weights: equal
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: true, normalize_obs: true}

# Swimmer-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 1,
# finals 356.5, 255.3, 342.0; benchmarks/results/tune/Swimmer-v5/cem.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Swimmer-v5:
  n_timesteps: 1000000
  policy: LinearPolicy
  n_perturbations: 32
  sigma: 0.542
  elite_fraction: 0.269
  extra_noise: 0.0075
  elite_weights: equal
  n_eval_episodes: 3
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: false}

# BipedalWalker-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 1,
# finals 203.7, -76.9, -92.9; benchmarks/results/tune/BipedalWalker-v3/cem.md). n_timesteps: the env's preset budget
# in configs/tune.yml.
BipedalWalker-v3:
  n_timesteps: 5000000
  policy: LinearPolicy
  n_perturbations: 16
  sigma: 0.202
  elite_fraction: 0.25
  extra_noise: 0.01
  elite_weights: equal
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -0.1
  policy_kwargs: {bias: false, normalize_obs: false, zero_output: true}

# HalfCheetah-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 1,
# finals 682.7, 650.5, 412.5; benchmarks/results/tune/HalfCheetah-v5/cem.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
HalfCheetah-v5:
  n_timesteps: 5000000
  policy: LinearPolicy
  n_perturbations: 32
  sigma: 0.542
  elite_fraction: 0.269
  extra_noise: 0.0075
  elite_weights: equal
  n_eval_episodes: 3
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: false}

# Hopper-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env steps,
# each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 3, finals
# 2859.1, 2311.8, 2971.7; benchmarks/results/tune/Hopper-v5/cem.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Hopper-v5:
  n_timesteps: 3000000
  policy: MlpPolicy
  n_perturbations: 16
  sigma: 0.165
  elite_fraction: 0.396
  extra_noise: 0.00127
  elite_weights: equal
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true

# Walker2d-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 3,
# finals 942.7, 385.0, 400.6; benchmarks/results/tune/Walker2d-v5/cem.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Walker2d-v5:
  n_timesteps: 5000000
  policy: MlpPolicy
  n_perturbations: 16
  sigma: 0.165
  elite_fraction: 0.396
  extra_noise: 0.00127
  elite_weights: equal
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true
