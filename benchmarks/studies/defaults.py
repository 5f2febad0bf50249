"""The constructor defaults on envs that ship no preset: every registered algorithm, built as a user builds it
(``Algo("MlpPolicy", env_id, seed=seed)``), trains for one minute of CPU time on one core, then plays 100 held-out
episodes. An env counts as solved by a run whose held-out mean reaches gymnasium's ``reward_threshold`` for it.

Read top to bottom: settings, one run (a child process pinned to one CPU, torch on one thread), the driver that runs
the missing (env, algorithm, seed) triples two at a time, and the table. Each run's record is written on its own
(``benchmarks/results/defaults/records/``), so an interrupted study resumes where it stopped; the table
(``defaults.md``) is regenerated from the records with the command, versions and machine.

    python -m benchmarks.studies.defaults --jobs 2
    python -m benchmarks.studies.defaults --envs InvertedPendulum-v5 --seeds 0   # another env, one seed
    python -m benchmarks.studies.defaults --algos ZerothOrder@Hopper-v5   # with another env's preset
    python -m benchmarks.studies.defaults --algos CEM+linear-normalised   # a candidate for other defaults

With every record there, the first command only rewrites the table.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

#: envs without a preset, with the threshold of gymnasium's registration
ENVS = ["InvertedDoublePendulum-v5", "Reacher-v5"]
SEEDS = [0, 1, 2]
TRAIN_CPU_SECONDS = 60.0
EPISODES, EVAL_SEED_OFFSET = 100, 10_000_000
OUT = Path(__file__).resolve().parents[1] / "results" / "defaults"
COMMAND = "python -m benchmarks.studies.defaults --jobs 2"
#: ``Algo@preset``: the algorithm with another env's preset, ``Algo.from_preset(preset, env_id)``
BORROWED = "@"
#: the reference row: no training, the midpoint of the action bounds at every step (what a zero output layer plays)
MIDPOINT = "midpoint action"
#: ``Algo+candidate``: the algorithm with its defaults changed by a candidate for defaults that carry over, by name
CHANGED = "+"
CANDIDATES: dict[str, dict[str, Any]] = {
    # a linear policy with a bias on running-normalised observations (ARS's V1 policy with V2's normalisation): the
    # defaults of CEM, CMAES and SNES; ZerothOrder's and PopulationES's defaults have a 128-unit hidden layer, PGPE's
    # raw observations
    "linear-normalised": {"policy": "LinearPolicy", "policy_kwargs": {"normalize_obs": True}},
}


class MidpointAction:
    """A policy without parameters: the midpoint of the Box action bounds whatever the observation."""

    def __init__(self, env_id: str) -> None:
        import gymnasium as gym

        space = gym.make(env_id).action_space
        if not isinstance(space, gym.spaces.Box):
            raise ValueError(f"the midpoint action needs a Box action space; {env_id} has {space}")
        self.action = (space.low + space.high) / 2
        self.num_timesteps, self.evaluator = 0, None

    def predict(self, obs, deterministic: bool = True):
        return self.action, None


def record_path(env_id: str, algo: str, seed: int) -> Path:
    name = algo.replace(" ", "-").replace(BORROWED, ".with-").replace(CHANGED, ".changed-")
    return OUT / "records" / f"{env_id}.{name}.seed{seed}.json"


def command_for(env_id: str, algo: str) -> str:
    """The study's command that makes this run: the default one, or with the env or the borrowed preset it names."""
    if BORROWED in algo or CHANGED in algo:
        return f"python -m benchmarks.studies.defaults --algos {algo}" + ("" if env_id in ENVS else f" --envs {env_id}")
    return COMMAND if env_id in ENVS else f"{COMMAND} --envs {env_id}"


def build(algo: str, env_id: str, seed: int) -> Any:
    """The model a user builds: ``Algo("MlpPolicy", env_id)``, another env's preset (``Algo@preset``) or the defaults
    changed by a candidate (``Algo+candidate``: ``CANDIDATES``)."""
    import copy

    import sb3_gradfree

    if CHANGED in algo:
        name, _, candidate = algo.partition(CHANGED)
        if candidate not in CANDIDATES:
            raise SystemExit(f"unknown candidate {candidate!r} in {algo!r}: one of {', '.join(CANDIDATES)}")
        kwargs = copy.deepcopy(CANDIDATES[candidate])
        return getattr(sb3_gradfree, name)(kwargs.pop("policy", "MlpPolicy"), env_id, seed=seed, **kwargs)
    name, _, preset = algo.partition(BORROWED)
    cls = getattr(sb3_gradfree, name)
    return cls.from_preset(preset, env_id, seed=seed) if preset else cls("MlpPolicy", env_id, seed=seed)


