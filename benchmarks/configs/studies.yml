# The seminar report's studies, run by benchmarks/compare.py with the same protocol as compare.yml:
#   python -m benchmarks.compare --config benchmarks/configs/studies.yml --out benchmarks/results/studies --jobs 2
# Every run trains the seminar report's budget of 500 iterations ("500 episodes" in the report: one theta update per episode
# pair / population). The seed gives these settings: hidden 128, lr 0.01, sigma0 0.5, m 1 episode per candidate,
# n 10 perturbations (PopulationES), annealing window 3, decay 0.95, target 100, sigma floor sigma0 / 20 = 0.025.
# Where the report does not say (Fig. 2's sigma and lr, Fig. 3's lr, Fig. 4's pair, Fig. 6's sigma0) we use those
# settings and change only the studied one. The *-1M runs are the longer budget of Figs. 5-7.
#   Fig. 2 hidden 64 vs 128:        zo-base, zo-hidden64
#   Fig. 3 sigma 0.1 / 0.5 / 1:     zo-sigma0.1, zo-base, zo-sigma1
#   Fig. 4 lr / sigma trade-off:    zo-base (sigma 0.5, lr 0.01) vs zo-sigma0.05-lr0.1 (an order of magnitude each way)
#   Fig. 5 ZO adaptive vs constant: zo-adaptive (annealing on the mean of R+ and R-) and zo-adaptive-best (on
#                                   max(R+, R-)) vs zo-base
#   Fig. 6 PopES adaptive vs const: pes-adaptive vs pes-base
#   Fig. 7 ZO vs PopES vs random:   zo-base, pes-base (and the adaptive ones), random; 100 held-out episodes

env: LunarLanderContinuous-v3
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19]   # 20 seeds for the claims (5 at first)
evaluation:
  every_steps: 25000        # sparser than compare.yml (10k): 500 PopulationES iterations can take millions of steps
  episodes: 10
  final_episodes: 100       # the same held-out seeds as compare.yml
  final_seed_offset: 10000000
  periodic_seed_offset: 20000000

runs:
  random:
    algo: random
    budget_steps: 0
  zo-base:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000   # a cap only: the budget is the 500 iterations
    budget_iterations: 500
    hyperparams: {sigma: 0.5, learning_rate: 0.01, n_eval_episodes: 1}
  zo-hidden64:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {sigma: 0.5, learning_rate: 0.01, n_eval_episodes: 1, policy_kwargs: {net_arch: [64]}}
  zo-sigma0.1:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {sigma: 0.1, learning_rate: 0.01, n_eval_episodes: 1}
  zo-sigma1:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {sigma: 1.0, learning_rate: 0.01, n_eval_episodes: 1}
  zo-sigma0.05-lr0.1:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {sigma: 0.05, learning_rate: 0.1, n_eval_episodes: 1}
  zo-adaptive:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {sigma: 0.5, learning_rate: 0.01, n_eval_episodes: 1}
    sigma_annealing: {window: 3, decay: 0.95, target: 100, min_ratio: 0.05}
  zo-adaptive-best:         # Fig. 5's other reading of the seminar report's "evaluation reward": max(R+, R-), not their mean
    algo: zeroth_order
    preset: seed-report
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {sigma: 0.5, learning_rate: 0.01, n_eval_episodes: 1}
    sigma_annealing: {window: 3, decay: 0.95, target: 100, min_ratio: 0.05, reward: best}
  pes-base:
    algo: population_es
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {n_perturbations: 10, sigma: 0.5, n_eval_episodes: 1}
  pes-adaptive:
    algo: population_es
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 100000000
    budget_iterations: 500
    hyperparams: {n_perturbations: 10, sigma: 0.5, n_eval_episodes: 1}
    sigma_annealing: {window: 3, decay: 0.95, target: 100, min_ratio: 0.05}
  # the longer budget: 1M env steps (a median 3,668-3,750 ZerothOrder / 555-695 PopulationES iterations over 20
  # seeds: REPORT.md, "The seminar report's own measures"), where the annealing has the time to fire; evaluated every 100k steps
  zo-base-1M:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    hyperparams: {sigma: 0.5, learning_rate: 0.01, n_eval_episodes: 1}
  zo-adaptive-1M:
    algo: zeroth_order
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    hyperparams: {sigma: 0.5, learning_rate: 0.01, n_eval_episodes: 1}
    sigma_annealing: {window: 3, decay: 0.95, target: 100, min_ratio: 0.05}
  pes-base-1M:
    algo: population_es
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    hyperparams: {n_perturbations: 10, sigma: 0.5, n_eval_episodes: 1}
  pes-adaptive-1M:
    algo: population_es
    preset: seed-report     # every option off unless hyperparams sets it
    budget_steps: 1000000
    evaluation: {every_steps: 100000}
    hyperparams: {n_perturbations: 10, sigma: 0.5, n_eval_episodes: 1}
    sigma_annealing: {window: 3, decay: 0.95, target: 100, min_ratio: 0.05}

quick:
  seeds: [0]
  budget_steps: {random: 0, zeroth_order: 3000, population_es: 3000}
  budget_iterations: 2   # ZerothOrder's 2 iterations end before 3000 steps
  learning_starts: 200
  evaluation: {every_steps: 1000, episodes: 2, final_episodes: 3}
