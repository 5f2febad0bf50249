"""Mid-run checkpoints of the benchmark harness (``python -m benchmarks.compare``): a run killed with SIGKILL and
started again resumes from its last intact checkpoint and ends bit-identical to an uninterrupted run; corrupt or
half-written checkpoints are never used; a run paused with SIGTERM checkpoints at its next safe point, exits, and
resumes from there.

The runs are this file's own small configs (SAC: the zoo's settings with a 32x32 network for 800 env steps, gradient
steps from the second episode), not `compare.py --quick`'s (the zoo's [400, 300] networks for 400 env steps, about
two episodes): a kill must land at a checkpoint after training has started and before the run ends, which needs
several episodes. The driver, its checkpoints and its resume are the same code as in the quick and the full runs."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest
import yaml

from benchmarks.harness.records import read_record
from tests.netns import REPO_ROOT

COMPARE = ("-m", "benchmarks.compare")
EVALUATION = {
    "every_steps": 500,
    "episodes": 2,
    "final_episodes": 3,
    "final_seed_offset": 10_000_000,
    "periodic_seed_offset": 20_000_000,
}
SMALL_NET = {"net_arch": [32, 32]}
RUNS = {
    "sac": {  # 9 episodes, so 9 checkpoints at checkpoint_every_seconds 0; gradient steps from the second episode on
        "algo": "sac",
        "budget_steps": 800,
        "hyperparams": {
            "learning_starts": 100,
            "batch_size": 32,
            "buffer_size": 5000,
            "learning_rate": "lin_7.3e-4",
            "ent_coef": "auto",
            "policy_kwargs": SMALL_NET,
        },
    },
    "ddpg": {
        "algo": "ddpg",
        "budget_steps": 1500,
        "hyperparams": {
            "learning_starts": 300,
            "batch_size": 32,
            "buffer_size": 5000,
            "action_noise_std": 0.1,
            "train_freq": [1, "episode"],
            "gradient_steps": -1,
            "policy_kwargs": SMALL_NET,
        },
    },
    "ars": {
        "algo": "ars",
        "budget_steps": 12000,
        "normalize_obs": True,
        "hyperparams": {"n_delta": 2, "n_top": 1, "delta_std": 0.1, "learning_rate": 0.02, "policy_kwargs": {"net_arch": [8]}},
    },
    "population_es": {
        "algo": "population_es",
        "preset": "seed-report",
        "budget_steps": 40000,
        "sigma_annealing": {"window": 3, "decay": 0.9, "target": -150},
        "hyperparams": {"n_perturbations": 4, "sigma": 0.1},
    },
}


def slow_but_sac(names) -> list:
    """SAC's runs are in the default test run; those of the other algorithms, a minute each, are marked slow."""
    return [name if name == "sac" else pytest.param(name, marks=pytest.mark.slow) for name in names]


def write_config(folder: Path, name: str, checkpoint_every_seconds: float = 0) -> Path:
    config = {
        "env": "LunarLanderContinuous-v3",
        "seeds": [0],
        "checkpoint_every_seconds": checkpoint_every_seconds,
        "evaluation": EVALUATION,
        "runs": {name: RUNS[name]},
    }
    path = folder / "config.yml"
    path.write_text(yaml.safe_dump(config))
    return path


def driver(config: Path, out: Path) -> subprocess.Popen:
    command = [sys.executable, *COMPARE, "--config", str(config), "--out", str(out)]
    return subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=REPO_ROOT, start_new_session=True
    )  # its own process group: killed with its run


def finish(process: subprocess.Popen) -> str:
    stdout, stderr = process.communicate(timeout=300)
    assert process.returncode == 0, stdout + stderr
    return stdout + stderr


def wait_for_checkpoint(process: subprocess.Popen, folder: Path, number: int) -> None:
    deadline = time.monotonic() + 240
    while not (folder / f"ckpt-{number}").is_dir():
        assert process.poll() is None, f"the run ended before checkpoint {number}"
        assert time.monotonic() < deadline, "no checkpoint appeared"
        time.sleep(0.02)


