"""The benchmark pipeline end to end in quick mode: runs, atomic records, resuming, report and figures."""

from __future__ import annotations

import json
import os
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from benchmarks.records import read_record, record_files, write_record
from sb3_gradfree.hyperparams import load_preset
from tests.netns import REPO_ROOT

COMPARE, REPORT = REPO_ROOT / "benchmarks" / "compare.py", REPO_ROOT / "benchmarks" / "report.py"
STUDIES = REPO_ROOT / "benchmarks" / "configs" / "studies.yml"
PRESETS = REPO_ROOT / "benchmarks" / "configs" / "presets.yml"
MAIN = REPO_ROOT / "benchmarks" / "configs" / "main.yml"
ENVPOOL = REPO_ROOT / "benchmarks" / "configs" / "envpool.yml"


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
    first = run(str(COMPARE), "--quick", "--jobs", "2", "--out", str(records))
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
    again = run(str(COMPARE), "--quick", "--out", str(records))
    assert again.returncode == 0, again.stderr
    assert "1 runs to do" in again.stdout and "done sac-zoo seed 0" in again.stdout
    studies = tmp_path / "studies"
    studied = run(str(COMPARE), "--quick", "--jobs", "2", "--config", str(STUDIES), "--out", str(studies))
    assert studied.returncode == 0, studied.stdout + studied.stderr
    for path in record_files(studies):
        record = read_record(path)
        if record["settings"].get("budget_iterations") and record["algo"] == "zeroth_order":
            iterations = record["settings"]["budget_iterations"]
            assert [point["iteration"] for point in record["train_curve"]] == list(range(1, iterations + 1))
            assert record["env_steps"] == record["train_curve"][-1]["steps"] == record["curve"][-1]["steps"]
    presets = tmp_path / "presets"
    preset_runs = run(
        str(COMPARE), "--quick", "--jobs", "2", "--config", str(PRESETS), "--out", str(presets), "--only", *QUICK_PRESET_RUNS
    )
    assert preset_runs.returncode == 0, preset_runs.stdout + preset_runs.stderr
    preset_names = QUICK_PRESET_RUNS
    assert sorted(path.name for path in record_files(presets)) == sorted(f"{name}__seed0.json.gz" for name in preset_names)
    reported = run(
        str(REPORT), "--results", str(records), "--studies", str(studies), "--presets", str(presets), "--out", str(report)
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
    command = [sys.executable, str(COMPARE), "--quick", "--out", str(tmp_path), "--only", *names]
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
    done = run(str(COMPARE), "--quick", "--config", str(MAIN), "--out", str(tmp_path), "--only", *names)
    assert done.returncode == 0, done.stdout + done.stderr
    for name in names:
        record = read_record(tmp_path / f"{name}__seed0.json.gz")
        assert record["env_steps"] >= record["settings"]["budget_steps"] and len(record["final_returns"]) == 3
        assert record["curve"][0]["steps"] == 0 and record["curve"][-1]["steps"] == record["env_steps"]
    assert read_record(tmp_path / "evotorch-pgpe__seed0.json.gz")["versions"]["evotorch"]


@pytest.mark.slow
def test_envpool_config_trains_on_envpool_and_evaluates_on_gymnasium(tmp_path):
    done = run(str(COMPARE), "--quick", "--jobs", "2", "--config", str(ENVPOOL), "--out", str(tmp_path))
    assert done.returncode == 0, done.stdout + done.stderr
    names = yaml.safe_load(ENVPOOL.read_text())["runs"]
    assert sorted(path.name for path in record_files(tmp_path)) == sorted(f"{name}__seed0.json.gz" for name in names)
    for path in record_files(tmp_path):
        record = read_record(path)
        assert record["settings"]["hyperparams"]["evaluator"] in ("envpool", "processes")
        assert len(record["final_returns"]) == 3 and record["env_steps"] >= 3000


def test_lockstep_evaluation_plays_the_same_episodes_as_one_at_a_time():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import compare

    from sb3_gradfree import PopulationES

    model = PopulationES("MlpPolicy", "LunarLanderContinuous-v3", seed=0, n_perturbations=4, n_eval_episodes=1)
    model.learn(20_000)
    envs = [compare.make_env("LunarLanderContinuous-v3") for _ in range(3)]
    seeds = list(range(7))  # more episodes than envs: played three at a time
    together = compare.evaluate(model, envs, seeds, run_seed=0)
    alone = [compare.lockstep_returns(model, envs[:1], [seed])[0] for seed in seeds]
    assert len(together) == len(seeds) and len(set(together)) == len(seeds)
    assert max(abs(a - b) for a, b in zip(together, alone)) < 0.5  # a batched forward pass rounds differently


def study_record(seed: int, rewards: list[float], final: float = 0.0) -> dict:
    curve = [{"iteration": i + 1, "steps": 100 * (i + 1), "reward": r} for i, r in enumerate(rewards)]
    return {"seed": seed, "train_curve": curve, "final_returns": [final] * 4, "curve": [{"steps": 0, "mean": -100.0}]}


def test_claim_verdicts_refuse_what_the_runs_cannot_tell():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import report

    claim = {"better": "adaptive", "worse": "base", "metric": "first_success"}
    # identical until both first reach 200 (iteration 3), different afterwards: equal by construction
    base = [study_record(seed, [0.0, 100.0, 250.0 + seed, 10.0]) for seed in range(5)]
    adaptive = [study_record(seed, [0.0, 100.0, 250.0 + seed, 20.0]) for seed in range(5)]
    measured, result = report.verdict(claim, {"adaptive": adaptive, "base": base})
    assert result == "not tested" and "by construction" in measured
    # no seed gets there
    never = [study_record(seed, [0.0, 100.0, 150.0, 10.0 + seed]) for seed in range(5)]
    measured, result = report.verdict(claim, {"adaptive": never, "base": [study_record(s, [1.0] * 4) for s in range(5)]})
    assert result == "not tested" and "within its budget" in measured
    # a real difference: adaptive first succeeds later on every seed
    later = [study_record(seed, [0.0, 100.0, 150.0, 250.0 + seed]) for seed in range(5)]
    assert report.verdict(claim, {"adaptive": later, "base": base})[1] == "agrees"
    # a single run of the seed against the range of 20 of ours: a 90 % prediction interval
    runs = {"ours": [study_record(seed, [float(seed)] * 100) for seed in range(20)]}
    level = {"run": "ours", "metric": "last100_mean", "relation": "in_range", "value": 25.0}
    measured, result = report.verdict(level, runs)
    assert result == "disagrees" and "90% coverage" in measured
    assert report.verdict({**level, "value": 7.5}, runs)[1] == "agrees"


def test_every_first_trial_of_the_searches_is_a_point_of_its_search_space():
    """The known settings a search starts from (tune.yml's first_trials) must be values its space can draw: Optuna
    would otherwise warn and run them anyway, and TPE would learn from a point outside its space."""
    import warnings

    import optuna

    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    first_trials = [
        (algo, params)
        for env in config["envs"].values()
        for algo, trials in env.get("first_trials", {}).items()
        for params in trials
    ]
    assert len(first_trials) >= 6
    for env_id in ("Swimmer-v5", "Hopper-v5", "HalfCheetah-v5", "Walker2d-v5", "BipedalWalker-v3"):
        assert set(config["envs"][env_id]["first_trials"]) == set(SEARCH_SPACES)  # a start for every algorithm
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for algo, params in first_trials:
            replay = optuna.trial.FixedTrial(params)
            SEARCH_SPACES[algo](replay)  # raises on a value outside the space
            assert set(replay.distributions) == set(params)  # and names no parameter the space does not draw
        try:
            SEARCH_SPACES["zeroth_order"](optuna.trial.FixedTrial({**first_trials[0][1], "top_fraction": 0.125}))
        except (ValueError, UserWarning) as error:
            assert "not in" in str(error)
        else:
            raise AssertionError("a value outside the space must be refused")


@pytest.mark.slow
def test_preset_search_prunes_confirms_and_resumes(tmp_path):
    """benchmarks/tune.py on CartPole with tiny budgets: trials, Optuna's pruner, the confirmation on every search seed,
    the summary; started again it adds no trial (the study is resumed from its SQLite file); with the SQLite file gone,
    the study is rebuilt from the summary, the same trials in the same order, and goes on."""
    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    config["startup_trials"], config["warmup_evaluations"] = 1, 1
    config["evaluation"].update(every_steps=1000, episodes=2, final_episodes=3)
    first = {"n_directions": 4, "top_fraction": 0.5, "sigma": 0.3, "learning_rate": 0.2, "network": "linear-nobias"}
    first |= {"normalize_obs": False, "zero_output": True, "n_eval_episodes": 1, "common_random_numbers": False}
    config["envs"] = {"CartPole-v1": {"n_timesteps": 3000, "budget_steps": 3000, "first_trials": {"zeroth_order": [first]}}}
    config["plan"] = {"trials": {"zeroth_order": 5}, "confirm": {"zeroth_order": 0}}  # what a search naming no counts runs
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    tune = str(REPO_ROOT / "benchmarks" / "tune.py")
    common = ["--config", str(tmp_path / "tune.yml"), "--env", "CartPole-v1", "--algo", "zeroth_order"]
    common += ["--storage", str(tmp_path / "studies"), "--out", str(tmp_path / "out")]
    done = run(tune, *common, "--trials", "4", "--confirm", "1")
    assert done.returncode == 0, done.stdout + done.stderr
    summary = json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())
    assert len(summary["trials"]) == 4 and {trial["state"] for trial in summary["trials"]} <= {"COMPLETE", "PRUNED"}
    assert [trial["seed"] for trial in summary["trials"]] == [100, 101, 102, 100]
    assert summary["trials"][0]["params"] == first  # the given settings first, then the sampler's
    chosen = summary["chosen"]
    assert len(chosen["finals"]) == 3 and "policy" in chosen["kwargs"]  # its own seed and the two others
    assert chosen["preset"]["n_timesteps"] == 3000 and chosen["preset"]["policy"] == chosen["kwargs"]["policy"]
    markdown = tmp_path / "out" / "CartPole-v1" / "zeroth_order.md"
    assert "Chosen: trial" in markdown.read_text()
    assert "ships another `CartPole-v1` preset, not this choice" in markdown.read_text()  # (the shipped one: 50k steps)
    shutil.copytree(REPO_ROOT / "sb3_gradfree" / "hyperparams", tmp_path / "presets")
    again = run(tune, *common, "--trials", "4", "--write-preset", "--presets", str(tmp_path / "presets"))
    assert again.returncode == 0, again.stdout + again.stderr
    assert len(json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())["trials"]) == 4
    presets = yaml.safe_load((tmp_path / "presets" / "zeroth_order.yml").read_text())
    assert presets["CartPole-v1"] == chosen["preset"]  # the shipped entry replaced by this search's choice, in its place
    assert list(presets) == list(yaml.safe_load((REPO_ROOT / "sb3_gradfree" / "hyperparams" / "zeroth_order.yml").read_text()))
    assert presets["LunarLanderContinuous-v3"] == load_preset("zeroth_order", "LunarLanderContinuous-v3")  # the others kept
    written = tmp_path / "presets" / "zeroth_order.yml"
    comment = "4 Optuna trials of 3,000 env steps, each on one of search seeds [100, 101, 102], the best rerun on every"
    assert comment in written.read_text().replace("\n# ", " ")
    assert f"This is the `CartPole-v1` preset that `{written}` ships." in markdown.read_text()
    shutil.rmtree(tmp_path / "studies")  # a new machine: the study is rebuilt from the summary and goes on
    rebuilt = run(tune, *common)  # the plan's 5 trials
    assert rebuilt.returncode == 0 and "study rebuilt from its summary: 4 trials" in rebuilt.stdout, rebuilt.stderr
    after = json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())
    kept = ("number", "state", "params", "seed", "value", "pruned_at", "confirmation", "intermediate_values")
    assert [{key: trial[key] for key in kept} for trial in after["trials"][:4]] == [
        {key: trial[key] for key in kept} for trial in summary["trials"]
    ]
    assert len(after["trials"]) == 5 and after["trials"][4]["seed"] == 101 and after["chosen"]["number"] == chosen["number"]
    for trial in after["trials"]:  # a summary written before it kept the pruner's reports and before zero_output
        del trial["intermediate_values"], trial["curve"]
        if trial["params"]["zero_output"] is False:  # such a trial ran from a random output layer
            del trial["params"]["zero_output"]
    (tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").write_text(json.dumps(after))
    shutil.rmtree(tmp_path / "studies")
    old = run(tune, *common, "--trials", "5", "--summary")
    assert old.returncode == 0 and "study rebuilt from its summary: 5 trials" in old.stdout, old.stderr
    again = json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())
    assert any("zero_output" not in trial["params"] for trial in after["trials"])
    older = [{"zero_output": False, **trial["params"]} for trial in after["trials"]]  # what they ran with
    assert [trial["params"] for trial in again["trials"]] == older and older[0]["zero_output"] is True
    pruned = [trial for trial in again["trials"] if trial["state"] == "PRUNED"]
    assert pruned and all(trial["intermediate_values"] == {str(trial["pruned_at"]): trial["value"]} for trial in pruned)
    other = run(tune, *common, "--trials", "1", "--budget-steps", "2000")  # another trial budget: a search of its own
    assert other.returncode == 0, other.stdout + other.stderr
    longer = json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order-2000steps.json").read_text())
    assert (
        len(longer["trials"]) == 1
        and longer["settings"]["budget_steps"] == 2000
        and "--budget-steps 2000" in longer["command"]
    )
    assert len(json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())["trials"]) == 5


