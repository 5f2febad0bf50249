# The preset search (benchmarks/tune.py): Optuna trials on search seeds 100-102 (MountainCarContinuous-v0: 100-107;
# the suite benchmark uses 0-9), each trained under the benchmark protocol for the env's budget_steps, shorter than
# the suite's budgets, and pruned on its periodic evaluations after warmup_evaluations (by Optuna's median pruner
# unless the search names another: pruner below). An env's hyperparams are fixed for every trial: the survival-bonus offsets of the zoo's ARS
# settings (alive_bonus_offset).
# first_trials: per algorithm, settings tried before the sampler's own (Optuna's enqueue_trial; again where such a
# trial's run was killed), in the search space's parameters: the zoo's ARS settings where ZerothOrder's space holds
# them (ARS's step alpha is learning_rate 2 * alpha / sigma here, as ZerothOrder's delta carries sigma and halves the
# pair's difference; hidden 16 -> mlp32). The zoo's linear ARS policy has no bias and clips its actions; ours has
# the bias optional and squashes with tanh.
# engine: what an env's trials train on, where EnvPool is the same task and cheaper (benchmarks/results/envpool/
# parity.md; mujoco_cost.md, untrained policies: BipedalWalker-v3 3.4x, HalfCheetah-v5 1.4x the env steps per CPU
# second of gymnasium's engine, Hopper and Walker2d 0.87x and 0.79x while their episodes are short); every evaluation
# is on gymnasium's env, and the preset leaves the engine out.
# n_timesteps: the budget of the preset the search finds, written into the preset and run by the suite benchmark: the
# zoo's ARS budget for the classic envs and LunarLander-v3; below it for Swimmer-v5 (1M of the zoo's 2M, its trials'
# budget: at 2M ZerothOrder's preset took 0.32 of the zoo's ARS's CPU seconds on the same machine, above the goal's
# 1/5, while its trials had reached 359.3, 354.8, 356.7 in 1M) and for the four envs whose zoo budgets take hours a
# trial (Hopper-v5 3M of its 7M, HalfCheetah-v5 5M of 12.5M, Walker2d-v5 5M of 75M, BipedalWalker-v3 5M of 100M).
# pruner: Optuna's median pruner unless an env's search names the margin pruner (tune.py's MarginPruner), which
# stops only a trial whose best report is behind the best finished trial's by more than the margin of that trial's
# progress since step 0. Its margins and warm-ups: on the periodic evaluations of the shipped presets' benchmark
# seeds, replayed as trials (two seeds finished, a third running), no run that ends above both finished ones is
# stopped (tests/test_benchmarks_results.py).
# searches: an env's searches of their own budget (tune.py --budget-steps N), with what they set apart from the
# env's search (evaluations, warm-up, startup trials, pruner, plan, engine, first trials).
# plan: the trials of a search run without --trials and --confirm, and how many of its best are confirmed on the
# other search seeds (an env's own plan may change a count). The classic envs' searches and LunarLander-v3's
# ZerothOrder and PopulationES ones ran 20-62 trials and confirmed 3 (their summaries list them); the others run this
# plan, so that the suite's MuJoCo and BipedalWalker part fits a few CPU-hours on 2 cores (benchmarks/results/envpool/
# mujoco_cost.md: its estimate), with 3 startup trials (the first trial, 2 random ones, then TPE and the pruner).
#   python -m benchmarks.tune --env Swimmer-v5 --algo zeroth_order                   # the plan
#   python -m benchmarks.tune --env Pendulum-v1 --algo zeroth_order --trials 30 --confirm 3
#   python -m benchmarks.tune --env Pendulum-v1 --algo zeroth_order --trials 20 --confirm 3 --budget-steps 2000000   # a search of its own
seeds: [100, 101, 102]
plan:
  trials: {zeroth_order: 10, population_es: 10, cem: 6, pgpe: 6, cmaes: 6}
  confirm: {zeroth_order: 2, population_es: 2, cem: 1, pgpe: 1, cmaes: 1}
