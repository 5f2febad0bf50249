"""What Reacher-v5's threshold asks: the score of a controller written by hand with the arm's kinematics, beside the
defaults study's one-minute runs. The controller pulls the fingertip towards the target through the transpose of the
arm's Jacobian and damps the joint velocities (a proportional-derivative controller in the plane):
``action = clip(gain * J(q)^T (target - fingertip) - damping * dq, -1, 1)``.

Read top to bottom: settings, the controller, the gain search on episodes of their own, the held-out score, the
driver that writes ``benchmarks/results/reacher_reference/reacher.{json,md}`` with the command, versions and machine.
It trains nothing and times nothing.

    python -m benchmarks.studies.reacher_reference
"""

from __future__ import annotations

import itertools
import statistics
import time
from pathlib import Path

import gymnasium as gym
import numpy as np

from benchmarks.harness.models import held_out_returns
from benchmarks.harness.provenance import provenance
from benchmarks.harness.records import write_study
from benchmarks.report.machines import machine_text

ENV_ID = "Reacher-v5"
GAINS = [10.0, 20.0, 30.0, 40.0, 50.0]
DAMPINGS = [0.05, 0.1, 0.15, 0.2, 0.3]
#: the gains are chosen on these episodes' seeds; the held-out ones are the defaults study's (10000000 + i)
SEARCH_EPISODES, SEARCH_SEED_OFFSET = 100, 30_000_000
EPISODES, EVAL_SEED_OFFSET = 100, 10_000_000
#: Reacher-v5's arm (reacher.xml): the first link is 0.1 long, the fingertip sits 0.11 along the second
LINKS = (0.1, 0.11)
OUT = Path(__file__).resolve().parents[1] / "results" / "reacher_reference"
COMMAND = "python -m benchmarks.studies.reacher_reference"


class KinematicPD:
    """The hand-written controller, with a model's ``predict`` so that the studies' held-out episodes can play it.

    Reacher-v5's observation: cos q (2), sin q (2), the target (2), dq (2), fingertip - target (3)."""

    def __init__(self, gain: float, damping: float) -> None:
        self.gain, self.damping = gain, damping

    def predict(self, obs: np.ndarray, deterministic: bool = True) -> tuple[np.ndarray, None]:
        (c1, c2), (s1, s2), dq, error = obs[0:2], obs[2:4], obs[6:8], -obs[8:10]
        c12, s12 = c1 * c2 - s1 * s2, s1 * c2 + c1 * s2  # cos and sin of q1 + q2
        l1, l2 = LINKS
        jacobian = np.array([[-l1 * s1 - l2 * s12, -l2 * s12], [l1 * c1 + l2 * c12, l2 * c12]])
        action = self.gain * jacobian.T @ error - self.damping * dq
        return np.clip(action, -1.0, 1.0).astype(np.float32), None


def search_gains() -> list[dict]:
    """Every (gain, damping) of the grid, scored on the search episodes."""
    grid = []
    for gain, damping in itertools.product(GAINS, DAMPINGS):
        returns = held_out_returns(KinematicPD(gain, damping), ENV_ID, SEARCH_EPISODES, SEARCH_SEED_OFFSET)
        grid.append({"gain": gain, "damping": damping, "mean": statistics.mean(returns)})
    return grid


def markdown(record: dict) -> str:
    best = record["chosen"]
    return "\n".join(
        [
            f"# {ENV_ID}: a controller written with the arm's kinematics",
            "",
            f"Command: `{record['command']}`  ",
            f"Date: {record['environment']['date']}, commit {record['environment']['git_commit'][:10]}, machine "
            f"{machine_text(record['environment']['machine'])}  ",
            "Versions: " + ", ".join(f"{k} {v}" for k, v in record["environment"]["versions"].items()) + "  ",
            "`action = clip(gain * J(q)^T (target - fingertip) - damping * dq, -1, 1)`; gains chosen on "
            f"{SEARCH_EPISODES} episodes (env seeds {SEARCH_SEED_OFFSET} + i), then {EPISODES} held-out episodes (env "
            f"seeds {EVAL_SEED_OFFSET} + i, the defaults study's). gymnasium's threshold: "
            f"{gym.spec(ENV_ID).reward_threshold}.",
            "",
            f"Chosen: gain {best['gain']:g}, damping {best['damping']:g}: **{record['mean']:.2f}** held-out "
            f"(worst episode {record['min']:.2f}, best {record['max']:.2f}).",
            "",
            "| gain | " + " | ".join(f"damping {d:g}" for d in DAMPINGS) + " |",
            "|---:|" + "---:|" * len(DAMPINGS),
            *(
                f"| {gain:g} | " + " | ".join(f"{row['mean']:.2f}" for row in record["grid"] if row["gain"] == gain) + " |"
                for gain in GAINS
            ),
            "",
        ]
    )


def main() -> None:
    grid = search_gains()
    chosen = max(grid, key=lambda row: row["mean"])
    returns = held_out_returns(KinematicPD(chosen["gain"], chosen["damping"]), ENV_ID, EPISODES, EVAL_SEED_OFFSET)
    record = {
        "command": COMMAND,
        "environment": {"date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), **provenance()},
        "settings": {
            "env": ENV_ID,
            "gains": GAINS,
            "dampings": DAMPINGS,
            "search_episodes": SEARCH_EPISODES,
            "search_seed_offset": SEARCH_SEED_OFFSET,
            "episodes": EPISODES,
            "eval_seed_offset": EVAL_SEED_OFFSET,
            "links": LINKS,
        },
        "grid": grid,
        "chosen": chosen,
        "returns": returns,
        "mean": statistics.mean(returns),
        "min": min(returns),
        "max": max(returns),
    }
    write_study(OUT, "reacher", record, markdown(record))


if __name__ == "__main__":
    main()