def test_a_search_plan_names_every_algorithms_counts_and_an_env_may_change_them(tmp_path):
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import tune

    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    shipped = REPO_ROOT / "benchmarks" / "configs" / "tune.yml"
    assert all(tune.load_plan(shipped, "Hopper-v5", algo)["trials"] >= 1 for algo in SEARCH_SPACES)
    config = {"plan": {"trials": {"cem": 6}, "confirm": {"cem": 1}}, "envs": {"Acrobot-v1": {"plan": {"confirm": {"cem": 3}}}}}
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    assert tune.load_plan(tmp_path / "tune.yml", "Acrobot-v1", "cem") == {"trials": 6, "confirm": 3}
    assert tune.load_plan(tmp_path / "tune.yml", "CartPole-v1", "cem") == {"trials": 6, "confirm": 1}
    with pytest.raises(SystemExit, match=r"plan.trials: 'pgpe' has no count; it names cem"):
        tune.load_plan(tmp_path / "tune.yml", "CartPole-v1", "pgpe")


def test_a_first_trial_whose_run_was_killed_is_tried_again_and_a_study_runs_in_one_process(tmp_path):
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import optuna
    import tune

    first = {"x": 0.25}
    the_study = optuna.create_study(direction="maximize")
    the_study.enqueue_trial(first)
    the_study.ask()  # it started, and its process was killed: RUNNING
    tune.search(the_study, {"first_trials": [first]}, n_trials=0)
    states = [(trial.state.name, tune.given_params(trial)) for trial in the_study.get_trials()]
    assert states == [("FAIL", first), ("WAITING", first)]
    tune.search(the_study, {"first_trials": [first]}, n_trials=0)
    assert len(the_study.get_trials()) == 2  # waiting already: not enqueued twice
    older = optuna.create_study(direction="maximize")  # a trial of a search from before its space drew zero_output
    older.add_trial(
        optuna.trial.create_trial(params=first, distributions={"x": optuna.distributions.FloatDistribution(0, 1)}, value=1.0)
    )
    tune.search(older, {"first_trials": [{**first, "zero_output": False}]}, n_trials=0)
    assert len(older.get_trials()) == 1  # it ran with zero_output off: this first trial is the one it played
    tune.search(older, {"first_trials": [{**first, "zero_output": True}]}, n_trials=0)
    assert [trial.state.name for trial in older.get_trials()] == ["COMPLETE", "WAITING"]  # this one it did not
    raised = optuna.create_study(direction="maximize")
    raised.enqueue_trial(first)
    raised.tell(raised.ask(), state=optuna.trial.TrialState.FAIL)  # it raised (not killed): not tried again
    tune.search(raised, {"first_trials": [first]}, n_trials=0)
    assert [trial.state.name for trial in raised.get_trials()] == ["FAIL"]
    settings = {"env": "CartPole-v1", "name": "cem"}
    held = tune.hold_study_lock(settings, tmp_path)
    other = subprocess.run(
        [sys.executable, "-c", f"import tune, pathlib; tune.hold_study_lock({settings}, pathlib.Path({str(tmp_path)!r}))"],
        capture_output=True,
        text=True,
        cwd=REPO_ROOT / "benchmarks",
    )
    assert other.returncode == 1 and "another tune.py runs the study CartPole-v1__cem" in other.stderr
    searched_args = ["--storage", str(tmp_path), "--out", str(tmp_path / "out")]
    searched = run(
        str(REPO_ROOT / "benchmarks" / "tune.py"), "--env", "CartPole-v1", "--algo", "cem", "--summary", *searched_args
    )
    assert searched.returncode == 1 and "another tune.py runs the study" in searched.stderr  # the script takes the lock
    held.close()


