# Presets of CMAES (sb3_gradfree.CMAES.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# Provisional: the best CMAES of a first search on 2 search seeds (benchmarks/configs/search-strategies.yml,
# cmaes-linear-full: final 229.8 and 273.2 after 1M steps, 57-58 training CPU s); not yet benchmarked.

LunarLanderContinuous-v3:
  sigma: 0.5
  separable: false
  n_eval_episodes: 2
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: true}
