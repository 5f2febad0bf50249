# The shipped presets (the constructor defaults) on 10 benchmark seeds, and one ablation per option on 5.
# Protocol of compare.py (benchmarks/configs/compare.yml): the unperturbed theta is evaluated on 10 fixed-seed episodes
# every `every_steps` env steps, and the final policy on 100 held-out episodes. Every run uses one core (in-process
# evaluator), two runs at a time (--jobs 2) on the 2-core machine.
#   python -m benchmarks.compare --jobs 2 --config benchmarks/configs/presets.yml --out benchmarks/results/presets
# The *-preset runs train 2M env steps (the README's learn(2_000_000)); the ablations and their baseline
# (*-preset-1M) 1M steps. An ablation turns one option of the preset off (or one the preset leaves off on) and changes
# nothing else, except zo-no-normalize-step: without the step normalisation the step is in units of return, so it
# uses the seminar report's learning rate 0.01 instead of 1.0.
env: LunarLanderContinuous-v3
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
evaluation:
  every_steps: 25000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  population_es-preset:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
  zeroth_order-preset:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
  # ---- ablations: 5 seeds, 1M steps
  population_es-preset-1M:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
  zeroth_order-preset-1M:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
  pes-no-elitism:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {elitism: false}
  pes-top1:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {top_k: 1}
  pes-no-crn:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {common_random_numbers: false}
  pes-no-obs-norm:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {policy_kwargs: {normalize_obs: false}}
  pes-m1:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {n_eval_episodes: 1}
  pes-ar1:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {noise_correlation: 0.5}
  pes-weight-decay:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {weight_decay: 0.001}
  pes-anneal-center:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    sigma_annealing: {window: 3, decay: 0.95, target: 200, reward: center}
  zo-no-normalize-step:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {normalize_step: false, learning_rate: 0.01}
  zo-all-directions:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {top_directions: null}
  zo-no-crn:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {common_random_numbers: false}
  zo-no-obs-norm:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {policy_kwargs: {normalize_obs: false}}
  zo-m1:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {n_eval_episodes: 1}
  zo-one-direction:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {n_directions: 1, top_directions: null}
  zo-centered-ranks:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {fitness_shaping: centered_ranks}
  zo-ar1:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {noise_correlation: 0.5}
  zo-weight-decay:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 1000000
    seeds: [0, 1, 2, 3, 4]
    evaluation: {every_steps: 50000}
    hyperparams: {weight_decay: 0.001}

# --quick: tiny budgets, 1 seed (exercises the pipeline and the report's presets section)
quick:
  seeds: [0]
  budget_steps: {zeroth_order: 3000, population_es: 3000}
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