def test_a_search_may_train_its_trials_on_another_engine(tmp_path):
    """tune.yml's engine settings reach every trial's constructor: a bad one fails the trial."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import tune

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    engine = {"evaluator": "envpool", "evaluator_kwargs": {"pool_threads": 0}}
    config["envs"] = {"CartPole-v1": {"n_timesteps": 3000, "budget_steps": 1000, "engine": engine}}
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    settings = tune.load_settings(tmp_path / "tune.yml", "CartPole-v1", "zeroth_order")
    kwargs = {"n_directions": 2, "top_directions": None, "policy": "LinearPolicy", "policy_kwargs": {}}
    with pytest.raises(ValueError, match=r"pool_threads'\] must be an integer >= 1, got 0"):
        tune.train_trial(settings, kwargs, seed=100)
    assert "Trials train with" in tune.engine_line(engine) and tune.engine_line({}) == ""
    config["envs"]["CartPole-v1"]["engine"] = {"simulator": "envpool"}
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    with pytest.raises(SystemExit, match=r"engine: \['simulator'\] are not engine settings; accepted: \('evaluator'"):
        tune.load_settings(tmp_path / "tune.yml", "CartPole-v1", "zeroth_order")


def test_a_trial_is_not_pruned_at_the_end_of_its_budget(tmp_path):
    """The pruner sees a trial's periodic evaluations before its budget's end, not the one at the end: a pruner that
    prunes every report after the first stops no trial of two evaluations, and one of three at its second."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import optuna
    import tune

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    config["evaluation"].update(every_steps=1000, episodes=1, final_episodes=1)
    config["envs"] = {"CartPole-v1": {"n_timesteps": 2000, "budget_steps": 2000}}
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    settings = tune.load_settings(tmp_path / "tune.yml", "CartPole-v1", "zeroth_order")
    kwargs = {"n_directions": 2, "top_directions": None, "policy": "LinearPolicy", "policy_kwargs": {}}
    study = optuna.create_study(direction="maximize", pruner=optuna.pruners.ThresholdPruner(lower=1e9, n_warmup_steps=1500))
    result = tune.train_trial(settings, kwargs, seed=100, trial=study.ask())
    assert result["env_steps"] >= 2000 and list(study.trials[0].intermediate_values) == [1000]
    settings["budget_steps"] = 3000
    with pytest.raises(optuna.TrialPruned, match="pruned at 2000 env steps"):
        tune.train_trial(settings, kwargs, seed=100, trial=study.ask())


