"""The benchmark harness: the pipeline end to end in quick mode (runs, atomic records, resuming, the report and its
figures), records, run keys, the protocol's evaluation, provenance. None of these reads a committed result."""

from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from benchmarks.harness.models import make_env
from benchmarks.harness.protocol import evaluate, lockstep_returns
from benchmarks.harness.records import read_record, record_files, write_record
from benchmarks.harness.settings import load_config, planned_runs, run_key, torch_threads
from benchmarks.harness.summary import threshold_cell
from benchmarks.report.statistics import load, planned_seeds
from benchmarks.report.suite import suite_lines
from benchmarks.studies import mujoco_cost
from sb3_gradfree.hyperparams import load_preset
from tests.netns import REPO_ROOT

COMPARE, REPORT = ("-m", "benchmarks.compare"), ("-m", "benchmarks.report")
CONFIGS = REPO_ROOT / "benchmarks" / "configs"
STUDIES, PRESETS, MAIN, ENVPOOL, SUITE = (
    CONFIGS / f"{name}.yml" for name in ("studies", "presets", "main", "envpool", "suite")
)


def run(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=1500, cwd=REPO_ROOT, env=env)


#: the presets.yml runs of the quick test: the two presets, their 1M-step baselines and two ablations (one each)
QUICK_PRESET_RUNS = [
    "population_es-preset",
    "zeroth_order-preset",
    "population_es-preset-1M",
    "zeroth_order-preset-1M",
    "pes-anneal-center",
    "zo-m1",
]


@pytest.mark.slow
@pytest.mark.timeout(1800)  # about 40 runs, each in its own process: 5 minutes here, three times that on slow machines
def test_quick_mode_runs_every_algorithm_resumes_and_reports(tmp_path):
    records, report = tmp_path / "records", tmp_path / "report"
    first = run(*COMPARE, "--quick", "--jobs", "2", "--out", str(records))
    assert first.returncode == 0, first.stdout + first.stderr
    names = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "compare.yml").read_text())["runs"]
    assert sorted(path.name for path in record_files(records)) == sorted(f"{name}__seed0.json.gz" for name in names)
    for path in record_files(records):
        record = read_record(path)
        assert len(record["final_returns"]) == 3 and record["curve"][0]["steps"] == 0
        assert record["env_steps"] >= record["settings"]["budget_steps"]
        assert record["train_wall_s"] <= record["total_wall_s"] and record["versions"]["stable_baselines3"]
        assert record["load_1min_median"] == statistics.median(entry["load_1min"] for entry in record["curve"]) >= 0
        assert record["machine_speed"]["python_ms"] > 0 and record["machine_speed"]["matmul_gflops"] > 0
    (records / "sac-zoo__seed0.json.gz").unlink()  # as if that run had been killed before it finished: only it runs again
    shutil.rmtree(records / "checkpoints" / "sac-zoo__seed0")
    again = run(*COMPARE, "--quick", "--out", str(records))
    assert again.returncode == 0, again.stderr
    assert "1 runs to do" in again.stdout and "done sac-zoo seed 0" in again.stdout
    studies = tmp_path / "studies"
    studied = run(*COMPARE, "--quick", "--jobs", "2", "--config", str(STUDIES), "--out", str(studies))
    assert studied.returncode == 0, studied.stdout + studied.stderr
    for path in record_files(studies):
        record = read_record(path)
        if record["settings"].get("budget_iterations") and record["algo"] == "zeroth_order":
            iterations = record["settings"]["budget_iterations"]
            assert [point["iteration"] for point in record["train_curve"]] == list(range(1, iterations + 1))
            assert record["env_steps"] == record["train_curve"][-1]["steps"] == record["curve"][-1]["steps"]
    presets = tmp_path / "presets"
    preset_runs = run(
        *COMPARE, "--quick", "--jobs", "2", "--config", str(PRESETS), "--out", str(presets), "--only", *QUICK_PRESET_RUNS
    )
    assert preset_runs.returncode == 0, preset_runs.stdout + preset_runs.stderr
    preset_names = QUICK_PRESET_RUNS
    assert sorted(path.name for path in record_files(presets)) == sorted(f"{name}__seed0.json.gz" for name in preset_names)
    reported = run(
        *REPORT, "--results", str(records), "--studies", str(studies), "--presets", str(presets), "--out", str(report)
    )
    assert reported.returncode == 0, reported.stderr
    text = (report / "REPORT.md").read_text()
    assert all(f"| {name} |" in text for name in names)
    claims = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "claims.yml").read_text())["claims"]
    assert all(f"| {claim['claim']} |" in text for claim in claims)  # every claim of the seed gets a verdict
    assert "## Equal CPU seconds" in text and "sigma went below sigma0" in text
    assert "| population_es-preset | 1 |" in text and "| zeroth_order-preset | 1 |" in text  # the targets table
    assert all(f"| {name} |" in text for name in preset_names if not name.endswith("-preset"))  # every ablation run
    incomplete = text.split("**Incomplete: runs of presets.yml without records yet:**")[1].split("\n")[0]
    assert "pes-no-elitism (" in incomplete and "zo-weight-decay (" in incomplete  # those not run are named
    assert "SigmaAnnealingCallback(window=3, decay=0.95, target=200, reward=center)" in text
    for figure in (
        "curves_steps.png",
        "curves_wall.png",
        "curves_cpu.png",
        "final_returns.png",
        "study_sigma.png",
        "study_zo_adaptive.png",
        "study_final_returns.png",
        "presets_wall.png",
    ):
        assert (report / figure).stat().st_size > 1_000


