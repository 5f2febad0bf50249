# Stage 2 of the preset search: variations around stage 1's best PopulationES candidate (elitism + top-k + common
# random numbers + observation normalisation), 120 s of training wall-clock (one core per run), 3 seeds.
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
  pes-top4-elit-s0.05-m3:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 120
    hyperparams: {n_perturbations: 16, top_k: 4, sigma: 0.05, n_eval_episodes: 3, elitism: true, common_random_numbers: true,
                  policy_kwargs: {normalize_obs: true}}
  pes-top4-elit-s0.1-m2:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 120
    hyperparams: {n_perturbations: 16, top_k: 4, sigma: 0.1, n_eval_episodes: 2, elitism: true, common_random_numbers: true,
                  policy_kwargs: {normalize_obs: true}}
  pes-top8-elit-s0.05-m2-n32:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 120
    hyperparams: {n_perturbations: 32, top_k: 8, sigma: 0.05, n_eval_episodes: 2, elitism: true, common_random_numbers: true,
                  policy_kwargs: {normalize_obs: true}}
  pes-top4-elit-s0.07-m3:
    algo: population_es
    preset: seed-report
    budget_steps: 100000000
    budget_seconds: 120
    hyperparams: {n_perturbations: 16, top_k: 4, sigma: 0.07, n_eval_episodes: 3, elitism: true, common_random_numbers: true,
                  policy_kwargs: {normalize_obs: true}}
