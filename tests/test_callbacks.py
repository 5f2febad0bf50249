"""SB3's stock callbacks and our sigma annealing work as SB3 users expect (the defects of ARS 2.9.2 included)."""

from __future__ import annotations

import os

import numpy as np
import pytest
from stable_baselines3.common.callbacks import (
    BaseCallback,
    CallbackList,
    CheckpointCallback,
    EvalCallback,
    EveryNTimesteps,
    StopTrainingOnMaxEpisodes,
    StopTrainingOnRewardThreshold,
)
from stable_baselines3.common.env_util import make_vec_env

from sb3_gradfree import SigmaAnnealingCallback, ZerothOrder
from tests.conftest import ENV_ID, Recorder, make_model


def test_eval_callback_frequency(algo, tmp_path):
    eval_env = make_vec_env(ENV_ID, n_envs=1, seed=100)
    callback = EvalCallback(eval_env, eval_freq=500, n_eval_episodes=1, log_path=str(tmp_path), warn=False)
    model = make_model(algo, seed=0).learn(3_000, callback=callback)
    evaluations = np.load(tmp_path / "evaluations.npz")
    assert len(evaluations["timesteps"]) == model.num_timesteps // 500
    np.testing.assert_array_equal(evaluations["timesteps"], 500 * np.arange(1, len(evaluations["timesteps"]) + 1))


def test_reward_threshold_stops_training(algo):
    """ARS 2.9.2 ignores on_step()'s return value; we stop at once and keep theta of the unfinished iteration."""
    eval_env = make_vec_env(ENV_ID, n_envs=1, seed=100)
    stop = StopTrainingOnRewardThreshold(reward_threshold=-1e9)
    eval_callback = EvalCallback(eval_env, eval_freq=300, n_eval_episodes=1, callback_on_new_best=stop, warn=False)
    record = Recorder()
    model = make_model(algo, seed=0).learn(100_000, callback=[record, eval_callback])
    assert model.num_timesteps == 300
    np.testing.assert_array_equal(model.policy.parameters_vector(), record.thetas[-1])


def test_max_episodes_stops_training(algo):
    callback = StopTrainingOnMaxEpisodes(max_episodes=5)
    model = make_model(algo, seed=0).learn(100_000, callback=callback)
    assert callback.n_episodes == 5
    assert model._episode_num == 5


