# Presets of PGPE (sb3_gradfree.PGPE.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# Provisional: EvoTorch's recipe for the env (linear policy on raw observations, radius 4.5, ClipUp max speed 0.3 and
# step size 0.15) with 100 candidates and common random numbers, the best of a first search on 2 search seeds
# (benchmarks/configs/search-strategies.yml: final 266.7 and 251.1 after 1M steps); not yet benchmarked.

LunarLanderContinuous-v3:
  learning_rate: 0.15
  sigma: 1.06
  n_directions: 50
  max_speed: 0.3
  momentum: 0.9
  stdev_learning_rate: 0.1
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: false}
