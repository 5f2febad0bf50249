# Presets of CEM (sb3_gradfree.CEM.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# The best CEM of the third search (benchmarks/configs/search-strategies-3.yml, cem-p64-en0.01: finals 270.4, 229.8
# and 232.6 after 2M env steps on search seeds 100-102). Benchmarked in benchmarks/results/REPORT.md (main
# comparison): 10 of 10 seeds end >= 200.

LunarLanderContinuous-v3:
  n_perturbations: 64
  sigma: 0.5
  elite_fraction: 0.25
  extra_noise: 0.01
  n_eval_episodes: 1
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: true}
