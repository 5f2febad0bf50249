# The discrete LunarLander-v3: the LunarLanderContinuous-v3 presets (the package's, as shipped) on the discrete env,
# 120 s of training wall-clock (one core per run), 3 search seeds. `python -m benchmarks.tune --rank` ranks them.
env: LunarLander-v3
seeds: [100, 101, 102]
evaluation:
  every_steps: 50000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  population_es-preset:
    algo: population_es
    preset: LunarLander-v3
    budget_steps: 100000000
    budget_seconds: 120
  zeroth_order-preset:
    algo: zeroth_order
    preset: LunarLander-v3
    budget_steps: 100000000
    budget_seconds: 120
