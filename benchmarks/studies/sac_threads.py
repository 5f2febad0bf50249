"""What a second torch thread buys SB3's SAC with the zoo's LunarLanderContinuous-v3 settings (main.yml's sac-zoo):
wall and CPU milliseconds per env step (one gradient step each) on one and on two threads, after learning_starts.

Usage::

    python -m benchmarks.studies.sac_threads --out benchmarks/results/sac_threads.md   # about 3 minutes; nothing else running
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

from benchmarks.harness.provenance import provenance

STEPS = 2_000  # timed env steps, after 600 untimed ones (learning_starts 500: gradient steps from there on)


def time_one(threads: int) -> tuple[float, float]:
    """(wall ms, CPU ms) per env step of a fresh SAC on ``threads`` torch threads."""
    import gymnasium as gym
    import torch
    from stable_baselines3 import SAC

    torch.set_num_threads(threads)
    model = SAC(
        "MlpPolicy", gym.make("LunarLanderContinuous-v3"), batch_size=256, learning_rate=7.3e-4, buffer_size=1_000_000,
        ent_coef="auto", gamma=0.99, tau=0.01, train_freq=1, gradient_steps=1, learning_starts=500,
        policy_kwargs={"net_arch": [400, 300]}, seed=0,
    )  # fmt: skip
    model.learn(600)
    wall, cpu = time.perf_counter(), time.process_time()
    model.learn(STEPS, reset_num_timesteps=False)
    return (time.perf_counter() - wall) / STEPS * 1e3, (time.process_time() - cpu) / STEPS * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", type=Path)
    parser.add_argument("--child", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(*time_one(args.child))
        return
    times: dict[int, list[tuple[float, float]]] = {1: [], 2: []}
    for _ in range(args.repeats):
        for threads in times:  # each in a fresh process, interleaved
            output = subprocess.run(
                [sys.executable, "-m", "benchmarks.studies.sac_threads", "--child", str(threads)],
                capture_output=True,
                text=True,
            )
            step, total = (float(value) for value in output.stdout.split())
            times[threads].append((step, total))
    lines = [
        f"# {' '.join(sys.argv)}",
        *(f"# {key}: {value}" for key, value in provenance().items()),
        "",
        f"| torch threads | wall ms per env step (median of {args.repeats}) | CPU ms per env step | each repeat: wall / CPU |",
        "|---:|---:|---:|---|",
    ]
    for threads, pairs in times.items():
        lines.append(
            f"| {threads} | {statistics.median(w for w, _ in pairs):.1f} | {statistics.median(c for _, c in pairs):.1f} "
            f"| {', '.join(f'{w:.1f} / {c:.1f}' for w, c in pairs)} |"
        )
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        args.out.write_text(text)


if __name__ == "__main__":
    main()