def kill_after_checkpoint(process: subprocess.Popen, folder: Path, number: int) -> None:
    """SIGKILL the driver and its run as soon as checkpoint ``number`` exists."""
    wait_for_checkpoint(process, folder, number)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()


def record(out: Path, name: str) -> dict:
    return read_record(out / f"{name}__seed0.json.gz")


def learned(record: dict) -> tuple:
    """Everything a run learned and measured, without its clocks."""
    return (
        [(point["steps"], point["returns"]) for point in record["curve"]],
        record["final_returns"],
        record["env_steps"],
        [(point["steps"], point["reward"], point["sigma"]) for point in record["train_curve"]],
    )


@pytest.mark.parametrize("name", slow_but_sac(RUNS))
def test_killed_run_resumes_bit_identical(tmp_path, name):
    config = write_config(tmp_path, name)
    plain, killed = tmp_path / "plain", tmp_path / "killed"
    undisturbed = driver(config, plain)
    victim = driver(config, killed)
    kill_after_checkpoint(victim, killed / "checkpoints" / f"{name}__seed0", 3)
    assert not (killed / f"{name}__seed0.json.gz").exists()
    output = finish(driver(config, killed))
    assert "resumed at" in output
    finish(undisturbed)
    resumed, reference = record(killed, name), record(plain, name)
    assert resumed["resumes"] == 1 and reference["resumes"] == 0
    assert resumed["env_steps"] >= RUNS[name]["budget_steps"]
    steps = [point["steps"] for point in resumed["curve"]]
    assert steps == sorted(set(steps)) and steps[0] == 0  # one continuous curve
    assert learned(resumed) == learned(reference)
    assert not list((killed / "checkpoints" / f"{name}__seed0").glob("ckpt-*"))  # the finished run's checkpoints go


@pytest.mark.parametrize("name", slow_but_sac(["sac", "population_es"]))
def test_paused_run_checkpoints_exits_and_resumes_bit_identical(tmp_path, name):
    """SIGTERM to the driver: it passes the pause on to its run, which writes a checkpoint at its next safe point and
    exits; the driver exits with status 75 and no record. Started again, the run resumes from that checkpoint. The pause
    comes once the first periodic checkpoint shows that the run trains (on any machine speed); the pause's checkpoint
    is the newest, at the step count where the run paused."""
    config = write_config(tmp_path, name, checkpoint_every_seconds=1)
    plain, paused = tmp_path / "plain", tmp_path / "paused"
    folder = paused / "checkpoints" / f"{name}__seed0"
    undisturbed = driver(config, plain)
    victim = driver(config, paused)
    wait_for_checkpoint(victim, folder, 1)
    victim.send_signal(signal.SIGTERM)
    stdout, stderr = victim.communicate(timeout=120)
    assert victim.returncode == 75, stdout + stderr
    assert f"paused {name} seed 0" in stdout and not (paused / f"{name}__seed0.json.gz").exists()
    paused_at = int(stdout.split("paused at ")[1].split()[0])
    number = int(stdout.split(f"{paused_at} env steps (checkpoint ")[1].split(")")[0])
    newest = max(int(path.name[5:]) for path in folder.glob("ckpt-*") if path.name[5:].isdigit())
    assert number == newest  # the pause's own checkpoint, or the periodic one the pause came during (a slow write)
    data = json.loads(zipfile.ZipFile(folder / f"ckpt-{newest}" / "model.zip").read("data"))
    assert data["num_timesteps"] == paused_at  # either way written at the safe point where the run paused
    assert paused_at < RUNS[name]["budget_steps"]  # at a safe point mid-run, not at the end of training
    output = finish(driver(config, paused))
    assert f"resumed at {paused_at} env steps" in output
    finish(undisturbed)
    resumed = record(paused, name)
    assert resumed["resumes"] == 1 and resumed["resumed_at_steps"] == [paused_at]
    assert learned(resumed) == learned(record(plain, name))


