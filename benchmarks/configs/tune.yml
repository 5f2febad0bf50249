# The preset search (benchmarks/tune.py): Optuna trials on search seeds 100-102 (the suite benchmark uses 0-9), each
# trained under the benchmark protocol for the env's budget_steps, shorter than the suite's budgets (CPU is the
# constraint here), and pruned by Optuna's median pruner on its periodic evaluations after warmup_evaluations. An env's
# hyperparams are fixed for every trial: the survival-bonus offsets of the zoo's ARS settings (alive_bonus_offset).
# first_trials: per algorithm, settings tried before the sampler's own (Optuna's enqueue_trial), in the search space's
# parameters: the zoo's ARS settings where ZerothOrder's space holds them (ARS's step alpha is learning_rate
# 2 * alpha / sigma here, as ZerothOrder's delta carries sigma and halves the pair's difference; hidden 16 -> mlp32).
# engine: what an env's trials train on, where EnvPool is the same task and cheaper (benchmarks/results/envpool/
# parity.md; mujoco_cost.md, untrained policies: BipedalWalker-v3 3.4x, HalfCheetah-v5 1.4x the env steps per CPU
# second of gymnasium's engine, Hopper and Walker2d 0.87x and 0.79x while their episodes are short); every evaluation
# is on gymnasium's env, and the preset leaves the engine out.
# n_timesteps: the budget of the preset the search finds (the zoo's ARS budget for the env; BipedalWalker and Walker2d
# capped at 20M, against the zoo's 100M and 75M), written into the preset and run by the suite benchmark.
#   python benchmarks/tune.py --env Pendulum-v1 --algo zeroth_order --trials 30
#   python benchmarks/tune.py --env Pendulum-v1 --algo zeroth_order --confirm 3
#   python benchmarks/tune.py --env Pendulum-v1 --algo zeroth_order --trials 20 --budget-steps 2000000   # a search of its own
seeds: [100, 101, 102]
startup_trials: 5             # random trials before TPE, and trials before the pruner prunes
warmup_evaluations: 3         # no pruning before this many periodic evaluations
evaluation:
  every_steps: 50000
  episodes: 5
  final_episodes: 20          # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

envs:
  CartPole-v1: {n_timesteps: 50000, budget_steps: 50000, evaluation: {every_steps: 5000}}
  Acrobot-v1: {n_timesteps: 500000, budget_steps: 200000, evaluation: {every_steps: 20000}}
  MountainCarContinuous-v0:
    n_timesteps: 500000
    budget_steps: 500000
    first_trials:   # the zoo's ARS settings (its Pendulum-v1 ones), added after trial 40
      zeroth_order: [{n_directions: 4, top_fraction: 0.25, sigma: 0.1, learning_rate: 0.36, network: mlp32,
                      normalize_obs: true, n_eval_episodes: 1, common_random_numbers: false}]
  Pendulum-v1:
    n_timesteps: 2000000
    budget_steps: 500000
    first_trials:
      zeroth_order: [{n_directions: 4, top_fraction: 0.25, sigma: 0.1, learning_rate: 0.36, network: mlp32,
                      normalize_obs: true, n_eval_episodes: 1, common_random_numbers: false}]
  LunarLander-v3: {n_timesteps: 2000000, budget_steps: 1000000, evaluation: {every_steps: 100000}}
  BipedalWalker-v3:
    n_timesteps: 20000000
    budget_steps: 2000000
    evaluation: {every_steps: 200000}
    engine: {evaluator: envpool}
    hyperparams: {reward_offset: -0.1}
    # the zoo's ARS: MLP [16], 64 directions, the best 32, delta_std 0.0075, step 0.02 (learning_rate 5.33 here,
    # capped at the space's 5.0; hidden 16 -> mlp32)
    first_trials:
      zeroth_order: [{n_directions: 64, top_fraction: 0.5, sigma: 0.0075, learning_rate: 5.0, network: mlp32,
                      normalize_obs: true, n_eval_episodes: 1, common_random_numbers: false}]
  Swimmer-v5:
    n_timesteps: 2000000
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    # the zoo's ARS: linear, no normalisation, n_delta 1, delta_std 0.01, step 0.02 (learning_rate 4.0 here); trial 0
    # ran before the space held them: 4 directions, the best 1, learning_rate 2.0
    first_trials:
      zeroth_order: [{n_directions: 4, top_fraction: 0.25, sigma: 0.01, learning_rate: 2.0, network: linear,
                      normalize_obs: false, n_eval_episodes: 1, common_random_numbers: false},
                     {n_directions: 1, top_fraction: 1.0, sigma: 0.01, learning_rate: 4.0, network: linear,
                      normalize_obs: false, n_eval_episodes: 1, common_random_numbers: false}]
  Hopper-v5:
    n_timesteps: 7000000
    budget_steps: 1500000
    evaluation: {every_steps: 150000}
    hyperparams: {reward_offset: -1.0}
    first_trials:
      zeroth_order: [{n_directions: 8, top_fraction: 0.5, sigma: 0.025, learning_rate: 0.8, network: linear,
                      normalize_obs: true, n_eval_episodes: 1, common_random_numbers: false}]
  HalfCheetah-v5:
    n_timesteps: 12500000
    budget_steps: 2000000
    evaluation: {every_steps: 200000}
    engine: {evaluator: envpool}
    # the zoo's ARS: linear, 32 directions, the best 4 (the space's nearest: the best 8), delta_std 0.03, step 0.02
    first_trials:
      zeroth_order: [{n_directions: 32, top_fraction: 0.25, sigma: 0.03, learning_rate: 1.33, network: linear,
                      normalize_obs: true, n_eval_episodes: 1, common_random_numbers: false}]
  Walker2d-v5:
    n_timesteps: 20000000
    budget_steps: 2000000
    evaluation: {every_steps: 200000}
    hyperparams: {reward_offset: -1.0}
    # the zoo's ARS: linear, 40 directions, the best 30 (the space's nearest: 32, all kept), delta_std 0.025, step 0.03
    first_trials:
      zeroth_order: [{n_directions: 32, top_fraction: 1.0, sigma: 0.025, learning_rate: 2.4, network: linear,
                      normalize_obs: true, n_eval_episodes: 1, common_random_numbers: false}]
