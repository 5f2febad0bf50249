"""save/load, get/set_parameters, continued training after load, and interrupted training."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.callbacks import BaseCallback

from sb3_gradfree import SigmaAnnealingCallback
from tests.conftest import ENV_ID, Recorder, make_model


def observations(n: int = 20) -> np.ndarray:
    env = gym.make(ENV_ID)
    return np.stack([env.observation_space.sample() for _ in range(n)])


def test_save_load_predictions_identical(algo, tmp_path):
    model = make_model(algo, seed=0).learn(2_000)
    obs = observations()
    before, _ = model.predict(obs)
    model.save(tmp_path / "model.zip")
    loaded = algo.load(tmp_path / "model.zip", env=gym.make(ENV_ID))
    after, _ = loaded.predict(obs)
    np.testing.assert_array_equal(before, after)
    np.testing.assert_array_equal(model.policy.parameters_vector(), loaded.policy.parameters_vector())
    for name in ("num_timesteps", "iteration", "noise_seed", "sigma", "n_eval_episodes"):
        assert getattr(loaded, name) == getattr(model, name)


def test_get_set_parameters(algo):
    source = make_model(algo, seed=0).learn(2_000)
    target = make_model(algo, seed=1)
    target.set_parameters(source.get_parameters())
    obs = observations()
    np.testing.assert_array_equal(source.predict(obs)[0], target.predict(obs)[0])


def test_training_after_load_starts_from_loaded_theta_and_sigma(annealed_algo, tmp_path):
    """ARS 2.9.2 restarts from a stale parameter vector after load; we start from the loaded theta and sigma."""
    algo = annealed_algo
    model = make_model(algo, seed=0, sigma=0.5)
    model.learn(3_000, callback=SigmaAnnealingCallback(decay=0.5, target=-1e9))
    model.save(tmp_path / "model.zip")
    loaded = algo.load(tmp_path / "model.zip", env=gym.make(ENV_ID))
    assert loaded.sigma_factor == model.sigma_factor < 1.0
    record = Recorder()
    loaded.learn(1_000, callback=record, reset_num_timesteps=False)
    np.testing.assert_array_equal(record.thetas[0], model.policy.parameters_vector())
    assert record.sigmas[0] == pytest.approx(model.current_sigma)
    assert loaded.iteration > model.iteration


def test_loaded_model_continues_like_the_original(algo, tmp_path):
    """Same seed and same env seeding: training on after load gives the same theta as training on without a save."""
    original = make_model(algo, seed=0).learn(2_000)
    original.save(tmp_path / "model.zip")
    loaded = algo.load(tmp_path / "model.zip", env=gym.make(ENV_ID))
    for model in (original, loaded):
        model.set_random_seed(42)
        model.learn(2_000, reset_num_timesteps=False)
    np.testing.assert_array_equal(original.policy.parameters_vector(), loaded.policy.parameters_vector())


def test_keyboard_interrupt_leaves_a_consistent_model(algo, tmp_path):
    """Ctrl-C in the middle of an iteration: theta is that of the iteration's start, and the model saves and loads."""
    thetas = []

    class Interrupt(BaseCallback):
        def _on_rollout_start(self) -> None:
            thetas.append(self.model.policy.parameters_vector())

        def _on_step(self) -> bool:
            if self.n_calls == 1_500:
                raise KeyboardInterrupt
            return True

    model = make_model(algo, seed=0)
    with pytest.raises(KeyboardInterrupt):
        model.learn(100_000, callback=Interrupt())
    assert model.num_timesteps == 1_500
    np.testing.assert_array_equal(model.policy.parameters_vector(), thetas[-1])
    model.save(tmp_path / "interrupted.zip")
    loaded = algo.load(tmp_path / "interrupted.zip", env=gym.make(ENV_ID))
    np.testing.assert_array_equal(loaded.policy.parameters_vector(), thetas[-1])
    loaded.learn(1_000, reset_num_timesteps=False)
    assert loaded.num_timesteps >= 2_500


def test_noise_seed_survives_save_load(algo, tmp_path):
    model = make_model(algo, seed=0)
    model.set_random_seed(7)
    model.save(tmp_path / "model.zip")
    assert algo.load(tmp_path / "model.zip").noise_seed == 7


def test_policy_save_load(algo, tmp_path):
    from sb3_gradfree import MlpPolicy

    model = make_model(algo, seed=0)
    model.policy.save(tmp_path / "policy.pt")
    policy = MlpPolicy.load(tmp_path / "policy.pt")
    obs = observations()
    np.testing.assert_array_equal(policy.predict(obs)[0], model.predict(obs)[0])