def test_corrupt_and_half_written_checkpoints_are_skipped(tmp_path):
    config = write_config(tmp_path, "sac")
    plain, killed = tmp_path / "plain", tmp_path / "killed"
    undisturbed = driver(config, plain)
    victim = driver(config, killed)
    folder = killed / "checkpoints" / "sac__seed0"
    kill_after_checkpoint(victim, folder, 4)
    newest = max(int(path.name[5:]) for path in folder.glob("ckpt-*") if path.name[5:].isdigit())
    with (folder / f"ckpt-{newest}" / "model.zip").open("r+b") as stream:  # bit rot in the newest
        stream.seek(100)
        stream.write(b"garbage")
    (folder / f"ckpt-{newest + 1}.tmp").mkdir()  # and a half-written one after it
    (folder / f"ckpt-{newest + 1}.tmp" / "model.zip").write_bytes(b"half")
    (folder / f"ckpt-{newest + 2}").mkdir()  # and one without a manifest
    output = finish(driver(config, killed))
    assert f"ckpt-{newest} skipped: model.zip does not match its checksum" in output
    assert f"ckpt-{newest + 2} skipped: no readable manifest" in output
    finish(undisturbed)
    resumed = record(killed, "sac")
    assert resumed["resumes"] == 1
    assert learned(resumed) == learned(record(plain, "sac"))


@pytest.mark.slow
def test_checkpoint_of_other_settings_is_not_resumed(tmp_path):
    config = write_config(tmp_path, "population_es")
    out = tmp_path / "out"
    kill_after_checkpoint(driver(config, out), out / "checkpoints" / "population_es__seed0", 2)
    changed = yaml.safe_load(config.read_text())
    changed["runs"]["population_es"]["hyperparams"]["sigma"] = 0.2
    config.write_text(yaml.safe_dump(changed))
    output = finish(driver(config, out))
    assert "skipped: made by other settings" in output and "resumed at" not in output
    assert record(out, "population_es")["resumes"] == 0


@pytest.mark.slow
def test_finished_record_comes_back_from_the_checkpoint_folder(tmp_path):
    config = write_config(tmp_path, "population_es")
    out = tmp_path / "out"
    finish(driver(config, out))
    first = record(out, "population_es")
    (out / "population_es__seed0.json.gz").unlink()  # e.g. a fresh checkout without the record
    assert "restored population_es seed 0" in finish(driver(config, out))
    assert record(out, "population_es") == first
    (out / "population_es__seed0.json.gz").unlink()
    changed = yaml.safe_load(config.read_text())
    changed["runs"]["population_es"]["hyperparams"]["sigma"] = 0.2  # e.g. a changed preset: the kept record is stale
    config.write_text(yaml.safe_dump(changed))
    output = finish(driver(config, out))
    assert "was made by other settings: running it again" in output and "restored" not in output
    assert record(out, "population_es")["settings"]["hyperparams"]["sigma"] == 0.2


def test_a_manifest_of_the_wrong_shape_is_skipped_not_a_crash(tmp_path):
    from benchmarks.harness.checkpoints import CheckpointStore

    messages: list[str] = []
    store = CheckpointStore(tmp_path / "run", key="k", report=messages.append)
    good = store.save(lambda folder: (folder / "model.zip").write_bytes(b"model"))
    for number, manifest in [(7, []), (8, {"key": "k"}), (9, {"key": "k", "files": {"model.zip": "abc"}})]:
        bad = tmp_path / "run" / f"ckpt-{number}"
        bad.mkdir()
        (bad / "model.zip").write_bytes(b"model")
        (bad / "manifest.json").write_text(json.dumps(manifest))
    assert store.candidates() == [good]
    assert len(messages) == 3 and all("(corrupt)" in message for message in messages), messages
