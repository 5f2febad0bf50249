# Acrobot-v1's PopulationES preset ends its 500k env steps no better than it was at 100k (the suite's periodic
# evaluations swing between -75 and -100 to the end, one -207): does sigma annealed linearly to 0 over the run
# ("lin_0.234", a Schedule of SB3's kind) end better, and does the preset do as well after 200k env steps (its
# search's trial budget)? On search seeds 100-104 (the suite's benchmark seeds are 0-9), under the suite's protocol.
#   python -m benchmarks.compare --config benchmarks/configs/acrobot_sigma.yml --out benchmarks/results/acrobot_sigma \
#     --jobs 2 --checkpoints /work/bench-state/acrobot-sigma-checkpoints
#   python -m benchmarks.summary benchmarks/results/acrobot_sigma     # -> SUMMARY.md
# Measured (2026-12-18, beside two benchmark jobs): final over the 5 seeds, preset -88.3 +- 6.2, preset-sigma-lin
# -84.9 +- 5.2, preset-200k -83.1 +- 2.5, preset-sigma-lin-200k -86.8 +- 4.3: within the seeds' spread of each other,
# and none above the zoo's published -82.9, so the preset stays as the search chose it.
env: Acrobot-v1
seeds: [100, 101, 102, 103, 104]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 20000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  preset: {algo: population_es, preset: auto}
  preset-sigma-lin: {algo: population_es, preset: auto, hyperparams: {sigma: lin_0.234}}
  preset-200k: {algo: population_es, preset: auto, budget_steps: 200000}
  preset-sigma-lin-200k: {algo: population_es, preset: auto, budget_steps: 200000, hyperparams: {sigma: lin_0.234}}
