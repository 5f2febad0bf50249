# Ant-v5 (the ARS paper's threshold 3580), before it has presets: what ZerothOrder with RL Zoo's ARS settings for
# Ant-v4 (linear policy on normalised observations from zero, 60 directions, the best 20, delta_std 0.025, step
# 0.015: learning_rate 1.2 here, as tune.yml translates the zoo's step; the alive bonus removed in training) reaches
# in 10M env steps on search seed 100, and what a run costs. The zoo trains 75M and publishes no ARS row for Ant.
# Beside it PGPE for 5M with the zoo's policy and directions (60 pairs) and the settings of its Hopper-v5 preset (the
# zoo's ARS policy and directions there too: σ 0.05, step 0.01).
#   python -m benchmarks.compare --config benchmarks/configs/ant_probe.yml --out benchmarks/results/ant_probe \
#     --checkpoints DIR --jobs 1
#   python -m benchmarks.summary benchmarks/results/ant_probe     # -> SUMMARY.md
env: Ant-v5
seeds: [100]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 250000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  zeroth_order-zoo-ars-10M:
    algo: zeroth_order
    budget_steps: 10000000
    hyperparams: {policy: LinearPolicy, n_directions: 60, top_k: 20, learning_rate: 1.2, sigma: 0.025,
                  normalize_step: true, fitness_shaping: none, n_eval_episodes: 1, reward_offset: -1.0,
                  policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}}
  pgpe-zoo-ars-5M:
    algo: pgpe
    budget_steps: 5000000
    hyperparams: {policy: LinearPolicy, n_directions: 60, learning_rate: 0.01, sigma: 0.05, max_speed: null,
                  momentum: 0.9, stdev_learning_rate: 0.1, stdev_max_change: 0.2, fitness_shaping: centered_ranks,
                  n_eval_episodes: 1, reward_offset: -1.0, policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}}
