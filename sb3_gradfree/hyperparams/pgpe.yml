# Presets of PGPE (sb3_gradfree.PGPE.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# EvoTorch's recipe for the env (linear policy on raw observations, radius 4.5, ClipUp step size 0.15 and max speed
# 0.3) with 50 candidates and common random numbers (the second search's best, benchmarks/configs/search-strategies-2.yml:
# first evaluation >= 200 after 300k-350k env steps), its step size decaying linearly to 0 over the budget and the max
# speed (None: twice the step size) with it (the third search, search-strategies-3.yml, 2M env steps on search seeds
# 100-102: finals 282.1, 279.2 and 283.8, every one of the 300 held-out episodes >= 200; with the constant step size
# 276.7, 236.7, 262.6 and 88.7 %). Benchmarked in benchmarks/configs/main.yml.

LunarLanderContinuous-v3:
  learning_rate: lin_0.15
  sigma: 1.06
  n_directions: 25
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.1
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: false}

# CartPole-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 50,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 7, finals 500.0, 500.0, 496.4;
# benchmarks/results/tune/CartPole-v1/pgpe.md). n_timesteps: the zoo's ARS budget for the env.
CartPole-v1:
  n_timesteps: 50000
  policy: MlpPolicy
  learning_rate: 0.342
  sigma: 0.0687
  n_directions: 8
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.113
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true

# Acrobot-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 200,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 14, finals -81.9, -93.1, -76.8;
# benchmarks/results/tune/Acrobot-v1/pgpe.md). n_timesteps: the zoo's ARS budget for the env.
Acrobot-v1:
  n_timesteps: 500000
  policy: LinearPolicy
  learning_rate: 0.418
  sigma: 0.69
  n_directions: 16
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.0576
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 2
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: true, normalize_obs: false}

# Pendulum-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 500,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 11, finals -195.0, -920.3, -216.6;
# benchmarks/results/tune/Pendulum-v1/pgpe.md). n_timesteps: the zoo's ARS budget for the env.
Pendulum-v1:
  n_timesteps: 2000000
  policy: MlpPolicy
  learning_rate: 0.353
  sigma: 0.0862
  n_directions: 16
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.189
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: false

# MountainCarContinuous-v0: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 21 Optuna trials of
# 500,000 env steps, each on one of search seeds [100, 101, 102, 104], the best rerun on every search seed [100, 101,
# 102, 103, 104, 105, 106, 107]; trial 12, finals 98.4, 94.7, 95.4, 93.9, 95.5, -0.2, 97.7, 95.3;
# benchmarks/results/tune/MountainCarContinuous-v0/pgpe.md). n_timesteps: the env's preset budget in configs/tune.yml.
MountainCarContinuous-v0:
  n_timesteps: 500000
  policy: LinearPolicy
  learning_rate: 0.0517
  sigma: 0.336
  n_directions: 25
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.193
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: true, normalize_obs: true}

# LunarLander-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 16 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 14,
# finals 274.1, 144.0, 279.1; benchmarks/results/tune/LunarLander-v3/pgpe.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
LunarLander-v3:
  n_timesteps: 2000000
  policy: LinearPolicy
  learning_rate: 0.22
  sigma: 0.532
  n_directions: 16
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.0263
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 2
  n_center_episodes: 0
  common_random_numbers: true
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true}

# Swimmer-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0,
# finals 352.1, 345.1, 350.5; benchmarks/results/tune/Swimmer-v5/pgpe.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Swimmer-v5:
  n_timesteps: 1000000
  policy: LinearPolicy
  learning_rate: 0.01
  sigma: 0.05
  n_directions: 8
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.1
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: false, zero_output: true}

# BipedalWalker-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 4,
# finals -62.3, -78.5, -87.4; benchmarks/results/tune/BipedalWalker-v3/pgpe.md). n_timesteps: the env's preset budget
# in configs/tune.yml.
BipedalWalker-v3:
  n_timesteps: 5000000
  policy: LinearPolicy
  learning_rate: 0.0247
  sigma: 0.139
  n_directions: 8
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.0621
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -0.1
  policy_kwargs: {bias: false, normalize_obs: false, zero_output: true}

# HalfCheetah-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 7 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 4,
# finals 2687.5, 1206.3, 941.4; benchmarks/results/tune/HalfCheetah-v5/pgpe.md). n_timesteps: the env's preset budget
# in configs/tune.yml.
HalfCheetah-v5:
  n_timesteps: 5000000
  policy: LinearPolicy
  learning_rate: 0.0435
  sigma: 0.197
  n_directions: 8
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.215
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true}

# Hopper-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env steps,
# each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0, finals
# 3080.7, 1819.7, 2609.1; benchmarks/results/tune/Hopper-v5/pgpe.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Hopper-v5:
  n_timesteps: 3000000
  policy: LinearPolicy
  learning_rate: 0.01
  sigma: 0.05
  n_directions: 8
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.1
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}

# Walker2d-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 5,
# finals 410.0, 296.2, 310.3; benchmarks/results/tune/Walker2d-v5/pgpe.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Walker2d-v5:
  n_timesteps: 5000000
  policy: MlpPolicy
  learning_rate: 0.0139
  sigma: 0.0624
  n_directions: 25
  max_speed: null
  momentum: 0.9
  stdev_learning_rate: 0.0215
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  noise_correlation: 0.0
  weight_decay: 0.0
  reward_offset: -1.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: true
    zero_output: true
