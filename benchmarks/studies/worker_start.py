"""What a worker process or Ray actor pays to start: the seconds and peak memory of a fresh interpreter that imports
what the worker imports, for the package at one or more source roots (e.g. a worktree of an older commit).

A "processes" worker imports its bootstrap module (``sb3_gradfree.engine.worker_process``, formerly
``sb3_gradfree.engine.processes``); a Ray actor imports
``sb3_gradfree.engine.ray_actors``, and before the engine stopped depending on torch the actor also imported torch in
its constructor, so the Ray row of a root runs what that root's actor ran (``import torch`` where its ray_actors.py
has it). Ray's own start is not included: the same for both.

    python -m benchmarks.studies.worker_start --roots /path/to/old/checkout . --out benchmarks/results/worker_start.json
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

WORKERS = {
    "processes": "import sb3_gradfree.engine.processes",
    "ray": "import sb3_gradfree.engine.ray_actors",
}
#: the child prints whether torch and SB3 got loaded, and its peak resident memory (KiB on Linux)
REPORT = (
    "; import resource, sys; print(int('torch' in sys.modules), int('stable_baselines3' in sys.modules), "
    "resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)"
)


def worker_code(root: Path, worker: str) -> str:
    code = WORKERS[worker]
    if worker == "processes" and (root / "sb3_gradfree" / "engine" / "worker_process.py").exists():
        code = "import sb3_gradfree.engine.worker_process"  # the worker's bootstrap module in that version
    ray_actors = (root / "sb3_gradfree" / "engine" / "ray_actors.py").read_text()
    if worker == "ray" and "        import torch\n" in ray_actors:  # that version's actor imported torch at start
        code += "; import torch"
    return code + REPORT


def start_once(root: Path, code: str) -> dict:
    begin = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, env={"PYTHONPATH": str(root)}
    )
    seconds = time.perf_counter() - begin
    torch, sb3, rss_kib = (int(value) for value in done.stdout.split())
    return {"seconds": seconds, "torch": bool(torch), "sb3": bool(sb3), "peak_rss_mb": rss_kib / 1024}


def measure(root: Path, worker: str, repeats: int) -> dict:
    code = worker_code(root, worker)
    start_once(root, code)  # warm the file cache
    runs = [start_once(root, code) for _ in range(repeats)]
    seconds = [run["seconds"] for run in runs]
    return {
        "root": str(root),
        "commit": git_commit(root),
        "worker": worker,
        "code": code,
        "loads_torch": runs[0]["torch"],
        "loads_sb3": runs[0]["sb3"],
        "seconds_median": statistics.median(seconds),
        "seconds_min": min(seconds),
        "seconds_max": max(seconds),
        "peak_rss_mb_median": statistics.median(run["peak_rss_mb"] for run in runs),
        "repeats": repeats,
    }


def git_commit(root: Path) -> str | None:
    done = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True)
    return done.stdout.strip() or None


def cpu_model() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--roots", nargs="+", type=Path, required=True, help="source roots holding sb3_gradfree/")
    parser.add_argument("--repeats", type=int, default=10)
    parser.add_argument("--out", type=Path, help="write the rows as JSON here")
    args = parser.parse_args()
    rows = [measure(root.resolve(), worker, args.repeats) for root in args.roots for worker in WORKERS]
    for row in rows:
        print(
            f"{row['commit'][:7] if row['commit'] else '-'} {row['worker']:9s} torch={row['loads_torch']!s:5s} "
            f"{row['seconds_median']:.3f} s ({row['seconds_min']:.3f}-{row['seconds_max']:.3f}), "
            f"{row['peak_rss_mb_median']:.0f} MB"
        )
    if args.out:
        machine = {"cpu": cpu_model(), "cores": len(__import__("os").sched_getaffinity(0)), "python": sys.version.split()[0]}
        args.out.write_text(json.dumps({"machine": machine, "rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
