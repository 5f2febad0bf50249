"""Presets ship with the package, load by name, and the LunarLanderContinuous-v3 preset is what the defaults are."""

from __future__ import annotations

import inspect

import pytest

from sb3_gradfree import PopulationES, ZerothOrder
from sb3_gradfree.hyperparams import load_preset, preset_names
from tests.conftest import ENV_ID

#: the env a preset is for (the env-named presets are for their own env)
PRESET_ENVS = {"seed-report": ENV_ID}


def test_the_defaults_are_the_lunar_lander_continuous_preset(algo):
    preset = load_preset(algo.preset_algorithm, ENV_ID)
    defaults = {name: p.default for name, p in inspect.signature(algo.__init__).parameters.items()}
    policy_kwargs = preset.pop("policy_kwargs")
    for name, value in preset.items():
        assert defaults[name] == value, name
    model = algo("MlpPolicy", ENV_ID)
    assert model.policy.net_arch == policy_kwargs["net_arch"]
    assert model.policy.normalize_obs == policy_kwargs["normalize_obs"]


@pytest.mark.parametrize("env_id", ["LunarLanderContinuous-v3", "LunarLander-v3"])
def test_each_env_has_a_preset(algo, env_id):
    assert env_id in preset_names(algo.preset_algorithm)


def test_every_preset_builds_a_model_with_its_settings(algo):
    for name in preset_names(algo.preset_algorithm):
        preset = load_preset(algo.preset_algorithm, name)
        model = algo.from_preset(name, PRESET_ENVS.get(name, name), seed=0)
        for key, value in preset.items():
            if key != "policy_kwargs":
                assert getattr(model, key if key != "n_perturbations" else "_n_perturbations") == value, (name, key)
        assert model.policy.normalize_obs == preset["policy_kwargs"]["normalize_obs"]


def test_from_preset_overrides_and_merges_policy_kwargs(algo):
    model = algo.from_preset("seed-report", ENV_ID, sigma=0.2, policy_kwargs={"net_arch": [16]})
    assert model.sigma == 0.2
    assert model.policy.net_arch == [16]
    assert model.policy.normalize_obs is False  # kept from the preset
    auto = algo.from_preset("auto", "LunarLander-v3")
    assert auto.policy.layer_sizes[-1] == 4  # the discrete env's preset, on the discrete env


def test_unknown_preset_names_the_accepted_ones(algo):
    with pytest.raises(ValueError, match=r"unknown preset 'fast' .*accepted: .*seed-report"):
        algo.from_preset("fast", ENV_ID)
    with pytest.raises(ValueError, match="needs env as an env id"):
        algo.from_preset("auto", None)


def test_presets_are_fresh_copies():
    load_preset("population_es", ENV_ID)["policy_kwargs"]["net_arch"].append(7)
    assert load_preset("population_es", ENV_ID)["policy_kwargs"]["net_arch"] == [128]
    assert isinstance(ZerothOrder("MlpPolicy", ENV_ID), ZerothOrder) and PopulationES.preset_algorithm == "population_es"
