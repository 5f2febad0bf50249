"""What training on the suite's MuJoCo and BipedalWalker envs costs on this machine: env steps per CPU second of
ZerothOrder on gymnasium's env (the default engine) and on EnvPool's (``evaluator="envpool"``), beside each
simulator stepped alone with random actions.

Read top to bottom: settings, the measurements (each in a fresh child process), the driver that repeats every
measurement ``--repeats`` times in interleaved rounds and writes ``benchmarks/results/envpool/mujoco_cost.{json,md}``
with the command, versions and machine. Run it on an idle machine (pause the long runs first).

- ``learn-<env>-<simulator>``: ``learn`` from scratch for ``--steps`` env steps (after a warm-up iteration) with the
  first setting the env's preset search tries (benchmarks/configs/tune.yml's first trial: the zoo's ARS settings
  where the space holds them; Swimmer's: 4 directions, the best 1, learning rate 2.0), seed 0. The policy is the
  untrained one, so on Hopper and Walker2d the episodes are short: EnvPool makes a pool for each iteration (it
  compiles the MuJoCo model for each env), which costs more against short episodes than long ones.
- ``random-<env>-<simulator>``: the simulator alone, random actions (gymnasium: one env; EnvPool: 16 envs on one
  thread), episodes reset as they end.

    python -m benchmarks.studies.mujoco_cost
    python -m benchmarks.studies.mujoco_cost --summary     # the tables again from the record (e.g. after a change here)
"""

from __future__ import annotations

import argparse
import functools
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import cast

import yaml

from benchmarks.harness.provenance import provenance
from benchmarks.harness.records import write_study
from benchmarks.report.machines import machine_text

ROOT = Path(__file__).resolve().parents[1]
ENVS = ["Swimmer-v5", "Hopper-v5", "HalfCheetah-v5", "Walker2d-v5", "BipedalWalker-v3"]
SIMULATORS = ["gymnasium", "envpool"]
POOL_ENVS = 16
SEED = 0


@functools.cache
def tune_config() -> dict:
    return yaml.safe_load((ROOT / "configs" / "tune.yml").read_text())


def first_trial_kwargs(env_id: str) -> dict:
    """The constructor arguments of the env's first ZerothOrder search trial (with the env's fixed hyperparams)."""
    from sb3_gradfree.hyperparams.search_spaces import trial_kwargs

    env = tune_config()["envs"][env_id]
    params = env["first_trials"]["zeroth_order"][0]
    return {**env.get("hyperparams", {}), **trial_kwargs("zeroth_order", params)}


def measure_learn(env_id: str, simulator: str, n_steps: int) -> dict:
    from sb3_gradfree import ZerothOrder

    kwargs = first_trial_kwargs(env_id)
    engine = {"evaluator": "envpool"} if simulator == "envpool" else {}
    model = ZerothOrder(kwargs.pop("policy"), env_id, seed=SEED, **kwargs, **engine)
    model.learn(1)  # one iteration: envs built, first pool made
    start_steps, cpu, wall = model.num_timesteps, time.process_time(), time.perf_counter()
    model.learn(n_steps, reset_num_timesteps=False)
    result = {"steps": model.num_timesteps - start_steps, "cpu_s": time.process_time() - cpu}
    result["wall_s"] = time.perf_counter() - wall
    model.close()
    return result


