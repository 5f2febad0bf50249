# Third search, for PGPE's steadiness: the second search's best PGPE (pgpe-lin-raw-d25, now the preset) reached 200
# fastest of all in the main comparison (10/10 seeds solved) but only 91.8 % of its held-out episodes
# reach 200 (the goal: 99 %), at a ClipUp max speed of 0.3
# to the end. Here its step size decays linearly to 0 over the budget, the speed limit with it (max_speed None:
# twice the step size), beside the preset; and larger populations for CMAES and CEM. 2M env steps (the main
# comparison's budget) on 3 search seeds.
#   python -m benchmarks.compare --jobs 2 --config benchmarks/configs/search-pgpe-decay-larger-populations.yml --out benchmarks/results/search/strategies-3
env: LunarLanderContinuous-v3
seeds: [100, 101, 102]       # search seeds: disjoint from the benchmark's seeds 0-9
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  pgpe-preset:
    algo: pgpe
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
  pgpe-lr-decay:
    algo: pgpe
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {learning_rate: lin_0.15, max_speed: null}
  # CMAES: the provisional preset (m 2, pycma's population 12) ended at 53 and 179 on the main comparison's first two
  # seeds; larger populations average the episode noise that misleads CMA's step-size and covariance updates
  cmaes-p48-m1:
    algo: cmaes
    budget_steps: 2000000
    hyperparams: {n_perturbations: 48, sigma: 0.5, separable: false, n_eval_episodes: 1,
                  policy_kwargs: {net_arch: [], normalize_obs: true}}
  cmaes-p24-m2:
    algo: cmaes
    budget_steps: 2000000
    hyperparams: {n_perturbations: 24, sigma: 0.5, separable: false, n_eval_episodes: 2,
                  policy_kwargs: {net_arch: [], normalize_obs: true}}
  # CEM: more candidates, and more extra noise against the early collapse of the variance (Szita & Lorincz's remedy)
  cem-p64-en0.01:
    algo: cem
    budget_steps: 2000000
    hyperparams: {n_perturbations: 64, sigma: 0.5, elite_fraction: 0.25, extra_noise: 0.01, n_eval_episodes: 1,
                  policy_kwargs: {net_arch: [], normalize_obs: true}}
  cem-p64-en0.05:
    algo: cem
    budget_steps: 2000000
    hyperparams: {n_perturbations: 64, sigma: 0.5, elite_fraction: 0.25, extra_noise: 0.05, n_eval_episodes: 1,
                  policy_kwargs: {net_arch: [], normalize_obs: true}}
