# Settings of benchmarks/compare.py: every run = one algorithm setting x one seed.
# Budgets are in env steps, and optionally in training wall seconds (budget_seconds) or training CPU seconds
# (budget_cpu_seconds; process + children, evaluations excluded): a run stops at whichever comes first.
# The equal-CPU comparison of REPORT.md reads every run's learning curve at the same training CPU seconds; the *-150s
# runs give ours (which finish 1M steps in about a minute) the 150 CPU seconds that DDPG, SAC and ARS get there.
# Hyperparameters of DDPG, SAC and ARS are rl-baselines3-zoo's tuned ones for LunarLanderContinuous (copied from
# DLR-RM/rl-baselines3-zoo hyperparams/{ddpg,sac,ars}.yml; stored copies at commits 1159e28, c94924e, c6c209e,
# where the entries are named LunarLanderContinuous-v2 for DDPG/SAC; the zoo renamed them to -v3 without changes).

env: LunarLanderContinuous-v3
seeds: [0, 1, 2, 3, 4]
evaluation:
  every_steps: 10000        # the deterministic (for ours: unperturbed) policy on `episodes` episodes
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  random:
    algo: random
    budget_steps: 0
  zeroth_order-seed:        # the seminar report's Algorithm 1 settings: sigma 0.5, lr 0.01, m 1, hidden 128
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    hyperparams: {sigma: 0.5, learning_rate: 0.01, n_eval_episodes: 1}
  zeroth_order-best:        # settings seen to learn in the first measurements: sigma 0.1, m 3
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    hyperparams: {sigma: 0.1, learning_rate: 0.01, n_eval_episodes: 3}
  population_es-seed:       # the seminar report's Algorithm 2 settings: n 10, sigma 0.5, m 1
    algo: population_es
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    hyperparams: {n_perturbations: 10, sigma: 0.5, n_eval_episodes: 1}
  population_es-best:
    algo: population_es
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    hyperparams: {n_perturbations: 10, sigma: 0.1, n_eval_episodes: 3}
  zeroth_order-best-150s:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_cpu_seconds: 150
    evaluation: {every_steps: 100000}   # 150 s is about 3M steps: evaluating every 10k would take longer than training
    hyperparams: {sigma: 0.1, learning_rate: 0.01, n_eval_episodes: 3}
  population_es-best-150s:
    algo: population_es
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_cpu_seconds: 150
    evaluation: {every_steps: 100000}
    hyperparams: {n_perturbations: 10, sigma: 0.1, n_eval_episodes: 3}
  ddpg-zoo:                 # the zoo trains 300k steps: about 70 min per seed here (72 steps/s); 60k steps fit the CPU budget of this comparison
    algo: ddpg
    budget_steps: 60000
    hyperparams:
      gamma: 0.98
      buffer_size: 200000
      learning_starts: 10000
      action_noise_std: 0.1   # zoo: noise_type normal, noise_std 0.1
      gradient_steps: -1
      train_freq: [1, episode]
      learning_rate: 0.001
      policy_kwargs: {net_arch: [400, 300]}
  sac-zoo:                  # the zoo trains 500k steps: about 2.7 h per seed here (51 steps/s); 50k steps fit the CPU budget of this comparison
    algo: sac
    budget_steps: 50000       # lin_7.3e-4 decays to 0 over this budget, as the zoo's does over its 500k
    hyperparams:
      batch_size: 256
      learning_rate: lin_7.3e-4
      buffer_size: 1000000
      ent_coef: auto
      gamma: 0.99
      tau: 0.01
      train_freq: 1
      gradient_steps: 1
      learning_starts: 10000
      policy_kwargs: {net_arch: [400, 300]}
  ars-zoo:
    algo: ars
    budget_steps: 2000000
    normalize_obs: true       # zoo: normalize dict(norm_obs=True, norm_reward=False)
    hyperparams:
      learning_rate: 0.018
      n_delta: 4
      n_top: 1
      delta_std: 0.1
      zero_policy: false
      policy_kwargs: {net_arch: [16]}

# --quick: tiny budgets for every run, 1 seed, small evaluations (exercises the whole pipeline in about a minute)
quick:
  seeds: [0]
  budget_steps: {random: 0, zeroth_order: 3000, population_es: 3000, ddpg: 400, sac: 400, ars: 3000}
  learning_starts: 200
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
