#!/usr/bin/env bash
# The preset search of benchmarks/tune.py for several envs, every algorithm in turn, resumable: a study continues from
# its SQLite file in STATE/tune, or, on a new machine, from its summary in the checkout (rewritten after every trial:
# commit it). It imports the package from a worktree of the commit it was started at (STATE/tune-tree), and writes
# the summaries into this checkout's benchmarks/results/tune/.
#   bash benchmarks/tune.sh Swimmer-v5                               # tune.yml's plan
#   TRIALS=20 CONFIRM=3 bash benchmarks/tune.sh CartPole-v1 Acrobot-v1 # counts of its own (one alone: none of the other)
#   BUDGET=2000000 TREE=/work/bench-state/tune-tree-2 bash benchmarks/tune.sh Pendulum-v1   # 2M-step trials, beside another search
set -euo pipefail
cd "$(dirname "$0")/.."
STATE=${STATE:-/work/bench-state}
counts=()  # none: tune.yml's plan
[[ -n "${TRIALS:-}" ]] && counts+=(--trials "$TRIALS")
[[ -n "${CONFIRM:-}" ]] && counts+=(--confirm "$CONFIRM")
ALGOS=${ALGOS:-"zeroth_order population_es cem pgpe cmaes"}
TREE=${TREE:-$STATE/tune-tree}   # a second search running beside another needs its own
budget=()
[[ -n "${BUDGET:-}" ]] && budget=(--budget-steps "$BUDGET")
results=$(pwd)/benchmarks/results/tune
python=$(pwd)/.venv/bin/python
git worktree remove --force "$TREE" 2>/dev/null || true
git worktree add --detach "$TREE" HEAD >/dev/null
cd "$TREE"
export PYTHONPATH="$TREE"
for env in "$@"; do
  for algo in $ALGOS; do
    "$python" -m benchmarks.tune --env "$env" --algo "$algo" "${counts[@]}" --storage "$STATE/tune" --out "$results" \
      "${budget[@]}"
  done
done
