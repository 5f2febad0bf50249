# Walker2d-v5 with ZerothOrder on RL Zoo's ARS settings for Walker2d (hyperparams/ars.yml, the ARS paper's V2-t: linear
# on normalised observations from zero, 40 directions, the best 30, delta_std 0.025, step 0.03 = learning_rate 2.4
# here, as tune.yml translates the zoo's step; the alive bonus removed in training) for 20M of the zoo's 75M env
# steps, on benchmark seed 0, under the suite's protocol. The zoo publishes 2993.6 for its run of 75M.
#   python -m benchmarks.compare --config benchmarks/configs/walker_probe.yml --out benchmarks/results/walker_probe \
#     --checkpoints DIR --jobs 1
#   python -m benchmarks.summary benchmarks/results/walker_probe     # -> SUMMARY.md
# Its record was made by this run while it stood in suite.yml (commit 9dd17ef; the same settings and run key). That
# checkout had one tracked file changed, the defaults study's generated table in docs/presets.md, so the record says
# git_dirty; no code differed from the commit.
seeds: [0]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  Walker2d-v5.zeroth_order.zoo-ars: {env: Walker2d-v5, algo: zeroth_order, budget_steps: 20000000,
                                     hyperparams: {policy: LinearPolicy, n_directions: 40, top_k: 30,
                                                   learning_rate: 2.4, sigma: 0.025, normalize_step: true,
                                                   fitness_shaping: none, n_eval_episodes: 1, reward_offset: -1.0,
                                                   policy_kwargs: {bias: false, normalize_obs: true,
                                                                   zero_output: true}},
                                     evaluation: {every_steps: 250000}}
