"""Train and evaluate the runs of a benchmark config side by side under one protocol: our algorithms, SB3's DDPG /
SAC, sb3-contrib's ARS, EvoTorch's PGPE and random actions, on LunarLanderContinuous-v3 (compare.yml, main.yml) and on
the ten-env suite of RL Zoo's control tasks and MuJoCo (suite.yml), or any other config in benchmarks/configs.

The harness is benchmarks/harness: settings (the config's runs and their keys), models, the evaluation protocol, one
run, the driver. Every run (one setting x one seed) is its own process and writes one record (gzip'd JSON,
benchmarks/harness/records.py), atomically, to ``--out`` (default benchmarks/results/compare/); finished runs are
skipped, so a killed benchmark resumes where it was.
A run also writes mid-run checkpoints (``--checkpoints``, every ``checkpoint_every_seconds`` of training): started
again after a kill, it resumes from its last intact checkpoint (model, replay buffer, optimisers, VecNormalize
statistics, every RNG state, the training env's episode stream, the curve so far and its clocks), and its record
counts the resumes. A resumed run is bit-identical to an uninterrupted one, for ours and for SB3's / sb3-contrib's
algorithms alike (tests/test_checkpoints.py checks it); only its clocks differ, by the work lost since the
checkpoint, which is not counted. To pause a long benchmark, send it SIGTERM (``kill`` or ``pkill -f``, to the driver
or to its runs): each run writes a checkpoint at its next safe point and exits (a run without checkpoints just
exits), and the driver starts no more runs. SIGKILL works too, losing the work since the last checkpoint. To go on,
start the same command again.

The protocol (benchmarks/harness/protocol.py) is the same for every algorithm: every ``every_steps`` env steps (and at
the start and the end) the current deterministic policy (for ours: the unperturbed theta) runs ``episodes`` episodes
with fixed env seeds; the final policy runs ``final_episodes`` episodes whose seeds are disjoint from all training and
periodic seeds. Wall and CPU seconds are recorded with and without the time spent in these evaluations (``train_*``:
without).

Usage (from the repository root)::

    python -m benchmarks.compare --jobs 2                       # everything in compare.yml, resumable
    python -m benchmarks.compare --only sac-zoo --seeds 0 1     # a subset
    python -m benchmarks.compare --quick --out /tmp/quick       # tiny budgets: the whole pipeline in about a minute
    python -m benchmarks.compare --config benchmarks/configs/suite.yml --out benchmarks/results/suite --jobs 2
    python -m benchmarks.compare --config benchmarks/configs/main.yml --checkpoints /work/ckpt   # checkpoints elsewhere
"""

from benchmarks.harness.driver import main

if __name__ == "__main__":
    main()
