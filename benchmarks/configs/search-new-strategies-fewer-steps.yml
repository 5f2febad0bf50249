# Second search for the presets of CEM, PGPE and CMAES (`python -m benchmarks.tune --rank` ranks the results), aimed at the
# goal of the new strategies: the first evaluation >= 200 in fewer env steps (and CPU seconds) than the ZerothOrder
# preset, then steady landings. Each candidate trains for 1.5M env steps on 3 search seeds under compare.py's protocol
# (evaluations every 25k steps); the ZerothOrder preset runs beside them as the yardstick. This stage ran beside the
# long baseline runs, so its clocks are not comparable across stages; compare env steps, solved count and finals.
#   python -m benchmarks.compare --jobs 2 --config benchmarks/configs/search-new-strategies-fewer-steps.yml --out benchmarks/results/search/strategies-2
env: LunarLanderContinuous-v3
seeds: [100, 101, 102]      # search seeds: disjoint from the benchmark's seeds 0-9
evaluation:
  every_steps: 25000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  zo-preset:                # the yardstick: ZerothOrder's shipped preset
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1500000
  pgpe-lin-norm-d16:        # linear policy on normalised observations, 32 candidates
    algo: pgpe
    budget_steps: 1500000
    hyperparams: {n_directions: 16, sigma: 0.5, learning_rate: 0.15, max_speed: 0.3, n_eval_episodes: 1,
                  common_random_numbers: true, policy_kwargs: {net_arch: [], normalize_obs: true}}
  pgpe-lin-norm-d8-m2:
    algo: pgpe
    budget_steps: 1500000
    hyperparams: {n_directions: 8, sigma: 0.5, learning_rate: 0.15, max_speed: 0.3, n_eval_episodes: 2,
                  common_random_numbers: true, policy_kwargs: {net_arch: [], normalize_obs: true}}
  pgpe-lin-norm-d16-fast:
    algo: pgpe
    budget_steps: 1500000
    hyperparams: {n_directions: 16, sigma: 0.5, learning_rate: 0.3, max_speed: 0.6, n_eval_episodes: 1,
                  common_random_numbers: true, policy_kwargs: {net_arch: [], normalize_obs: true}}
  pgpe-lin-raw-d25:         # EvoTorch's recipe with 50 candidates
    algo: pgpe
    budget_steps: 1500000
    hyperparams: {n_directions: 25, sigma: 1.06, learning_rate: 0.15, max_speed: 0.3, n_eval_episodes: 1,
                  common_random_numbers: true, policy_kwargs: {net_arch: [], normalize_obs: false}}
  pgpe-mlp-d8-m2:           # the ZerothOrder preset's policy and sigma, with PGPE's update
    algo: pgpe
    budget_steps: 1500000
    hyperparams: {n_directions: 8, sigma: 0.05, learning_rate: 0.05, max_speed: 0.1, n_eval_episodes: 2,
                  common_random_numbers: true, policy_kwargs: {net_arch: [128], normalize_obs: true}}
  cmaes-lin-m1:
    algo: cmaes
    budget_steps: 1500000
    hyperparams: {sigma: 0.5, separable: false, n_eval_episodes: 1, policy_kwargs: {net_arch: [], normalize_obs: true}}
  cmaes-lin-s1-p24:
    algo: cmaes
    budget_steps: 1500000
    hyperparams: {n_perturbations: 24, sigma: 1.0, separable: false, n_eval_episodes: 1,
                  policy_kwargs: {net_arch: [], normalize_obs: true}}
  cem-lin-p16-m1:
    algo: cem
    budget_steps: 1500000
    hyperparams: {n_perturbations: 16, sigma: 0.5, elite_fraction: 0.25, extra_noise: 0.001, n_eval_episodes: 1,
                  policy_kwargs: {net_arch: [], normalize_obs: true}}
  cem-lin-p32-m1:
    algo: cem
    budget_steps: 1500000
    hyperparams: {n_perturbations: 32, sigma: 0.5, elite_fraction: 0.25, extra_noise: 0.001, n_eval_episodes: 1,
                  policy_kwargs: {net_arch: [], normalize_obs: true}}
