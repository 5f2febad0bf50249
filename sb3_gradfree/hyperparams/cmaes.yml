# Presets of CMAES (sb3_gradfree.CMAES.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# The best CMAES of the fourth search (benchmarks/configs/search-strategies-4.yml, cmaes-p24-m8: finals 269.5, 261.0
# and 261.6 after 2M env steps on search seeds 100-102, every held-out episode >= 200). Eight episodes per candidate
# instead of the third search's two (cmaes-p24-m2 there: 238.8, 270.8, 250.4; 7 of 10 main-comparison seeds ended
# >= 200): CMA's ranks, step size and covariance are then not misled by the episodes' noise. Benchmarked in
# benchmarks/results/REPORT.md (main comparison).

LunarLanderContinuous-v3:
  n_perturbations: 24
  sigma: 0.5
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 8
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: true}

# CartPole-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 50,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 3, finals 500.0, 500.0, 500.0;
# benchmarks/results/tune/CartPole-v1/cmaes.md). n_timesteps: the zoo's ARS budget for the env.
CartPole-v1:
  n_timesteps: 50000
  policy: MlpPolicy
  n_perturbations: 16
  sigma: 0.195
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true

# Acrobot-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 200,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 3, finals -75.7, -87.0, -84.0;
# benchmarks/results/tune/Acrobot-v1/cmaes.md). n_timesteps: the zoo's ARS budget for the env.
Acrobot-v1:
  n_timesteps: 500000
  policy: MlpPolicy
  n_perturbations: 16
  sigma: 0.195
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true

# Pendulum-v1: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 20 Optuna trials of 500,000 env steps
# on search seeds [100, 101, 102], the best rerun on every search seed; trial 1, finals -606.3, -804.3, -718.4;
# benchmarks/results/tune/Pendulum-v1/cmaes.md). n_timesteps: the zoo's ARS budget for the env.
Pendulum-v1:
  n_timesteps: 2000000
  policy: MlpPolicy
  n_perturbations: 8
  sigma: 0.53
  separable: true
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 2
  n_center_episodes: 0
  common_random_numbers: true
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: false

# MountainCarContinuous-v0: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 21 Optuna trials of
# 500,000 env steps, each on one of search seeds [100, 101, 102, 104], the best rerun on every search seed [100, 101,
# 102, 103, 104, 105, 106, 107]; trial 10, finals 98.6, 98.0, 98.2, 96.4, 97.9, -0.1, 98.1, 98.6;
# benchmarks/results/tune/MountainCarContinuous-v0/cmaes.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
MountainCarContinuous-v0:
  n_timesteps: 500000
  policy: MlpPolicy
  n_perturbations: 24
  sigma: 0.0503
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 2
  n_center_episodes: 0
  common_random_numbers: false
  reward_offset: 0.0
  policy_kwargs:
    net_arch: [64]
    normalize_obs: true

# LunarLander-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 4,
# finals 234.2, 265.6, 265.3; benchmarks/results/tune/LunarLander-v3/cmaes.md). n_timesteps: the env's preset budget
# in configs/tune.yml.
LunarLander-v3:
  n_timesteps: 2000000
  policy: LinearPolicy
  n_perturbations: 24
  sigma: 1.95
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: true
  reward_offset: 0.0
  policy_kwargs: {bias: true, normalize_obs: true}

# Swimmer-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0,
# finals 349.5, 355.2, 274.0; benchmarks/results/tune/Swimmer-v5/cmaes.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Swimmer-v5:
  n_timesteps: 1000000
  policy: LinearPolicy
  n_perturbations: 8
  sigma: 0.05
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: false, zero_output: true}

# BipedalWalker-v3: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 1,
# finals -81.2, -96.7, -98.0; benchmarks/results/tune/BipedalWalker-v3/cmaes.md). n_timesteps: the env's preset budget
# in configs/tune.yml.
BipedalWalker-v3:
  n_timesteps: 5000000
  policy: LinearPolicy
  n_perturbations: 8
  sigma: 0.202
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  reward_offset: -0.1
  policy_kwargs: {bias: false, normalize_obs: false, zero_output: true}

# HalfCheetah-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0,
# finals 2206.6, 2384.4, 2328.0; benchmarks/results/tune/HalfCheetah-v5/cmaes.md). n_timesteps: the env's preset
# budget in configs/tune.yml.
HalfCheetah-v5:
  n_timesteps: 5000000
  policy: LinearPolicy
  n_perturbations: 48
  sigma: 0.05
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  reward_offset: 0.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}

# Hopper-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env steps,
# each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 5, finals
# 3031.5, 2411.0, 1246.8; benchmarks/results/tune/Hopper-v5/cmaes.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Hopper-v5:
  n_timesteps: 3000000
  policy: MlpPolicy
  n_perturbations: 8
  sigma: 0.17
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  reward_offset: -1.0
  policy_kwargs:
    net_arch: [32]
    normalize_obs: true
    zero_output: true

# Walker2d-v5: the preset search's choice (benchmarks/tune.py, configs/tune.yml: 6 Optuna trials of 1,000,000 env
# steps, each on one of search seeds [100, 101, 102], the best rerun on every search seed [100, 101, 102]; trial 0,
# finals 1889.1, 627.2, 2197.4; benchmarks/results/tune/Walker2d-v5/cmaes.md). n_timesteps: the env's preset budget in
# configs/tune.yml.
Walker2d-v5:
  n_timesteps: 5000000
  policy: LinearPolicy
  n_perturbations: 48
  sigma: 0.05
  separable: false
  restarts: 0
  restart_patience: null
  restart_popsize_factor: 2.0
  n_eval_episodes: 1
  n_center_episodes: 0
  common_random_numbers: false
  reward_offset: -1.0
  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}
