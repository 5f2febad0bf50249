#!/usr/bin/env bash
# Reproduces the README's "What the main command printed here" and stores it with versions and machine facts;
# also records docs/lander.gif, the README's GIF, from the trained model.
# Usage (inside the venv of the README's main command): bash benchmarks/readme_main.sh
set -euo pipefail
cd "$(dirname "$0")/.."
out=benchmarks/results/readme_main.txt
command=(sb3-gradfree train --timesteps 2000000 --seed 0 --output lander.zip --no-progress-bar --verbose 0)
record=(sb3-gradfree record lander.zip --output docs/lander.gif)
{
  echo "# date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "# command: ${command[*]}"
  echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
  echo "# versions: $(python -c 'import sys, sb3_gradfree, stable_baselines3, gymnasium, torch, numpy, Box2D
print(f"python {sys.version.split()[0]}, sb3_gradfree {sb3_gradfree.__version__}, stable-baselines3 {stable_baselines3.__version__}, "
      f"gymnasium {gymnasium.__version__}, torch {torch.__version__}, numpy {numpy.__version__}, box2d {Box2D.__version__}")')"
  start=$SECONDS
  "${command[@]}" 2>&1 | grep -v Warning
  echo "# wall time of the whole command (training, saving, 100-episode evaluation): $((SECONDS - start)) s"
  echo "# then: ${record[*]}"
  "${record[@]}" 2>&1 | grep -v Warning
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