def test_mujoco_cost_measures_training_and_estimates_the_suites_cpu_hours():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import mujoco_cost

    learned = mujoco_cost.run_measurement("learn|Swimmer-v5|envpool", 2_000)
    assert learned["steps"] >= 2_000 and learned["steps_per_cpu_s"] > 0
    assert mujoco_cost.run_measurement("random|Hopper-v5|gymnasium", 500)["steps"] == 500
    hours = mujoco_cost.cpu_hours("Hopper-v5", 1_000.0)  # tune.yml: 1M steps a trial, 3M a suite run
    runs = 2 * (10 + 2 * 2) + 3 * (6 + 2 * 1)  # the plan: each algorithm's trials, its best confirmed on 2 more seeds
    assert hours["search"] == pytest.approx(runs * 1_000_000 / 1_000 / 3600)
    assert hours["suite"] == pytest.approx(13 * 3_000_000 / 1_000 / 3600)


def test_thresholds_per_env():
    """Solving is gymnasium's reward_threshold, the ARS paper's for the MuJoCo tasks, and undefined for Pendulum."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    from report import summary_row, threshold

    assert [threshold(env) for env in ("LunarLanderContinuous-v3", "CartPole-v1", "Hopper-v5", "Pendulum-v1")] == [
        200.0,
        475.0,
        3120.0,
        None,
    ]
    curve = [{"steps": 0, "mean": -900.0, "train_wall_s": 0.0, "train_cpu_s": 0.0}]
    record = {"final_mean": -150.0, "final_returns": [-150.0], "curve": curve, "env_steps": 1, "train_cpu_s": 1.0,
              "train_wall_s": 1.0, "machine": "2 cores, Xeon, Linux 6.1"}  # fmt: skip
    row = summary_row("pendulum", [record], threshold("Pendulum-v1"))
    assert row["solved"] is None and row["success_rate"] is None and row["solve_steps"] is None
    assert summary_row("pendulum", [record], -200.0)["solved"] == 1


def test_the_report_names_the_suite_envs_without_runs_of_ours():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    from report import pending_suite_lines

    runs = {
        "A.zo": {"env": "A", "algo": "zeroth_order", "preset": "auto"},
        "A.pes": {"env": "A", "algo": "population_es", "preset": "auto"},
        "B.zo": {"env": "B", "algo": "zeroth_order", "preset": "auto"},
        "C.ars": {"env": "C", "algo": "ars", "budget_steps": 10},  # the zoo's ARS is no run of ours
    }
    line = pending_suite_lines({"envs": ["A", "B", "C"], "runs": runs})[0]
    assert line.endswith(": B (population_es); C (every algorithm).") and "A (" not in line
    assert pending_suite_lines({"envs": ["A"], "runs": runs}) == []


def test_the_report_compares_cpu_seconds_of_a_trajectory_run_crowded_and_alone():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    from report import crowding_lines

    def record(seed, returns, cpu, wall, build):
        return {"seed": seed, "final_returns": returns, "train_cpu_s": cpu, "train_wall_s": wall,
                "machine": f"2 cores, Xeon, Linux {build}"}  # fmt: skip

    crowded = {"ars": [record(0, [1.0], 110.0, 300.0, "a"), record(1, [2.0], 100.0, 250.0, "a")]}
    alone = {"ars": [record(0, [1.0], 100.0, 100.0, "b"), record(1, [2.5], 50.0, 50.0, "b")]}  # seed 1: another run
    lines = crowding_lines(crowded, alone)
    expected = (
        "- ars, 1 seeds: 110 training CPU s here (training wall / CPU s 2.73-2.73; a) against 100 in the other records "
        "(1.00-1.00; b): +10.0%."
    )
    assert lines[2] == expected
    assert crowding_lines(crowded, {}) == []


def test_iqm_is_the_mean_of_the_middle_half():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import numpy as np
    from report import iqm

    assert iqm(np.array([0.0, 10.0, 20.0, 30.0, 1000.0])) == 20.0  # the values within the 25th-75th percentiles
    assert iqm(np.array([1.0, 4.0])) == 2.5  # none lies strictly inside: the mean, not NaN


def test_rows_carry_the_machine_speed_and_load_of_their_records():
    """A row's machine cell: medians over the records that store the yardstick and the load; '-' for older ones."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    from report import machine_cell, machine_conditions

    old = {"final_mean": 1.0, "machine": "2 cores, Xeon, Linux 6.1-a"}
    slow = {
        "machine_speed": {"python_ms": 80.0, "matmul_gflops": 20.0},
        "load_1min_median": 2.5,
        "machine": "2 cores, Xeon, Linux 6.1-b",
    }
    fast = {
        "machine_speed": {"python_ms": 26.0, "matmul_gflops": 40.0},
        "load_1min_median": 1.5,
        "machine": "2 cores, Xeon, Linux 6.1-a",
    }
    assert machine_conditions([old, slow, fast]) == {"machines": ["6.1-a", "6.1-b"], "python_ms": 53.0, "load_1min": 2.0}
    assert machine_cell(machine_conditions([old, fast])) == "6.1-a: 26 / 1.5"
    assert machine_cell(machine_conditions([old])) == "6.1-a: - / -"