@pytest.mark.slow
def test_two_drivers_share_a_results_folder_without_running_a_run_twice(tmp_path):
    names = ["random", "zeroth_order-seed", "zeroth_order-best", "population_es-seed", "population_es-best"]
    command = [sys.executable, *COMPARE, "--quick", "--out", str(tmp_path), "--only", *names]
    drivers = [subprocess.Popen(command, stdout=subprocess.PIPE, text=True, cwd=REPO_ROOT) for _ in range(2)]
    outputs = [driver.communicate(timeout=300)[0] for driver in drivers]
    assert all(driver.returncode == 0 for driver in drivers), outputs
    done = [line for output in outputs for line in output.splitlines() if line.startswith("done ")]
    assert sorted(line.split(":")[0] for line in done) == sorted(f"done {name} seed 0" for name in names)
    assert sorted(path.name for path in record_files(tmp_path)) == sorted(f"{name}__seed0.json.gz" for name in names)


def test_records_are_read_gzipped_or_plain(tmp_path):
    record = {"name": "run", "seed": 0, "curve": [{"steps": 0, "mean": -1.5}]}
    write_record(tmp_path / "run__seed0.json.gz", record)
    (tmp_path / "old__seed1.json").write_text(json.dumps({**record, "name": "old"}))
    assert [path.name for path in record_files(tmp_path)] == ["old__seed1.json", "run__seed0.json.gz"]
    assert [read_record(path)["name"] for path in record_files(tmp_path)] == ["old", "run"]
    first = (tmp_path / "run__seed0.json.gz").read_bytes()
    write_record(tmp_path / "run__seed0.json.gz", record)
    assert (tmp_path / "run__seed0.json.gz").read_bytes() == first  # the same record, the same bytes


@pytest.mark.slow
def test_main_comparison_runs_the_new_strategies_and_the_evotorch_peer(tmp_path):
    names = ["cem", "pgpe", "cmaes", "evotorch-pgpe"]
    done = run(*COMPARE, "--quick", "--config", str(MAIN), "--out", str(tmp_path), "--only", *names)
    assert done.returncode == 0, done.stdout + done.stderr
    for name in names:
        record = read_record(tmp_path / f"{name}__seed0.json.gz")
        assert record["env_steps"] >= record["settings"]["budget_steps"] and len(record["final_returns"]) == 3
        assert record["curve"][0]["steps"] == 0 and record["curve"][-1]["steps"] == record["env_steps"]
    assert read_record(tmp_path / "evotorch-pgpe__seed0.json.gz")["versions"]["evotorch"]


