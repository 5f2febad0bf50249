# RL Zoo's published numbers for sb3-contrib ARS: one trained agent per env, its deterministic policy evaluated for
# about 150k env steps (mean and std over those episodes). Source: DLR-RM/rl-baselines3-zoo, benchmark.md (commit
# 0088472b8cb622732bdbc4aa3d0d0abde86c67ed), rows "ars"; the zoo ran MuJoCo v3 and LunarLanderContinuous-v2 (the suite runs
# v5 and v3). The zoo publishes no ARS row for LunarLander and BipedalWalker.
# n_timesteps: the zoo's ars.yml budget (benchmark.md's budget column rounds HalfCheetah's 1.25e7 to 12M).
source: https://github.com/DLR-RM/rl-baselines3-zoo/blob/master/benchmark.md
envs:
  CartPole-v1: {zoo_env: CartPole-v1, mean: 500.0, std: 0.0, n_timesteps: 50000}
  Acrobot-v1: {zoo_env: Acrobot-v1, mean: -82.884, std: 23.825, n_timesteps: 500000}
  MountainCarContinuous-v0: {zoo_env: MountainCarContinuous-v0, mean: 96.672, std: 0.784, n_timesteps: 500000}
  Pendulum-v1: {zoo_env: Pendulum-v1, mean: -212.540, std: 160.444, n_timesteps: 2000000}
  LunarLanderContinuous-v3: {zoo_env: LunarLanderContinuous-v2, mean: 167.959, std: 147.071, n_timesteps: 2000000}
  Swimmer-v5: {zoo_env: Swimmer-v3, mean: 355.267, std: 12.796, n_timesteps: 2000000}
  Hopper-v5: {zoo_env: Hopper-v3, mean: 3343.919, std: 5.730, n_timesteps: 7000000}
  HalfCheetah-v5: {zoo_env: HalfCheetah-v3, mean: 4815.192, std: 1340.752, n_timesteps: 12500000}
  Walker2d-v5: {zoo_env: Walker2d-v3, mean: 2993.582, std: 166.289, n_timesteps: 75000000}
