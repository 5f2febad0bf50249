#!/usr/bin/env bash
# The long benchmark runs in the background, resumable: SB3 DDPG and SAC of configs/main.yml (one driver each, so
# that the two cores run one of each) and the seed report's studies at 20 seeds. Records go into the checkout
# (commit them); checkpoints go to STATE, outside it, so that they survive a fresh checkout. The runs import the
# package from a worktree of the commit they were started at (STATE/tree), so editing the checkout meanwhile cannot
# change or break them.
#   benchmarks/long_runs.sh start     # start, or resume from the last checkpoints
#   benchmarks/long_runs.sh stop      # pause (SIGTERM: a checkpoint, then exit; `start` resumes them), e.g. before timing
#   benchmarks/long_runs.sh status    # what runs, and where each checkpointed run stands
set -euo pipefail
cd "$(dirname "$0")/.."
STATE=${STATE:-/work/bench-state}
mkdir -p "$STATE"
case "${1:-status}" in
  start)
    . .venv/bin/activate
    results=$(pwd)/benchmarks/results
    git worktree remove --force "$STATE/tree" 2>/dev/null || true
    git worktree add --detach "$STATE/tree" HEAD >/dev/null
    cd "$STATE/tree"
    export PYTHONPATH="$STATE/tree"
    for run in sac-zoo ddpg-zoo; do
      setsid nohup python benchmarks/compare.py --config benchmarks/configs/main.yml --out "$results/main" \
        --checkpoints "$STATE/main-checkpoints" --only "$run" >> "$STATE/$run.log" 2>&1 &
    done
    setsid nohup python benchmarks/compare.py --config benchmarks/configs/studies.yml --out "$results/studies" \
      --checkpoints "$STATE/studies-checkpoints" >> "$STATE/studies.log" 2>&1 &
    ;;
  stop)
    # SIGTERM: each run checkpoints at its next safe point (SAC and DDPG: the end of an episode) and exits; whatever
    # is still running after WAIT seconds is killed, and resumes from its last periodic checkpoint
    runs="benchmarks/compare.py --config benchmarks/configs/(main|studies).yml"
    pkill -TERM -f "$runs" || true
    for _ in $(seq "${WAIT:-300}"); do pgrep -f "$runs" >/dev/null || break; sleep 1; done
    pkill -KILL -f "$runs" || true
    ;;
  status)
    pgrep -fa "benchmarks/compare.py --config" || echo "nothing runs"
    . .venv/bin/activate
    python - "$STATE" <<'PY'
import pickle, sys
from pathlib import Path
for state in sorted(Path(sys.argv[1]).glob("*/*/ckpt-*/state.pkl")):
    protocol = pickle.loads(state.read_bytes())["protocol"]
    last = protocol["curve"][-1]
    print(f"{state.parent.parent.name} {state.parent.name}: {last['steps']} steps, {protocol['train_cpu']:.0f} CPU s, "
          f"last evaluation {last['mean']:.1f}")
PY
    ;;
esac
