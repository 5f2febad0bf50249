"""Presets ship with the package, load by name, and the LunarLanderContinuous-v3 preset is what the defaults are."""

from __future__ import annotations

import inspect

import pytest
import yaml

from sb3_gradfree import ALGORITHMS, PopulationES, ZerothOrder
from sb3_gradfree.hyperparams import (
    DEFAULT_TIMESTEPS,
    NoPresetWarning,
    load_preset,
    preset_names,
    preset_timesteps,
    schedule_value,
    shipped_presets,
)
from tests.conftest import ENV_ID
from tests.netns import REPO_ROOT

#: the algorithms of the seminar report, which have its presets and a discrete LunarLander one
SEED_ALGOS = [ZerothOrder, PopulationES]

#: the env a preset is for (the env-named presets are for their own env)
PRESET_ENVS = {"seminar-report": ENV_ID}


def same_setting(actual, preset_value) -> bool:
    """Whether a model's setting is the preset's (a schedule such as ``lin_0.15``: the same values along the run)."""
    expected = schedule_value(preset_value)
    if callable(expected):
        return [actual(p) for p in (1.0, 0.5, 0.01)] == [expected(p) for p in (1.0, 0.5, 0.01)]
    return actual == expected


def test_every_presets_file_is_an_algorithms():
    assert set(shipped_presets()) <= set(ALGORITHMS)


@pytest.mark.parametrize(
    "algo",
    [algo for algo in ALGORITHMS.values() if ENV_ID in preset_names(algo.algorithm_name)],
    ids=lambda algo: algo.__name__,
)
def test_the_defaults_are_the_lunar_lander_continuous_preset(algo):
    preset = algo.with_current_names(load_preset(algo.algorithm_name, ENV_ID))
    defaults = {name: p.default for name, p in inspect.signature(algo.__init__).parameters.items()}
    policy_kwargs = preset.pop("policy_kwargs")
    for name, value in preset.items():
        assert same_setting(defaults[name], value), name
    model = algo("MlpPolicy", ENV_ID)
    assert model.policy.net_arch == policy_kwargs["net_arch"]
    assert model.policy.normalize_obs == policy_kwargs["normalize_obs"]


@pytest.mark.parametrize("algo", SEED_ALGOS, ids=lambda algo: algo.__name__)
@pytest.mark.parametrize("env_id", ["LunarLanderContinuous-v3", "LunarLander-v3", "seminar-report"])
def test_each_env_has_a_preset(algo, env_id):
    assert env_id in preset_names(algo.algorithm_name)


def test_every_preset_builds_a_model_with_its_settings(algo):
    for name in preset_names(algo.algorithm_name):
        preset = algo.with_current_names(load_preset(algo.algorithm_name, name))  # (a preset keeps its search's names)
        model = algo.from_preset(name, PRESET_ENVS.get(name, name), seed=0)
        assert type(model.policy).__name__ == preset.pop("policy", "MlpPolicy")
        for key, value in preset.items():
            if key not in ("policy_kwargs", "n_timesteps"):
                assert same_setting(getattr(model, key), value), (name, key)
        assert model.policy.normalize_obs == preset["policy_kwargs"]["normalize_obs"]


@pytest.mark.parametrize("algo", SEED_ALGOS, ids=lambda algo: algo.__name__)
def test_the_old_name_of_the_seminar_report_preset_still_loads(algo):
    with pytest.warns(DeprecationWarning, match="the preset 'seed-report' is now 'seminar-report'"):
        old = load_preset(algo.algorithm_name, "seed-report")
    assert old == load_preset(algo.algorithm_name, "seminar-report")
    assert "seed-report" not in preset_names(algo.algorithm_name)


@pytest.mark.parametrize("algo", SEED_ALGOS, ids=lambda algo: algo.__name__)
def test_from_preset_overrides_and_merges_policy_kwargs(algo):
    model = algo.from_preset("seminar-report", ENV_ID, sigma=0.2, policy_kwargs={"net_arch": [16]})
    assert model.sigma == 0.2
    assert model.policy.net_arch == [16]
    assert model.policy.normalize_obs is False  # kept from the preset
    auto = algo.from_preset("auto", "LunarLander-v3")
    assert auto.policy.layer_sizes[-1] == 4  # the discrete env's preset, on the discrete env


def test_unknown_preset_names_the_accepted_ones(algo):
    accepted = ".*LunarLanderContinuous-v3" if preset_names(algo.algorithm_name) else r"none \(it ships no presets\)"
    with pytest.raises(ValueError, match=rf"unknown preset 'fast' .*accepted: {accepted}"):
        algo.from_preset("fast", ENV_ID)
    with pytest.raises(ValueError, match="needs env as an env id"):
        algo.from_preset("auto", None)


def test_auto_without_a_preset_warns_and_uses_the_defaults(algo):
    shipped = ".*LunarLanderContinuous-v3" if preset_names(algo.algorithm_name) else "no env"
    with pytest.warns(NoPresetWarning, match=rf"no preset for MountainCar-v0.*shipped for: {shipped}"):
        model = algo.from_preset("auto", "MountainCar-v0", seed=0)
    defaults = algo("MlpPolicy", "MountainCar-v0", seed=0)
    assert model.policy.layer_sizes == defaults.policy.layer_sizes and model.sigma == defaults.sigma


