"""The driver of ``python -m benchmarks.compare``: every planned run (one setting x one seed) in a child process of
its own, ``--jobs`` at a time, each claimed by a lock file so that two drivers on one results folder never run a run
twice; finished runs (a record in ``--out``, or kept beside the checkpoints) are skipped; SIGTERM pauses."""

from __future__ import annotations

import argparse
import fcntl
import os
import shutil
import signal
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from benchmarks.harness.protocol import PAUSED_EXIT, PauseRequest, RunPaused
from benchmarks.harness.records import SUFFIX, existing_record, read_record, record_path, write_record
from benchmarks.harness.resume import NOTE, checkpoint_folder, note
from benchmarks.harness.run import run_one
from benchmarks.harness.settings import DEFAULT_CONFIG, DEFAULT_OUT, ROOT, load_config, planned_runs, run_key

#: the checkout: the repository root
REPOSITORY = ROOT.parent
#: a finished run's record, kept beside its checkpoints
KEPT_RECORD = f"record{SUFFIX}"


def claim(out: Path, name: str, seed: int) -> int | None:
    """An open descriptor of the run's claim file, exclusively locked, or None when another driver holds it. The lock
    lasts while any process holds the descriptor (this driver and the run's child inherit it), so two drivers on one
    folder never run the same run twice, and a run whose processes have all died is free again."""
    out.mkdir(parents=True, exist_ok=True)
    descriptor = os.open(out / f"{name}__seed{seed}.claim", os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(descriptor)
        return None
    return descriptor


def finish(out: Path, checkpoints: Path, name: str, seed: int, record: dict) -> None:
    """Store the record, first beside the checkpoints (so that a results folder that is lost, e.g. a fresh checkout,
    gets it back on the next start), then in ``out``; the checkpoints go."""
    folder = checkpoint_folder(checkpoints, name, seed)
    if folder.is_dir():
        write_record(folder / KEPT_RECORD, record)
        for checkpoint in folder.glob("ckpt-*"):
            shutil.rmtree(checkpoint)
    write_record(record_path(out, name, seed), record)


#: the runs' child processes that are running now (a pause passes SIGTERM on to them)
RUNNING: set[subprocess.Popen] = set()


def pause_driver(signum: int, frame: Any) -> None:
    """SIGTERM to the driver: start no more runs, and pause the running ones."""
    PauseRequest.requested = True
    for child in list(RUNNING):
        child.send_signal(signal.SIGTERM)


def made_by_these_settings(record: dict, config: dict, name: str, seed: int) -> bool:
    """Whether a record comes from the run's settings now: its key is the run's (or the run's as computed before the
    seed list left it, with the seeds the record names); a record from before keys were stored is taken as it is."""
    key = record.get("run_key")
    seeds = record.get("settings", {}).get("seeds", config["seeds"])
    return key is None or key in (run_key(config, name, seed), run_key(config, name, seed, seeds))


def launch(args: argparse.Namespace, config: dict, name: str, seed: int) -> str:
    """Run one (name, seed) in a child process (its own CPU and memory accounting)."""
    if PauseRequest.requested:
        return f"not started {name} seed {seed}: paused"
    descriptor = claim(args.out, name, seed)
    if descriptor is None:
        return f"skipped {name} seed {seed}: running in another driver"
    try:
        if existing_record(args.out, name, seed) is not None:
            return f"skipped {name} seed {seed}: finished by another driver"
        folder = checkpoint_folder(args.checkpoints, name, seed)
        for kept in (folder / KEPT_RECORD, folder / "record.json"):  # (.json: kept by an earlier version)
            if not kept.exists():
                continue
            record = read_record(kept)
            if not made_by_these_settings(record, config, name, seed):
                print(f"{name} seed {seed}: its kept record {kept} was made by other settings: running it again", flush=True)
                break
            write_record(record_path(args.out, name, seed), record)
            return f"restored {name} seed {seed}: its record from {kept}"
        return run_child(args, name, seed, descriptor)
    finally:
        os.close(descriptor)


def child_command(args: argparse.Namespace, name: str, seed: int) -> list[str]:
    """The command of one run's child process: this checkout's compare entry point with ``--single``."""
    command = [sys.executable, "-m", "benchmarks.compare", "--config", str(args.config), "--out", str(args.out)]
    command += ["--checkpoints", str(args.checkpoints), "--single", name, str(seed)]
    return [*command, "--quick"] if args.quick else command


def child_environment() -> dict[str, str]:
    """The driver's environment, with this checkout first on the import path: the child runs the driver's code,
    wherever it was started from."""
    paths = [str(REPOSITORY), *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep))]
    return {**os.environ, "PYTHONPATH": os.pathsep.join(paths)}


