"""Where a benchmark number comes from: machine, git commit, package versions (shared by the benchmark scripts)."""

from __future__ import annotations

import importlib
import os
import platform
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent
PACKAGES = (
    "sb3_gradfree",
    "numpy",
    "torch",
    "gymnasium",
    "Box2D",
    "stable_baselines3",
    "sb3_contrib",
    "ray",
    "cma",
    "evotorch",
)


def provenance() -> dict:
    cpuinfo = Path("/proc/cpuinfo").read_text().splitlines()
    cpu = next((line.split(":", 1)[1].strip() for line in cpuinfo if line.startswith("model name")), "?")
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
    versions = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            versions[name] = importlib.import_module(name).__version__
        except ImportError:
            continue
    return {
        "machine": f"{os.cpu_count()} cores, {cpu}, {platform.system()} {platform.release()}",
        "git_commit": commit,
        "versions": versions,
    }
