#!/usr/bin/env bash
# Runs benchmarks/studies/throughput.py inside a loopback-only network namespace (its Ray measurements start a local Ray
# cluster, whose traffic must stay on 127.0.0.1). Needs root and iproute2. Arguments go to throughput.py.
# Usage (inside the README's venv, with the ray and sb3-contrib extras): bash benchmarks/studies/throughput.sh [--repeats 3]
set -euo pipefail
cd "$(dirname "$0")/../.."
ns="sb3gf-bench-$$"
ip netns add "$ns"
trap 'ip netns delete "$ns"' EXIT
ip netns exec "$ns" ip link set lo up
ip netns exec "$ns" python -m benchmarks.studies.throughput "$@"