def test_a_ratio_bound_is_infinite_where_too_many_baseline_seeds_never_solved():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import numpy as np
    from report import fmt_ratio, median_ratio_ci

    ours = np.array([6e5, 7e5, 6.5e5, 8e5, 5e5])
    assert fmt_ratio(*median_ratio_ci(np.array([2e5, 2.2e5, 2.5e5, np.inf]), ours)) == "0.36 [0.29, ∞]"
    assert fmt_ratio(*median_ratio_ci(np.array([np.inf]), ours)) == "∞ [∞, ∞]"


def test_seconds_are_compared_only_between_records_of_one_machine():
    """A run measured on two machines has a row per machine, a run resumed on another machine compares with
    nothing, CPU-second ratios pair a baseline's seeds with ours on the same machine (env steps: all seeds), the
    suite's CPU share is taken on a machine that ran both, and a suite row's seconds on one machine."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import report

    def record(name: str, build: str, steps: int, cpu: float, machines: list[str] | None = None) -> dict:
        curve = [{"steps": 0, "mean": -200.0, "train_cpu_s": 0.0}, {"steps": steps, "mean": 250.0, "train_cpu_s": cpu}]
        return {"name": name, "machine": f"2 cores, Xeon, Linux {build}", "curve": curve, "train_cpu_s": 2 * cpu,
                **({"machines": [f"2 cores, Xeon, Linux {m}" for m in machines]} if machines else {})}  # fmt: skip

    runs = {
        "population_es": [record("population_es", "fast", 1000, 10.0), record("population_es", "slow", 1000, 40.0)],
        "sac-zoo": [
            record("sac-zoo", "fast", 100, 300.0),
            record("sac-zoo", "slow", 100, 400.0),
            record("sac-zoo", "slow", 400, 400.0, machines=["fast", "slow"]),
        ],
    }
    assert [report.machine_of(r) for r in runs["sac-zoo"]] == ["fast", "slow", report.MIXED]
    assert report.machine_of({**runs["sac-zoo"][0], "torch_threads": 2}) == "fast, 2 torch threads"  # its own yardstick
    split = report.split_by_machine(runs)
    assert {name: len(records) for name, records in split.items()} == {
        "population_es, machine fast": 1,
        "population_es, machine slow": 1,
        "sac-zoo, machine fast": 1,
        "sac-zoo, machine mixed machines": 1,
        "sac-zoo, machine slow": 1,
    }
    lines = report.ratio_lines(runs)
    assert "| sac-zoo (3 seeds) | 0.1 [0.1, 0.4] |" in lines  # env steps: median 100 of all three seeds over 1000
    cpu = {line.split(" | ")[0]: line.split(" | ")[1].rstrip(" |") for line in lines if ", machine " in line}
    assert cpu["| sac-zoo, machine fast (1 seed)"] == "30 [30, 30] (1)"  # 300 / 10, not over the slow seed
    assert cpu["| sac-zoo, machine slow (1 seed)"] == "10 [10, 10] (1)"  # 400 / 40
    assert cpu["| sac-zoo, machine mixed machines (1 seed)"] == "resumed on another machine: compares with nothing"
    ours = [
        record("zeroth_order", "fast", 1, 5.0),
        record("zeroth_order", "slow", 1, 30.0),
        record("zeroth_order", "slow", 1, 50.0),
    ]
    assert report.suite_cpu_share(ours, runs["population_es"][:1]) == "0.50"  # on the one machine ARS ran on: 10 / 20
    assert report.suite_cpu_share(ours, runs["population_es"]) == "1.00"  # the machine with most of ours: 80 / 80
    assert report.suite_cpu_share(ours[:1], runs["population_es"][1:]) == report.OTHER_MACHINE
    timed, where = report.seconds_records(ours)  # a suite row's seconds: the machine of most of its seeds
    assert [record["train_cpu_s"] for record in timed] == [60.0, 100.0] and where == " (2 of 3 seeds, machine slow)"
    assert report.seconds_records(ours[1:]) == (ours[1:], "")
    assert report.seconds_records(runs["sac-zoo"][2:]) == ([], " (mixed machines)")


def test_a_run_on_several_machines_gets_a_pooled_row_without_seconds_then_a_row_per_machine():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import report

    def record(build: str, final: float, solve_steps: int) -> dict:
        curve = [{"steps": solve_steps, "mean": 250.0, "train_cpu_s": 9.0, "train_wall_s": 9.0}]
        return {"machine": f"2 cores, Xeon, Linux {build}", "curve": curve, "final_mean": final,
                "final_returns": [final] * 4, "env_steps": 1000, "train_cpu_s": 10.0, "train_wall_s": 10.0}  # fmt: skip

    runs = {"sac-zoo": [record("fast", 260.0, 100), record("slow", 240.0, 300), record("slow", 150.0, 500)]}
    rows = report.rows_pooled_and_per_machine(runs)
    assert [row["name"] for row in rows] == ["sac-zoo, all machines", "sac-zoo, machine fast", "sac-zoo, machine slow"]
    pooled = rows[0]
    assert (pooled["seeds"], pooled["solved"], pooled["solve_steps"]) == (3, 2, 300)
    assert pooled["final_mean"] == pytest.approx(650.0 / 3) and pooled["train_cpu_s"] is None
    assert rows[1]["train_cpu_s"] == 10.0
    line = report.table_lines(rows)[2]
    assert line.endswith("| 300 / - / - | - | - | - | fast, slow: see each machine's row |")
    single = report.rows_pooled_and_per_machine({"ars": runs["sac-zoo"][1:]})
    assert [row["name"] for row in single] == ["ars"]


SUITE = REPO_ROOT / "benchmarks" / "configs" / "suite.yml"


def test_suite_runs_the_env_presets_and_reports_beside_the_zoo(tmp_path):
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import compare
    import report

    config = compare.load_config(SUITE, quick=False)
    for name, spec in config["runs"].items():  # a run of ours trains for its preset's n_timesteps
        if spec["algo"] != "ars":
            assert spec["budget_steps"] == load_preset(spec["algo"], spec["env"])["n_timesteps"], name
    recommended = config["recommended"]
    for name, spec in config["runs"].items():  # 5 seeds for README's recommendation, at least 2 for every other run
        seeds = len(spec.get("seeds", config["seeds"]))
        assert seeds >= (5 if recommended.get(spec["env"]) == spec["algo"] else 2), name
    names = ["CartPole-v1.zeroth_order", "CartPole-v1.pgpe", "CartPole-v1.ars-zoo"]
    temp = tmp_path / "tmp"  # SB3's default logger would leave an empty SB3-<time> folder there per run
    temp.mkdir()
    done = run(
        str(COMPARE),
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
    lines = report.suite_lines(report.load(tmp_path), config, zoo, report.planned_seeds(config))
    rows = [line for line in lines if line.startswith("| CartPole-v1 |")]
    assert rows[0].startswith("| CartPole-v1 | zeroth_order (recommended) | 1 |")  # the recommended algorithm first
    assert "ARS, the zoo's settings (run here)" in rows[2] and "the zoo's published run" in rows[3]
    assert all(("met:" in row) for row in rows[:2]) and "CPU share" in rows[0]
    write_record(tmp_path / "CartPole-v1.pgpe__seed0.json.gz", {**pgpe, "run_key": "of a preset since changed"})
    stale = run(str(COMPARE), "--quick", "--config", str(SUITE), "--out", str(tmp_path), "--only", "CartPole-v1.pgpe")
    assert "0 runs to do" in stale.stdout and "was made by other settings than the config's now" in stale.stdout


def test_a_run_keeps_its_key_when_seeds_are_added():
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import compare

    config = compare.load_config(SUITE, quick=False)
    name = "LunarLander-v3.population_es"
    key = compare.run_key(config, name, 3)
    config["runs"][name]["seeds"] = [*config["runs"][name]["seeds"], 10, 11]
    assert compare.run_key(config, name, 3) == key
    config["runs"][name]["budget_steps"] += 1
    assert compare.run_key(config, name, 3) != key


def test_threads_by_seed_changes_only_the_key_and_threads_of_its_seeds():
    """Some seeds of main.yml's SAC on two torch threads: the other seeds' keys (so their records and checkpoints)
    stay what they were, and a seed's key changes with its threads (a one-thread checkpoint is not resumed on two)."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import compare

    config = compare.load_config(REPO_ROOT / "benchmarks" / "configs" / "main.yml", quick=False)
    one_thread_keys = [compare.run_key(config, "sac-zoo", seed) for seed in range(5)]
    config["runs"]["sac-zoo"]["threads_by_seed"] = {3: 2, 4: 2}
    assert [compare.torch_threads(config, "sac-zoo", seed) for seed in range(5)] == [1, 1, 1, 2, 2]
    keys = [compare.run_key(config, "sac-zoo", seed) for seed in range(5)]
    assert keys[:3] == one_thread_keys[:3]
    assert all(key != one_thread_key for key, one_thread_key in zip(keys[3:], one_thread_keys[3:], strict=True))


