# Presets of CMAES (sb3_gradfree.CMAES.from_preset(name, env)). LunarLanderContinuous-v3 is the constructor defaults.
# Provisional: the best CMAES of the third search (benchmarks/configs/search-strategies-3.yml, cmaes-p24-m2: finals
# 238.8, 270.8 and 250.4 after 2M env steps on search seeds 100-102, 82 % of the held-out episodes >= 200). The first
# preset (pycma's population of 12) ended at 53 and 179 on the main comparison's first two seeds. Not yet benchmarked.

LunarLanderContinuous-v3:
  n_perturbations: 24
  sigma: 0.5
  separable: false
  n_eval_episodes: 2
  common_random_numbers: true
  policy_kwargs: {net_arch: [], normalize_obs: true}
