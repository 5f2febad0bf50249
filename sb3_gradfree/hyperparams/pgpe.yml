# Presets of PGPE (sb3_gradfree.PGPE.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# Provisional: chosen from a first search (benchmarks/configs/search-strategies.yml), not yet benchmarked on the
# benchmark seeds.

LunarLanderContinuous-v3:
  learning_rate: 0.01
  sigma: 0.1
  n_directions: 16
  momentum: 0.9
  stdev_learning_rate: 0.1
  stdev_max_change: 0.2
  fitness_shaping: centered_ranks
  n_eval_episodes: 1
  common_random_numbers: true
  policy_kwargs: {net_arch: [128], normalize_obs: true}