def test_a_suite_run_without_a_preset_is_refused(tmp_path):
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import compare

    config = {"seeds": [0], "evaluation": {}, "runs": {"bare": {"env": "MountainCar-v0", "algo": "cem", "preset": "auto"}}}
    (tmp_path / "suite.yml").write_text(yaml.safe_dump(config))
    try:
        compare.load_config(tmp_path / "suite.yml", quick=False)
    except SystemExit as error:
        assert "cem has no preset for MountainCar-v0" in str(error)
    else:
        raise AssertionError("a run of ours with no preset for its env must not fall back to the defaults")


def test_the_long_runs_queue_every_search_still_to_run_once_in_both_lanes(tmp_path):
    """Both lanes take the searches from one queue: each lane lists every search whose env has no preset yet once, in
    the same order (tune.py's lock keeps a study to the lane that reached it first), ZerothOrder's and PopulationES's
    before the other algorithms'. Every search of the shipped package has run; a checkout whose preset files lack
    three of them queues those three."""
    from sb3_gradfree.hyperparams import env_presets
    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    def plan(checkout: Path, *lane: str, **env: str) -> list[str]:
        environment = {"STATE": str(tmp_path / "state"), "PATH": "/usr/bin:/bin", **env}
        command = ["bash", str(checkout / "benchmarks" / "long_runs.sh"), "plan", *lane]
        return subprocess.run(command, capture_output=True, text=True, check=True, env=environment).stdout.splitlines()

    def search_queues(planned: list[str]) -> dict[str, list[tuple[str, str]]]:
        queues: dict[str, list[tuple[str, str]]] = {}
        for words in (line.split() for line in planned if "benchmarks/tune.py" in line):
            queues.setdefault(words[1], []).append((words[words.index("--env") + 1], words[words.index("--algo") + 1]))
        return queues

    tune_envs = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())["envs"]
    assert all(env in env_presets(algo) for env in tune_envs for algo in SEARCH_SPACES)
    planned = plan(REPO_ROOT)
    assert search_queues(planned) == {}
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


