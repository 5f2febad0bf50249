# Fourth search, for CMAES only: the third search's best (lambda 24, m 2, now the preset) reached an evaluation >= 200
# on every main-comparison seed but ended below 200 on 3 of 10 (held-out means 176-275, many crashes): CMA ranks its
# candidates on m episodes, and noisy ranks mislead its step-size and covariance updates. More episodes per candidate
# (m 4, m 8), a larger population at m 4, and independent episode seeds per candidate. 2M env steps (the main
# comparison's budget) on the third search's seeds, where the preset (cmaes-p24-m2 there) ended at 238.8, 270.8, 250.4.
#   python -m benchmarks.compare --jobs 2 --config benchmarks/configs/search-cmaes-episodes.yml --out benchmarks/results/search/strategies-4
env: LunarLanderContinuous-v3
seeds: [100, 101, 102]       # search seeds: disjoint from the benchmark's seeds 0-9
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  cmaes-p24-m4:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {n_eval_episodes: 4}
  cmaes-p24-m8:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {n_eval_episodes: 8}
  cmaes-p48-m4:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {n_perturbations: 48, n_eval_episodes: 4}
  cmaes-p24-m4-nocrn:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {n_eval_episodes: 4, common_random_numbers: false}
