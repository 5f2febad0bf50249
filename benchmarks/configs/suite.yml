# The suite benchmark: the package's env presets (sb3_gradfree/hyperparams/*.yml, found by benchmarks/tune.py on search
# seeds 100-102, MountainCarContinuous-v0's on 100-107) on benchmark seeds 0-1 (0-4 or 0-9 where a run says), each for
# its preset's n_timesteps (at most the zoo's ARS budget for the env; below it for Swimmer-v5, Hopper-v5,
# HalfCheetah-v5, Walker2d-v5 and BipedalWalker-v3: configs/tune.yml), and sb3-contrib ARS with the zoo's settings
# (rl_zoo3 2.9.2, hyperparams/ars.yml; its v4 MuJoCo settings on the v5 tasks) under the same protocol. Per env: at
# least 5 seeds for the algorithm README recommends there, 2 for the others. A run of ours names no budget: it trains
# for its preset's n_timesteps.
# Thresholds and the zoo's published numbers: benchmarks/report, benchmarks/configs/zoo_ars.yml.
#   python -m benchmarks.compare --config benchmarks/configs/suite.yml --out benchmarks/results/suite --jobs 2 \
#     --checkpoints /work/bench-state/suite-checkpoints
# An env's runs are added once its presets are shipped (a run of ours with `preset: auto` and no preset fails to load).
seeds: [0, 1]
#: the suite's envs: every one gets runs of each algorithm of ours once its presets ship (REPORT.md lists those without)
envs: [CartPole-v1, Acrobot-v1, MountainCarContinuous-v0, Pendulum-v1, LunarLander-v3, Swimmer-v5, Hopper-v5,
       HalfCheetah-v5, Walker2d-v5, BipedalWalker-v3, Ant-v5]
checkpoint_every_seconds: 600
evaluation:
  every_steps: 10000
  episodes: 10
  final_episodes: 100       # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

#: README's recommendation per env (5 seeds; the others 2): the best mean final of the search's confirmation, or of
#: the benchmark seeds where those ranked the algorithms the other way (Hopper-v5, HalfCheetah-v5, BipedalWalker-v3)
recommended:
  CartPole-v1: zeroth_order
  Acrobot-v1: population_es
  MountainCarContinuous-v0: zeroth_order
  Pendulum-v1: zeroth_order
  LunarLander-v3: zeroth_order
  Swimmer-v5: zeroth_order
  Hopper-v5: cem
  HalfCheetah-v5: zeroth_order
  Walker2d-v5: cmaes   # first by its search's confirmation and by the benchmark seeds' mean (CEM's 12 below)
  BipedalWalker-v3: pgpe
  Ant-v5: zeroth_order   # its only preset

x-recommended: &recommended [0, 1, 2, 3, 4]
x-ten: &ten [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]   # LunarLander-v3's goal: solved on >= 9 of 10 seeds by each seed algorithm
x-pendulum-ars: &pendulum-ars   # the zoo's Pendulum-v1 settings, which its Acrobot, MountainCarContinuous and LunarLander reuse
  learning_rate: 0.018
  n_delta: 4
  n_top: 1
  delta_std: 0.1
  zero_policy: false
  policy_kwargs: {net_arch: [16]}