def test_a_search_chooses_among_the_trials_played_on_every_search_seed():
    """Where an env's search seeds grow after a confirmation, a trial rerun on all of them beats one with a higher mean
    over fewer (3 lucky seeds must not outrank 8 that include its failures), and only such a trial is shipped."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import optuna
    import tune

    the_study = optuna.create_study(direction="maximize")
    distributions = {"x": optuna.distributions.FloatDistribution(0.0, 1.0)}
    seeds = list(range(100, 108))
    for number, (value, confirmed) in enumerate([(99.0, [98.0, 99.0]), (95.0, [94.0] * 7)]):
        the_study.add_trial(
            optuna.trial.create_trial(
                value=value, params={"x": 0.5}, distributions=distributions, user_attrs={"seed": 100, "train_cpu_s": 1.0}
            )
        )
        runs = [{"seed": seed, "final_mean": final, "train_cpu_s": 1.0} for seed, final in zip(seeds[1:], confirmed)]
        the_study.set_user_attr(f"confirmation-{number}", runs)
    lucky, steady = the_study.get_trials()
    assert tune.preference(the_study, steady, seeds) > tune.preference(the_study, lucky, seeds)
    assert tune.preference(the_study, lucky, seeds)[1] > tune.preference(the_study, steady, seeds)[1]  # higher, on 3
    chosen = {"number": 0, "finals": [99.0, 98.0, 99.0], "seeds": [100, 101, 102], "preset": {}}
    with pytest.raises(SystemExit, match=r"trial 0 has not played search seeds \[103, 104, 105, 106, 107\]"):
        tune.write_preset({"settings": {"seeds": seeds, "env": "X", "algo": "cem"}, "chosen": chosen}, Path("unused"))


def test_a_record_says_whether_tracked_files_differed_from_its_commit(tmp_path):
    """provenance's git_dirty: a number measured from an uncommitted tree names the last commit, and says so."""
    shutil.copy(REPO_ROOT / "benchmarks" / "provenance.py", tmp_path / "provenance.py")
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