def run_child(args: argparse.Namespace, name: str, seed: int, claim_descriptor: int) -> str:
    command = child_command(args, name, seed)
    child = subprocess.Popen(
        command,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        pass_fds=(claim_descriptor,),
        env=child_environment(),
    )
    RUNNING.add(child)
    if PauseRequest.requested:  # a pause that came after launch() looked, and before the child was in RUNNING
        child.send_signal(signal.SIGTERM)
    try:
        _, stderr = child.communicate()
    finally:
        RUNNING.discard(child)
    notes = "".join(f"\n  {line.removeprefix(NOTE)}" for line in stderr.splitlines() if line.startswith(NOTE))
    if child.returncode == PAUSED_EXIT or (PauseRequest.requested and child.returncode == -signal.SIGTERM):
        pause_driver(signal.SIGTERM, None)  # a run paused by itself pauses its driver too
        return f"paused {name} seed {seed}{notes}"  # (-SIGTERM: paused before it could catch the signal)
    if child.returncode != 0:
        return f"FAILED {name} seed {seed}:\n{stderr[-3000:]}"
    record = read_record(record_path(args.out, name, seed))
    return (
        f"done {name} seed {seed}: final {record['final_mean']:.1f} +/- {record['final_std']:.1f}, "
        f"{record['env_steps']} steps, {record['train_wall_s']:.0f} s{notes}"
    )


def parse_args() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description="Train and evaluate the runs of a benchmark config under one protocol.")
    parser.add_argument("--config", type=Path, default=DEFAULT_CONFIG)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--only", nargs="*", help="names of runs in the config (default: all)")
    parser.add_argument("--seeds", nargs="*", type=int, help="seeds (default: the config's)")
    parser.add_argument("--jobs", type=int, default=1, help="runs in parallel processes")
    parser.add_argument("--quick", action="store_true", help="tiny budgets (the config's quick section)")
    parser.add_argument(
        "--checkpoints",
        type=Path,
        help="mid-run checkpoints (default: OUT/checkpoints); keep them outside a checkout that may be replaced",
    )
    parser.add_argument("--single", nargs=2, metavar=("NAME", "SEED"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    args.checkpoints = args.checkpoints or args.out / "checkpoints"
    return args


def run_single(args: argparse.Namespace, config: dict, name: str, seed: int) -> None:
    """A child process's one run: pausable on SIGTERM at its next safe point."""
    signal.signal(signal.SIGTERM, PauseRequest.handle)
    try:
        record = run_one(config, name, seed, args.checkpoints)
    except RunPaused as paused:
        note(f"{name} seed {seed}: {paused}")
        raise SystemExit(PAUSED_EXIT) from None
    finish(args.out, args.checkpoints, name, seed, record)


def runs_to_do(args: argparse.Namespace, config: dict) -> list[tuple[str, int]]:
    """The planned runs without a record in ``--out`` (a record of other settings is kept, with a warning)."""
    todo = []
    for name, seed in planned_runs(config, args.only, args.seeds):
        if (path := existing_record(args.out, name, seed)) is None:
            todo.append((name, seed))
        elif not made_by_these_settings(read_record(path), config, name, seed):  # e.g. its preset has changed since
            print(f"WARNING: {path} was made by other settings than the config's now: delete it to run it again")
    return todo


def main() -> None:
    args = parse_args()
    config = load_config(args.config, args.quick)
    if args.single:
        run_single(args, config, args.single[0], int(args.single[1]))
        return
    signal.signal(signal.SIGTERM, pause_driver)
    todo = runs_to_do(args, config)
    print(f"{len(todo)} runs to do (finished ones in {args.out} are skipped)", flush=True)
    failed = paused = False
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        for message in pool.map(lambda run: launch(args, config, *run), todo):
            print(message, flush=True)
            failed |= message.startswith("FAILED")
            paused |= message.startswith(("paused", "not started"))
    if failed:
        raise SystemExit(1)
    if paused:
        raise SystemExit(PAUSED_EXIT)
