# Presets of CEM (sb3_gradfree.CEM.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# Provisional: chosen from a first search (benchmarks/configs/search-strategies.yml), not yet benchmarked on the
# benchmark seeds.

LunarLanderContinuous-v3:
  n_perturbations: 32
  sigma: 0.1
  elite_fraction: 0.25
  extra_noise: 0.001
  n_eval_episodes: 2
  common_random_numbers: true
  policy_kwargs: {net_arch: [128], normalize_obs: true}
