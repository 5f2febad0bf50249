# Fifth search, for CMAES only: with eight episodes per candidate (the fourth search's best, cmaes-p24-m8) CMA runs
# only about 50 iterations in 2M env steps, and on main-comparison seeds its step size was still growing (0.5 -> 2.3)
# when the budget ended: sigma0 0.5 is too small for a linear policy on normalised observations. Larger sigma0 (at
# m 4 and m 8), and pycma's own population (12) at m 8 (about 100 iterations). 2M env steps on the third search's
# seeds. (cmaes-p24-m4-s1, sigma0 1 at m 4, ended at 197.2 on seed 100 and was dropped.) Stopped after 5 of its 9
# runs, when the m 8 preset ended >= 200 on 9 of 10 main-comparison seeds; pycma's population at m 8 (3/3, finals
# 272.9, 261.8, 278.2) and sigma0 2 at m 4 (2/2) are candidates for a steadier preset (SEARCH.md there).
#   python -m benchmarks.compare --jobs 2 --config benchmarks/configs/search-cmaes-sigma0.yml --out benchmarks/results/search/strategies-5
env: LunarLanderContinuous-v3
seeds: [100, 101, 102]       # search seeds: disjoint from the benchmark's seeds 0-9
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  cmaes-p12-m8:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {n_perturbations: 12, n_eval_episodes: 8}
  cmaes-p24-m4-s2:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {n_eval_episodes: 4, sigma: 2.0}
  cmaes-p24-m8-s2:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {n_eval_episodes: 8, sigma: 2.0}
