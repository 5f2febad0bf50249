# BipedalWalker-v3's PGPE at 15M env steps: its preset as shipped (8 directions, a constant learning rate 0.0247)
# against 16 directions with the learning rate decaying linearly to 0 over the run (suite.yml's
# BipedalWalker-v3.pgpe.15M-lr-decay-16-directions), on the search seeds 100-104 (the suite's benchmark seeds are
# 0-9), under the suite's protocol, trained on EnvPool's env as the suite's runs (evaluations on gymnasium's).
#   python -m benchmarks.compare --config benchmarks/configs/bipedal_directions.yml \
#     --out benchmarks/results/bipedal_directions --checkpoints DIR --jobs 2
#   python -m benchmarks.summary benchmarks/results/bipedal_directions     # -> SUMMARY.md
env: BipedalWalker-v3
seeds: [100, 101, 102, 103, 104]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 250000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  preset-15M: {algo: pgpe, preset: auto, budget_steps: 15000000,
               hyperparams: {evaluator: envpool, learning_rate: 0.0247, n_directions: 8}}
  lr-lin-16-directions-15M: {algo: pgpe, preset: auto, budget_steps: 15000000,
                             hyperparams: {evaluator: envpool, learning_rate: lin_0.0247, n_directions: 16}}
