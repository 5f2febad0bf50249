# Pendulum-v1's ZerothOrder preset ends 4 of 5 benchmark seeds above the zoo's published -212.5 and seed 3 at -384.4
# (some of its held-out episodes never swing up): does a step size or a sigma decaying linearly to 0 over the run
# ("lin_X", a Schedule of SB3's kind) end steadier? On search seeds 100-104 (the suite's benchmark seeds are 0-9),
# under the suite's protocol.
#   python -m benchmarks.compare --config benchmarks/configs/pendulum_schedules.yml \
#     --out benchmarks/results/pendulum_schedules --checkpoints /work/bench-state/pendulum-schedules-checkpoints
#   python -m benchmarks.summary benchmarks/results/pendulum_schedules     # -> SUMMARY.md
# Result (SUMMARY.md): sigma linear to 0 ends steadier (-192.3 +/- 12.4 over the seeds against the preset's
# -198.6 +/- 50.4), the step size linear to 0 or both worse (-353.7 and -360.3): the preset now decays sigma.
env: Pendulum-v1
seeds: [100, 101, 102, 103, 104]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  preset: {algo: zeroth_order, preset: auto}
  preset-lr-lin: {algo: zeroth_order, preset: auto, hyperparams: {learning_rate: lin_0.242}}
  preset-sigma-lin: {algo: zeroth_order, preset: auto, hyperparams: {sigma: lin_0.711}}
  preset-both-lin: {algo: zeroth_order, preset: auto, hyperparams: {learning_rate: lin_0.242, sigma: lin_0.711}}