@pytest.mark.slow
def test_envpool_config_trains_on_envpool_and_evaluates_on_gymnasium(tmp_path):
    done = run(*COMPARE, "--quick", "--jobs", "2", "--config", str(ENVPOOL), "--out", str(tmp_path))
    assert done.returncode == 0, done.stdout + done.stderr
    names = yaml.safe_load(ENVPOOL.read_text())["runs"]
    assert sorted(path.name for path in record_files(tmp_path)) == sorted(f"{name}__seed0.json.gz" for name in names)
    for path in record_files(tmp_path):
        record = read_record(path)
        assert record["settings"]["hyperparams"]["evaluator"] in ("envpool", "processes")
        assert len(record["final_returns"]) == 3 and record["env_steps"] >= 3000


def test_lockstep_evaluation_plays_the_same_episodes_as_one_at_a_time():

    from sb3_gradfree import PopulationES

    model = PopulationES("MlpPolicy", "LunarLanderContinuous-v3", seed=0, n_perturbations=4, n_eval_episodes=1)
    model.learn(20_000)
    envs = [make_env("LunarLanderContinuous-v3") for _ in range(3)]
    seeds = list(range(7))  # more episodes than envs: played three at a time
    together = evaluate(model, envs, seeds, run_seed=0)
    alone = [lockstep_returns(model, envs[:1], [seed])[0] for seed in seeds]
    assert len(together) == len(seeds) and len(set(together)) == len(seeds)
    assert max(abs(a - b) for a, b in zip(together, alone)) < 0.5  # a batched forward pass rounds differently


def test_suite_runs_the_env_presets_and_reports_beside_the_zoo(tmp_path):
    config = load_config(SUITE, quick=False)
    names = ["CartPole-v1.zeroth_order", "CartPole-v1.pgpe", "CartPole-v1.ars-zoo"]
    temp = tmp_path / "tmp"  # SB3's default logger would leave an empty SB3-<time> folder there per run
    temp.mkdir()
    done = run(
        *COMPARE,
        "--quick",
        "--jobs",
        "2",
        "--config",
        str(SUITE),
        "--out",
        str(tmp_path),
        "--only",
        *names,
        env={**os.environ, "TMPDIR": str(temp)},
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert not list(temp.glob("SB3-*"))
    pgpe = read_record(tmp_path / "CartPole-v1.pgpe__seed0.json.gz")
    assert pgpe["env"] == "CartPole-v1" and len(pgpe["final_returns"]) == 3
    assert pgpe["preset_hyperparams"] == load_preset("pgpe", "CartPole-v1")  # what ran, not only "preset: auto"
    zoo = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "zoo_ars.yml").read_text())

    def cartpole_rows():
        lines = suite_lines(load(tmp_path), config, zoo, planned_seeds(config))
        return [line for line in lines if line.startswith("| CartPole-v1 |")]

    # the recommended algorithm first, marked only where its records are not from a clean commit of this history
    recommended = tmp_path / "CartPole-v1.zeroth_order__seed0.json.gz"
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True).stdout.strip()
    for dirty, expected in ((False, ""), (True, " †")):
        write_record(recommended, {**read_record(recommended), "git_commit": head, "git_dirty": dirty})
        rows = cartpole_rows()
        assert rows[0].startswith(f"| CartPole-v1 | zeroth_order (recommended){expected} | 1 |")
    assert "ARS, the zoo's settings (run here)" in rows[2] and "the zoo's published run" in rows[3]
    assert all(("met:" in row) for row in rows[:2]) and "CPU share" in rows[0]
    write_record(tmp_path / "CartPole-v1.pgpe__seed0.json.gz", {**pgpe, "run_key": "of a preset since changed"})
    stale = run(*COMPARE, "--quick", "--config", str(SUITE), "--out", str(tmp_path), "--only", "CartPole-v1.pgpe")
    assert "0 runs to do" in stale.stdout and "was made by other settings than the config's now" in stale.stdout


def test_a_summary_gives_a_threshold_as_it_is():
    assert [threshold_cell(value) for value in (-3.75, 3580, 325, -100, None)] == ["-3.75", "3,580", "325", "-100", "-"]


