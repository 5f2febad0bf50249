"""The preset search (benchmarks/tune.py): its settings and plans, trials, the pruner, the study's lock, resuming and
rebuilding a study, the choice of the preset."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from benchmarks import tune
from sb3_gradfree.hyperparams import load_preset
from tests.conftest import stopped_by
from tests.netns import REPO_ROOT


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=1500, cwd=REPO_ROOT)


def test_every_first_trial_of_the_searches_is_a_point_of_its_search_space():
    """The known settings a search starts from (tune.yml's first_trials, an env's and its own-budget searches') must be
    values its space can draw: Optuna would otherwise warn and run them anyway, and TPE would learn from a point
    outside its space."""
    import warnings

    import optuna

    from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    searches = list(config["envs"].values())
    searches += [own for env in config["envs"].values() for own in env.get("searches", {}).values()]
    first_trials = [
        (algo, params) for search in searches for algo, trials in search.get("first_trials", {}).items() for params in trials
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
    tune_cli = "-m", "benchmarks.tune"
    common = ["--config", str(tmp_path / "tune.yml"), "--env", "CartPole-v1", "--algo", "zeroth_order"]
    common += ["--storage", str(tmp_path / "studies"), "--out", str(tmp_path / "out")]
    done = run(*tune_cli, *common, "--trials", "4", "--confirm", "1")
    assert done.returncode == 0, done.stdout + done.stderr
    summary = json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())
    assert len(summary["trials"]) == 4 and {trial["state"] for trial in summary["trials"]} <= {"COMPLETE", "PRUNED"}
    assert [trial["seed"] for trial in summary["trials"]] == [100, 101, 102, 100]
    assert summary["trials"][0]["params"] == first  # the given settings first, then the sampler's
    assert all(trial["pruning"] == tune.pruning(summary["settings"]) for trial in summary["trials"])
    chosen = summary["chosen"]
    assert len(chosen["finals"]) == 3 and "policy" in chosen["kwargs"]  # its own seed and the two others
    assert chosen["preset"]["n_timesteps"] == 3000 and chosen["preset"]["policy"] == chosen["kwargs"]["policy"]
    markdown = tmp_path / "out" / "CartPole-v1" / "zeroth_order.md"
    assert "Chosen: trial" in markdown.read_text()
    assert "ships another `CartPole-v1` preset, not this choice" in markdown.read_text()  # (the shipped one: 50k steps)
    shutil.copytree(REPO_ROOT / "sb3_gradfree" / "hyperparams", tmp_path / "presets")
    again = run(*tune_cli, *common, "--trials", "4", "--write-preset", "--presets", str(tmp_path / "presets"))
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
    rebuilt = run(*tune_cli, *common)  # the plan's 5 trials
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
    old = run(*tune_cli, *common, "--trials", "5", "--summary")
    assert old.returncode == 0 and "study rebuilt from its summary: 5 trials" in old.stdout, old.stderr
    again = json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())
    assert any("zero_output" not in trial["params"] for trial in after["trials"])
    older = [{"zero_output": False, **trial["params"]} for trial in after["trials"]]  # what they ran with
    assert [trial["params"] for trial in again["trials"]] == older and older[0]["zero_output"] is True
    pruned = [trial for trial in again["trials"] if trial["state"] == "PRUNED"]
    assert pruned and all(trial["intermediate_values"] == {str(trial["pruned_at"]): trial["value"]} for trial in pruned)
    other = run(*tune_cli, *common, "--trials", "1", "--budget-steps", "2000")  # another trial budget: a search of its own
    assert other.returncode == 0, other.stdout + other.stderr
    longer = json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order-2000steps.json").read_text())
    assert (
        len(longer["trials"]) == 1
        and longer["settings"]["budget_steps"] == 2000
        and "--budget-steps 2000" in longer["command"]
    )
    assert len(json.loads((tmp_path / "out" / "CartPole-v1" / "zeroth_order.json").read_text())["trials"]) == 5


def test_a_search_plan_names_every_algorithms_counts_and_an_env_may_change_them(tmp_path):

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
    import optuna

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
    hold = f"from benchmarks import tune; import pathlib; tune.hold_study_lock({settings}, pathlib.Path({str(tmp_path)!r}))"
    other = subprocess.run(
        [sys.executable, "-c", hold],
        capture_output=True,
        text=True,
        cwd=REPO_ROOT,
    )
    assert other.returncode == 1 and "another tune.py runs the study CartPole-v1__cem" in other.stderr
    searched_args = ["--storage", str(tmp_path), "--out", str(tmp_path / "out")]
    searched = run("-m", "benchmarks.tune", "--env", "CartPole-v1", "--algo", "cem", "--summary", *searched_args)
    assert searched.returncode == 1 and "another tune.py runs the study" in searched.stderr  # the script takes the lock
    held.close()


def test_a_search_may_train_its_trials_on_another_engine(tmp_path):
    """tune.yml's engine settings reach every trial's constructor: a bad one fails the trial."""

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    engine = {"evaluator": "envpool", "evaluator_kwargs": {"pool_threads": 0}}
    config["envs"] = {"CartPole-v1": {"n_timesteps": 3000, "budget_steps": 1000, "engine": engine}}
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    settings = tune.load_settings(tmp_path / "tune.yml", "CartPole-v1", "zeroth_order")
    kwargs = {"n_directions": 2, "top_k": None, "policy": "LinearPolicy", "policy_kwargs": {}}
    with pytest.raises(ValueError, match=r"pool_threads'\] must be an integer >= 1, got 0"):
        tune.train_trial(settings, kwargs, seed=100)
    assert "Trials train with" in tune.engine_line(engine) and tune.engine_line({}) == ""
    config["envs"]["CartPole-v1"]["engine"] = {"simulator": "envpool"}
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    with pytest.raises(SystemExit, match=r"engine: \['simulator'\] are not engine settings; accepted: \('evaluator'"):
        tune.load_settings(tmp_path / "tune.yml", "CartPole-v1", "zeroth_order")


def test_a_trial_is_not_pruned_at_the_end_of_its_budget(tmp_path):
    """The pruner sees a trial's periodic evaluations before its budget's end (the untrained one at step 0 too), not the
    one at the end: a pruner that prunes every report after the first stops no trial of two evaluations, and one of
    three at its second."""
    import optuna

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    config["evaluation"].update(every_steps=1000, episodes=1, final_episodes=1)
    config["envs"] = {"CartPole-v1": {"n_timesteps": 2000, "budget_steps": 2000}}
    (tmp_path / "tune.yml").write_text(yaml.safe_dump(config))
    settings = tune.load_settings(tmp_path / "tune.yml", "CartPole-v1", "zeroth_order")
    kwargs = {"n_directions": 2, "top_k": None, "policy": "LinearPolicy", "policy_kwargs": {}}
    study = optuna.create_study(direction="maximize", pruner=optuna.pruners.ThresholdPruner(lower=1e9, n_warmup_steps=1500))
    result = tune.train_trial(settings, kwargs, seed=100, trial=study.ask())
    assert result["env_steps"] >= 2000 and list(study.trials[0].intermediate_values) == [0, 1000]
    settings["budget_steps"] = 3000
    with pytest.raises(optuna.TrialPruned, match="pruned at 2000 env steps"):
        tune.train_trial(settings, kwargs, seed=100, trial=study.ask())


def test_a_search_table_says_whether_the_presets_ship_its_choice_and_what_they_changed(tmp_path):
    shipped = load_preset("zeroth_order", "Swimmer-v5")
    (tmp_path / "zeroth_order.yml").write_text(yaml.safe_dump({"Swimmer-v5": shipped}))
    record = {"settings": {"env": "Swimmer-v5", "algo": "zeroth_order"}, "chosen": {"preset": dict(shipped)}}
    assert tune.shipped_line(record, tmp_path).startswith("This is the `Swimmer-v5` preset that")
    record["chosen"]["preset"] |= {"learning_rate": "lin_0.1", "n_timesteps": 3}
    with_ = f"with `learning_rate` {shipped['learning_rate']}, `n_timesteps` {shipped['n_timesteps']} ("
    assert f"ships this choice {with_}" in tune.shipped_line(record, tmp_path)
    record["chosen"]["preset"] = {**shipped, "noise_correlation_new": 0.5}  # a key the shipped preset does not set
    assert "ships this choice with no `noise_correlation_new` (" in tune.shipped_line(record, tmp_path)
    record["chosen"]["preset"] |= {"learning_rate": "lin_0.1", "n_timesteps": 3}  # a third change: another preset
    assert "ships another `Swimmer-v5` preset, not this choice" in tune.shipped_line(record, tmp_path)
    record["settings"]["env"] = "Hopper-v5"
    assert "ships no `Hopper-v5` preset" in tune.shipped_line(record, tmp_path)


def test_a_search_table_names_the_trials_that_ran_under_other_pruning_settings():
    settings = {"pruner": {"kind": "margin", "margin": 0.7}, "startup_trials": 2, "warmup_evaluations": 12}
    settings["evaluation"] = {"every_steps": 250_000}
    before = {**tune.pruning(settings), "margin": 0.5, "warmup_steps": 1_000_000}
    trials = [{"number": 0, "pruning": before}, {"number": 1, "pruning": tune.pruning(settings)}, {"number": 2}]
    assert tune.pruning(settings) == {"kind": "margin", "margin": 0.7, "startup_trials": 2, "warmup_steps": 3_000_000}
    lines = tune.other_pruning_lines({"settings": settings, "trials": trials})  # trial 2: a summary of before
    assert lines == ["", f"Trial 0 ran under other pruning settings: {json.dumps(before)}."]
    assert tune.other_pruning_lines({"settings": settings, "trials": trials[1:]}) == []


def test_a_search_chooses_among_the_trials_played_on_every_search_seed():
    """Where an env's search seeds grow after a confirmation, a trial rerun on all of them beats one with a higher mean
    over fewer (3 lucky seeds must not outrank 8 that include its failures), and only such a trial is shipped."""
    import optuna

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


def test_a_resumed_search_draws_anew_and_a_study_of_an_older_space_is_rebuilt(tmp_path):
    """tune.py's study: each start seeds its sampler by the trials so far (seeded alike, a restarted search drew its
    first start's parameters again); trials drawn from a space that has changed since are rebuilt from the summary
    onto today's space (Optuna refuses new trials beside them), the old file kept; a failed first trial stays tried."""
    import optuna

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


def test_the_margin_pruner_stops_only_trials_far_behind_the_leaders_progress():
    """Optuna's median pruner stops half of a crowd of near-ceiling trials; the margin pruner stops a trial only where
    its best report so far is behind the best finished trial's at that step by more than the margin of that trial's
    progress since step 0, after the startup trials and the warm-up steps."""
    import optuna

    pruner = tune.MarginPruner(0.5, n_startup_trials=2, n_warmup_steps=200)
    leader = {0: -100.0, 100: -50.0, 200: 0.0, 300: 100.0}  # 200 of progress by step 300
    second = {0: -100.0, 100: -60.0, 200: -20.0, 300: 50.0}
    assert not stopped_by(pruner, [leader], {0: -100.0, 300: -90.0})  # one finished trial: fewer than the startup ones
    assert not stopped_by(pruner, [leader, second], {0: -100.0, 100: -99.0})  # before the warm-up steps
    assert not stopped_by(pruner, [leader, second], {0: -100.0, 300: 1.0})
    assert stopped_by(pruner, [leader, second], {0: -100.0, 300: -1.0})  # behind by more than 100: stopped
    assert not stopped_by(pruner, [leader, second], {0: -100.0, 200: 20.0, 300: -50.0})  # its best report, not its dip
    assert stopped_by(pruner, [leader, second], {0: -100.0, 200: -51.0})  # at 200: 100 of progress, 50 is the margin
    assert not stopped_by(pruner, [leader, second], {0: -100.0, 250: -1e9})  # no finished trial reported at this step
    assert not stopped_by(pruner, [leader, second, {0: 10.0, 400: 5.0}], {0: 10.0, 400: -1e9})  # a leader without progress
    median = optuna.pruners.MedianPruner(n_startup_trials=2, n_warmup_steps=200)
    assert stopped_by(median, [{300: 1000.0}, {300: 990.0}], {300: 980.0})  # within 2% of the best: the median stops it


def test_a_search_of_its_own_budget_sets_its_pruner_evaluations_and_plan_apart(tmp_path):
    import optuna

    config = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "tune.yml").read_text())
    config["envs"]["CartPole-v1"]["searches"] = {
        200_000: {
            "pruner": {"kind": "margin", "margin": 0.25},
            "evaluation": {"every_steps": 20_000},
            "plan": {"trials": {"cem": 3}},
        }
    }
    path = tmp_path / "tune.yml"
    path.write_text(yaml.safe_dump(config))
    own = tune.load_settings(path, "CartPole-v1", "cem", budget_steps=200_000)
    assert own["pruner"] == {"kind": "margin", "margin": 0.25} and own["evaluation"]["every_steps"] == 20_000
    assert own["evaluation"]["episodes"] == config["evaluation"]["episodes"]
    assert isinstance(tune.pruner(own), tune.MarginPruner) and tune.pruner(own).n_warmup_steps == 20_000 * 3
    assert tune.load_plan(path, "CartPole-v1", "cem", 200_000)["trials"] == 3
    usual = tune.load_settings(path, "CartPole-v1", "cem")
    assert usual["pruner"] == {"kind": "median"} and isinstance(tune.pruner(usual), optuna.pruners.MedianPruner)
    assert tune.load_plan(path, "CartPole-v1", "cem")["trials"] == config["plan"]["trials"]["cem"]
    assert "by more than 25% of that trial's progress" in tune.summary_markdown(
        {"settings": own, "command": "c", "trials": [], "chosen": None}, tmp_path
    )
    for wrong, message in (
        ({"pruner": {"kind": "percentile"}}, r"pruner.kind: 'percentile' is not a pruner; accepted: median, margin"),
        ({"pruner": "margin"}, r"pruner.kind: 'margin' is not a pruner; accepted: median, margin"),
        ({"pruner": {"kind": "margin"}}, r"the margin pruner takes \['margin'\], got \[\]"),
        ({"pruner": {"kind": "margin", "margin": -1}}, r"pruner.margin: a fraction .* between 0 and 1, got -1"),
        ({"pruner": {"kind": "margin", "margin": float("nan")}}, r"pruner.margin: a fraction .* got nan"),
        ({"n_timesteps": 5}, r"searches.200000: \['n_timesteps'\] are not a search's own; accepted: evaluation"),
    ):
        config["envs"]["CartPole-v1"]["searches"] = {200_000: wrong}
        path.write_text(yaml.safe_dump(config))
        with pytest.raises(SystemExit, match=message):
            tune.load_settings(path, "CartPole-v1", "cem", budget_steps=200_000)
    config["envs"]["CartPole-v1"]["searches"] = {"5e6": {}}  # YAML reads 5e6 as a string
    path.write_text(yaml.safe_dump(config))
    with pytest.raises(SystemExit, match=r"searches: keys are budgets in env steps \(integers\), got \['5e6'\]"):
        tune.load_settings(path, "CartPole-v1", "cem")


def test_every_search_of_its_own_budget_in_tune_yml_loads_with_its_pruner_plan_and_first_trials():
    config = yaml.safe_load(tune.DEFAULT_CONFIG.read_text())
    own = [
        (env_id, steps, search) for env_id, env in config["envs"].items() for steps, search in env.get("searches", {}).items()
    ]
    assert {env_id for env_id, _, _ in own} >= {"Walker2d-v5", "BipedalWalker-v3"}
    for env_id, steps, search in own:
        for algo in search["plan"]["trials"]:
            settings = tune.load_settings(tune.DEFAULT_CONFIG, env_id, algo, budget_steps=steps)
            assert settings["pruner"] == search["pruner"] and settings["first_trials"] == search["first_trials"][algo]
            assert tune.load_plan(tune.DEFAULT_CONFIG, env_id, algo, steps)["trials"] == search["plan"]["trials"][algo]
            assert settings["evaluation"]["episodes"] == config["evaluation"]["episodes"]  # merged key by key
