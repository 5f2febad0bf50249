#!/usr/bin/env bash
# The long benchmark work in the background, resumable, in two lanes (one per core: a third process inflates the
# CPU seconds of the others, not only their wall seconds):
#   lane A: the shipped defaults' seeds of configs/main.yml still to run, SB3 DDPG, the suite runs still to
#           do (configs/suite.yml), then every preset search still to run (python -m benchmarks.tune, tune.yml's plan;
#           SEARCHES below);
#   lane B: the same defaults' seeds, SB3 SAC (about 4 hours a seed: it resumes from its checkpoint when started
#           again), the seminar report's presets, the suite runs, then the same searches. The two lanes' drivers share
#           the runs of a config through the records folder's claims, and the searches as a queue: a lane that
#           reaches a search the other one runs finds its study locked and goes on with the next (logged as failed),
#           and a finished one only rewrites its summary.
#           Shipping a search's choice stays a step by hand (tune.py --summary --write-preset, then its suite runs
#           into configs/suite.yml).
# Records and search summaries go into the checkout (commit them); checkpoints and Optuna's SQLite files go to STATE,
# outside it (a search whose SQLite file is lost is rebuilt from its committed summary). Each lane imports the package
# from a worktree of the commit it was started at (STATE/tree-a, STATE/tree-b), so editing the checkout meanwhile
# cannot change or break it.
#   benchmarks/long_runs.sh start [a|b]   # start both lanes (or one), or resume them from the last checkpoints
#   benchmarks/long_runs.sh stop [a|b]    # pause (SIGTERM: a checkpoint, then exit; `start` resumes), e.g. before timing
#   benchmarks/long_runs.sh status        # what runs, and where each checkpointed run stands
#   benchmarks/long_runs.sh plan [a|b]    # the commands each lane would run, one a line; starts nothing
set -euo pipefail
cd "$(dirname "$0")/.."
# the suite runs to do (names in configs/suite.yml; left empty: all of them, in the config's order: compare.py skips
# every run that has its record)
SUITE_RUNS=${SUITE_RUNS:-}
# the preset searches still to run (ENV:ALGO, tune.yml's plan: those whose env has no preset of the algorithm yet), in
# order (a failed search is logged and the lane goes on with the next; tune.py's lock keeps a study to one process).
# ZerothOrder's and PopulationES's first, env by env (every env then has presets of both), then the strategies'.
MUJOCO_AND_BIPEDAL="Swimmer-v5 HalfCheetah-v5 BipedalWalker-v3 Hopper-v5 Walker2d-v5"
unshipped() {  # unshipped ENV:ALGO...: those whose env is not a preset of the algorithm's file
  local search
  for search in "$@"; do
    grep -q "^${search%%:*}:" "sb3_gradfree/hyperparams/${search#*:}.yml" || echo "$search"
  done
}
SEARCHES=${SEARCHES-"$(unshipped $(for env in $MUJOCO_AND_BIPEDAL; do echo "$env:zeroth_order $env:population_es"; done
  echo "LunarLander-v3:pgpe LunarLander-v3:cmaes"
  for env in $MUJOCO_AND_BIPEDAL; do echo "$env:cem $env:pgpe $env:cmaes"; done))"}