def test_seeds_given_run_in_their_order_among_a_runs_own():
    config = load_config(SUITE, quick=False)
    name = "Hopper-v5.cem.zoo-budget-2-episodes"  # its own seeds: [0, 1]
    assert planned_runs(config, [name], None) == [(name, 0), (name, 1)]
    assert planned_runs(config, [name], [1, 7, 0, 1]) == [(name, 1), (name, 0)]
    with pytest.raises(SystemExit, match="--only: unknown runs"):
        planned_runs(config, ["Hopper-v5.no-such-run"], None)


def test_a_run_keeps_its_key_when_seeds_are_added():

    config = load_config(SUITE, quick=False)
    name = "LunarLander-v3.population_es"
    key = run_key(config, name, 3)
    config["runs"][name]["seeds"] = [*config["runs"][name]["seeds"], 10, 11]
    assert run_key(config, name, 3) == key
    config["runs"][name]["budget_steps"] += 1
    assert run_key(config, name, 3) != key


def test_threads_by_seed_changes_only_the_key_and_threads_of_its_seeds():
    """Some seeds of main.yml's SAC on two torch threads: the other seeds' keys (so their records and checkpoints)
    stay what they were, and a seed's key changes with its threads (a one-thread checkpoint is not resumed on two)."""

    config = load_config(REPO_ROOT / "benchmarks" / "configs" / "main.yml", quick=False)
    one_thread_keys = [run_key(config, "sac-zoo", seed) for seed in range(5)]
    config["runs"]["sac-zoo"]["threads_by_seed"] = {3: 2, 4: 2}
    assert [torch_threads(config, "sac-zoo", seed) for seed in range(5)] == [1, 1, 1, 2, 2]
    keys = [run_key(config, "sac-zoo", seed) for seed in range(5)]
    assert keys[:3] == one_thread_keys[:3]
    assert all(key != one_thread_key for key, one_thread_key in zip(keys[3:], one_thread_keys[3:], strict=True))


def test_a_suite_run_without_a_preset_is_refused(tmp_path):

    config = {"seeds": [0], "evaluation": {}, "runs": {"bare": {"env": "MountainCar-v0", "algo": "cem", "preset": "auto"}}}
    (tmp_path / "suite.yml").write_text(yaml.safe_dump(config))
    try:
        load_config(tmp_path / "suite.yml", quick=False)
    except SystemExit as error:
        assert "cem has no preset for MountainCar-v0" in str(error)
    else:
        raise AssertionError("a run of ours with no preset for its env must not fall back to the defaults")


def test_a_record_says_whether_tracked_files_differed_from_its_commit(tmp_path):
    """provenance's git_dirty: a number measured from an uncommitted tree names the last commit, and says so."""
    shutil.copy(REPO_ROOT / "benchmarks" / "harness" / "provenance.py", tmp_path / "provenance.py")
    git = ["git", "-C", str(tmp_path), "-c", "user.name=t", "-c", "user.email=t@t"]
    for command in (["init", "-q"], ["add", "provenance.py"], ["commit", "-qm", "provenance"]):
        subprocess.run([*git, *command], check=True)
    read = [sys.executable, "-c", "import provenance; print(provenance.provenance()['git_dirty'])"]
    assert subprocess.run(read, cwd=tmp_path, capture_output=True, text=True, check=True).stdout.strip() == "False"
    (tmp_path / "untracked.txt").write_text("not part of the commit, not of what ran")
    (tmp_path / "benchmarks" / "results").mkdir(parents=True)
    (tmp_path / "benchmarks" / "results" / "record.json").write_text("{}")
    subprocess.run([*git, "add", "benchmarks"], check=True)
    subprocess.run([*git, "commit", "-qm", "a result"], check=True)
    (tmp_path / "benchmarks" / "results" / "record.json").write_text('{"rewritten": true}')  # an output, not an input
    assert subprocess.run(read, cwd=tmp_path, capture_output=True, text=True, check=True).stdout.strip() == "False"
    with (tmp_path / "provenance.py").open("a") as module:
        module.write("\n# changed\n")
    assert subprocess.run(read, cwd=tmp_path, capture_output=True, text=True, check=True).stdout.strip() == "True"


