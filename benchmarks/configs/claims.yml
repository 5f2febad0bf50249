# The seed report's claims (../shared/reference/seed-report.txt, sections 2.2-3) and how benchmarks/report.py tests
# each on the records of benchmarks/configs/studies.yml (5 seeds, 500 iterations). Metrics, one value per seed:
#   final_mean         mean of the 100 held-out episodes of the final (unperturbed) policy
#   final_median       median of those 100 episodes; final_spread: their std
#   last100_mean       mean of the last 100 iteration rewards (the seed's "average of the last 100 episodes";
#                      ZerothOrder: mean of R+ and R-, PopulationES: best candidate's return)
#   last100_std        std of the last 100 iteration rewards (the variation of the training curve)
#   first_success      first iteration whose iteration reward is >= 200 (runs that never get there count as the
#                      budget + 1, so the comparison is conservative)
#   solved_share       1 if the final mean is >= 200, else 0; success_share: share of the 100 episodes >= 200
# A comparison claim (better: A, worse: B, metric M) "agrees" when the 95 % bootstrap CI of mean(M of A) - mean(M of B)
# over seeds lies above 0, "disagrees" when it lies below 0, and is "not shown" otherwise; runs with the same seeds
# are compared seed by seed (paired: one seed's runs share noise and episode seeds). Two runs that are identical seed
# by seed (e.g. annealing that never fired) are "not tested". A level claim (run R, metric M, value V) tests the 95 %
# bootstrap CI [lo, hi] of mean(M of R): relation ">=" agrees when lo >= V and disagrees when hi < V; "<=" agrees when
# hi <= V and disagrees when lo > V. The seed's numbers are single runs, so "in_range" agrees when V lies within the
# range of our single runs (per seed), else disagrees. Fewer than 3 seeds of a run: "not tested".
# With 5 seeds a percentile bootstrap covers somewhat less than 95 %: over about 30 claims, expect a spurious verdict.
claims:
  - figure: Fig. 2
    claim: "128 hidden units learn a policy that leads to success in most cases (above 200); 64 struggles"
    better: zo-base
    worse: zo-hidden64
    metric: last100_mean
  - figure: Fig. 2
    claim: "128 hidden units: most episodes score above 200 (tested on the 100 held-out episodes)"
    run: zo-base
    metric: success_share
    relation: ">="
    value: 0.5
  - figure: Fig. 2
    claim: "perturbations of the bigger network give a higher variance of the rewards"
    better: zo-base
    worse: zo-hidden64
    metric: last100_std
  - figure: Fig. 3
    claim: "sigma = 1 is never able to learn the right policy"
    run: zo-sigma1
    metric: solved_share
    relation: "<="
    value: 0.0
  - figure: Fig. 3
    claim: "sigma = 1 learns worse than sigma 0.5"
    better: zo-base
    worse: zo-sigma1
    metric: last100_mean
  - figure: Fig. 3
    claim: "sigma 0.5 finds successful episodes earlier (around episode 200) than sigma 0.1"
    better: zo-sigma0.1     # a larger first_success is later: sigma 0.1 should have the larger value
    worse: zo-base
    metric: first_success
  - figure: Fig. 3
    claim: "a smaller sigma gives lower variation in the rewards"
    better: zo-base         # the larger spread
    worse: zo-sigma0.1
    metric: last100_std
  - figure: Fig. 4
    claim: "high sigma / low lr and low sigma / high lr both approach optima, the higher sigma reverts more often"
    better: zo-base         # the larger spread
    worse: zo-sigma0.05-lr0.1
    metric: last100_std
  - figure: Fig. 5
    claim: "ZerothOrder with adaptive sigma has a higher last-100 average than constant sigma (272 vs 172)"
    better: zo-adaptive
    worse: zo-base
    metric: last100_mean
  - figure: Fig. 5
    claim: "ZerothOrder adaptive sigma: last-100 average 272"
    run: zo-adaptive
    metric: last100_mean
    relation: in_range
    value: 272
  - figure: Fig. 5
    claim: "ZerothOrder constant sigma: last-100 average 172"
    run: zo-base
    metric: last100_mean
    relation: in_range
    value: 172
  - figure: Fig. 6
    claim: "PopulationES with adaptive sigma has a higher last-100 average (225.32) than constant sigma"
    better: pes-adaptive
    worse: pes-base
    metric: last100_mean
  - figure: Fig. 6
    claim: "PopulationES adaptive sigma: last-100 average 225.32"
    run: pes-adaptive
    metric: last100_mean
    relation: in_range
    value: 225.32
  - figure: Fig. 6
    claim: "adaptive sigma takes more time to reach successful episodes than constant sigma"
    better: pes-adaptive    # the later first success
    worse: pes-base
    metric: first_success
  - figure: Sec. 2.3
    claim: "population methods converge to successful policies in fewer iterations than zeroth-order"
    better: zo-base         # the later first success
    worse: pes-base
    metric: first_success
  - figure: Fig. 7
    claim: "ZerothOrder after 500 iterations is better than the random baseline (100 test episodes)"
    better: zo-base
    worse: random
    metric: final_mean
  - figure: Fig. 7
    claim: "PopulationES after 500 iterations is better than the random baseline (100 test episodes)"
    better: pes-base
    worse: random
    metric: final_mean
  - figure: Fig. 7
    claim: "PopulationES has a better median than ZerothOrder"
    better: pes-base
    worse: zo-base
    metric: final_median
  - figure: Fig. 7
    claim: "PopulationES has a higher standard deviation than ZerothOrder"
    better: pes-base
    worse: zo-base
    metric: final_spread
  # the same claims at the longer budget (1M env steps), where the annealing has the time to fire
  - figure: Fig. 5, 1M steps
    claim: "ZerothOrder with adaptive sigma has a higher last-100 average than constant sigma (1M steps)"
    better: zo-adaptive-1M
    worse: zo-base-1M
    metric: last100_mean
  - figure: Fig. 5, 1M steps
    claim: "ZerothOrder with adaptive sigma ends with a better policy than constant sigma (1M steps, 100 test episodes)"
    better: zo-adaptive-1M
    worse: zo-base-1M
    metric: final_mean
  - figure: Fig. 6, 1M steps
    claim: "PopulationES with adaptive sigma has a higher last-100 average than constant sigma (1M steps)"
    better: pes-adaptive-1M
    worse: pes-base-1M
    metric: last100_mean
  - figure: Fig. 6, 1M steps
    claim: "PopulationES with adaptive sigma ends with a better policy than constant sigma (1M steps, 100 test episodes)"
    better: pes-adaptive-1M
    worse: pes-base-1M
    metric: final_mean
  - figure: Fig. 7, 1M steps
    claim: "ZerothOrder is better than the random baseline (1M steps, 100 test episodes)"
    better: zo-base-1M
    worse: random
    metric: final_mean
  - figure: Fig. 7, 1M steps
    claim: "PopulationES is better than the random baseline (1M steps, 100 test episodes)"
    better: pes-base-1M
    worse: random
    metric: final_mean
  - figure: Fig. 7, 1M steps
    claim: "PopulationES has a better median than ZerothOrder (1M steps)"
    better: pes-base-1M
    worse: zo-base-1M
    metric: final_median