LANES=${2:-a b}
case "$LANES" in a | b | "a b") ;; *) echo "long_runs.sh: the lane is a or b (both when left out), not '$LANES'" >&2; exit 2 ;; esac
[[ $# -le 2 ]] || { echo "long_runs.sh: one lane or none, not '${*:2}'" >&2; exit 2; }
mkdir -p "${STATE:=/work/bench-state}"
STATE=$(cd "$STATE" && pwd -P)  # as /proc/PID/cwd reads it
lane_processes() {  # lane_processes NAME: the pids of the lane's shell and runs (working directory: its worktree)
  local pid cwd
  for pid in $(pgrep -f "long-runs-lane-$1|benchmarks[/.](compare|tune)"); do
    cwd=$(readlink "/proc/$pid/cwd" 2>/dev/null) || continue
    [[ $cwd == "$STATE/tree-$1" || $cwd == "$STATE/tree-$1 (deleted)" ]] && echo "$pid"
  done
  return 0
}
lane() {  # lane NAME COMMAND...: the commands one after the other, in the lane's worktree, stopping at the first failure
  local name=$1
  shift
  [[ " $LANES " == *" $name "* ]] || return 0
  if [[ -n ${PLAN_ONLY:-} ]]; then printf "lane $name: %s\n" "$@"; return 0; fi
  if [[ -n $(lane_processes "$name") ]]; then echo "lane $name runs already"; return 0; fi
  git worktree remove --force "$STATE/tree-$name" 2>/dev/null || true
  git worktree add --detach "$STATE/tree-$name" HEAD >/dev/null
  # exec: no shell of this script stays behind holding the caller's stdout (a caller reading it would wait for the lane)
  (cd "$STATE/tree-$name" && PYTHONPATH="$STATE/tree-$name" exec setsid nohup bash -c "$(printf '%s && ' "$@") true" \
    "long-runs-lane-$name") < /dev/null >> "$STATE/lane-$name.log" 2>&1 &
}
case "${1:-status}" in
  start | plan)
    [[ $1 == plan ]] && PLAN_ONLY=1
    results=$(pwd)/benchmarks/results
    python=$(pwd)/.venv/bin/python
    main=(-m benchmarks.compare --config benchmarks/configs/main.yml --out "$results/main" --checkpoints "$STATE/main-checkpoints")
    suite=(-m benchmarks.compare --config benchmarks/configs/suite.yml --out "$results/suite" --checkpoints "$STATE/suite-checkpoints")
    searches=()
    for search in $SEARCHES; do
      search_command="$python -m benchmarks.tune --env ${search%%:*} --algo ${search#*:} --storage $STATE/tune"
      search_command+=" --out $results/tune || echo 'search $search failed'"
      searches+=("{ $search_command; }")
    done
    lane a "$python ${main[*]} --only population_es zeroth_order" "$python ${main[*]} --only ddpg-zoo" \
      "$python ${suite[*]}${SUITE_RUNS:+ --only $SUITE_RUNS}" "${searches[@]}"
    lane b "$python ${main[*]} --only zeroth_order population_es" "$python ${main[*]} --only sac-zoo" \
      "$python ${main[*]} --only population_es-seed-report zeroth_order-seed-report" \
      "$python ${suite[*]}${SUITE_RUNS:+ --only $SUITE_RUNS}" "${searches[@]}"
    ;;
  stop)
    # SIGTERM: each benchmark run checkpoints at its next safe point (SAC and DDPG: the end of an episode) and exits, a
    # search loses its running trial; whatever still runs after WAIT seconds is killed
    pkill -TERM -f "long-runs-lane-($(echo "$LANES" | tr ' ' '|'))" || true  # the lanes' shells: they start nothing more
    runs=()
    for name in $LANES; do
      mapfile -t -O "${#runs[@]}" runs < <(lane_processes "$name")
    done
    [[ ${#runs[@]} -gt 0 ]] || { echo "lanes $LANES: nothing runs"; exit 0; }
    kill -TERM "${runs[@]}" 2>/dev/null || true
    for _ in $(seq "${WAIT:-300}"); do kill -0 "${runs[@]}" 2>/dev/null || break; sleep 1; done
    kill -KILL "${runs[@]}" 2>/dev/null || true
    ;;
  status)
    pgrep -fa "benchmarks[/.](compare|tune)(\.py)? --" || echo "nothing runs"
    .venv/bin/python - "$STATE" <<'PY'
import json, pickle, sys, zipfile
from pathlib import Path
for state in sorted(Path(sys.argv[1]).glob("*/*/ckpt-*/state.pkl")):
    protocol = pickle.loads(state.read_bytes())["protocol"]
    steps = json.loads(zipfile.ZipFile(state.parent / "model.zip").read("data"))["num_timesteps"]
    last = protocol["curve"][-1]
    print(f"{state.parent.parent.name} {state.parent.name}: {steps} env steps, {protocol['train_cpu']:.0f} training CPU s, "
          f"last evaluation {last['mean']:.1f} at {last['steps']}")
PY
    ;;
  *)
    echo "long_runs.sh: the command is start, stop, status or plan, not '$1'" >&2
    exit 2
    ;;
esac
