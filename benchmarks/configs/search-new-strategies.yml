# First search for the presets of CEM, PGPE and CMAES (`python -m benchmarks.tune --rank` ranks the results): candidate settings,
# each trained for 1M env steps on 2 search seeds under compare.py's protocol (evaluations every 50k steps). Steps, not
# seconds, bound the runs: this stage ran beside other jobs, so its clocks are not comparable; its ranking uses the
# solved count and the final return. Policies: linear (net_arch []) or the seminar report's 8 -> 128 -> 2 MLP, observations
# normalised in the policy.
#   python -m benchmarks.compare --jobs 2 --config benchmarks/configs/search-new-strategies.yml --out benchmarks/results/search/strategies
env: LunarLanderContinuous-v3
seeds: [100, 101]           # search seeds: disjoint from the benchmark's seeds 0-9
evaluation:
  every_steps: 50000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  pgpe-recipe:              # EvoTorch's LunarLanderContinuous recipe: popsize 200, radius 4.5 (s = 4.5 / sqrt(18)),
    algo: pgpe              # max speed radius / 15, step size half of it, no observation normalisation (ours has a bias)
    budget_steps: 1000000
    hyperparams: {n_directions: 100, sigma: 1.06, learning_rate: 0.15, max_speed: 0.3, n_eval_episodes: 1,
                  common_random_numbers: false, policy_kwargs: {net_arch: [], normalize_obs: false}}
  pgpe-recipe-crn:
    algo: pgpe
    budget_steps: 1000000
    hyperparams: {n_directions: 100, sigma: 1.06, learning_rate: 0.15, max_speed: 0.3, n_eval_episodes: 1,
                  common_random_numbers: true, policy_kwargs: {net_arch: [], normalize_obs: false}}
  pgpe-recipe-crn-p100:
    algo: pgpe
    budget_steps: 1000000
    hyperparams: {n_directions: 50, sigma: 1.06, learning_rate: 0.15, max_speed: 0.3, n_eval_episodes: 1,
                  common_random_numbers: true, policy_kwargs: {net_arch: [], normalize_obs: false}}
  pgpe-mlp-p40:
    algo: pgpe
    budget_steps: 1000000
    hyperparams: {n_directions: 20, sigma: 0.05, learning_rate: 0.02, max_speed: 0.04, n_eval_episodes: 1,
                  policy_kwargs: {net_arch: [128]}}
  cem-linear-p32:
    algo: cem
    budget_steps: 1000000
    hyperparams: {n_perturbations: 32, sigma: 0.5, elite_fraction: 0.25, extra_noise: 0.001, n_eval_episodes: 2,
                  policy_kwargs: {net_arch: []}}
  cem-mlp-p32:
    algo: cem
    budget_steps: 1000000
    hyperparams: {n_perturbations: 32, sigma: 0.05, elite_fraction: 0.25, extra_noise: 0.0001, n_eval_episodes: 2,
                  policy_kwargs: {net_arch: [128]}}
  cmaes-linear-full:
    algo: cmaes
    budget_steps: 1000000
    hyperparams: {sigma: 0.5, separable: false, n_eval_episodes: 2, policy_kwargs: {net_arch: []}}
  cmaes-mlp-sep:
    algo: cmaes
    budget_steps: 1000000
    hyperparams: {n_perturbations: 16, sigma: 0.05, separable: true, n_eval_episodes: 2, policy_kwargs: {net_arch: [128]}}

quick:
  seeds: [100]
  budget_steps: {pgpe: 3000, cem: 3000, cmaes: 3000}
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