runs:
  CartPole-v1.zeroth_order: {env: CartPole-v1, algo: zeroth_order, preset: auto, seeds: *recommended, evaluation: {every_steps: 5000}}
  CartPole-v1.population_es: {env: CartPole-v1, algo: population_es, preset: auto, evaluation: {every_steps: 5000}}
  CartPole-v1.cem: {env: CartPole-v1, algo: cem, preset: auto, evaluation: {every_steps: 5000}}
  CartPole-v1.pgpe: {env: CartPole-v1, algo: pgpe, preset: auto, evaluation: {every_steps: 5000}}
  CartPole-v1.cmaes: {env: CartPole-v1, algo: cmaes, preset: auto, evaluation: {every_steps: 5000}}
  CartPole-v1.ars-zoo: {env: CartPole-v1, algo: ars, budget_steps: 50000, seeds: *recommended, evaluation: {every_steps: 5000},
                        hyperparams: {policy: LinearPolicy, n_delta: 2}}

  Acrobot-v1.population_es: {env: Acrobot-v1, algo: population_es, preset: auto, seeds: *recommended, evaluation: {every_steps: 20000}}
  Acrobot-v1.zeroth_order: {env: Acrobot-v1, algo: zeroth_order, preset: auto, evaluation: {every_steps: 20000}}
  Acrobot-v1.cem: {env: Acrobot-v1, algo: cem, preset: auto, evaluation: {every_steps: 20000}}
  Acrobot-v1.pgpe: {env: Acrobot-v1, algo: pgpe, preset: auto, evaluation: {every_steps: 20000}}
  Acrobot-v1.cmaes: {env: Acrobot-v1, algo: cmaes, preset: auto, evaluation: {every_steps: 20000}}
  Acrobot-v1.ars-zoo: {env: Acrobot-v1, algo: ars, budget_steps: 500000, normalize_obs: true, seeds: *recommended,
                       evaluation: {every_steps: 20000}, hyperparams: *pendulum-ars}

  MountainCarContinuous-v0.cem: {env: MountainCarContinuous-v0, algo: cem, preset: auto, seeds: *recommended,
                                 evaluation: {every_steps: 20000}}
  MountainCarContinuous-v0.zeroth_order: {env: MountainCarContinuous-v0, algo: zeroth_order, preset: auto,
                                          seeds: *recommended, evaluation: {every_steps: 20000}}
  MountainCarContinuous-v0.population_es: {env: MountainCarContinuous-v0, algo: population_es, preset: auto,
                                           evaluation: {every_steps: 20000}}
  MountainCarContinuous-v0.pgpe: {env: MountainCarContinuous-v0, algo: pgpe, preset: auto, evaluation: {every_steps: 20000}}
  MountainCarContinuous-v0.cmaes: {env: MountainCarContinuous-v0, algo: cmaes, preset: auto, evaluation: {every_steps: 20000}}
  # seeds 5-9 ran on the machine of ZerothOrder's records (0-4 on another), so that their CPU seconds compare
  MountainCarContinuous-v0.ars-zoo: {env: MountainCarContinuous-v0, algo: ars, budget_steps: 500000, normalize_obs: true,
                                     seeds: *ten, evaluation: {every_steps: 20000},
                                     hyperparams: {<<: *pendulum-ars, delta_std: 0.2}}

  Pendulum-v1.zeroth_order: {env: Pendulum-v1, algo: zeroth_order, preset: auto, seeds: *recommended, evaluation: {every_steps: 50000}}
  Pendulum-v1.population_es: {env: Pendulum-v1, algo: population_es, preset: auto, evaluation: {every_steps: 50000}}
  Pendulum-v1.cem: {env: Pendulum-v1, algo: cem, preset: auto, evaluation: {every_steps: 50000}}
  Pendulum-v1.pgpe: {env: Pendulum-v1, algo: pgpe, preset: auto, evaluation: {every_steps: 50000}}
  Pendulum-v1.cmaes: {env: Pendulum-v1, algo: cmaes, preset: auto, evaluation: {every_steps: 50000}}
  Pendulum-v1.ars-zoo: {env: Pendulum-v1, algo: ars, budget_steps: 2000000, normalize_obs: true, seeds: *recommended,
                        evaluation: {every_steps: 50000}, hyperparams: *pendulum-ars}
  LunarLander-v3.zeroth_order: {env: LunarLander-v3, algo: zeroth_order, preset: auto, seeds: *ten, evaluation: {every_steps: 50000}}
  LunarLander-v3.population_es: {env: LunarLander-v3, algo: population_es, preset: auto, seeds: *ten, evaluation: {every_steps: 50000}}
  LunarLander-v3.cem: {env: LunarLander-v3, algo: cem, preset: auto, evaluation: {every_steps: 50000}}
  LunarLander-v3.cmaes: {env: LunarLander-v3, algo: cmaes, preset: auto, evaluation: {every_steps: 50000}}
  LunarLander-v3.pgpe: {env: LunarLander-v3, algo: pgpe, preset: auto, evaluation: {every_steps: 50000}}
  # ZerothOrder's Swimmer-v5 preset as its search chose it (4 directions, the best 1), at the search's 1M: the preset
  # before its directions doubled for the zoo's 2M (Swimmer-v5.zeroth_order.zoo-budget-8-directions is the preset now)
  Swimmer-v5.zeroth_order: {env: Swimmer-v5, algo: zeroth_order, preset: auto, budget_steps: 1000000, seeds: *recommended,
                            hyperparams: {n_directions: 4, top_k: 1}, evaluation: {every_steps: 50000}}
  Swimmer-v5.population_es: {env: Swimmer-v5, algo: population_es, preset: auto, evaluation: {every_steps: 50000}}
  Swimmer-v5.cem: {env: Swimmer-v5, algo: cem, preset: auto, evaluation: {every_steps: 50000}}
  Swimmer-v5.pgpe: {env: Swimmer-v5, algo: pgpe, preset: auto, evaluation: {every_steps: 50000}}
  Swimmer-v5.cmaes: {env: Swimmer-v5, algo: cmaes, preset: auto, evaluation: {every_steps: 50000}}
  # HalfCheetah-v5's runs of ours train on EnvPool's env, as their search's trials did (evaluations on gymnasium's)
  HalfCheetah-v5.zeroth_order: {env: HalfCheetah-v5, algo: zeroth_order, preset: auto, seeds: *recommended,
                                hyperparams: {evaluator: envpool}, evaluation: {every_steps: 100000}}
  HalfCheetah-v5.population_es: {env: HalfCheetah-v5, algo: population_es, preset: auto, seeds: *recommended,
                                 hyperparams: {evaluator: envpool}, evaluation: {every_steps: 100000}}
  HalfCheetah-v5.cem: {env: HalfCheetah-v5, algo: cem, preset: auto, hyperparams: {evaluator: envpool},
                      evaluation: {every_steps: 100000}}
  HalfCheetah-v5.pgpe: {env: HalfCheetah-v5, algo: pgpe, preset: auto, hyperparams: {evaluator: envpool},
                       evaluation: {every_steps: 100000}}
  HalfCheetah-v5.cmaes: {env: HalfCheetah-v5, algo: cmaes, preset: auto, hyperparams: {evaluator: envpool},
                        evaluation: {every_steps: 100000}}
  Hopper-v5.zeroth_order: {env: Hopper-v5, algo: zeroth_order, preset: auto, seeds: *recommended, evaluation: {every_steps: 100000}}
  Hopper-v5.population_es: {env: Hopper-v5, algo: population_es, preset: auto, evaluation: {every_steps: 100000}}
  Hopper-v5.pgpe: {env: Hopper-v5, algo: pgpe, preset: auto, evaluation: {every_steps: 100000}}
  # CEM's seeds 0-1 ended above ZerothOrder's (3147.6 and 3254.5, both solved): all five benchmark seeds
  Hopper-v5.cem: {env: Hopper-v5, algo: cem, preset: auto, seeds: *recommended, evaluation: {every_steps: 100000}}
  Hopper-v5.cmaes: {env: Hopper-v5, algo: cmaes, preset: auto, evaluation: {every_steps: 100000}}
  Walker2d-v5.population_es: {env: Walker2d-v5, algo: population_es, preset: auto, seeds: *recommended, evaluation: {every_steps: 100000}}
  Walker2d-v5.zeroth_order: {env: Walker2d-v5, algo: zeroth_order, preset: auto, evaluation: {every_steps: 100000}}
  # CEM's seeds 0-1 ended above PopulationES's (2181.3 and 2144.6 against 1732.6 and 2007.2): all five benchmark seeds
  Walker2d-v5.cem: {env: Walker2d-v5, algo: cem, preset: auto, seeds: *recommended, evaluation: {every_steps: 100000}}
  Walker2d-v5.pgpe: {env: Walker2d-v5, algo: pgpe, preset: auto, evaluation: {every_steps: 100000}}
  # CMAES's search confirmation (1889.1, 627.2, 2197.4: mean 1571.2) is above PopulationES's (1421.5): all five seeds
  Walker2d-v5.cmaes: {env: Walker2d-v5, algo: cmaes, preset: auto, seeds: *recommended, evaluation: {every_steps: 100000}}
  # BipedalWalker-v3's runs of ours train on EnvPool's env, as their search's trials did (evaluations on gymnasium's)
  BipedalWalker-v3.zeroth_order: {env: BipedalWalker-v3, algo: zeroth_order, preset: auto, seeds: *recommended,
                                  hyperparams: {evaluator: envpool}, evaluation: {every_steps: 100000}}
  BipedalWalker-v3.population_es: {env: BipedalWalker-v3, algo: population_es, preset: auto, seeds: *recommended,
                                   hyperparams: {evaluator: envpool}, evaluation: {every_steps: 100000}}
  BipedalWalker-v3.cem: {env: BipedalWalker-v3, algo: cem, preset: auto, hyperparams: {evaluator: envpool},
                        evaluation: {every_steps: 100000}}
  # PGPE's seeds 0-1 ended above ZerothOrder's (270.6 and 230.1): all five benchmark seeds, which ranked it first
  BipedalWalker-v3.pgpe: {env: BipedalWalker-v3, algo: pgpe, preset: auto, seeds: *recommended,
                         hyperparams: {evaluator: envpool}, evaluation: {every_steps: 100000}}
  BipedalWalker-v3.cmaes: {env: BipedalWalker-v3, algo: cmaes, preset: auto, hyperparams: {evaluator: envpool},
                          evaluation: {every_steps: 100000}}
  # the recommended presets at the zoo's ARS budgets (Swimmer-v5 2M, Hopper-v5 7M, HalfCheetah-v5 12.5M): the same
  # presets, trained for longer; Swimmer-v5's ZerothOrder with its search's 4 directions, the best 1 (the preset then)
  Swimmer-v5.zeroth_order.zoo-budget: {env: Swimmer-v5, algo: zeroth_order, preset: auto, budget_steps: 2000000,
                                       seeds: *recommended, hyperparams: {n_directions: 4, top_k: 1},
                                       evaluation: {every_steps: 50000}}
  Hopper-v5.cem.zoo-budget: {env: Hopper-v5, algo: cem, preset: auto, budget_steps: 7000000, seeds: *recommended,
                             evaluation: {every_steps: 100000}}
  HalfCheetah-v5.zeroth_order.zoo-budget: {env: HalfCheetah-v5, algo: zeroth_order, preset: auto, budget_steps: 12500000,
                                           seeds: *recommended, hyperparams: {evaluator: envpool},
                                           evaluation: {every_steps: 250000}}
  # Walker2d-v5's recommended preset at 20M env steps (the zoo's ARS ran 75M) and BipedalWalker-v3's at 15M (3x its
  # preset budget), as their presets' runs train (BipedalWalker-v3 on EnvPool's env; evaluations on gymnasium's)
  Walker2d-v5.cmaes.20M: {env: Walker2d-v5, algo: cmaes, preset: auto, budget_steps: 20000000, seeds: *recommended,
                          evaluation: {every_steps: 250000}}
  BipedalWalker-v3.pgpe.15M: {env: BipedalWalker-v3, algo: pgpe, preset: auto, budget_steps: 15000000, seeds: *recommended,
                              hyperparams: {evaluator: envpool}, evaluation: {every_steps: 250000}}
  # Swimmer-v5's at the same budget (4 directions) with the centre's learning rate decaying linearly to 0 over the run
  # (rl-zoo's lin_X), so that the last iterate settles; on the search seeds it did not (configs/swimmer_schedules.yml)
  Swimmer-v5.zeroth_order.zoo-budget-lr-decay: {env: Swimmer-v5, algo: zeroth_order, preset: auto, budget_steps: 2000000,
                                                seeds: *recommended,
                                                hyperparams: {n_directions: 4, top_k: 1, learning_rate: lin_0.442},
                                                evaluation: {every_steps: 50000}}
  # BipedalWalker-v3's at 15M with each candidate scored on 2 episodes instead of 1: the 15M runs fall in 7-18% of the
  # held-out episodes (one seed in none), and a candidate that is lucky on one terrain is selected less often
  BipedalWalker-v3.pgpe.15M-2-episodes: {env: BipedalWalker-v3, algo: pgpe, preset: auto, budget_steps: 15000000,
                                         seeds: *recommended, hyperparams: {evaluator: envpool, n_eval_episodes: 2},
                                         evaluation: {every_steps: 250000}}
  # BipedalWalker-v3's at 15M with the centre's learning rate decaying linearly to 0 over the run (as PGPE's default
  # does): the 15M runs pass 300 on the periodic checks and then fall back in their last millions of steps
  BipedalWalker-v3.pgpe.15M-lr-decay: {env: BipedalWalker-v3, algo: pgpe, preset: auto, budget_steps: 15000000,
                                       seeds: *recommended, hyperparams: {evaluator: envpool, learning_rate: lin_0.0247},
                                       evaluation: {every_steps: 250000}}
  # Walker2d-v5's CMAES at 20M with the choice of its search with trials of 4M env steps (tune.yml's searches; trial 2,
  # finals 3136.6, 2919.4, 3030.5 on the search seeds): MLP [32] from a zero output layer, sigma0 0.29. It ends at
  # 2428.9 +/- 343.5 (the linear preset's 2445.8 +/- 1539.0): steadier, no higher; each seed's periodic evaluations
  # (10 episodes) peak at 3206-3607 and fall back
  Walker2d-v5.cmaes.20M-mlp32: {env: Walker2d-v5, algo: cmaes, preset: auto, budget_steps: 20000000, seeds: *recommended,
                                hyperparams: {policy: MlpPolicy, sigma: 0.29,
                                              policy_kwargs: {net_arch: [32], normalize_obs: true, zero_output: true}},
                                evaluation: {every_steps: 250000}}
  # Walker2d-v5's CMAES preset at 20M with twice the population (96 candidates an iteration; IPOP-CMA-ES's remedy for
  # a multimodal landscape): at 48, seeds 0, 2 and 4 settle by 1-6M on gaits of about 600-2,300 and never climb past
  # 2,400 (held-out 1747.2, 817.4, 1273.4), while seeds 1 and 3 climb to 4972.0 and 3418.6. At 96 seeds 0-2 end at
  # 1191.8, 3585.1 and 834.2 (the preset's 1747.2, 4972.0, 817.4): stuck seeds stay stuck and the walking one walks
  # slower, so it ran on three seeds
  Walker2d-v5.cmaes.20M-96: {env: Walker2d-v5, algo: cmaes, preset: auto, budget_steps: 20000000, seeds: [0, 1, 2],
                             hyperparams: {n_perturbations: 96}, evaluation: {every_steps: 250000}}
  # the preset with restarts: a run whose iteration reward (its best candidate's training return) has not passed its
  # best for 150 iterations starts again from theta 0 and sigma0 with the same 48 candidates, at most 4 times, and the
  # policy stays the best stalled run's mean until a new run's mean reward over 20 iterations is higher. On the 20M
  # records the rule stalls seeds 0, 2 and 4 (at 4.3M, 4.3M and 1.6M env steps, best training returns 2010, 1898 and
  # 270) and neither seed 1 nor 3 (pycma's own criteria aside). First on the stuck seeds: seed 2 3725.4, seed 4 4294.1
  # (the preset's 817.4 and 1273.4), each after one restart, so on all five
  Walker2d-v5.cmaes.20M-restarts: {env: Walker2d-v5, algo: cmaes, preset: auto, budget_steps: 20000000,
                                   seeds: [2, 4, 0, 1, 3],
                                   hyperparams: {restarts: 4, restart_patience: 150, restart_popsize_factor: 1.0},
                                   evaluation: {every_steps: 250000}}
  # Swimmer-v5's CMAES preset at the zoo's budget: at 1M its two seeds were the steadiest (352.2 +/- 0.3)
  Swimmer-v5.cmaes.zoo-budget: {env: Swimmer-v5, algo: cmaes, preset: auto, budget_steps: 2000000, seeds: *recommended,
                                evaluation: {every_steps: 50000}}
  # Hopper-v5's PGPE preset at the zoo's 7M: at 3M its two seeds were the steadiest (2981.1 +/- 9.3, still rising). At
  # 7M they end at 3120.0 and 2800.3, below CEM's 3225.1 and 3279.4 on the same seeds: two seeds, not five
  Hopper-v5.pgpe.zoo-budget: {env: Hopper-v5, algo: pgpe, preset: auto, budget_steps: 7000000, seeds: [0, 1],
                              evaluation: {every_steps: 100000}}
  # BipedalWalker-v3's at 15M with the decaying learning rate and twice the directions (16, 32 candidates an iteration):
  # a gradient estimate of half the variance, so that fewer updates step into a gait that falls. It ends at 287.2 +/-
  # 13.1, 1/5 at 300: no steadier than the 8 directions (287.6 +/- 16.2 constant, 282.8 +/- 31.6 decaying)
  BipedalWalker-v3.pgpe.15M-lr-decay-16-directions: {env: BipedalWalker-v3, algo: pgpe, preset: auto,
                                                     budget_steps: 15000000, seeds: *recommended,
                                                     hyperparams: {evaluator: envpool, learning_rate: lin_0.0247,
                                                                   n_directions: 16},
                                                     evaluation: {every_steps: 250000}}
  # BipedalWalker-v3's at 15M with the decaying learning rate and common random numbers (every candidate of an
  # iteration on the same terrain): a direction's two returns then differ by its parameters, not by its terrain. It
  # ends at 298.7, 300.7, 291.6, 296.3 and 239.0 (285.2 +/- 23.3, 1/5 at 300): falls in at most 2 of 100 held-out
  # episodes per seed, and slower walks (medians 240.9-304.2), no nearer 3 seeds of 5 at 300
  BipedalWalker-v3.pgpe.15M-lr-decay-crn: {env: BipedalWalker-v3, algo: pgpe, preset: auto, budget_steps: 15000000,
                                           seeds: *recommended,
                                           hyperparams: {evaluator: envpool, learning_rate: lin_0.0247,
                                                         common_random_numbers: true},
                                           evaluation: {every_steps: 250000}}
  # Ant-v5 (the ARS paper's threshold 3580): ZerothOrder's Ant-v5 preset, RL Zoo's ARS settings for Ant-v4 (as
  # configs/ant_probe.yml, which reached 3473.6 after 10M on search seed 100, still rising), for 15M of the zoo's 75M,
  # the preset's budget until its 20M run below. It names the settings, as the preset is made from them
  Ant-v5.zeroth_order.zoo-ars: {env: Ant-v5, algo: zeroth_order, budget_steps: 15000000, seeds: *recommended,
                                hyperparams: &ant-zoo-ars {policy: LinearPolicy, n_directions: 60, top_k: 20, learning_rate: 1.2,
                                              sigma: 0.025, normalize_step: true, fitness_shaping: none,
                                              n_eval_episodes: 1, reward_offset: -1.0,
                                              policy_kwargs: {bias: false, normalize_obs: true, zero_output: true}},
                                evaluation: {every_steps: 250000}}
  # the same at 20M (of the zoo's 75M): at 15M seeds 0 and 4 (3569.5 and 3366.5) still rise. It ends at 3809.5 +/-
  # 570.2, 4 of 5 seeds at 3580 (at 15M 3540.1 +/- 542.7, 2 of 5): the preset's budget since, this its run
  # (tests/test_presets.py)
  Ant-v5.zeroth_order.zoo-ars-20M: {env: Ant-v5, algo: zeroth_order, budget_steps: 20000000, seeds: *recommended,
                                    hyperparams: *ant-zoo-ars, evaluation: {every_steps: 250000}}
  # Hopper-v5's CEM preset at the zoo's 7M with each candidate scored on 2 episodes instead of 1: its 7M runs end at
  # 3012.2-3340.1 with held-out stds of 283-391 (some episodes fall; at 3M three seeds fell in none), and a candidate
  # that stays up from one start state only is selected less often. It ends at 3149.3 and 3172.2 on seeds 0-1 (held-out
  # stds 39.0 and 18.9, no episode below 3000; the preset's 3225.1 and 3279.4): it falls no more and hops slower, at
  # first reaching 3000 at 4.1M and 4.4M (the preset at 1.3M and 0.8M), so it ran on two seeds
  Hopper-v5.cem.zoo-budget-2-episodes: {env: Hopper-v5, algo: cem, preset: auto, budget_steps: 7000000,
                                        seeds: [0, 1], hyperparams: {n_eval_episodes: 2},
                                        evaluation: {every_steps: 100000}}
  # Hopper-v5's CEM preset at the zoo's 7M with its variance floor (extra_noise) decaying linearly to 0 over the run:
  # the refitted variance settles where the floor holds it (a search spread of about 0.078 on every seed from 0.3M to
  # 7M), so the last iterations search as widely as the first; with the floor decaying, the spread narrows and the
  # last iterate settles. On seeds 0 and 4, the preset's two lowest (3225.1 and 3012.2 at 7M). On seed 4 it ends at
  # 2319.9, 45 of 100 held-out episodes below 2500 (the preset's 5): its periodic evaluations rise to 3212 at 4M
  # (spread 0.051) and fall back as the spread narrows (0.024 at 6.4M)
  Hopper-v5.cem.zoo-budget-noise-decay: {env: Hopper-v5, algo: cem, preset: auto, budget_steps: 7000000,
                                        seeds: [0, 4], hyperparams: {extra_noise: lin_0.00127},
                                        evaluation: {every_steps: 100000}}
  # the other way: twice the floor (extra_noise 0.00254), a wider settled spread, so that the iterate the spread
  # selects scores well over a wider neighbourhood of its parameters. On seeds 4 and 0, the preset's two lowest
  # (3012.2 and 3225.1 at 7M). Seed 4: 3273.1 +/- 9.6, no held-out episode below 3000 (the preset's 9); seed 0: 1837.2,
  # 67 of 100 below 2500, its last periodic evaluations falling
  Hopper-v5.cem.zoo-budget-noise-2x: {env: Hopper-v5, algo: cem, preset: auto, budget_steps: 7000000,
                                     seeds: [0, 4], hyperparams: {extra_noise: 0.00254},
                                     evaluation: {every_steps: 100000}}
  # the same preset with twice the candidates an iteration (32, the best 13): half the iterations, each a mean of twice
  # the elites, so that a step follows the returns more and the sampling noise less. Seed 4: 3276.8 +/- 9.9, none
  # below 3000; its spread settles at about 0.11, as with twice the floor. Seed 0: 2880.4, 27 of 100 below 2500 (the
  # preset's 4)
  Hopper-v5.cem.zoo-budget-32: {env: Hopper-v5, algo: cem, preset: auto, budget_steps: 7000000, seeds: [0, 4],
                                hyperparams: {n_perturbations: 32, top_k: 13}, evaluation: {every_steps: 100000}}
  # the same preset with a hidden layer of 64 units instead of 32: the preset's 7M seeds that stay up hop at 3287-3422
  # on average (seed 4 at 3073), so the lever is a faster gait, not fewer falls, and the wider spreads above found
  # none. On seeds 4 and 0, the preset's two lowest (3012.2 and 3225.1 at 7M). Seed 4: 3040.2, median 3258.0 (the
  # preset's 3072.4), 7 of 100 below 2500 (the preset's 5); seed 0: 2877.8 (the preset's 3225.1)
  Hopper-v5.cem.zoo-budget-64: {env: Hopper-v5, algo: cem, preset: auto, budget_steps: 7000000, seeds: [4, 0],
                                hyperparams: {policy_kwargs: {net_arch: [64], normalize_obs: true}},
                                evaluation: {every_steps: 100000}}
  # the same preset with CMA-ES's rank weights on its 6 elites (elite_weights log: the best elite weighs 0.40, the
  # sixth 0.02): the mean moves further toward the best candidates each iteration, for a faster gait. Seeds 4 and 0.
  # Seed 4: 2914.5, median 3339.3 (the preset's 3072.4), 19 of 100 below 2500 (the preset's 5); seed 0: 2922.5
  Hopper-v5.cem.zoo-budget-log-weights: {env: Hopper-v5, algo: cem, preset: auto, budget_steps: 7000000, seeds: [4, 0],
                                         hyperparams: {elite_weights: log}, evaluation: {every_steps: 100000}}
  # BipedalWalker-v3's at 15M on normalised observations (the running mean and std of what the policy saw, as ARS's
  # V2): its observations range from joint speeds of about 1 to lidar fractions that barely move, and a linear policy
  # from zero weighs them all with one sigma. First on seeds 2 and 4, where the 15M run falls most (4 and 2 of 100
  # held-out episodes below 0; means 285.6 and 267.4, medians 307.4 and 306.7): 280.5 and 307.1, so on seeds 0 and 1
  # as well: 230.5 and 198.6 (the preset's 289.6 and 278.9), none of their held-out episodes at 300, 7 and 9 below 0.
  # Below the preset on three seeds of four, so seed 3 did not run
  BipedalWalker-v3.pgpe.15M-normalized: {env: BipedalWalker-v3, algo: pgpe, preset: auto, budget_steps: 15000000,
                                         seeds: [2, 4, 0, 1],
                                         hyperparams: {evaluator: envpool,
                                                       policy_kwargs: {bias: false, normalize_obs: true,
                                                                       zero_output: true}},
                                         evaluation: {every_steps: 250000}}
  # BipedalWalker-v3's at 15M with common random numbers at the preset's constant learning rate: with the decaying
  # rate they fell in at most 2 of 100 held-out episodes a seed but walked slower (medians 240.9-304.2)
  BipedalWalker-v3.pgpe.15M-crn: {env: BipedalWalker-v3, algo: pgpe, preset: auto, budget_steps: 15000000,
                                  seeds: [2, 4], hyperparams: {evaluator: envpool, common_random_numbers: true},
                                  evaluation: {every_steps: 250000}}
  # Swimmer-v5's ZerothOrder at the zoo's 2M with twice its search's directions (8, the best 2 of them in the step):
  # with 4 its final iterates end within 349.0-360.8 on seeds 0-4 and swing by 8.5-18.5 between periodic checks after
  # 1M, a step that follows one direction of four (8 directions: 5.3-12.6). It ends at 358.9 +/- 1.5 (all five above the zoo's 355.3), and on the search
  # seeds (configs/swimmer_schedules.yml) level with 4 directions and steadier: the preset since, this its run
  Swimmer-v5.zeroth_order.zoo-budget-8-directions: {env: Swimmer-v5, algo: zeroth_order, preset: auto,
                                                    budget_steps: 2000000, seeds: *recommended,
                                                    hyperparams: {n_directions: 8, top_k: 2},
                                                    evaluation: {every_steps: 50000}}
  # the zoo's ARS on the MuJoCo envs
  # seeds 0-1, 2 and 3 ran on three machines; seed 3 on the one of ZerothOrder's 1M-step records, so that their CPU
  # seconds compare
  Swimmer-v5.ars-zoo: {env: Swimmer-v5, algo: ars, budget_steps: 2000000, seeds: [0, 1, 2, 3], evaluation: {every_steps: 50000},
                       hyperparams: {policy: LinearPolicy, learning_rate: 0.02, delta_std: 0.01, n_delta: 1, n_top: 1}}
  Hopper-v5.ars-zoo: {env: Hopper-v5, algo: ars, budget_steps: 7000000, normalize_obs: true, evaluation: {every_steps: 100000},
                      hyperparams: {policy: LinearPolicy, learning_rate: 0.01, delta_std: 0.025, n_delta: 8, n_top: 4,
                                    alive_bonus_offset: -1}}

quick:
  seeds: [0]
  budget_steps: {zeroth_order: 3000, population_es: 3000, cem: 3000, pgpe: 3000, cmaes: 3000, ars: 3000}
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