def measure_random(env_id: str, simulator: str, n_steps: int) -> dict:
    import gymnasium as gym
    import numpy as np

    rng = np.random.default_rng(SEED)
    if simulator == "gymnasium":
        env = gym.make(env_id)
        env.reset(seed=SEED)
        box = cast(gym.spaces.Box, env.action_space)
        low, high = box.low, box.high
        cpu = time.process_time()
        for _ in range(n_steps):
            _, _, terminated, truncated, _ = env.step(rng.uniform(low, high))
            if terminated or truncated:
                env.reset()
        return {"steps": n_steps, "cpu_s": time.process_time() - cpu}
    import envpool

    pool = envpool.make_gymnasium(env_id, num_envs=POOL_ENVS, seed=SEED, num_threads=1)
    pool.reset()
    low, high = pool.action_space.low, pool.action_space.high
    cpu = time.process_time()
    for _ in range(n_steps // POOL_ENVS):
        pool.step(rng.uniform(low, high, (POOL_ENVS, len(low))))  # EnvPool resets an env that ended by itself
    return {"steps": n_steps // POOL_ENVS * POOL_ENVS, "cpu_s": time.process_time() - cpu}


def run_measurement(name: str, n_steps: int) -> dict:
    kind, env_id, simulator = name.split("|")
    result = (measure_learn if kind == "learn" else measure_random)(env_id, simulator, n_steps)
    return {**result, "steps_per_cpu_s": result["steps"] / result["cpu_s"]}


# ------------------------------------------------------------------------------------------------ driver
def measurement_names() -> list[str]:
    return [f"{kind}|{env_id}|{simulator}" for env_id in ENVS for kind in ("learn", "random") for simulator in SIMULATORS]


def run_child(name: str, n_steps: int) -> dict:
    command = [sys.executable, "-m", "benchmarks.studies.mujoco_cost", "--measure", name, "--steps", str(n_steps)]
    completed = subprocess.run(command, capture_output=True, text=True, check=False)
    if completed.returncode != 0:
        raise RuntimeError(f"{name} failed:\n{completed.stderr[-4000:]}")
    return json.loads(completed.stdout.strip().splitlines()[-1])


def search_runs(env_id: str) -> int:
    """The training runs of the env's searches under tune.yml's plan: every algorithm's trials and the confirmation
    of its best on the other search seeds (none pruned)."""
    from benchmarks.tune import load_plan
    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    other_seeds = len(tune_config()["envs"][env_id].get("seeds", tune_config()["seeds"])) - 1
    plans = [load_plan(ROOT / "configs" / "tune.yml", env_id, algo) for algo in SEARCH_SPACES]
    return sum(plan["trials"] + other_seeds * plan["confirm"] for plan in plans)


def suite_runs() -> int:
    """5 seeds of the algorithm README recommends for an env, 2 of each other one."""
    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    return 5 + 2 * (len(SEARCH_SPACES) - 1)


def configured_engine(env_id: str) -> str:
    """What the env's searches train on (tune.yml's engine), and its suite runs with them."""
    return "envpool" if tune_config()["envs"][env_id].get("engine", {}).get("evaluator") == "envpool" else "gymnasium"


def cpu_hours(env_id: str, steps_per_cpu_s: float) -> dict:
    """CPU-hours of the env's searches (at tune.yml's budget_steps) and suite runs (at the presets' n_timesteps) at
    this training rate; evaluations and pruning left out."""
    env = tune_config()["envs"][env_id]
    search_steps = search_runs(env_id) * env["budget_steps"]
    suite_steps = suite_runs() * env["n_timesteps"]
    return {"search": search_steps / steps_per_cpu_s / 3600, "suite": suite_steps / steps_per_cpu_s / 3600}


def summarise(runs: dict[str, list[dict]], settings: dict[str, dict]) -> dict:
    """Medians of the measurements and the estimate, per env; ``settings``: the ZerothOrder arguments measured."""
    median = {name: statistics.median(run["steps_per_cpu_s"] for run in results) for name, results in runs.items()}
    rows = {}
    for env_id in ENVS:
        learn = {simulator: median[f"learn|{env_id}|{simulator}"] for simulator in SIMULATORS}
        rows[env_id] = {
            "learn_steps_per_cpu_s": learn,
            "random_steps_per_cpu_s": {simulator: median[f"random|{env_id}|{simulator}"] for simulator in SIMULATORS},
            "learn_envpool_over_gymnasium": learn["envpool"] / learn["gymnasium"],
            "cpu_hours": {simulator: cpu_hours(env_id, rate) for simulator, rate in learn.items()},
            "settings": settings[env_id],
        }
    return rows


def plan_line() -> str:
    plan = tune_config()["plan"]
    counts = ", ".join(f"{algo} {trials} ({plan['confirm'][algo]})" for algo, trials in plan["trials"].items())
    return f"trials (of them confirmed): {counts}"


def markdown(record: dict) -> str:
    environment = record["environment"]
    lines = [
        "# What training costs on the MuJoCo and BipedalWalker envs: gymnasium's engine against EnvPool's",
        "",
        f"Command: `{record['command']}`  ",
        f"Date: {environment['date']}, commit {environment['git_commit'][:10]}  ",
        f"Machine: {machine_text(environment['machine'])}  ",
        "Versions: " + ", ".join(f"{k} {v}" for k, v in environment["versions"].items()) + "  ",
        f"Settings: {record['steps']:,} env steps per measurement, {record['repeats']} repeats (medians), seed {SEED}; "
        "ZerothOrder with each env's first search trial as tune.yml had it when measured (the record's settings), "
        "from its untrained policy. The estimate below counts no zoo ARS run and no evaluation.",
        "",
        "| env | learn: gymnasium (steps / CPU s) | learn: EnvPool | EnvPool / gymnasium | random actions: gymnasium, "
        f"1 env | random actions: EnvPool, {POOL_ENVS} envs |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for env_id, row in record["summary"].items():
        learn, random = row["learn_steps_per_cpu_s"], row["random_steps_per_cpu_s"]
        lines.append(
            f"| {env_id} | {learn['gymnasium']:,.0f} | {learn['envpool']:,.0f} | {row['learn_envpool_over_gymnasium']:.2f} "
            f"| {random['gymnasium']:,.0f} | {random['envpool']:,.0f} |"
        )
    lines += [
        "",
        "What the suite asks for at these rates (an estimate, CPU-hours on this machine): for each env, the searches "
        f"of tune.yml's plan ({plan_line()}; {search_runs(ENVS[0])} training runs at tune.yml's budget_steps, none "
        f"pruned) and {suite_runs()} suite runs at the presets' n_timesteps (5 seeds of the recommended "
        "algorithm, 2 of each other); evaluations left out.",
        "",
        "| env | search steps per trial | suite steps per run | gymnasium: search + suite CPU-h | "
        "EnvPool: search + suite CPU-h | tune.yml's engine |",
        "|---|---:|---:|---:|---:|---|",
    ]
    totals, configured = dict.fromkeys(SIMULATORS, 0.0), 0.0
    tune = tune_config()["envs"]
    for env_id, row in record["summary"].items():
        cells = []
        for simulator in SIMULATORS:
            hours = row["cpu_hours"][simulator]
            totals[simulator] += hours["search"] + hours["suite"]
            cells.append(f"{hours['search']:,.0f} + {hours['suite']:,.0f}")
        engine = configured_engine(env_id)
        configured += sum(row["cpu_hours"][engine].values())
        budget, n_timesteps = tune[env_id]["budget_steps"], tune[env_id]["n_timesteps"]
        lines.append(f"| {env_id} | {budget:,} | {n_timesteps:,} | {cells[0]} | {cells[1]} | {engine} |")
    lines.append(f"| all | | | {totals['gymnasium']:,.0f} | {totals['envpool']:,.0f} | {configured:,.0f} |")
    lines += ["", f"With each env's engine as tune.yml sets it (its suite runs on the same): {configured:,.0f} CPU-hours."]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--steps", type=int, default=30_000, help="env steps per measurement")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "envpool")
    parser.add_argument("--summary", action="store_true", help="only rewrite the summary of the --out folder's record")
    parser.add_argument("--measure", help=argparse.SUPPRESS)  # internal: one measurement in this (child) process
    args = parser.parse_args()
    if args.measure:
        print(json.dumps(run_measurement(args.measure, args.steps)))
        return
    if args.summary:
        record = json.loads((args.out / "mujoco_cost.json").read_text())
        measured = {env_id: row["settings"] for env_id, row in record["summary"].items()}  # not tune.yml's now
        write(record | {"summary": summarise(record["runs"], measured)}, args.out)
        return
    runs: dict[str, list[dict]] = {name: [] for name in measurement_names()}
    for round_index in range(args.repeats):
        for name in runs:
            runs[name].append(run_child(name, args.steps))
            print(
                f"round {round_index + 1}/{args.repeats} {name}: {runs[name][-1]['steps_per_cpu_s']:,.0f} steps/CPU s",
                flush=True,
            )
    record = {
        "command": f"python -m benchmarks.studies.mujoco_cost --repeats {args.repeats} --steps {args.steps}",
        "environment": {"date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), **provenance()},
        "steps": args.steps,
        "repeats": args.repeats,
        "runs": runs,
        "summary": summarise(runs, {env_id: first_trial_kwargs(env_id) for env_id in ENVS}),
    }
    write(record, args.out)


def write(record: dict, out: Path) -> None:
    write_study(out, "mujoco_cost", record, markdown(record))


if __name__ == "__main__":
    main()
