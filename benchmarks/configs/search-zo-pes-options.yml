# Stage 1 of the preset search (`python -m benchmarks.tune --rank` ranks the results): candidate settings of the options of ZerothOrder and PopulationES,
# each trained for 90 s of training wall-clock (one core per run) on 3 seeds, under compare.py's protocol. The stage was
# stopped after zo-ars-n16-b8-s0.03's first seed (its result: one record), to give the time to stage 2.
# Every candidate keeps the seminar report's network (8 -> 128 ReLU -> 2 tanh).
env: LunarLanderContinuous-v3
seeds: [100, 101, 102]      # search seeds: disjoint from the benchmark's seeds 0-9
evaluation:
  every_steps: 50000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  pes-elit-s0.1-m3:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_perturbations: 10, sigma: 0.1, n_eval_episodes: 3, elitism: true, common_random_numbers: true,
                  policy_kwargs: {normalize_obs: true}}
  pes-elit-s0.05-m3:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_perturbations: 10, sigma: 0.05, n_eval_episodes: 3, elitism: true, common_random_numbers: true,
                  policy_kwargs: {normalize_obs: true}}
  pes-top4-s0.05-m2:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_perturbations: 16, top_k: 4, sigma: 0.05, n_eval_episodes: 2, common_random_numbers: true,
                  policy_kwargs: {normalize_obs: true}}
  pes-top4-elit-s0.05-m2:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_perturbations: 16, top_k: 4, sigma: 0.05, n_eval_episodes: 2, elitism: true,
                  common_random_numbers: true, policy_kwargs: {normalize_obs: true}}
  pes-elit-s0.1-m3-nonorm:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_perturbations: 10, sigma: 0.1, n_eval_episodes: 3, elitism: true, common_random_numbers: true}
  zo-ars-n8-b4-s0.05:
    algo: zeroth_order
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_directions: 8, top_directions: 4, normalize_step: true, sigma: 0.05, learning_rate: 1.0,
                  n_eval_episodes: 1, common_random_numbers: true, policy_kwargs: {normalize_obs: true}}
  zo-ars-n8-b4-s0.05-m2:
    algo: zeroth_order
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_directions: 8, top_directions: 4, normalize_step: true, sigma: 0.05, learning_rate: 1.0,
                  n_eval_episodes: 2, common_random_numbers: true, policy_kwargs: {normalize_obs: true}}
  zo-ars-n16-b8-s0.03:
    algo: zeroth_order
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 90
    hyperparams: {n_directions: 16, top_directions: 8, normalize_step: true, sigma: 0.03, learning_rate: 1.0,
                  n_eval_episodes: 1, common_random_numbers: true, policy_kwargs: {normalize_obs: true}}
