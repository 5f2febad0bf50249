"""Loopback-only network namespaces for tests that start servers (Ray), so their traffic stays on 127.0.0.1."""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent


@contextlib.contextmanager
def loopback_namespace(name: str) -> Iterator[str]:
    """Create network namespace ``name`` with only ``lo`` up; delete it afterwards. Needs root and iproute2."""
    subprocess.run(["ip", "netns", "delete", name], capture_output=True, check=False)
    subprocess.run(["ip", "netns", "add", name], check=True, capture_output=True)
    try:
        subprocess.run(["ip", "netns", "exec", name, "ip", "link", "set", "lo", "up"], check=True, capture_output=True)
        yield name
    finally:
        subprocess.run(["ip", "netns", "delete", name], capture_output=True, check=False)


def run_in_namespace(name: str, module: str, *args: str, timeout: float) -> subprocess.CompletedProcess:
    """Run ``python -m module args`` from the repository root inside namespace ``name``."""
    return subprocess.run(
        ["ip", "netns", "exec", name, sys.executable, "-m", module, *args],
        cwd=REPO_ROOT,
        env={**os.environ, "RAY_ADDRESS": ""},
        capture_output=True,
        text=True,
        timeout=timeout,
    )
