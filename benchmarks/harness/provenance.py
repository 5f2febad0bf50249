"""Where a benchmark number comes from: machine, its speed, git commit, package versions (shared by the benchmark
scripts)."""

from __future__ import annotations

import importlib.metadata
import os
import platform
import subprocess
import timeit
from pathlib import Path

import sb3_gradfree

ROOT = Path(__file__).resolve().parent
PACKAGES = (
    "numpy",
    "torch",
    "gymnasium",
    "Box2D",
    "stable_baselines3",
    "sb3_contrib",
    "ray",
    "cma",
    "evotorch",
    "envpool",
    "mujoco",
)


def machine_name() -> str:
    """Cores, CPU name, operating system and kernel: records of one name were measured on one machine (the reports
    name it by CPU model and a short label, :func:`benchmarks.report.machines.machine_label`)."""
    cpuinfo = Path("/proc/cpuinfo").read_text().splitlines()
    cpu = next((line.split(":", 1)[1].strip() for line in cpuinfo if line.startswith("model name")), "?")
    return f"{os.cpu_count()} cores, {cpu}, {platform.system()} {platform.release()}"


def provenance() -> dict:
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
    inputs = ["--", ":(top,exclude)benchmarks/results"]  # the results written so far are outputs, not what ran
    status = subprocess.run(
        ["git", "status", "--porcelain", "--untracked-files=no", *inputs], capture_output=True, text=True, cwd=ROOT
    )
    versions = {"python": platform.python_version(), "sb3_gradfree": sb3_gradfree.__version__}
    for name in PACKAGES:
        try:  # from the installed metadata: importing ray, cma and evotorch costs seconds of CPU in every run
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            continue
    return {
        "machine": machine_name(),
        "machine_speed": machine_speed(),
        "git_commit": commit,
        # tracked files (results aside; untracked ones are not counted) differed from the commit when this was written;
        # None: no git
        "git_dirty": bool(status.stdout.strip()) if status.returncode == 0 else None,
        "versions": versions,
    }


def machine_speed() -> dict:
    """Two yardsticks, measured when the record is written: machines differ (one ran Python about 7x
    slower than another with the same CPU name), so CPU seconds compare only between records of similar speed.
    ``python_ms``: the best of 3 times ``sum(range(1_000_000))`` (the interpreter, which runs the simulators' and the
    engine's Python); ``matmul_gflops``: a 256 x 256 float32 matrix product (torch's and numpy's BLAS)."""
    import numpy as np

    python_ms = 1000 * min(timeit.repeat("sum(range(1_000_000))", number=1, repeat=3))
    matrix = np.ones((256, 256), dtype=np.float32)
    seconds = min(timeit.repeat(lambda: matrix @ matrix, number=10, repeat=3)) / 10
    return {"python_ms": round(python_ms, 2), "matmul_gflops": round(2 * 256**3 / seconds / 1e9, 1)}