def test_checkpoint_every_n_timesteps_and_callback_list(algo, tmp_path):
    checkpoint = CheckpointCallback(save_freq=1_000, save_path=str(tmp_path), name_prefix="model")
    triggered = []

    class Record(BaseCallback):
        def _on_step(self) -> bool:
            triggered.append(self.num_timesteps)
            return True

    every = EveryNTimesteps(n_steps=700, callback=Record())
    model = make_model(algo, seed=0).learn(3_000, callback=CallbackList([checkpoint, every]))
    saved = sorted(os.listdir(tmp_path))
    assert saved == [f"model_{1000 * k}_steps.zip" for k in range(1, model.num_timesteps // 1_000 + 1)]
    assert triggered == [700 * k for k in range(1, model.num_timesteps // 700 + 1)]
    type(model).load(tmp_path / saved[0])


@pytest.mark.parametrize("n_envs", [1, 3])
def test_progress_bar_follows_num_timesteps(algo, n_envs):
    """SB3's bar adds num_envs per VecEnv step; ours must equal the steps counted, also with idle envs and after a
    second learn(reset_num_timesteps=False)."""
    from sb3_gradfree.common.timeline import TimestepProgressBarCallback

    model = make_model(algo, env=make_vec_env(ENV_ID, n_envs=n_envs, seed=0), seed=0)
    (_, installed) = model._init_callback(None, progress_bar=True).callbacks
    assert isinstance(installed, TimestepProgressBarCallback)
    for reset in (True, False):
        start = 0 if reset else model.num_timesteps
        bar = TimestepProgressBarCallback()
        model.learn(1_000, callback=bar, reset_num_timesteps=reset)
        assert (bar.pbar.n, bar.pbar.total) == (model.num_timesteps - start, 1_000)
    model.learn(1_000, progress_bar=True)


@pytest.mark.parametrize("n_envs", [1, 3])
def test_max_episodes_with_several_envs(algo, n_envs):
    """Idle envs' episodes are invisible to callbacks: dones, infos and rewards are masked for them."""
    seen = []

    class Check(BaseCallback):
        def _on_step(self) -> bool:
            dones, infos = self.locals["dones"], self.locals["infos"]
            assert len(infos) == len(dones) == n_envs
            seen.extend(info["episode"]["l"] for info, done in zip(infos, dones) if done)
            assert all("episode" not in info for info, done in zip(infos, dones) if not done)
            return True

    model = make_model(algo, env=make_vec_env(ENV_ID, n_envs=n_envs, seed=0), seed=0, stats_window_size=10_000)
    model.learn(3_000, callback=Check())
    assert sorted(seen) == sorted(episode["l"] for episode in model.ep_info_buffer)


def test_reset_num_timesteps_false_continues(algo):
    """ARS 2.9.2's progress goes negative after a second learn(); ours continues within [0, 1]."""
    record = Recorder()
    model = make_model(algo, seed=0).learn(2_000, callback=record)
    first = model.num_timesteps
    model.learn(2_000, callback=record, reset_num_timesteps=False)
    assert model.num_timesteps >= first + 2_000
    assert model._total_timesteps == first + 2_000
    assert all(0.0 <= progress <= 1.0 for progress in record.progress)
    # the second learn's progress starts where the first stopped, relative to the new total
    assert max(record.progress[first:]) == pytest.approx(1.0 - first / (first + 2_000))


def test_sigma_annealing_decays_to_the_floor(annealed_algo):
    algo = annealed_algo
    """Target always reached: sigma *= d every iteration, never below sigma0 / 20."""
    model = make_model(algo, seed=0, sigma=0.5)
    model.learn(8_000, callback=SigmaAnnealingCallback(window=3, decay=0.5, target=-1e9))
    assert model.iteration >= 5
    assert model.sigma_factor == pytest.approx(max(0.5**model.iteration, 0.05))
    assert model.current_sigma == pytest.approx(0.025)


def test_sigma_annealing_grows_up_to_the_bound(annealed_algo):
    algo = annealed_algo
    """Target never reached: sigma /= d every iteration, up to max_ratio * sigma0."""
    model = make_model(algo, seed=0, sigma=0.1)
    model.learn(3_000, callback=SigmaAnnealingCallback(decay=0.9, target=1e9, max_ratio=1.5))
    assert model.sigma_factor == pytest.approx(min(0.9**-model.iteration, 1.5))
    plain = make_model(algo, seed=0, sigma=0.1)
    plain.learn(3_000, callback=SigmaAnnealingCallback(decay=0.9, target=1e9))
    assert plain.sigma_factor == 1.0


def test_sigma_annealing_uses_the_rolling_mean(annealed_algo):
    algo = annealed_algo
    """The decision follows the mean of the last ``window`` iteration rewards."""
    record = Recorder()
    model = make_model(algo, seed=0, sigma=0.5)
    annealing = SigmaAnnealingCallback(window=2, decay=0.9, target=-300.0, min_ratio=1e-6, max_ratio=1e6)
    model.learn(6_000, callback=[annealing, record])
    factor = 1.0
    for index, got in enumerate(record.factors):
        rolling = np.mean(record.rewards[max(0, index - 1) : index + 1])
        factor = factor * 0.9 if rolling >= -300.0 else factor / 0.9
        assert got == pytest.approx(factor)


def test_sigma_annealing_rejects_other_models():
    from stable_baselines3 import PPO

    with pytest.raises(TypeError, match="PopulationES, ZerothOrder"):
        PPO("MlpPolicy", "Pendulum-v1", n_steps=64, batch_size=64).learn(64, callback=SigmaAnnealingCallback())


def test_zeroth_order_logs_learning_rate_schedule():
    model = ZerothOrder("MlpPolicy", ENV_ID, learning_rate=lambda progress: 0.01 * progress, seed=0)
    record = Recorder()
    model.learn(2_000, callback=record)
    assert record.learning_rates[0] == pytest.approx(0.01)
    assert record.learning_rates == sorted(record.learning_rates, reverse=True)


def test_sigma_annealing_on_the_best_candidate(annealed_algo):
    """reward="best" anneals on the iteration's best candidate return: for ZerothOrder with one direction max(R+, R-)."""
    seen = []

    class Best(BaseCallback):
        def _on_step(self) -> bool:
            return True

        def _on_rollout_end(self) -> None:
            seen.append((self.model.last_best_return, self.logger.name_to_value["train/candidate_return_best"]))

    model = make_model(annealed_algo, seed=0, sigma=0.5)
    annealing = SigmaAnnealingCallback(window=2, decay=0.5, target=1e9, reward="best")
    model.learn(2_000, callback=[annealing, Best()])
    assert len(seen) == model.iteration >= 2 and all(best == logged for best, logged in seen)
    assert list(annealing.rewards) == [best for best, _ in seen[-2:]]  # the window holds the best returns
    assert model.sigma_factor == 1.0  # never reached: sigma grew and stayed at the bound
