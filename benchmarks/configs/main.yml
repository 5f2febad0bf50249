# The main comparison: what the package ships against SB3's DDPG and SAC at the zoo's full budgets, sb3-contrib ARS
# and random actions, under one protocol. The deterministic (for ours: unperturbed) policy plays 10 fixed-seed episodes
# every 10k env steps (and at the start and the end); the final policy plays 100 held-out episodes. One torch thread
# and one core per run, two runs at a time on the 2-core machine. Hyperparameters of DDPG, SAC and ARS: the zoo's
# tuned ones, as in compare.yml (rl-baselines3-zoo hyperparams/{ddpg,sac,ars}.yml, LunarLanderContinuous).
#   python -m benchmarks.compare --config benchmarks/configs/main.yml --out benchmarks/results/main --jobs 2
# DDPG and SAC take about 1 and 2.5 CPU-hours a seed: they write checkpoints (keep them outside the checkout with
# --checkpoints DIR) and resume after a kill.
env: LunarLanderContinuous-v3
seeds: [0, 1, 2, 3, 4]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

# The shipped defaults: seeds 0-9, 10-14 run on the machine that ran SAC's seed 1 and DDPG's seeds 3-4, 15-19 on the
# one that ran SAC's seed 2, and 20-24 on the one that ran SAC's seeds 3-4 (seconds compare only between records of
# one machine: report.py pairs CPU seconds by the records' `machine`)
x-timed-per-machine: &timed-per-machine [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24]

runs:
  random:
    algo: random
    budget_steps: 0
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  population_es:            # PopulationES("MlpPolicy", env): the defaults are the LunarLanderContinuous-v3 preset
    algo: population_es
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    seeds: *timed-per-machine
  zeroth_order:
    algo: zeroth_order
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    seeds: *timed-per-machine
  cem:                      # CEM("MlpPolicy", env): its LunarLanderContinuous-v3 preset
    algo: cem
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  pgpe:
    algo: pgpe
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  cmaes:
    algo: cmaes
    preset: LunarLanderContinuous-v3
    budget_steps: 2000000
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  evotorch-pgpe:            # EvoTorch's own recipe (its notebook Gym_Experiments_with_PGPE_and_CoSyNE): linear policy
    algo: evotorch_pgpe     # without bias, popsize 200, radius 4.5, ClipUp max speed radius / 15, step half of it
    budget_steps: 2000000
    seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
    problem: {network: "Linear(obs_length, act_length, bias=False)", observation_normalization: false, num_episodes: 1}
    hyperparams: {popsize: 200, radius_init: 4.5, center_learning_rate: 0.15, stdev_learning_rate: 0.1,
                  optimizer: clipup, optimizer_config: {max_speed: 0.3, momentum: 0.9}}
  population_es-seed-report:  # the seminar report's Algorithm 2: n 10, sigma 0.5, one episode; 5 seeds, as its
    algo: population_es         # short episodes in lockstep batches of 10 make it ~450 CPU s a run (4.9k env steps/s)
    preset: seed-report
    budget_steps: 2000000
  zeroth_order-seed-report:   # the seminar report's Algorithm 1: sigma 0.5, learning rate 0.01, one episode
    algo: zeroth_order
    preset: seed-report
    budget_steps: 2000000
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
  ddpg-zoo:                 # the zoo's 300k steps
    algo: ddpg
    budget_steps: 300000
    hyperparams:
      gamma: 0.98
      buffer_size: 200000
      learning_starts: 10000
      action_noise_std: 0.1   # zoo: noise_type normal, noise_std 0.1
      gradient_steps: -1
      train_freq: [1, episode]
      learning_rate: 0.001
      policy_kwargs: {net_arch: [400, 300]}
  sac-zoo:                  # the zoo's 500k steps; lin_7.3e-4 decays to 0 over them, as the zoo's does
    algo: sac
    budget_steps: 500000
    seeds: [0, 1, 2]          # hours a seed (below), and its replay buffer is too large for a checkpoint kept with the records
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
    # Every seed on one torch thread. A seed takes hours (on an AMD EPYC core: 27.9 ms of wall a gradient step,
    # about 3.9 h for 500k steps; benchmarks/results/sac_threads.md): a run stopped midway resumes from its last
    # checkpoint (every 10 minutes) when started again with the same checkpoints folder.

# --quick: tiny budgets for every run, 1 seed, small evaluations
quick:
  seeds: [0]
  budget_steps: {random: 0, zeroth_order: 3000, population_es: 3000, cem: 3000, pgpe: 3000, cmaes: 3000, ddpg: 600,
                 sac: 600, ars: 3000, evotorch_pgpe: 3000}
  learning_starts: 200
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
