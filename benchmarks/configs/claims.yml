# The seminar report's claims (sections 2.2-3) and how benchmarks/report tests
# each on the records of benchmarks/configs/studies.yml (20 seeds; 500 iterations, and 1M steps for *-1M). Metrics,
# per seed:
#   final_mean         mean of the 100 held-out episodes of the final (unperturbed) policy
#   final_median       median of those 100 episodes; final_spread: their std
#   last100_mean       mean of the last 100 iteration rewards (the seminar report's "average of the last 100 episodes";
#                      ZerothOrder: mean of R+ and R-, PopulationES: best candidate's return)
#   last100_std        std of the last 100 iteration rewards (the variation of the training curve)
#   first_success      first iteration whose iteration reward is >= 200 (runs that never get there count as the
#                      budget + 1, so the comparison is conservative)
#   first_solve_iteration  iterations done at the first periodic evaluation of the unperturbed policy (10 episodes)
#                      with mean >= 200: when the policy itself succeeds, not its best noisy candidate (never: budget + 1)
#   solved_share       1 if the final mean is >= 200, else 0; success_share: share of the 100 episodes >= 200
#   why                the explanation shown with the verdict (written after looking at the records)
# A comparison claim (better: A, worse: B, metric M) "agrees" when the 95 % bootstrap CI of mean(M of A) - mean(M of B)
# over seeds lies above 0, "disagrees" when it lies below 0, and is "not shown" otherwise; runs with the same seeds
# are compared seed by seed (paired: one seed's runs share noise and episode seeds). It is "not tested" when the
# measurement cannot tell: the two runs are identical seed by seed (e.g. annealing that never fired); for the
# first-iteration metrics, no seed of either run gets there within its budget, or each seed's two runs are identical
# up to the later first iteration (so the two are equal by construction). A level claim (run R, metric M, value V)
# tests the 95 % bootstrap CI [lo, hi] of mean(M of R): relation ">=" agrees when lo >= V and disagrees when hi < V;
# "<=" agrees when hi <= V and disagrees when lo > V. The seminar report's numbers are single runs, so "in_range" asks whether
# V is a plausible single run of ours: it agrees when V lies within the range of our n runs, a distribution-free
# prediction interval for one more run with coverage (n - 1) / (n + 1) (90 % with 20 seeds), else disagrees.
# Fewer than 3 seeds of a run: "not tested". Over about 30 claims at 95 %, expect a spurious verdict or two.
claims:
  - figure: Fig. 2
    claim: "128 hidden units learn a policy that leads to success in most cases (above 200); 64 struggles"
    why: "Neither network learns in 500 iterations (about 70k env steps of one-episode, sigma-0.5 candidates)."
    better: zo-base
    worse: zo-hidden64
    metric: last100_mean
  - figure: Fig. 2
    claim: "128 hidden units: most episodes score above 200 (tested on the 100 held-out episodes)"
    why: "Almost no held-out episode reaches 200 after 500 iterations; the seminar report's curve is one run and we cannot reproduce it."
    run: zo-base
    metric: success_share
    relation: ">="
    value: 0.5
  - figure: Fig. 2
    claim: "perturbations of the bigger network give a higher variance of the rewards"
    why: "The reverse, narrowly: the 64-unit curves vary more (one 64-unit seed at 220.6); the CI ends at -0.2, and over about 30 claims one such verdict may be chance."
    better: zo-base
    worse: zo-hidden64
    metric: last100_std
  - figure: Fig. 3
    claim: "sigma = 1 is never able to learn the right policy"
    why: "True, but not specific to sigma 1: at 500 iterations sigma 0.5 and 0.1 do not solve either."
    run: zo-sigma1
    metric: solved_share
    relation: "<="
    value: 0.0
  - figure: Fig. 3
    claim: "sigma = 1 learns worse than sigma 0.5"
    why: "Sigma 0.5 is no better than sigma 1 here (one sigma-0.5 seed diverges far below)."
    better: zo-base
    worse: zo-sigma1
    metric: last100_mean
  - figure: Fig. 3
    claim: "sigma 0.5 finds successful episodes earlier (around episode 200) than sigma 0.1"
    why: "Neither is earlier: 3 of 20 sigma-0.5 runs and 5 of 20 sigma-0.1 runs have an iteration reward of 200 within 500 iterations; if anything sigma 0.1 is earlier."
    better: zo-sigma0.1     # a larger first_success is later: sigma 0.1 should have the larger value
    worse: zo-base
    metric: first_success
  - figure: Fig. 3
    claim: "a smaller sigma gives lower variation in the rewards"
    why: "The training curves of sigma 0.1 vary as much or more."
    better: zo-base         # the larger spread
    worse: zo-sigma0.1
    metric: last100_std
  - figure: Fig. 4
    claim: "high sigma / low lr and low sigma / high lr both approach optima, the higher sigma reverts more often"
    why: "Low sigma with high lr is the unstable one here: its curve varies most and its policies end far below the others."
    better: zo-base         # the larger spread
    worse: zo-sigma0.05-lr0.1
    metric: last100_std
  - figure: Fig. 5
    claim: "ZerothOrder with adaptive sigma has a higher last-100 average than constant sigma (272 vs 172)"
    why: "The rolling mean of R+ and R- reaches the target 100 on 3 of 20 seeds only, late; on the other 17 the two runs are the same run, and where sigma moved the last-100 average fell."
    better: zo-adaptive
    worse: zo-base
    metric: last100_mean
  - figure: Fig. 5
    claim: "ZerothOrder adaptive sigma: last-100 average 272"
    why: "No seed comes near (the best of 20 is -6.5); see the line above for why annealing hardly acts here."
    run: zo-adaptive
    metric: last100_mean
    relation: in_range
    value: 272
  - figure: Fig. 5
    claim: "ZerothOrder constant sigma: last-100 average 172"
    why: "No seed comes near: the best of our 20 runs of the seminar report's settings is 23.9 (the seminar report's number is one run; we cannot tell why)."
    run: zo-base
    metric: last100_mean
    relation: in_range
    value: 172
  - figure: Fig. 5
    claim: "ZerothOrder with adaptive sigma has a higher last-100 average than constant sigma (272 vs 172): annealing on max(R+, R-)"
    why: "The other reading of the seminar report's evaluation reward: sigma moved on 4 of 20 seeds (3 with the mean of the pair); on those the last-100 average rose on 2 (to 159.6 and 126.4) and fell on 2."
    better: zo-adaptive-best
    worse: zo-base
    metric: last100_mean
  - figure: Fig. 5
    claim: "ZerothOrder adaptive sigma: last-100 average 272 (annealing on max(R+, R-))"
    why: "The last-100 average is still the mean of R+ and R-, as for every ZerothOrder run; the best of 20 is 159.6."
    run: zo-adaptive-best
    metric: last100_mean
    relation: in_range
    value: 272
  - figure: Fig. 6
    claim: "PopulationES with adaptive sigma has a higher last-100 average (225.32) than constant sigma"
    why: "PopulationES's iteration reward is its best candidate's return, which reaches 100 early, so sigma does shrink: below sigma0 on 15 of 20 seeds, to the floor on 12."
    better: pes-adaptive
    worse: pes-base
    metric: last100_mean
  - figure: Fig. 6
    claim: "PopulationES adaptive sigma: last-100 average 225.32"
    why: "Within the range of our 20 runs (-125.2 to 255.1), near its top: a plausible single run, though far above our mean."
    run: pes-adaptive
    metric: last100_mean
    relation: in_range
    value: 225.32
  - figure: Fig. 6
    claim: "adaptive sigma takes more time to reach successful episodes than constant sigma"
    why: "The two runs of a seed are identical until the rolling mean first reaches 100, so the first success is at the same iteration. As the report suspected, stochasticity, not annealing."
    better: pes-adaptive    # the later first success
    worse: pes-base
    metric: first_success
  - figure: Sec. 2.3
    claim: "population methods converge to successful policies in fewer iterations than zeroth-order"
    why: "Tested on the policy itself (its first periodic evaluation >= 200), not on a best-of-10 noisy candidate: at 500 iterations the held-out success is 1 % (ZerothOrder) and 3 % (PopulationES)."
    better: zo-base         # the later first success
    worse: pes-base
    metric: first_solve_iteration
  - figure: Sec. 2.3, 1M steps
    claim: "population methods converge to successful policies in fewer iterations than zeroth-order (1M steps)"
    why: "One PopulationES iteration plays 10 episodes against ZerothOrder's 2."
    better: zo-base-1M
    worse: pes-base-1M
    metric: first_solve_iteration
  - figure: Fig. 7
    claim: "ZerothOrder after 500 iterations is better than the random baseline (100 test episodes)"
    why: "19 of 20 seeds end above every random seed; one diverges far below (-607)."
    better: zo-base
    worse: random
    metric: final_mean
  - figure: Fig. 7
    claim: "PopulationES after 500 iterations is better than the random baseline (100 test episodes)"
    why: "The kept candidate is the best of 10 noisy single episodes; the centre policy it leaves is worse than every random seed on 5 of 20 seeds."
    better: pes-base
    worse: random
    metric: final_mean
  - figure: Fig. 7
    claim: "PopulationES has a better median than ZerothOrder"
    why: "The medians of both are far below 200 and vary too much across seeds."
    better: pes-base
    worse: zo-base
    metric: final_median
  - figure: Fig. 7
    claim: "PopulationES has a higher standard deviation than ZerothOrder"
    why: "Agrees: PopulationES's final policies vary much more from episode to episode."
    better: pes-base
    worse: zo-base
    metric: final_spread
  # the same claims at the longer budget (1M env steps), where the annealing has the time to fire
  - figure: Fig. 5, 1M steps
    claim: "ZerothOrder with adaptive sigma has a higher last-100 average than constant sigma (1M steps)"
    why: "Annealing fired on 14 of 20 seeds; the other seeds are identical runs, and the paired CI lies above 0."
    better: zo-adaptive-1M
    worse: zo-base-1M
    metric: last100_mean
  - figure: Fig. 5, 1M steps
    claim: "ZerothOrder with adaptive sigma ends with a better policy than constant sigma (1M steps, 100 test episodes)"
    why: "The policy itself is better on 11 of the 14 seeds where annealing fired (46.0 against 5.3 on average), but the spread is large and the CI still touches 0."
    better: zo-adaptive-1M
    worse: zo-base-1M
    metric: final_mean
  - figure: Fig. 6, 1M steps
    claim: "PopulationES with adaptive sigma has a higher last-100 average than constant sigma (1M steps)"
    why: "Agrees: the best-candidate return is higher with a sigma shrunk to the floor."
    better: pes-adaptive-1M
    worse: pes-base-1M
    metric: last100_mean
  - figure: Fig. 6, 1M steps
    claim: "PopulationES with adaptive sigma ends with a better policy than constant sigma (1M steps, 100 test episodes)"
    why: "Agrees at 20 seeds: the centre policy's held-out return is higher too, though both stay far below 200."
    better: pes-adaptive-1M
    worse: pes-base-1M
    metric: final_mean
  - figure: Fig. 7, 1M steps
    claim: "ZerothOrder is better than the random baseline (1M steps, 100 test episodes)"
    why: "Agrees at the longer budget."
    better: zo-base-1M
    worse: random
    metric: final_mean
  - figure: Fig. 7, 1M steps
    claim: "PopulationES is better than the random baseline (1M steps, 100 test episodes)"
    why: "Agrees at the longer budget, though far below 200."
    better: pes-base-1M
    worse: random
    metric: final_mean
  - figure: Fig. 7, 1M steps
    claim: "PopulationES has a better median than ZerothOrder (1M steps)"
    why: "ZerothOrder has the better median at equal env steps: PopulationES keeps the best noisy single-episode candidate even when it is worse than the current policy."
    better: pes-base-1M
    worse: zo-base-1M
    metric: final_median
