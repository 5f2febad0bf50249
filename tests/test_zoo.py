"""The RL Zoo entry point, end to end on small budgets: train (with our presets), --optimize, enjoy, plot_train."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
import yaml

from sb3_gradfree import ALGORITHMS, ZerothOrder
from sb3_gradfree.hyperparams import load_preset
from sb3_gradfree.zoo import main, zoo_hyperparams


@pytest.fixture(autouse=True)
def in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")


def test_our_presets_in_the_zoo_format():
    hyperparams = zoo_hyperparams("pgpe")
    entry = hyperparams["LunarLanderContinuous-v3"]
    preset = load_preset("pgpe", "LunarLanderContinuous-v3")
    assert entry["policy"] == "MlpPolicy" and entry["n_timesteps"] == 2_000_000
    assert entry["learning_rate"] == "lin_0.15" == preset["learning_rate"]  # the zoo makes the schedule itself
    assert {key: entry[key] for key in preset} == preset
    assert hyperparams["default"] == {"policy": "MlpPolicy", "n_timesteps": 2_000_000}


def test_train_with_the_env_preset_then_enjoy_and_plot(tmp_path, capsys):
    main(["train", "--algo", "zeroth_order", "--env", "LunarLanderContinuous-v3", "-n", "3000", "--seed", "0",
          "-f", "logs", "--eval-freq", "-1"])  # fmt: skip
    config = yaml.safe_load((tmp_path / "logs" / "sb3_gradfree_zeroth_order.yml").read_text())
    assert config["LunarLanderContinuous-v3"]["n_directions"] == 8
    run = tmp_path / "logs" / "zeroth_order" / "LunarLanderContinuous-v3_1"
    model = ZerothOrder.load(run / "LunarLanderContinuous-v3.zip")
    assert model.num_timesteps >= 3000 and model.n_directions == 8 and model.seed == 0
    obs, _ = gym.make("LunarLanderContinuous-v3").reset(seed=0)
    assert model.action_space.contains(model.predict(obs)[0])
    capsys.readouterr()
    main(["enjoy", "--algo", "zeroth_order", "--env", "LunarLanderContinuous-v3", "-f", "logs", "--no-render", "-n", "300",
          "--deterministic"])  # fmt: skip
    assert "Episode Reward" in capsys.readouterr().out
    main(["plot_train", "--algo", "zeroth_order", "--env", "LunarLanderContinuous-v3", "-f", "logs"])


def test_optimize_samples_our_search_space(tmp_path, capsys):
    main(["train", "--algo", "population_es", "--env", "CartPole-v1", "-n", "2000", "--optimize", "--n-trials", "2",
          "--n-jobs", "1", "--n-startup-trials", "2", "--n-evaluations", "1", "--eval-episodes", "2", "--seed", "0",
          "-f", "logs"])  # fmt: skip
    out = capsys.readouterr().out
    assert "Number of finished trials:  2" in out
    assert "n_perturbations:" in out and "network:" in out


def test_every_algorithm_is_registered():
    from sb3_gradfree.zoo import register

    register()
    from rl_zoo3 import ALGOS
    from rl_zoo3.hyperparams_opt import HYPERPARAMS_CONVERTER, HYPERPARAMS_SAMPLER

    for name, algorithm in ALGORITHMS.items():
        assert issubclass(ALGOS[name], algorithm) and ALGOS[name].__name__ == algorithm.__name__
        assert name in HYPERPARAMS_SAMPLER
        kwargs = HYPERPARAMS_CONVERTER[name]({**fixed_params(name)})
        model = algorithm(kwargs.pop("policy"), "Pendulum-v1", **kwargs)
        assert np.isfinite(model.policy.parameters_vector()).all()


def test_a_preset_schedule_the_zoo_does_not_read_becomes_a_schedule(tmp_path):
    """rl_zoo3 turns only its own few hyperparameters (learning_rate, ...) from lin_X into a schedule: our algorithms
    as the zoo registers them turn any other (Pendulum-v1's ZerothOrder sigma), and their models load as ours."""
    from sb3_gradfree.zoo import register

    register()
    from rl_zoo3 import ALGOS

    entry = zoo_hyperparams("zeroth_order")["Pendulum-v1"]
    assert entry["sigma"] == "lin_0.711"
    model = ALGOS["zeroth_order"]("MlpPolicy", "Pendulum-v1", sigma=entry["sigma"], seed=0)
    assert model.sigma_schedule(1.0) == pytest.approx(0.711) and model.sigma_schedule(0.5) == pytest.approx(0.3555)
    model.save(tmp_path / "model.zip")
    loaded = ZerothOrder.load(tmp_path / "model.zip")
    assert loaded.sigma_schedule(0.25) == pytest.approx(0.17775)
    with pytest.raises(ValueError, match="lin_X with X a number"):
        ALGOS["zeroth_order"]("MlpPolicy", "Pendulum-v1", sigma="lin_fast")


def fixed_params(name: str) -> dict:
    """One random point of the algorithm's search space (its trial.params)."""
    import optuna

    from sb3_gradfree.hyperparams.search_spaces import search_space

    trial = optuna.create_study(sampler=optuna.samplers.RandomSampler(seed=0)).ask()
    search_space(name)(trial)
    return trial.params


def test_unknown_script_names_the_accepted_ones():
    with pytest.raises(SystemExit, match="SCRIPT is one of train, enjoy, plot_train"):
        main(["fly"])
