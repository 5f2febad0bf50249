# Presets of CEM (sb3_gradfree.CEM.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# Provisional: the best CEM of a first search on 2 search seeds (benchmarks/configs/search-strategies.yml, cem-linear-p32:
# final 266.4 and 195.0 after 1M steps); not yet benchmarked.

LunarLanderContinuous-v3:
  n_perturbations: 32
  sigma: 0.5
  elite_fraction: 0.25
  extra_noise: 0.001
  n_eval_episodes: 2
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: true}
