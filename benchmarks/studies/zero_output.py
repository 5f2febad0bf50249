"""Whether a MountainCarContinuous-v0 run finds the flag depends on its seed's random output layer: CEM's preset for
the env from its random initialisation and from a zero output layer (``policy_kwargs["zero_output"]``), on the
benchmark seeds 0-4 and the fresh seeds 200-204, each run evaluated on 20 fixed-seed episodes.

Read top to bottom: settings, one run, the driver that writes ``benchmarks/results/zero_output/mcc.{json,md}`` with
the command, versions and machine. It times nothing.

    python -m benchmarks.studies.zero_output
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

from benchmarks.harness.models import held_out_returns
from benchmarks.harness.provenance import provenance
from benchmarks.harness.records import write_study
from benchmarks.report.machines import machine_text
from sb3_gradfree import CEM
from sb3_gradfree.hyperparams import load_preset

ENV_ID = "MountainCarContinuous-v0"
SEEDS = [0, 1, 2, 3, 4, 200, 201, 202, 203, 204]
EPISODES, EVAL_SEED_OFFSET = 20, 10_000_000
FLAG = 90.0  # gymnasium's reward_threshold: a run that ends below it has not learnt to reach the flag
OUT = Path(__file__).resolve().parents[1] / "results" / "zero_output"


def run(seed: int, zero_output: bool) -> float:
    """The preset's mean return over the held-out episodes after its n_timesteps, from seed ``seed``."""
    extra = {"policy_kwargs": {"zero_output": True}} if zero_output else {}  # updates the preset's policy_kwargs
    model = CEM.from_preset(ENV_ID, ENV_ID, seed=seed, **extra)
    model.learn(load_preset("cem", ENV_ID)["n_timesteps"])
    returns = held_out_returns(model, ENV_ID, EPISODES, EVAL_SEED_OFFSET)
    return statistics.mean(returns)


def main() -> None:
    finals: dict[str, dict] = {variant: {} for variant in ("random", "zero_output")}
    for seed in SEEDS:
        for variant in finals:
            finals[variant][seed] = run(seed, variant == "zero_output")
            print(f"seed {seed} {variant}: {finals[variant][seed]:.1f}", flush=True)
    record = {
        "command": "python -m benchmarks.studies.zero_output",
        "environment": {"date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), **provenance()},
        "settings": {"env": ENV_ID, "algo": "cem", "preset": ENV_ID, "seeds": SEEDS, "episodes": EPISODES},
        "finals": finals,
    }
    write_study(OUT, "mcc", record, markdown(record))


def markdown(record: dict) -> str:
    environment, finals = record["environment"], record["finals"]
    lines = [
        f"# {ENV_ID}: CEM's preset from its random output layer and from a zero one",
        "",
        f"Command: `{record['command']}`  ",
        f"Date: {environment['date']}, commit {environment['git_commit'][:10]}, "
        f"machine {machine_text(environment['machine'])}  ",
        "Versions: " + ", ".join(f"{k} {v}" for k, v in environment["versions"].items()) + "  ",
        f"Each run: the preset's n_timesteps from the seed, then {EPISODES} fixed-seed episodes (mean return); a run "
        f"below {FLAG:.0f} has not learnt to reach the flag.",
        "",
        "| output layer | " + " | ".join(f"seed {seed}" for seed in SEEDS) + " | runs that reach the flag |",
        "|---|" + "---:|" * (len(SEEDS) + 1),
    ]
    for variant, by_seed in finals.items():
        values = list(by_seed.values())
        cells = " | ".join(f"{value:.1f}" for value in values)
        lines.append(f"| {variant.replace('_', ' ')} | {cells} | {sum(value >= FLAG for value in values)}/{len(values)} |")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