startup_trials: 5             # random trials before TPE, and trials before the pruner prunes
warmup_evaluations: 3         # no pruning before this many periodic evaluations
evaluation:
  every_steps: 50000
  episodes: 5
  final_episodes: 20          # env seeds final_seed_offset + i: disjoint from every training and periodic-eval seed
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000


# the zoo's ARS policies and episode settings, as first trials share them: its policy starts from zero (sb3-contrib
# ARS's zero_policy; ours zeroes the output layer, theirs every weight, the same for a linear policy); linear-raw:
# with a bias and from a random output layer, as Swimmer-v5's trial 0 ran
x-linear-raw: &linear-raw {network: linear, normalize_obs: false, zero_output: false, n_eval_episodes: 1,
                           common_random_numbers: false}
x-nobias-raw: &nobias-raw {network: linear-nobias, normalize_obs: false, zero_output: true, n_eval_episodes: 1,
                           common_random_numbers: false}
x-nobias-normalised: &nobias-normalised {network: linear-nobias, normalize_obs: true, zero_output: true, n_eval_episodes: 1,
                                         common_random_numbers: false}
x-mlp-normalised: &mlp-normalised {network: mlp32, normalize_obs: true, zero_output: true, n_eval_episodes: 1,
                                   common_random_numbers: false}