def run_one(env_id: str, algo: str, seed: int) -> dict:
    """One user's minute: the defaults, ``TRAIN_CPU_SECONDS`` of this process's CPU time, then the held-out episodes."""
    import torch
    from stable_baselines3.common.callbacks import BaseCallback

    from benchmarks.harness.models import held_out_returns
    from benchmarks.harness.provenance import provenance

    torch.set_num_threads(1)

    class CpuTimeLimit(BaseCallback):
        def _on_training_start(self) -> None:
            self.start = time.process_time()

        def _on_step(self) -> bool:
            return time.process_time() - self.start < TRAIN_CPU_SECONDS

    cpu_start, wall_start = time.process_time(), time.perf_counter()
    if algo == MIDPOINT:
        model: Any = MidpointAction(env_id)
    else:
        model = build(algo, env_id, seed)
        model.learn(10**9, callback=CpuTimeLimit())
        model.env.close()
    train_cpu, train_wall = time.process_time() - cpu_start, time.perf_counter() - wall_start
    returns = held_out_returns(model, env_id, EPISODES, EVAL_SEED_OFFSET)
    return {
        "command": command_for(env_id, algo),
        "environment": {"date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), **provenance()},
        "settings": {
            "env": env_id,
            "algo": algo,
            "seed": seed,
            "train_cpu_seconds": TRAIN_CPU_SECONDS,
            "episodes": EPISODES,
            "eval_seed_offset": EVAL_SEED_OFFSET,
            "evaluator": model.evaluator,
        },
        "env_steps": int(model.num_timesteps),
        "train_cpu_s": round(train_cpu, 2),
        "train_wall_s": round(train_wall, 2),
        "returns": returns,
        "mean": statistics.mean(returns),
        "min": min(returns),
    }


def run_child(env_id: str, algo: str, seed: int, cpu: int) -> subprocess.Popen[bytes]:
    command = [sys.executable, "-m", "benchmarks.studies.defaults", "--single", env_id, algo, str(seed)]
    environment = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    return subprocess.Popen(["taskset", "-c", str(cpu), *command], env=environment)


def run_missing(envs: list[str], algos: list[str], seeds: list[int], jobs: int) -> None:
    triples = [(e, a, s) for e in envs for a in algos for s in seeds] + [(e, MIDPOINT, 0) for e in envs]
    todo = [triple for triple in triples if not record_path(*triple).exists()]
    print(f"{len(todo)} runs to do", flush=True)
    cpus = sorted(os.sched_getaffinity(0))[:jobs]
    running: dict[int, tuple[subprocess.Popen[bytes], str]] = {}  # cpu -> (child, what it runs)
    while todo or running:
        for cpu in cpus:
            if cpu not in running and todo:
                env_id, algo, seed = todo.pop(0)
                running[cpu] = run_child(env_id, algo, seed, cpu), f"{env_id} {algo} seed {seed}"
        time.sleep(1)
        for cpu, (child, what) in list(running.items()):
            if child.poll() is not None:
                if child.returncode != 0:
                    raise SystemExit(f"the run of {what} failed (exit status {child.returncode})")
                del running[cpu]


def threshold(env_id: str) -> float:
    import gymnasium as gym

    value = gym.spec(env_id).reward_threshold
    if value is None:
        raise ValueError(f"env {env_id} registers no reward_threshold: the study counts a run as solved by it")
    return float(value)


DOCS_START = "<!-- defaults: written by python -m benchmarks.studies.defaults; do not edit by hand -->"
DOCS_END = "<!-- /defaults -->"
DOCS = Path(__file__).resolve().parents[2] / "docs" / "presets.md"


def load_records() -> list[dict]:
    return [json.loads(path.read_text()) for path in sorted((OUT / "records").glob("*.json"))]


def env_tables(records: list[dict]) -> list[str]:
    """Per env: each algorithm's held-out mean per seed, the seeds that solved it, its worst episode and its steps."""
    lines = []
    for env_id in dict.fromkeys(r["settings"]["env"] for r in records):
        limit = threshold(env_id)
        lines += [
            f"**{env_id}** (threshold {limit:g})",
            "",
            "| algorithm | held-out mean per seed | solved | worst episode | env steps in the minute |",
            "|---|---|---:|---:|---:|",
        ]
        for algo in dict.fromkeys(r["settings"]["algo"] for r in records):
            runs = sorted(
                (r for r in records if r["settings"]["env"] == env_id and r["settings"]["algo"] == algo),
                key=lambda r: r["settings"]["seed"],
            )
            if runs:
                means = ", ".join(f"{r['mean']:.1f}" for r in runs)
                solved = sum(r["mean"] >= limit for r in runs)
                steps = statistics.mean(r["env_steps"] for r in runs)
                worst = min(r["min"] for r in runs)
                lines.append(f"| {label(algo)} | {means} | {solved}/{len(runs)} | {worst:.1f} | {steps:,.0f} |")
        lines.append("")
    return lines


def label(algo: str) -> str:
    if CHANGED in algo:
        name, _, candidate = algo.partition(CHANGED)
        return f"{name}, {candidate}"
    name, _, preset = algo.partition(BORROWED)
    return f"{name}, {preset}'s preset" if preset else algo


def protocol_line() -> str:
    return (
        f'Each run: `Algo("MlpPolicy", env_id, seed=seed)`, {TRAIN_CPU_SECONDS:.0f} s of the process\'s CPU time on'
        f" one core (torch on one thread), then {EPISODES} held-out episodes (env seeds {EVAL_SEED_OFFSET} + i)."
        " Solved: the seeds whose held-out mean reaches gymnasium's threshold. The midpoint-action row: no training,"
        " the midpoint of the action bounds at every step; a row naming another env's preset:"
        " `Algo.from_preset(that_env, env_id, seed=seed)`; a row naming a candidate: the defaults it changes"
        ' (linear-normalised: `Algo("LinearPolicy", env_id, policy_kwargs={"normalize_obs": True})`).'
    )


def markdown(records: list[dict]) -> str:
    from benchmarks.report.machines import machine_text

    dates = sorted(r["environment"]["date"] for r in records)
    commits = ", ".join(sorted({r["environment"]["git_commit"][:10] for r in records}))
    lines = [
        "# The constructor defaults on envs without a preset: one minute of training on one core",
        "",
        "Commands: " + ", ".join(f"`{command}`" for command in sorted({r["command"] for r in records})) + "  ",
        f"Dates: {dates[0]} to {dates[-1]}, commits {commits}, machine {machine_text(records[0]['environment']['machine'])}  ",
        "Versions: " + ", ".join(f"{k} {v}" for k, v in records[0]["environment"]["versions"].items()) + "  ",
        protocol_line(),
        "",
        *env_tables(records),
    ]
    return "\n".join(lines)


def docs_block(records: list[dict]) -> list[str]:
    from benchmarks.report.machines import machine_text

    machine = machine_text(records[0]["environment"]["machine"])
    commands = ", ".join(f"`{command}`" for command in sorted({r["command"] for r in records}))
    source = f"{commands}, machine {machine}; the records: `benchmarks/results/defaults/`"
    return [DOCS_START, protocol_line() + f" From {source}.", "", *env_tables(records), DOCS_END]


def write_table() -> None:
    from benchmarks.harness.records import write_atomically
    from benchmarks.report.results_table import write_between

    records = load_records()
    if records:
        write_atomically(OUT / "defaults.md", markdown(records).encode())
        write_between(DOCS, DOCS_START, DOCS_END, docs_block(records))
        print(markdown(records))


def main() -> None:
    from sb3_gradfree.algorithms import REGISTRY

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--envs", nargs="+", default=ENVS)
    parser.add_argument("--algos", nargs="+", default=list(REGISTRY))
    parser.add_argument("--seeds", nargs="+", type=int, default=SEEDS)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--single", nargs=3, metavar=("ENV", "ALGO", "SEED"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.single:
        env_id, algo, seed = args.single
        record = run_one(env_id, algo, int(seed))
        from benchmarks.harness.records import write_atomically

        path = record_path(env_id, algo, int(seed))
        path.parent.mkdir(parents=True, exist_ok=True)
        write_atomically(path, (json.dumps(record) + "\n").encode())
        print(f"{env_id} {algo} seed {seed}: {record['mean']:.1f} after {record['env_steps']} steps", flush=True)
        return
    run_missing(args.envs, args.algos, args.seeds, args.jobs)
    write_table()


if __name__ == "__main__":
    main()
