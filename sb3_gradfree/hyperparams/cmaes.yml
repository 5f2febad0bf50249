# Presets of CMAES (sb3_gradfree.CMAES.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# Provisional: chosen from a first search (benchmarks/configs/search-strategies.yml), not yet benchmarked on the
# benchmark seeds.

LunarLanderContinuous-v3:
  sigma: 0.1
  separable: true
  n_eval_episodes: 2
  common_random_numbers: true
  policy_kwargs: {net_arch: [128], normalize_obs: true}
