# BipedalWalker-v3's stretch goal (>= 300 on some seeds): its PGPE preset's suite runs still climb at the preset's 5M
# env steps (seeds 0-1: 270.6 and 230.1 over 100 held-out episodes; 284.5 at seed 1's 5M evaluation, its best
# episode 287.4). Does it reach 300 with three times the budget? The suite's protocol and benchmark seed 1, trained
# on EnvPool's env as the suite's runs (evaluations on gymnasium's).
#   python -m benchmarks.compare --config benchmarks/configs/bipedal_long.yml --out benchmarks/results/bipedal_long \
#     --checkpoints /work/bench-state/bipedal-long-checkpoints
#   python -m benchmarks.summary benchmarks/results/bipedal_long     # -> SUMMARY.md
# Measured (2026-12-23, beside one benchmark job): 278.9 +- 76.6 over the 100 held-out episodes after 15M env steps, 86
# of them >= 300 (best 307.3), 5 at 299.2-299.9, 9 falls (-42.4 to 150.0), so not solved by gymnasium's rule (the
# mean >= 300); its periodic evaluations' mean first >= 300 at 11.25M env steps (687 training CPU s), 271.7-304.4
# from 8.75M on (a fall in some); 902 training CPU s in all.
env: BipedalWalker-v3
seeds: [1]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 250000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  pgpe-15M: {algo: pgpe, preset: auto, budget_steps: 15000000, hyperparams: {evaluator: envpool}}
