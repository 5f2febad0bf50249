# The shipped presets trained on EnvPool's LunarLanderContinuous-v3 (the engine's "envpool" simulator), evaluated on
# gymnasium's env under the main comparison's protocol (configs/main.yml): the deterministic policy plays 10
# fixed-seed gymnasium episodes every 10k env steps, the final policy 100 held-out gymnasium episodes. One process
# (evaluator="envpool", two runs at a time on the 2-core machine), two worker processes each with its own pool
# (evaluator="processes", simulator "envpool"; one run at a time), and one process whose pools step on EnvPool's two
# C++ threads (pool_threads 2; one run at a time). Against the same presets on gymnasium's env in
# benchmarks/results/main (population_es, zeroth_order).
#   python -m benchmarks.compare --jobs 2 --config benchmarks/configs/envpool.yml --out benchmarks/results/envpool --only population_es zeroth_order
#   python -m benchmarks.compare --jobs 1 --config benchmarks/configs/envpool.yml --out benchmarks/results/envpool --only population_es-2w zeroth_order-2w
#   python -m benchmarks.compare --jobs 1 --config benchmarks/configs/envpool.yml --out benchmarks/results/envpool --only population_es-2t zeroth_order-2t
# Training CPU seconds count worker processes only once they exit: read wall seconds for the -2w rows.
env: LunarLanderContinuous-v3
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  population_es:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {evaluator: envpool}
  zeroth_order:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {evaluator: envpool}
  population_es-2w:
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {evaluator: processes, evaluator_kwargs: {n_workers: 2, simulator: envpool}}
  zeroth_order-2w:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {evaluator: processes, evaluator_kwargs: {n_workers: 2, simulator: envpool}}
  population_es-2t:         # one process, EnvPool's two C++ threads stepping each pool
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {evaluator: envpool, evaluator_kwargs: {pool_threads: 2}}
  zeroth_order-2t:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    hyperparams: {evaluator: envpool, evaluator_kwargs: {pool_threads: 2}}

# --quick: tiny budgets for every run, 1 seed, small evaluations
quick:
  seeds: [0]
  budget_steps: {zeroth_order: 3000, population_es: 3000}
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