envs:
  CartPole-v1: {n_timesteps: 50000, budget_steps: 50000, evaluation: {every_steps: 5000}}
  Acrobot-v1: {n_timesteps: 500000, budget_steps: 200000, evaluation: {every_steps: 20000}}
  MountainCarContinuous-v0:
    n_timesteps: 500000
    budget_steps: 500000
    # the best 3 of each search confirmed on 5 more search seeds: on 3, settings that find the flag only on some
    # seeds (CEM's and CMAES's choices: 3 of 5 and 1 of 2 benchmark seeds) looked as reliable as those that always do
    seeds: [100, 101, 102, 103, 104, 105, 106, 107]
    # trials 42 (ZerothOrder), 20 (CEM, PGPE, CMAES) and 40 (PopulationES) and later: each search's choice on 8
    # seeds again from a zero output layer (zero_output; from its random one, seeds 1 and 3 of the suite never found
    # the flag with CEM's: benchmarks/results/zero_output/mcc.md), ZerothOrder's also with the zoo's settings
    plan:
      trials: {zeroth_order: 66, population_es: 41, cem: 21, pgpe: 21, cmaes: 21}
      confirm: {zeroth_order: 3, population_es: 3, cem: 3, pgpe: 3, cmaes: 3}
    first_trials:
      zeroth_order:   # the zoo's ARS settings of Pendulum-v1, from a random output layer (trial 42)
        - {n_directions: 4, top_fraction: 0.25, sigma: 0.1, learning_rate: 0.36, network: mlp32, normalize_obs: true,
           zero_output: false, n_eval_episodes: 1, common_random_numbers: false}
        # the zoo's settings for this env (its Pendulum-v1 ones with delta_std 0.2: learning_rate 0.18 here), from a
        # random output layer as the zoo's (zero_policy: false) and from a zero one
        - {n_directions: 4, top_fraction: 0.25, sigma: 0.2, learning_rate: 0.18, network: mlp32, normalize_obs: true,
           zero_output: false, n_eval_episodes: 1, common_random_numbers: false}
        - {n_directions: 4, top_fraction: 0.25, sigma: 0.2, learning_rate: 0.18, network: mlp32, normalize_obs: true,
           zero_output: true, n_eval_episodes: 1, common_random_numbers: false}
        # the choices of the search (trial 44) and the shipped preset (trial 32), from a zero output layer
        - {n_directions: 4, top_fraction: 0.25, sigma: 0.0857687439335979, learning_rate: 0.15142391336502556,
           network: mlp32, normalize_obs: true, zero_output: true, n_eval_episodes: 1, common_random_numbers: false}
        - {n_directions: 8, top_fraction: 0.25, sigma: 0.11100257613912685, learning_rate: 1.5059576859606227,
           network: mlp64, normalize_obs: true, zero_output: true, n_eval_episodes: 3, common_random_numbers: false}
      population_es:
        - {n_perturbations: 16, sigma: 0.040570432326003145, top_k: 4, elitism: true, network: linear-nobias,
           normalize_obs: true, zero_output: true, n_eval_episodes: 1, common_random_numbers: false}
      cem:
        - {n_perturbations: 16, elite_fraction: 0.1882126153027429, sigma: 0.18885587459583283,
           extra_noise: 0.0010754812537634385, network: mlp32, normalize_obs: true, zero_output: true, n_eval_episodes: 2,
           common_random_numbers: false}
      pgpe:
        - {n_directions: 25, learning_rate: 0.05174645623871611, sigma: 0.3356494438431955,
           stdev_learning_rate: 0.19321194887741325, network: linear, normalize_obs: true, zero_output: true,
           n_eval_episodes: 1, common_random_numbers: true}
      cmaes:
        - {n_perturbations: 24, sigma: 0.05033879868890647, separable: false, network: mlp64, normalize_obs: true,
           zero_output: true, n_eval_episodes: 2, common_random_numbers: false}
  Pendulum-v1:
    n_timesteps: 2000000
    budget_steps: 500000
    first_trials:   # shared by the 500k-step search and the 2M-step one (tune.py --budget-steps 2000000)
      zeroth_order:
        # the zoo's ARS settings, from a random output layer (trial 20; trial 0 of the 2M-step search)
        - {n_directions: 4, top_fraction: 0.25, sigma: 0.1, learning_rate: 0.36, network: mlp32, normalize_obs: true,
           zero_output: false, n_eval_episodes: 1, common_random_numbers: false}
        # the 2M-step search's choice (its trial 10, the preset), from a zero output layer (its trial 20)
        - {n_directions: 16, top_fraction: 0.25, sigma: 0.7108712754193253, learning_rate: 0.24182543763871467,
           network: mlp64, normalize_obs: true, zero_output: true, n_eval_episodes: 1, common_random_numbers: true}
  LunarLander-v3:
    n_timesteps: 2000000
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    startup_trials: 3
    # CEM's search ran its 6 trials before it had a first trial (trial 6 is it)
    plan: {trials: {cem: 7}}
    # the LunarLanderContinuous-v3 presets of CEM, PGPE and CMAES, in their spaces (PGPE's step size 0.15 constant:
    # the space has no schedule); the continuous env is the same lander
    first_trials:
      cem: [{n_perturbations: 64, elite_fraction: 0.25, sigma: 0.5, extra_noise: 0.01, network: linear,
             normalize_obs: true, zero_output: false, n_eval_episodes: 1, common_random_numbers: true}]
      pgpe: [{n_directions: 25, learning_rate: 0.15, sigma: 1.06, stdev_learning_rate: 0.1, network: linear,
              normalize_obs: false, zero_output: false, n_eval_episodes: 1, common_random_numbers: true}]
      cmaes: [{n_perturbations: 24, sigma: 0.5, separable: false, network: linear, normalize_obs: true,
               zero_output: false, n_eval_episodes: 8, common_random_numbers: true}]
  # The MuJoCo and BipedalWalker searches' first trials: the zoo's ARS settings for ZerothOrder (where the space lacks
  # a value, the nearest one, said so). For the other algorithms the zoo's policy, observation normalisation, one
  # episode per candidate and no common random numbers, and:
  # - PopulationES: twice the zoo's directions as perturbations and its top directions as top_k (the space's
  #   nearest: 8-64 and at most 8), sigma the zoo's delta_std, no elitism (ARS keeps no elite);
  # - CEM, PGPE (whose n_directions are pairs) and CMAES: twice the zoo's directions as candidates (the space's
  #   nearest), sigma 0.05, the floor of their spaces (1.7-6.7x the zoo's delta_std), and the constructors' defaults
  #   otherwise (CEM elite_fraction 0.25, extra_noise 0.01; PGPE stdev_learning_rate 0.1; CMAES not separable), with
  #   PGPE's step size at its space's floor, 0.01 (its LunarLanderContinuous-v3 preset's 0.15 for sigma 1.06 scaled
  #   to 0.05: 0.007).
  BipedalWalker-v3:
    n_timesteps: 5000000
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    startup_trials: 3
    engine: {evaluator: envpool}
    hyperparams: {reward_offset: -0.1}
    # the zoo's ARS: MLP [16], 64 directions, the best 32, delta_std 0.0075, step 0.02 (learning_rate 5.33 here,
    # capped at the space's 5.0; hidden 16 -> mlp32)
    # Then ZerothOrder's choice (trial 2: linear without a bias on raw observations from a zero output layer, 4 pairs,
    # sigma 0.20; the only trial of its search that learned to walk in 1M env steps, where every other one of both
    # searches fell or stood still), carried over as the others' second first trial: its 8 candidates (the space's
    # nearest) and its sigma; PopulationES its top 2, PGPE a step of 0.03 (its LunarLanderContinuous-v3 preset's 0.15
    # for sigma 1.06, scaled to 0.20). PopulationES's ran after its 10 trials (--trials 11 --confirm 3).
    first_trials:
      zeroth_order: [{n_directions: 64, top_fraction: 0.5, sigma: 0.0075, learning_rate: 5.0, <<: *mlp-normalised}]
      population_es: [{n_perturbations: 64, sigma: 0.0075, top_k: 8, elitism: false, <<: *mlp-normalised},
                      {n_perturbations: 8, sigma: 0.2023, top_k: 2, elitism: false, <<: *nobias-raw}]
      cem: [{n_perturbations: 128, elite_fraction: 0.25, sigma: 0.05, extra_noise: 0.01, <<: *mlp-normalised},
            {n_perturbations: 16, elite_fraction: 0.25, sigma: 0.2023, extra_noise: 0.01, <<: *nobias-raw}]
      pgpe: [{n_directions: 50, learning_rate: 0.01, sigma: 0.05, stdev_learning_rate: 0.1, <<: *mlp-normalised},
             {n_directions: 8, learning_rate: 0.03, sigma: 0.2023, stdev_learning_rate: 0.1, <<: *nobias-raw}]
      cmaes: [{n_perturbations: 48, sigma: 0.05, separable: false, <<: *mlp-normalised},
              {n_perturbations: 8, sigma: 0.2023, separable: false, <<: *nobias-raw}]
    # Trials of the preset's 5M env steps (python -m benchmarks.tune --env BipedalWalker-v3 --algo pgpe
    # --budget-steps 5000000): at 1M most trials fell or stood still, and PGPE's choice (-62.3, -78.5, -87.4 on the
    # search seeds) walks at 5M (270.9 +/- 21.1 on the benchmark seeds). PGPE and ZerothOrder (the next best at 5M:
    # 164.0 +/- 83.1), each from its shipped preset, then the sampler's; the margin pruner, not before 3M steps.
    searches:
      5000000:
        evaluation: {every_steps: 250000}
        warmup_evaluations: 12
        startup_trials: 2
        pruner: {kind: margin, margin: 0.7}
        plan: {trials: {pgpe: 4, zeroth_order: 4}, confirm: {pgpe: 1, zeroth_order: 1}}
        first_trials:
          pgpe: [{n_directions: 8, learning_rate: 0.024682860356488763, sigma: 0.1387651682236214,
                  stdev_learning_rate: 0.06214601846281923, <<: *nobias-raw}]
          zeroth_order: [{n_directions: 4, top_fraction: 0.5, sigma: 0.20234599854357932,
                          learning_rate: 0.34297082056643485, <<: *nobias-raw}]
  Swimmer-v5:
    n_timesteps: 1000000
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    startup_trials: 3
    # the zoo's ARS: linear, no normalisation, n_delta 1, delta_std 0.01, step 0.02 (learning_rate 4.0 here); trial 0
    # ran before the space held them: 4 directions, the best 1, learning_rate 2.0 (with a bias)
    first_trials:
      zeroth_order: [{n_directions: 4, top_fraction: 0.25, sigma: 0.01, learning_rate: 2.0, <<: *linear-raw},
                     {n_directions: 1, top_fraction: 1.0, sigma: 0.01, learning_rate: 4.0, <<: *nobias-raw}]
      population_es: [{n_perturbations: 8, sigma: 0.01, top_k: 1, elitism: false, <<: *nobias-raw}]
      cem: [{n_perturbations: 16, elite_fraction: 0.25, sigma: 0.05, extra_noise: 0.01, <<: *nobias-raw}]
      pgpe: [{n_directions: 8, learning_rate: 0.01, sigma: 0.05, stdev_learning_rate: 0.1, <<: *nobias-raw}]
      cmaes: [{n_perturbations: 8, sigma: 0.05, separable: false, <<: *nobias-raw}]
  Hopper-v5:
    n_timesteps: 3000000
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    startup_trials: 3
    hyperparams: {reward_offset: -1.0}
    # the zoo's ARS: linear, 8 directions, the best 4, delta_std 0.025, step 0.01
    first_trials:
      zeroth_order: [{n_directions: 8, top_fraction: 0.5, sigma: 0.025, learning_rate: 0.8, <<: *nobias-normalised}]
      population_es: [{n_perturbations: 16, sigma: 0.025, top_k: 4, elitism: false, <<: *nobias-normalised}]
      cem: [{n_perturbations: 16, elite_fraction: 0.25, sigma: 0.05, extra_noise: 0.01, <<: *nobias-normalised}]
      pgpe: [{n_directions: 8, learning_rate: 0.01, sigma: 0.05, stdev_learning_rate: 0.1, <<: *nobias-normalised}]
      cmaes: [{n_perturbations: 16, sigma: 0.05, separable: false, <<: *nobias-normalised}]
    # Trials of the preset's 3M env steps (python -m benchmarks.tune --env Hopper-v5 --algo cem --budget-steps
    # 3000000): the 1M ranking put ZerothOrder first (2995.6, 2510.9, 2909.3), its 5 benchmark seeds at 3M ended
    # 2860.5 +/- 405.4 and CEM's 3100.7 +/- 291.6. CEM, ZerothOrder and PGPE, each from its shipped preset, then the
    # sampler's; the margin pruner, not before 1M steps.
    searches:
      3000000:
        evaluation: {every_steps: 200000}
        warmup_evaluations: 5
        startup_trials: 2
        pruner: {kind: margin, margin: 0.5}
        plan: {trials: {cem: 4, zeroth_order: 4, pgpe: 4}, confirm: {cem: 1, zeroth_order: 1, pgpe: 1}}
        first_trials:
          cem: [{n_perturbations: 16, elite_fraction: 0.39632219169165567, sigma: 0.1647439348783759,
                 extra_noise: 0.0012665020213609153, network: mlp32, normalize_obs: true, zero_output: false,
                 n_eval_episodes: 1, common_random_numbers: true}]
          zeroth_order: [{n_directions: 8, top_fraction: 0.5, sigma: 0.020017861595057845,
                          learning_rate: 0.672409379520439, <<: *nobias-normalised}]
          pgpe: [{n_directions: 8, learning_rate: 0.01, sigma: 0.05, stdev_learning_rate: 0.1, <<: *nobias-normalised}]
  HalfCheetah-v5:
    n_timesteps: 5000000
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    startup_trials: 3
    engine: {evaluator: envpool}
    # the zoo's ARS: linear, 32 directions, the best 4 (the space's nearest: the best 8), delta_std 0.03, step 0.02
    # PGPE's second: its trial 5's settings (rounded), which the pruner had stopped at the evaluation at its budget's
    # end (2308.0 there; that evaluation is no longer the pruner's), run after its 6 trials (--trials 7 --confirm 2).
    first_trials:
      zeroth_order: [{n_directions: 32, top_fraction: 0.25, sigma: 0.03, learning_rate: 1.33, <<: *nobias-normalised}]
      population_es: [{n_perturbations: 64, sigma: 0.03, top_k: 4, elitism: false, <<: *nobias-normalised}]
      cem: [{n_perturbations: 64, elite_fraction: 0.25, sigma: 0.05, extra_noise: 0.01, <<: *nobias-normalised}]
      pgpe: [{n_directions: 25, learning_rate: 0.01, sigma: 0.05, stdev_learning_rate: 0.1, <<: *nobias-normalised},
             {n_directions: 8, learning_rate: 0.102, sigma: 0.2029, stdev_learning_rate: 0.0968, <<: *nobias-normalised,
              zero_output: false}]
      cmaes: [{n_perturbations: 48, sigma: 0.05, separable: false, <<: *nobias-normalised}]
  Walker2d-v5:
    n_timesteps: 5000000
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    startup_trials: 3
    hyperparams: {reward_offset: -1.0}
    # the zoo's ARS: linear, 40 directions, the best 30 (the space's nearest: 32, all kept), delta_std 0.025, step 0.03
    first_trials:
      zeroth_order: [{n_directions: 32, top_fraction: 1.0, sigma: 0.025, learning_rate: 2.4, <<: *nobias-normalised}]
      population_es: [{n_perturbations: 64, sigma: 0.025, top_k: 8, elitism: false, <<: *nobias-normalised}]
      cem: [{n_perturbations: 64, elite_fraction: 0.25, sigma: 0.05, extra_noise: 0.01, <<: *nobias-normalised}]
      pgpe: [{n_directions: 50, learning_rate: 0.01, sigma: 0.05, stdev_learning_rate: 0.1, <<: *nobias-normalised}]
      cmaes: [{n_perturbations: 48, sigma: 0.05, separable: false, <<: *nobias-normalised}]
    # Trials of 4M env steps (python -m benchmarks.tune --env Walker2d-v5 --algo cmaes --budget-steps 4000000): the
    # 1M-step trials ranked the settings other than the 5M benchmark seeds did (CEM's choice 942.7, 385.0, 400.6 at
    # 1M, 1984.8 +/- 565.1 at 5M). CMAES, CEM and PopulationES (within 130 of each other at 5M), each from its
    # shipped preset, then the sampler's; the margin pruner, not before 2M steps.
    searches:
      4000000:
        evaluation: {every_steps: 250000}
        warmup_evaluations: 8
        startup_trials: 2
        pruner: {kind: margin, margin: 0.8}
        plan: {trials: {cmaes: 4, cem: 4, population_es: 4}, confirm: {cmaes: 1, cem: 1, population_es: 1}}
        first_trials:
          cmaes: [{n_perturbations: 48, sigma: 0.05, separable: false, <<: *nobias-normalised}]
          cem: [{n_perturbations: 16, elite_fraction: 0.39632219169165567, sigma: 0.1647439348783759,
                 extra_noise: 0.0012665020213609153, network: mlp32, normalize_obs: true, zero_output: false,
                 n_eval_episodes: 1, common_random_numbers: true}]
          population_es: [{n_perturbations: 64, sigma: 0.11398577172410275, top_k: 4, elitism: true, network: mlp64,
                           normalize_obs: true, zero_output: true, n_eval_episodes: 3, common_random_numbers: true}]
