# Does training on EnvPool's MuJoCo and BipedalWalker envs give gymnasium's result? The same ZerothOrder settings (the
# zoo's ARS settings for the env, as the preset search's first trials write them: benchmarks/configs/tune.yml) trained
# on gymnasium's env (the default engine) and on EnvPool's (evaluator="envpool"), every policy evaluated on gymnasium's
# env under the suite's protocol: if the finals agree within the seeds' spread, a preset search may train on EnvPool
# and still choose by gymnasium returns (what each engine costs: benchmarks/results/envpool/mujoco_cost.md).
#   python -m benchmarks.compare --config benchmarks/configs/envpool_mujoco.yml --out benchmarks/results/envpool_mujoco \
#     --checkpoints /work/bench-state/envpool-mujoco-checkpoints
seeds: [0, 1]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 50000
  episodes: 10
  final_episodes: 100
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

x-swimmer: &swimmer   # the zoo's ARS: linear, no normalisation, 1 direction, delta_std 0.01, step 0.02
  policy: LinearPolicy
  policy_kwargs: {normalize_obs: false}
  n_directions: 1
  top_directions: null
  sigma: 0.01
  learning_rate: 4.0
  n_eval_episodes: 1
  common_random_numbers: false
x-hopper: &hopper     # the zoo's ARS: linear, 8 directions, the best 4, delta_std 0.025, step 0.01, survival offset -1
  policy: LinearPolicy
  policy_kwargs: {normalize_obs: true}
  n_directions: 8
  top_directions: 4
  sigma: 0.025
  learning_rate: 0.8
  n_eval_episodes: 1
  common_random_numbers: false
  reward_offset: -1.0

runs:
  Swimmer-v5.gymnasium: {env: Swimmer-v5, algo: zeroth_order, budget_steps: 500000, hyperparams: *swimmer}
  Swimmer-v5.envpool: {env: Swimmer-v5, algo: zeroth_order, budget_steps: 500000,
                       hyperparams: {<<: *swimmer, evaluator: envpool}}
  Hopper-v5.gymnasium: {env: Hopper-v5, algo: zeroth_order, budget_steps: 500000, hyperparams: *hopper}
  Hopper-v5.envpool: {env: Hopper-v5, algo: zeroth_order, budget_steps: 500000, hyperparams: {<<: *hopper, evaluator: envpool}}

quick:
  seeds: [0]
  budget_steps: {zeroth_order: 3000}
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
