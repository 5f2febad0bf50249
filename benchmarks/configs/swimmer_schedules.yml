# Swimmer-v5's ZerothOrder preset then (4 directions, the best 1) at the zoo's ARS budget (2M env steps) ends at
# 354.5 +/- 4.6 over the benchmark seeds with its constant step size, 357.3 +/- 2.3 on the same seeds with the step size decaying linearly to 0 over the run
# (suite.yml's Swimmer-v5.zeroth_order.zoo-budget-lr-decay; RL Zoo's published ARS: 355.3). Does the decay hold on
# the search seeds 100-104 (the suite's benchmark seeds are 0-9), under the suite's protocol?
#   python -m benchmarks.compare --config benchmarks/configs/swimmer_schedules.yml \
#     --out benchmarks/results/swimmer_schedules --checkpoints /work/bench-state/swimmer-schedules-checkpoints --jobs 2
#   python -m benchmarks.summary benchmarks/results/swimmer_schedules     # -> SUMMARY.md
# Result (SUMMARY.md): 356.5 +/- 3.9 with the decay against 355.8 +/- 4.0 (per seed -0.6, -5.2, +2.5, -4.5, +10.9):
# not steadier and within the seeds' spread, so the preset keeps its constant step size.
# preset-8-directions-2M: the preset with twice the directions (8, the best 2 in the step; suite.yml's
# Swimmer-v5.zeroth_order.zoo-budget-8-directions on the benchmark seeds), for the same question: 356.1 +/- 2.5 against
# 355.8 +/- 4.0 (per seed -6.3, -1.5, +1.2, -3.4, +11.1), level and steadier (its worst seed 353.7, the 4 directions'
# 348.3); on the benchmark seeds 358.9 +/- 1.5 against 354.5 +/- 4.6. It is ZerothOrder's Swimmer-v5 preset since; the
# runs above spell the search's 4 directions, the best 1, the preset they ran.
env: Swimmer-v5
seeds: [100, 101, 102, 103, 104]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 50000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  preset-2M: {algo: zeroth_order, preset: auto, budget_steps: 2000000, hyperparams: {n_directions: 4, top_k: 1}}
  preset-lr-lin-2M: {algo: zeroth_order, preset: auto, budget_steps: 2000000,
                     hyperparams: {n_directions: 4, top_k: 1, learning_rate: lin_0.442}}
  preset-8-directions-2M: {algo: zeroth_order, preset: auto, budget_steps: 2000000, hyperparams: {n_directions: 8, top_k: 2}}