def test_mujoco_cost_measures_training_and_estimates_the_suites_cpu_hours():

    learned = mujoco_cost.run_measurement("learn|Swimmer-v5|envpool", 2_000)
    assert learned["steps"] >= 2_000 and learned["steps_per_cpu_s"] > 0
    assert mujoco_cost.run_measurement("random|Hopper-v5|gymnasium", 500)["steps"] == 500
    hours = mujoco_cost.cpu_hours("Hopper-v5", 1_000.0)  # tune.yml: 1M steps a trial, 3M a suite run
    runs = 2 * (10 + 2 * 2) + 3 * (6 + 2 * 1)  # the plan: each algorithm's trials, its best confirmed on 2 more seeds
    assert hours["search"] == pytest.approx(runs * 1_000_000 / 1_000 / 3600)
    assert hours["suite"] == pytest.approx(13 * 3_000_000 / 1_000 / 3600)


def test_the_long_runs_queue_every_search_still_to_run_once_in_both_lanes(tmp_path):
    """Both lanes take the searches from one queue: each lane lists every search whose env has no preset yet once, in
    the same order (tune.py's lock keeps a study to the lane that reached it first), ZerothOrder's and PopulationES's
    before the other algorithms': a checkout whose preset files lack three searches' envs queues those three (that the
    shipped package queues none is a result: tests/test_benchmarks_results.py)."""
    from sb3_gradfree.hyperparams import env_presets
    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    def plan(checkout: Path, *lane: str, **env: str) -> list[str]:
        environment = {"STATE": str(tmp_path / "state"), "PATH": "/usr/bin:/bin", **env}
        command = ["bash", str(checkout / "benchmarks" / "long_runs.sh"), "plan", *lane]
        return subprocess.run(command, capture_output=True, text=True, check=True, env=environment).stdout.splitlines()

    def search_queues(planned: list[str]) -> dict[str, list[tuple[str, str]]]:
        queues: dict[str, list[tuple[str, str]]] = {}
        for words in (line.split() for line in planned if "benchmarks.tune" in line):
            queues.setdefault(words[1], []).append((words[words.index("--env") + 1], words[words.index("--algo") + 1]))
        return queues

    planned = plan(REPO_ROOT)
    # a checkout whose preset files lack three searches' envs (the script reads only their top-level keys)
    missing = [("Walker2d-v5", "cmaes"), ("Hopper-v5", "population_es"), ("Walker2d-v5", "cem")]
    checkout = tmp_path / "checkout"
    (checkout / "benchmarks").mkdir(parents=True)
    shutil.copy(REPO_ROOT / "benchmarks" / "long_runs.sh", checkout / "benchmarks")
    (checkout / "sb3_gradfree" / "hyperparams").mkdir(parents=True)
    for algo in SEARCH_SPACES:
        shipped = [env for env in env_presets(algo) if (env, algo) not in missing]
        (checkout / "sb3_gradfree" / "hyperparams" / f"{algo}.yml").write_text("".join(f"{env}:\n" for env in shipped))
    queues = search_queues(plan(checkout))
    assert set(queues) == {"a:", "b:"} and queues["a:"] == queues["b:"]
    assert queues["a:"] == [("Hopper-v5", "population_es"), ("Walker2d-v5", "cem"), ("Walker2d-v5", "cmaes")]
    suite_names = set(yaml.safe_load(SUITE.read_text())["runs"])
    suite_lines = [line for line in planned if "configs/suite.yml" in line]
    assert sorted(line.split()[1] for line in suite_lines) == ["a:", "b:"]
    assert not any("--only" in line for line in suite_lines)  # by default the whole suite: compare.py skips finished runs
    named = plan(REPO_ROOT, "a", SUITE_RUNS="Hopper-v5.ars-zoo Swimmer-v5.cem")
    queued = {word for line in named if "configs/suite.yml" in line for word in line.split("--only")[1].split()}
    assert queued == {"Hopper-v5.ars-zoo", "Swimmer-v5.cem"} and queued <= suite_names
    script = REPO_ROOT / "benchmarks" / "long_runs.sh"
    wrong = subprocess.run(["bash", str(script), "frob"], capture_output=True, text=True, env={"STATE": str(tmp_path)})
    assert wrong.returncode == 2 and "start, stop, status or plan, not 'frob'" in wrong.stderr