def test_a_preset_budget_is_its_n_timesteps_else_the_default():
    assert preset_timesteps("zeroth_order", "Pendulum-v1") == load_preset("zeroth_order", "Pendulum-v1")["n_timesteps"]
    assert preset_timesteps("zeroth_order", "CartPole-v1") == 50_000
    assert preset_timesteps("zeroth_order", ENV_ID) == preset_timesteps("zeroth_order", None) == DEFAULT_TIMESTEPS
    with pytest.raises(ValueError, match="unknown preset 'fast' of cem; accepted: LunarLanderContinuous-v3"):
        preset_timesteps("cem", "fast")


def test_presets_are_fresh_copies():
    load_preset("population_es", ENV_ID)["policy_kwargs"]["net_arch"].append(7)
    assert load_preset("population_es", ENV_ID)["policy_kwargs"]["net_arch"] == [128]
    assert isinstance(ZerothOrder("MlpPolicy", ENV_ID), ZerothOrder) and PopulationES.algorithm_name == "population_es"


def test_a_zoo_style_linear_schedule_in_a_preset_decays_to_zero():
    from sb3_gradfree import PGPE

    model = PGPE.from_preset(ENV_ID, ENV_ID, learning_rate="lin_0.2", max_speed=None)
    assert model.lr_schedule(1.0) == pytest.approx(0.2) and model.lr_schedule(0.25) == pytest.approx(0.05)
    model._current_progress_remaining = 0.5
    assert model.current_learning_rate == pytest.approx(0.1)
    assert schedule_value("linear") == "linear" and schedule_value(0.3) == 0.3  # other values are themselves
    with pytest.warns(NoPresetWarning):  # an env without a preset: the override is a schedule all the same
        bare = PGPE.from_preset("auto", "MountainCar-v0", learning_rate="lin_0.2")
    assert bare.lr_schedule(0.5) == pytest.approx(0.1)
    with pytest.raises(ValueError, match="lin_X with X a number"):
        schedule_value("lin_fast")


#: presets set by hand, not by a search: the defaults' env (tuned before the search existed) and the seminar report's
HAND_SET = {ENV_ID, "seminar-report"}
#: presets that a committed study changed after their search: (algorithm, env) -> (the study's config in
#: benchmarks/configs, its run that the preset now is: the search's preset with the run's hyperparams, and its budget
#: where the run names one)
STUDIED = {
    ("zeroth_order", "Pendulum-v1"): ("pendulum_schedules.yml", "preset-sigma-lin"),
    ("zeroth_order", "Swimmer-v5"): ("swimmer_schedules.yml", "preset-8-directions-2M"),
}
#: presets that no search chose, each the hyperparams and budget of a committed run that names no preset (the zoo's
#: settings): (algorithm, env) -> (the run's config in benchmarks/configs, the run)
FROM_RUNS = {("zeroth_order", "Ant-v5"): ("suite.yml", "Ant-v5.zeroth_order.zoo-ars-20M")}


@pytest.mark.results
@pytest.mark.parametrize("algo", sorted(ALGORITHMS))
def test_every_env_preset_is_a_trial_of_a_committed_search(algo):
    """Each searched env preset equals a completed trial of a search summary in benchmarks/results/tune (the search's
    choice or one the benchmark seeds preferred), or that trial as a committed study changed it (STUDIED), or the
    settings of a committed run where no search chose it (FROM_RUNS), so a preset cannot drift from the search, study or
    run that justify it."""
    import json

    from benchmarks.tune import preset_entry
    from sb3_gradfree.hyperparams.search_spaces import trial_kwargs

    for name in preset_names(algo):
        if name in HAND_SET:
            continue
        if (algo, name) in FROM_RUNS:
            config, run = FROM_RUNS[algo, name]
            spec = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / config).read_text())["runs"][run]
            assert spec["algo"] == algo and spec["env"] == name and "preset" not in spec
            assert load_preset(algo, name) == {"n_timesteps": spec["budget_steps"], **spec["hyperparams"]}
            continue
        summaries = sorted((REPO_ROOT / "benchmarks" / "results" / "tune" / name).glob(f"{algo}*.json"))
        trials = [
            preset_entry(record["settings"], trial_kwargs(algo, trial["params"]))
            for record in (json.loads(path.read_text()) for path in summaries)
            for trial in record["trials"]
            if trial["state"] == "COMPLETE" and trial["params"]
        ]
        if (algo, name) in STUDIED:
            config, run = STUDIED[algo, name]
            spec = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / config).read_text())["runs"][run]
            assert spec["algo"] == algo and spec["preset"] == "auto" and spec["hyperparams"]
            budget = {"n_timesteps": spec["budget_steps"]} if "budget_steps" in spec else {}
            trials = [{**trial, **spec["hyperparams"], **budget} for trial in trials]
        # a preset keeps the parameter names its search ran with: compare under the current names
        current = ALGORITHMS[algo].with_current_names
        preset = current(load_preset(algo, name))
        assert preset in [current(trial) for trial in trials], (
            f"{algo} preset {name!r} is no trial of {[p.name for p in summaries]}"
        )
