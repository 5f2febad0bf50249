"""TensorBoard: the event file holds the documented tags."""

from __future__ import annotations

import glob

from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_gradfree import SigmaAnnealingCallback
from tests.conftest import make_model

COMMON_TAGS = {
    "rollout/ep_rew_mean",
    "rollout/ep_len_mean",
    "train/sigma",
    "train/iterations",
    "train/iteration_reward",
    "train/candidate_return_best",
    "train/candidate_return_mean",
    "train/candidate_return_std",
    "train/center_return",
    "time/fps",
    "engine/worker_restarts",
}
#: each algorithm's own keys
OWN_TAGS = {
    "ZerothOrder": {"train/learning_rate", "train/sigma_rolling_reward"},
    "PopulationES": {"train/sigma_rolling_reward"},
    "CEM": {"train/extra_noise"},
    "PGPE": {"train/learning_rate", "train/speed"},
}


def test_tensorboard_tags(algo, tmp_path):
    model = make_model(algo, seed=0, tensorboard_log=str(tmp_path), n_center_episodes=1)
    callback = SigmaAnnealingCallback() if algo.supports_sigma_annealing else None
    model.learn(2_000, tb_log_name="run", callback=callback)
    (event_file,) = glob.glob(str(tmp_path / "run_1" / "events.out.tfevents.*"))
    accumulator = EventAccumulator(event_file)
    accumulator.Reload()
    tags = set(accumulator.Tags()["scalars"])
    expected = COMMON_TAGS | OWN_TAGS.get(algo.__name__, set())
    assert expected <= tags
    sigma_events = accumulator.Scalars("train/sigma")
    assert len(sigma_events) == model.iteration
    assert sigma_events[-1].step == model.num_timesteps


def test_default_run_name_is_the_algorithm(algo, tmp_path):
    make_model(algo, seed=0, tensorboard_log=str(tmp_path)).learn(500)
    assert glob.glob(str(tmp_path / f"{algo.__name__}_1" / "events.out.tfevents.*"))
