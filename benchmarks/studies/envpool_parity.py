"""Are EnvPool's MuJoCo and BipedalWalker envs gymnasium's task? Three checks, without training:

1. Same start, same actions (MuJoCo only: both take ``reset_noise_scale=0``, so both start from the model's initial
   state): a fixed linear policy plays one episode on each, step by step, and we record the largest observation
   difference over the first 100 steps, the step where the two first differ by more than 1e-6, where each episode
   ends and why, and both returns. Chaotic tasks (HalfCheetah) drift apart from the float rounding alone.
2. The start distribution (MuJoCo): ``--resets`` first observations of each; per observation dimension, the ratio of
   the stds and the difference of the means in standard errors (the largest over the dimensions).
3. Random starts (every env, gymnasium's own reset noise and EnvPool's): the same fixed policies play
   ``--episodes`` episodes on each; the returns and lengths of both, with the difference of the means in standard
   errors. EnvPool's start seeds are not gymnasium's, so only the distributions can agree (the returns of a policy
   that falls are few distinct values: a normal approximation of their mean needs many episodes).

The policies: ``a = clip(tanh(W obs + b))``, W and b drawn N(0, 0.3^2) from seeds 0, 1, 2 (b makes Swimmer move).

    python -m benchmarks.studies.envpool_parity --out benchmarks/results/envpool
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import cast

import envpool
import gymnasium as gym
import numpy as np

from benchmarks.harness.provenance import provenance
from benchmarks.harness.records import write_study
from benchmarks.report.machines import machine_text

ROOT = Path(__file__).resolve().parents[1]
MUJOCO = ["Swimmer-v5", "Hopper-v5", "HalfCheetah-v5", "Walker2d-v5"]
ENVS = [*MUJOCO, "BipedalWalker-v3"]
POLICY_SEEDS = [0, 1, 2]


def linear_policy(seed: int, obs_dim: int, action_space: gym.spaces.Box):
    rng = np.random.default_rng(seed)
    weights, bias = rng.normal(0, 0.3, (action_space.shape[0], obs_dim)), rng.normal(0, 0.3, action_space.shape[0])
    return lambda obs: np.clip(np.tanh(obs @ weights.T + bias) * action_space.high, action_space.low, action_space.high)


def obs_size(env: gym.Env) -> int:
    return int(np.prod(cast(gym.spaces.Box, env.observation_space).shape))


def same_start(env_id: str, policy_seed: int) -> dict:
    """One episode on each simulator from the same initial state, with the same policy."""
    env = gym.make(env_id, reset_noise_scale=0.0)
    pool = envpool.make_gymnasium(env_id, num_envs=1, seed=0, reset_noise_scale=0.0)
    policy = linear_policy(policy_seed, obs_size(env), cast(gym.spaces.Box, env.action_space))
    gym_obs, _ = env.reset(seed=0)
    pool_obs = pool.reset()[0][0]
    start_diff = float(np.abs(gym_obs - pool_obs).max())
    returns, first_apart, early_diff = [0.0, 0.0], None, 0.0
    ends: list[list[int | str] | None] = [None, None]
    assert env.spec is not None and env.spec.max_episode_steps is not None
    for step in range(env.spec.max_episode_steps):
        gym_obs, gym_reward, gym_term, gym_trunc, _ = env.step(policy(gym_obs))
        pool_obs, pool_reward, pool_term, pool_trunc, _ = pool.step(policy(pool_obs)[None])
        pool_obs = pool_obs[0]
        returns[0] += float(gym_reward)
        returns[1] += float(pool_reward[0])
        diff = float(np.abs(gym_obs - pool_obs).max())
        early_diff = max(early_diff, diff) if step < 100 else early_diff
        if first_apart is None and diff > 1e-6:
            first_apart = step
        for index, (terminated, truncated) in enumerate([(gym_term, gym_trunc), (pool_term[0], pool_trunc[0])]):
            if ends[index] is None and (terminated or truncated):
                ends[index] = [step + 1, "terminated" if terminated else "truncated"]
        if all(ends):
            break
    pool.close()
    return {
        "policy_seed": policy_seed,
        "start_obs_diff": start_diff,
        "max_obs_diff_first_100_steps": early_diff,
        "first_step_apart": first_apart,
        "gymnasium": {"return": returns[0], "end": ends[0]},
        "envpool": {"return": returns[1], "end": ends[1]},
    }


def start_distribution(env_id: str, resets: int) -> dict:
    env = gym.make(env_id)
    gym_starts = np.array([env.reset(seed=seed)[0] for seed in range(resets)])
    pool = envpool.make_gymnasium(env_id, num_envs=resets, seed=0)
    pool_starts = pool.reset()[0]
    pool.close()
    standard_errors = np.sqrt((gym_starts.var(0, ddof=1) + pool_starts.var(0, ddof=1)) / resets)
    std_ratio = pool_starts.std(0) / gym_starts.std(0)
    mean_diff = np.abs(pool_starts.mean(0) - gym_starts.mean(0)) / standard_errors
    return {
        "std_ratio_range": [float(std_ratio.min()), float(std_ratio.max())],
        "max_mean_diff_in_standard_errors": float(mean_diff.max()),
        "max_abs_deviation": [float(np.abs(starts - starts.mean(0)).max()) for starts in (gym_starts, pool_starts)],
    }


def gymnasium_episodes(env_id: str, policy, episodes: int) -> tuple[list[float], list[int]]:
    env = gym.make(env_id)
    returns, lengths = [], []
    for episode in range(episodes):
        obs, _ = env.reset(seed=episode)
        total, length, done = 0.0, 0, False
        while not done:
            obs, reward, terminated, truncated, _ = env.step(policy(obs))
            total, length, done = total + float(reward), length + 1, terminated or truncated
        returns.append(total)
        lengths.append(length)
    return returns, lengths


def envpool_episodes(env_id: str, policy, episodes: int) -> tuple[list[float], list[int]]:
    pool = envpool.make_gymnasium(env_id, num_envs=episodes, seed=0)
    obs, _ = pool.reset()
    returns, lengths, running = np.zeros(episodes), np.zeros(episodes, dtype=int), np.ones(episodes, dtype=bool)
    while running.any():
        obs, rewards, terminated, truncated, _ = pool.step(policy(obs))
        returns += rewards * running
        lengths += running
        running &= ~(terminated | truncated)
    pool.close()
    return returns.tolist(), lengths.tolist()


def random_starts(env_id: str, policy_seed: int, episodes: int) -> dict:
    spaces = gym.make(env_id)
    policy = linear_policy(policy_seed, obs_size(spaces), cast(gym.spaces.Box, spaces.action_space))
    sides = {"gymnasium": gymnasium_episodes(env_id, policy, episodes), "envpool": envpool_episodes(env_id, policy, episodes)}
    result: dict = {"policy_seed": policy_seed}
    for side, (returns, lengths) in sides.items():
        result[side] = {"mean": float(np.mean(returns)), "std": float(np.std(returns)), "mean_length": float(np.mean(lengths))}
    (a, _), (b, _) = sides["gymnasium"], sides["envpool"]
    standard_error = np.sqrt(np.var(a, ddof=1) / len(a) + np.var(b, ddof=1) / len(b))
    result["diff_in_standard_errors"] = float((np.mean(b) - np.mean(a)) / standard_error) if standard_error > 0 else 0.0
    return result


def per_side(run: dict, cell) -> list[str]:
    """A run's cell for gymnasium, then for EnvPool."""
    return [cell(run[side]) for side in ("gymnasium", "envpool")]