def test_a_resumed_search_draws_anew_and_a_study_of_an_older_space_is_rebuilt(tmp_path):
    """tune.py's study: each start seeds its sampler by the trials so far (seeded alike, a restarted search drew its
    first start's parameters again); trials drawn from a space that has changed since are rebuilt from the summary
    onto today's space (Optuna refuses new trials beside them), the old file kept; a failed first trial stays tried."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import optuna
    import tune

    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    settings = tune.load_settings(tune.DEFAULT_CONFIG, "CartPole-v1", "zeroth_order")

    def draw(the_study: optuna.Study) -> dict:
        trial = the_study.ask()
        SEARCH_SPACES["zeroth_order"](trial)
        the_study.tell(trial, 1.0)
        return trial.params

    starts = [draw(tune.study(settings, tmp_path / "resumed")) for _ in range(2)]  # two starts, one trial each
    assert starts[0] != starts[1]

    older = tmp_path / "older"
    older.mkdir()
    the_study = tune.open_study(settings, older / "CartPole-v1__zeroth_order.db")
    params = {**starts[0], "n_directions": 8}
    drawn = tune.search_space_distributions("zeroth_order", params)
    drawn["n_directions"] = optuna.distributions.CategoricalDistribution([4, 8, 16])  # the space's choices before
    the_study.add_trial(optuna.trial.create_trial(params=params, distributions=drawn, value=1.0, user_attrs={"seed": 100}))
    first = {**starts[1], "n_directions": 16}
    the_study.enqueue_trial(first)
    the_study.tell(the_study.ask(), state=optuna.trial.TrialState.FAIL)  # it raised
    tune.write_summary(tune.summary(the_study, settings), tmp_path / "out")
    with pytest.raises(SystemExit, match=r"drew n_directions from .* there is no summary to rebuild it from"):
        tune.study(settings, older)
    rebuilt = tune.study(settings, older, tmp_path / "out" / "zeroth_order.json")
    assert len(list(older.glob("CartPole-v1__zeroth_order.db.before-space-change-*"))) == 1
    assert [trial.params for trial in rebuilt.trials[:1]] == [params]
    assert (
        rebuilt.trials[0].distributions["n_directions"]
        == tune.search_space_distributions("zeroth_order", params)["n_directions"]
    )
    draw(rebuilt)  # a new trial beside the rebuilt ones
    tune.search(rebuilt, {**settings, "first_trials": [first]}, n_trials=0)
    assert not rebuilt.get_trials(states=(optuna.trial.TrialState.WAITING,))  # the first trial that raised is not redone


def test_the_headline_says_who_needs_fewer_env_steps_and_who_fewer_cpu_seconds_per_machine():
    """The headline's sentences and tables from made-up records: ratios per machine, a machine where the baseline
    never got to 200 (∞), a one-seed run (no CI), a run resumed on another machine (in no column), no DDPG records."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import report

    def record(build: str, solve: tuple[int, float] | None, final: float = 250.0, machines: list[str] | None = None):
        curve = [{"steps": 0, "mean": -100.0, "train_cpu_s": 0.0, "train_wall_s": 0.0}]
        if solve:
            curve.append({"steps": solve[0], "mean": 210.0, "train_cpu_s": solve[1], "train_wall_s": solve[1]})
        return {"machine": f"2 cores, Xeon, Linux {build}", "curve": curve, "final_mean": final,
                "final_returns": [final] * 2, "env_steps": 10_000, "train_cpu_s": 100.0, "train_wall_s": 100.0,
                **({"machines": [f"2 cores, Xeon, Linux {m}" for m in machines]} if machines else {})}  # fmt: skip

    ours = [record("a", (1000, 10.0)), record("a", (1000, 10.0)), record("b", (1000, 20.0))]
    runs = {
        "population_es": ours,
        "zeroth_order": [record("a", (500, 5.0)), record("b", (500, 10.0))],
        "sac-zoo": [record("a", (100, 300.0)), record("b", None, 150.0), record("a", (100, 300.0), machines=["a", "b"])],
    }
    lines = report.headline_lines(runs)
    assert len([line for line in lines if line.startswith("- **")]) == 1  # SAC's; no DDPG, no ARS
    sac = lines[1]
    assert "(3 seeds, 2 with a final mean ≥ 200) needs fewer env steps and more training CPU seconds" in sac
    assert "env steps (medians over all seeds) 0.1× PopulationES's, 0.2× ZerothOrder's" in sac
    assert "its seeds: 1 on `a`, 1 on `b`) 30× (∞ on `b`, where half its seeds or more never got there)" in sac
    assert "60× (∞ on `b`, where half its seeds or more never got there) ZerothOrder's." in sac
    returns = next(line for line in lines if line.startswith("| SB3 SAC"))
    assert returns.endswith("| 3 | 216.7 ± 47.1 | 250.0 [150.0, 250.0] | 2/3 | 67% | 100 (2 of 3) |")
    seconds = [line for line in lines if line.startswith("| SB3 SAC")][1]
    assert seconds == "| SB3 SAC (zoo settings, 500k env steps) | 300 / 100 (1) | - / 100 (0 of 1) |"
    assert (
        "Seeds resumed on another machine than they started on are in no column: SB3 SAC (zoo settings, 500k env steps) 1."
        in lines
    )
    one_seed = report.headline_returns_lines({"random": [record("a", None, -200.0)]})[2]
    assert "| -200.0 [-] (one seed) |" in one_seed
    assert report.headline_sentences({"sac-zoo": runs["sac-zoo"]}) == []  # ours missing: nothing to compare with


def test_readme_headline_is_what_report_py_makes_of_the_records():
    """README's headline block is written by `report.py --readme README.md`; a record added without rerunning it
    (or a hand edit inside the block) leaves README stale."""
    sys.path.insert(0, str(REPO_ROOT / "benchmarks"))
    import report

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "main.yml").read_text())
    records = report.load(REPO_ROOT / "benchmarks" / "results" / "main")
    runs = {name: records[name] for name in config["runs"] if name in records}
    readme = (REPO_ROOT / "README.md").read_text()
    block = readme[readme.index(report.README_START) : readme.index(report.README_END) + len(report.README_END)]
    assert block == "\n".join(report.headline_lines(runs)), "run: python benchmarks/report.py --readme README.md"
