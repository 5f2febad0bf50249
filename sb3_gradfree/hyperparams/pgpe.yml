# Presets of PGPE (sb3_gradfree.PGPE.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# EvoTorch's recipe for the env (linear policy on raw observations, radius 4.5, ClipUp max speed 0.3 and step size
# 0.15) with 50 candidates and common random numbers: the best of the second search on search seeds 100 and 101
# (benchmarks/configs/search-strategies-2.yml, pgpe-lin-raw-d25: finals 278.8 and 279.9 after 1.5M env steps, first
# evaluation >= 200 after 350k and 300k steps). Benchmarked in benchmarks/configs/main.yml.

LunarLanderContinuous-v3:
  learning_rate: 0.15
  sigma: 1.06
  n_directions: 25
  max_speed: 0.3
  momentum: 0.9
  stdev_learning_rate: 0.1
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: false}