def markdown(record: dict) -> str:
    lines = [
        "# EnvPool against gymnasium: the same task?",
        "",
        f"Command: `{record['command']}`. EnvPool {record['versions'].get('envpool')}, mujoco "
        f"{record['versions'].get('mujoco')}, gymnasium {record['versions'].get('gymnasium')}; "
        f"{machine_text(record['machine'])}.",
        "",
        "## Same start, same actions (reset noise 0)",
        "",
        "| env | policy | max obs diff, first 100 steps | steps before an obs diff > 1e-6 | gymnasium: return, end | "
        "EnvPool: return, end |",
        "|---|---:|---:|---:|---|---|",
    ]
    for env_id, runs in record["same_start"].items():
        for run in runs:
            ends = per_side(run, lambda side: f"{side['return']:.3f}, {side['end'][1]} at {side['end'][0]}")
            apart = "never" if run["first_step_apart"] is None else run["first_step_apart"]
            diff = f"{run['max_obs_diff_first_100_steps']:.1e}"
            lines.append(f"| {env_id} | {run['policy_seed']} | {diff} | {apart} | {ends[0]} | {ends[1]} |")
    lines += [
        "",
        f"## The start distribution ({record['resets']} resets each)",
        "",
        "| env | std ratio EnvPool / gymnasium, over the dimensions | largest mean difference (SE) | "
        "largest deviation from the mean: gymnasium, EnvPool |",
        "|---|---|---:|---|",
    ]
    for env_id, starts in record["start_distribution"].items():
        low, high = starts["std_ratio_range"]
        deviations = ", ".join(f"{value:.4f}" for value in starts["max_abs_deviation"])
        shift = starts["max_mean_diff_in_standard_errors"]
        lines.append(f"| {env_id} | {low:.3f} to {high:.3f} | {shift:.1f} | {deviations} |")
    lines += [
        "",
        f"## Random starts ({record['episodes']} episodes each)",
        "",
        "| env | policy | gymnasium: mean ± std, mean length | EnvPool: mean ± std, mean length | difference of means (SE) |",
        "|---|---:|---|---|---:|",
    ]
    for env_id, runs in record["random_starts"].items():
        for run in runs:
            cells = per_side(run, lambda side: f"{side['mean']:.2f} ± {side['std']:.2f}, {side['mean_length']:.1f}")
            lines.append(
                f"| {env_id} | {run['policy_seed']} | {cells[0]} | {cells[1]} | {run['diff_in_standard_errors']:+.1f} |"
            )
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--episodes", type=int, default=100, help="random-start episodes per policy and simulator")
    parser.add_argument("--resets", type=int, default=2000, help="first observations per simulator (MuJoCo)")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "envpool")
    args = parser.parse_args()
    started = time.time()
    record = {
        "command": f"python -m benchmarks.studies.envpool_parity --episodes {args.episodes} --resets {args.resets}",
        "episodes": args.episodes,
        "resets": args.resets,
        "same_start": {env_id: [same_start(env_id, seed) for seed in POLICY_SEEDS] for env_id in MUJOCO},
        "start_distribution": {env_id: start_distribution(env_id, args.resets) for env_id in MUJOCO},
        "random_starts": {env_id: [random_starts(env_id, seed, args.episodes) for seed in POLICY_SEEDS] for env_id in ENVS},
        "wall_s": round(time.time() - started, 1),
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        **provenance(),
    }
    write_study(args.out, "parity", record, markdown(record))


if __name__ == "__main__":
    main()