def test_run_keys_are_the_ones_records_and_checkpoints_were_made_with():
    """The key of a run's settings, as earlier versions computed it: records and checkpoints written before (and by a
    benchmark still running from an older checkout) must stay this run's."""
    evaluation = {"every_steps": 1000, "episodes": 2, "final_episodes": 3, "final_seed_offset": 10, "periodic_seed_offset": 20}
    spec = {"env": "Hopper-v5", "algo": "ars", "budget_steps": 5000, "seeds": [0, 1, 2], "hyperparams": {"n_delta": 8}}
    config = {"seeds": [0, 1], "evaluation": evaluation, "runs": {"Hopper-v5.ars-zoo": spec}}
    assert run_key(config, "Hopper-v5.ars-zoo", 1) == "2dc0c87f0469ed6a31f4"
    assert run_key(config, "Hopper-v5.ars-zoo", 1, seeds=[0, 1]) == "26e25b37bc137963237c"
    spec["threads_by_seed"] = {1: 2}
    assert run_key(config, "Hopper-v5.ars-zoo", 1) == "9d1f8a9ecc66bd711a43"


def test_the_defaults_study_builds_each_row_as_its_name_says():
    from benchmarks.studies import defaults
    from sb3_gradfree.common.policies import LinearPolicy

    plain = defaults.build("ZerothOrder", "InvertedPendulum-v5", 0)
    linear = defaults.build("ZerothOrder+linear-normalised", "InvertedPendulum-v5", 0)
    assert plain.policy.normalize_obs and type(plain.policy) is not LinearPolicy  # the 128-unit hidden layer
    assert linear.policy.normalize_obs and isinstance(linear.policy, LinearPolicy)
    assert linear.n_directions == plain.n_directions  # only what the candidate names changes
    assert not defaults.build("PGPE", "InvertedPendulum-v5", 0).policy.normalize_obs
    assert defaults.build("PGPE+linear-normalised", "InvertedPendulum-v5", 0).policy.normalize_obs
    assert defaults.label("CEM+linear-normalised") == "CEM, linear-normalised"
    name = defaults.record_path("Reacher-v5", "CEM+linear-normalised", 1).name
    assert name == "Reacher-v5.CEM.changed-linear-normalised.seed1.json"
    assert defaults.command_for("Reacher-v5", "CEM+linear-normalised").endswith("--algos CEM+linear-normalised")
    assert defaults.command_for("Hopper-v5", "CEM+linear-normalised").endswith("--envs Hopper-v5")
    with pytest.raises(SystemExit, match="unknown candidate 'bigger' in 'CEM\\+bigger': one of linear-normalised"):
        defaults.build("CEM+bigger", "InvertedPendulum-v5", 0)


def test_the_reacher_reference_controller_knows_the_arm_and_reaches():
    """The hand-written controller's kinematics are Reacher-v5's (the fingertip where its links put it), and it plays
    better than the midpoint action."""
    from benchmarks.harness.models import held_out_returns
    from benchmarks.studies.reacher_reference import LINKS, KinematicPD

    env = make_env("Reacher-v5")
    obs, _ = env.reset(seed=0)
    env.action_space.seed(0)
    for _ in range(20):
        (c1, c2), (s1, s2) = obs[0:2], obs[2:4]
        q1, q12 = np.arctan2(s1, c1), np.arctan2(s1 * c2 + c1 * s2, c1 * c2 - s1 * s2)
        fingertip = obs[4:6] + obs[8:10]  # the target plus fingertip - target
        assert np.allclose(
            fingertip,
            [LINKS[0] * np.cos(q1) + LINKS[1] * np.cos(q12), LINKS[0] * np.sin(q1) + LINKS[1] * np.sin(q12)],
            atol=1e-5,
        )
        obs, *_ = env.step(env.action_space.sample())
    controlled = statistics.mean(held_out_returns(KinematicPD(20.0, 0.1), "Reacher-v5", 5, 0))
    still = statistics.mean(held_out_returns(KinematicPD(0.0, 0.0), "Reacher-v5", 5, 0))  # the zero action
    assert controlled > still + 3
