"""The options of ZerothOrder and PopulationES: each does what its docstring says, is off-able, keeps runs reproducible."""

from __future__ import annotations

import itertools
import math

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.logger import configure
from stable_baselines3.common.vec_env import VecNormalize

from sb3_gradfree import PopulationES, SigmaAnnealingCallback, ZerothOrder
from sb3_gradfree.common.fitness import shape_fitness
from sb3_gradfree.engine import GaussianCandidates
from tests.conftest import ANNEALED_ALGOS, ENV_ID, Recorder, make_model
from tests.test_backends import BACKENDS, train

#: every option on (each algorithm's own ones included), small enough for a test
ALL_OPTIONS = {
    ZerothOrder: dict(
        n_directions=3,
        top_k=2,
        normalize_step=True,
        fitness_shaping="centered_ranks",
        learning_rate=0.5,
        common_random_numbers=True,
        noise_correlation=0.5,
        weight_decay=1e-3,
        reward_offset=-0.5,
        policy_kwargs=dict(normalize_obs=True),
    ),
    PopulationES: dict(
        n_perturbations=3,
        elitism=True,
        top_k=2,
        common_random_numbers=True,
        noise_correlation=0.5,
        weight_decay=1e-3,
        reward_offset=-0.5,
        policy_kwargs=dict(normalize_obs=True),
    ),
}


@pytest.fixture(params=ANNEALED_ALGOS, ids=lambda algo: algo.__name__)
def algo(request):
    """This module tests the options of the seminar report's algorithms (those SigmaAnnealingCallback works with)."""
    return request.param


def plain(algo, **kwargs):
    """A model with every option off (the seminar-report preset), then ``kwargs``: each test turns on what it tests. It has
    a logger, so that ``_update`` can be called directly."""
    model = algo.from_preset("seminar-report", ENV_ID, **{"seed": 0, **kwargs})
    model.set_logger(configure(None, []))
    return model


class NoiseRecorder(Recorder):
    """Also records each iteration's standard-normal noise (the AR(1) state the model keeps)."""

    def __init__(self) -> None:
        super().__init__()
        self.noises: list[np.ndarray] = []

    def _on_rollout_end(self) -> None:
        super()._on_rollout_end()
        self.noises.append(self.locals["candidates"].standard_noise().copy())


def tell(model, theta: np.ndarray, deltas: np.ndarray, returns: np.ndarray) -> tuple[np.ndarray, float]:
    """The model's update for candidates with the given centre and perturbations (its own candidate layout)."""
    layout = model._ask(model.policy.parameters_vector())
    candidates = GaussianCandidates(theta, 1.0, 0, 0, len(deltas), layout.rows, layout.signs, deltas)
    update = model._tell(candidates, returns)
    return update.theta, update.reward


# ------------------------------------------------------------------------------------------------ all options
def test_all_options_give_the_same_theta_on_every_backend(algo):
    models = {backend: train(algo, backend, **ALL_OPTIONS[algo]) for backend in BACKENDS}
    reference = models["sequential"]
    assert reference.iteration >= 2
    for backend, model in models.items():
        assert model.policy.parameters_vector().tobytes() == reference.policy.parameters_vector().tobytes(), backend
        assert model.policy.obs_mean.numpy().tobytes() == reference.policy.obs_mean.numpy().tobytes(), backend


def test_all_options_survive_save_load(algo, tmp_path):
    """The AR(1) state and the observation statistics are saved: training on after load is training on."""
    original = make_model(algo, seed=0, **ALL_OPTIONS[algo]).learn(2_000)
    original.save(tmp_path / "model.zip")
    loaded = algo.load(tmp_path / "model.zip", env=gym.make(ENV_ID))
    assert loaded.noise_state is not None
    np.testing.assert_array_equal(loaded.noise_state, original.noise_state)
    np.testing.assert_array_equal(loaded.policy.obs_var.numpy(), original.policy.obs_var.numpy())
    for model in (original, loaded):
        model.learn(2_000, reset_num_timesteps=False)
    np.testing.assert_array_equal(original.policy.parameters_vector(), loaded.policy.parameters_vector())


def test_options_off_are_the_seed_algorithm(algo):
    """With every option off (the seminar-report preset), nothing else is evaluated and the update is the report's."""
    model = algo.from_preset("seminar-report", ENV_ID, seed=0)
    assert model.n_candidates == (2 if algo is ZerothOrder else 10)
    assert not model.evaluates_center and not model.policy.normalize_obs
    record = Recorder()
    model.learn(1_000, callback=record)
    assert math.isnan(model.last_center_return)


# ------------------------------------------------------------------------------------------------ observation normalisation
def test_obs_statistics_count_every_training_step_and_stay_frozen_outside_learn(algo, tmp_path):
    model = make_model(algo, seed=1, policy_kwargs=dict(normalize_obs=True)).learn(2_000)
    assert float(model.policy.obs_count) == pytest.approx(model.num_timesteps + 1e-4)
    assert not np.allclose(model.policy.obs_var.numpy(), 1.0)
    frozen = model.policy.state_dict()
    evaluate_policy(model, model.get_env(), n_eval_episodes=2)
    for name, value in model.policy.state_dict().items():
        assert value.equal(frozen[name]), name
    model.save(tmp_path / "model.zip")
    loaded = algo.load(tmp_path / "model.zip")
    obs = np.stack([gym.make(ENV_ID).observation_space.sample() for _ in range(16)])
    np.testing.assert_array_equal(loaded.predict(obs)[0], model.predict(obs)[0])


def test_normalized_predict_matches_the_engine():
    """The torch policy and the engine (numpy forward on normalised observations) act the same."""
    model = make_model(PopulationES, seed=3, policy_kwargs=dict(normalize_obs=True))
    model.learn(2_000)
    obs = np.stack([gym.make(ENV_ID).observation_space.sample() for _ in range(64)])
    forward = model.policy.batched_forward()
    params = np.repeat(model.policy.parameters_vector()[None], len(obs), axis=0)
    normalization = model.policy.obs_normalization(update=False)
    assert normalization is not None
    np.testing.assert_allclose(forward(normalization(obs), forward.bind(params)), model.predict(obs)[0], atol=1e-5)


def test_obs_normalization_twice_is_refused(algo):
    env = VecNormalize(make_vec_env(ENV_ID, n_envs=1))
    with pytest.raises(ValueError, match="normalised twice"):
        make_model(algo, env=env, policy_kwargs=dict(normalize_obs=True))
    make_model(algo, env=VecNormalize(make_vec_env(ENV_ID, n_envs=1), norm_obs=False), policy_kwargs=dict(normalize_obs=True))


# ------------------------------------------------------------------------------------------------ common random numbers
def test_common_random_numbers_give_every_candidate_the_same_episodes():
    """theta as an elitist candidate and as the n_center_episodes centre: same parameters, same seeds, same return."""
    model = plain(PopulationES, seed=2, n_perturbations=2, elitism=True, n_center_episodes=1, common_random_numbers=True)
    task = model._iteration_task(model._ask(model.policy.parameters_vector()))
    seeds = task.seeds_of(np.arange(task.n_jobs))
    assert len(set(seeds.tolist())) == 1
    returns = model._evaluate(task).per_candidate(task)
    assert returns[2, 0] == returns[3, 0]  # elitist theta == centre
    assert returns[0, 0] != returns[1, 0]
    other = plain(PopulationES, seed=2, n_perturbations=2)
    independent = other._iteration_task(other._ask(task.candidates.center))
    assert len(set(independent.seeds_of(np.arange(independent.n_jobs)).tolist())) == 2


# ------------------------------------------------------------------------------------------------ PopulationES elitism, top-k
def test_elitism_keeps_theta_unless_a_candidate_beats_it():
    model = plain(PopulationES, n_perturbations=3, elitism=True)
    theta, deltas = np.zeros(4, dtype=np.float32), np.eye(3, 4, dtype=np.float32)
    kept, reward = tell(model, theta, deltas, np.array([1.0, 2.0, 3.0, 3.0]))
    np.testing.assert_array_equal(kept, theta)
    assert reward == 3.0
    moved, reward = tell(model, theta, deltas, np.array([1.0, 5.0, 3.0, 3.0]))
    np.testing.assert_array_equal(moved, deltas[1])
    assert reward == 5.0


def test_elitism_re_evaluates_theta_every_iteration():
    model = plain(PopulationES, sigma=0.1, n_perturbations=2, elitism=True)
    assert model.evaluates_center
    centre_returns = []

    class Centre(Recorder):
        def _on_rollout_end(self) -> None:
            centre_returns.append(self.model.last_center_return)

    model.learn(3_000, callback=Centre())
    assert len(set(centre_returns)) == len(centre_returns) > 2  # fresh episodes each time, even for a kept theta


def test_top_k_moves_by_the_mean_of_the_best_k():
    model = plain(PopulationES, n_perturbations=4, top_k=2)
    theta, deltas = np.ones(4, dtype=np.float32), np.eye(4, dtype=np.float32)
    new_theta, reward = tell(model, theta, deltas, np.array([0.0, 9.0, 1.0, 7.0]))
    np.testing.assert_array_equal(new_theta, theta + 0.5 * (deltas[1] + deltas[3]))
    assert reward == 9.0


# ------------------------------------------------------------------------------------------------ ZerothOrder (BRS / ARS)
def test_centered_ranks():
    np.testing.assert_allclose(shape_fitness(np.array([10.0, -3.0, 4.0]), "centered_ranks"), [0.5, -0.5, 0.0])
    np.testing.assert_array_equal(shape_fitness(np.array([10.0, -3.0]), "none"), [10.0, -3.0])


@pytest.mark.parametrize("options", [dict(fitness_shaping="centered_ranks"), dict(normalize_step=True)])
def test_shaped_steps_ignore_the_scale_of_the_returns(options):
    """Centred ranks are invariant to increasing maps of the returns, the ARS step to their scale."""
    model = plain(ZerothOrder, n_directions=3, **options)
    theta, deltas = np.zeros(5, dtype=np.float32), np.random.default_rng(0).standard_normal((3, 5)).astype(np.float32)
    returns = np.array([3.0, -1.0, 0.5, 2.0, -4.0, 1.0])
    step, _ = tell(model, theta, deltas, returns)
    scaled, _ = tell(model, theta, deltas, 10.0 * returns)
    np.testing.assert_allclose(step, scaled, rtol=1e-6)
    assert np.abs(step).sum() > 0


def test_top_k_uses_the_best_directions_only():
    model = plain(ZerothOrder, learning_rate=1.0, n_directions=3, top_k=1)
    theta, deltas = np.zeros(3, dtype=np.float32), np.eye(3, dtype=np.float32)
    new_theta, reward = tell(model, theta, deltas, np.array([1.0, 0.0, -5.0, 8.0, 2.0, 2.0]))
    np.testing.assert_allclose(new_theta, [0.0, 0.5 * (-13.0), 0.0])  # direction 1: max(R+, R-) = 8
    assert reward == pytest.approx(8.0 / 6)


def test_one_direction_is_the_seed_update():
    model = plain(ZerothOrder, learning_rate=0.01)
    theta, deltas = np.ones(3, dtype=np.float32), np.array([[0.1, -0.2, 0.3]], dtype=np.float32)
    new_theta, reward = tell(model, theta, deltas, np.array([5.0, 1.0]))
    np.testing.assert_array_equal(new_theta, (theta + 0.01 * (0.5 * (5.0 - 1.0) * deltas[0])).astype(np.float32))
    assert reward == 3.0


@pytest.mark.parametrize(
    "name, value, message",
    [
        ("top_k", 4, "top_k must be <= n_directions=3"),
        ("top_k", 0, "top_k must be an int >= 1"),
        ("fitness_shaping", "ranks", "fitness_shaping must be one of 'none', 'centered_ranks'"),
        ("normalize_step", 1, "normalize_step must be True or False"),
    ],
)
def test_bad_zeroth_order_options(name, value, message):
    with pytest.raises(ValueError, match=message):
        plain(ZerothOrder, n_directions=3, **{name: value})


@pytest.mark.parametrize(
    "name, value, message",
    [
        ("top_k", 11, "top_k must be <= n_perturbations=10"),
        ("top_k", 0, "top_k must be an int >= 1"),
        ("elitism", "yes", "elitism must be True or False"),
    ],
)
def test_bad_population_es_options(name, value, message):
    with pytest.raises(ValueError, match=message):
        plain(PopulationES, n_perturbations=10, **{name: value})


@pytest.mark.parametrize(
    "name, value, message",
    [
        ("noise_correlation", 1.0, r"noise_correlation must be a number in \[0, 1\)"),
        ("noise_correlation", -0.1, r"noise_correlation must be a number in \[0, 1\)"),
        ("weight_decay", 1.5, r"weight_decay must be a number in \[0, 1\)"),
        ("reward_offset", math.nan, "reward_offset must be a finite number"),
        ("common_random_numbers", "no", "common_random_numbers must be True or False"),
        ("policy_kwargs", dict(normalize_obs="yes"), "normalize_obs must be True or False"),
        ("policy_kwargs", dict(clip_obs=0), "clip_obs must be a number > 0"),
    ],
)
def test_bad_shared_options(algo, name, value, message):
    with pytest.raises(ValueError, match=message):
        plain(algo, **{name: value})


# ------------------------------------------------------------------------------------------------ AR(1) noise, weight decay
def test_autocorrelated_noise_has_the_asked_correlation_and_unit_variance():
    model = plain(ZerothOrder, sigma=0.1, noise_correlation=0.8)
    record = NoiseRecorder()
    model.learn(4_000, callback=record)
    noises = np.concatenate(record.noises)
    assert len(noises) >= 5
    correlations = [np.corrcoef(a, b)[0, 1] for a, b in itertools.pairwise(noises)]
    assert np.mean(correlations) == pytest.approx(0.8, abs=0.05)
    assert noises[1:].var() == pytest.approx(1.0, abs=0.1)
    independent = NoiseRecorder()
    plain(ZerothOrder, sigma=0.1).learn(4_000, callback=independent)
    np.testing.assert_array_equal(independent.noises[0], record.noises[0])  # the chain starts from the same noise
    assert abs(np.corrcoef(independent.noises[0][0], independent.noises[1][0])[0, 1]) < 0.1


def test_weight_decay_shrinks_the_updated_theta(algo):
    undecayed, decayed = (make_model(algo, seed=4, weight_decay=wd) for wd in (0.0, 0.1))
    undecayed.learn(1)
    decayed.learn(1)
    assert undecayed.iteration == decayed.iteration == 1
    expected = (0.9 * undecayed.policy.parameters_vector()).astype(np.float32)
    np.testing.assert_array_equal(decayed.policy.parameters_vector(), expected)


class FirstIteration(BaseCallback):
    """The first iteration's mean candidate return (the training objective) and the episodes the callbacks saw."""

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        if not hasattr(self, "objective"):
            self.objective = self.logger.name_to_value["train/candidate_return_mean"]
            self.episodes = [(info["r"], info["l"]) for info in self.model.ep_info_buffer]


def test_reward_offset_shifts_the_objective_by_the_episode_lengths_only(algo):
    runs = {}
    for offset in (0.0, -1.0):
        model, record = make_model(algo, seed=6, n_eval_episodes=2, reward_offset=offset), FirstIteration()
        model.learn(1, callback=record)
        runs[offset] = (model, record)
    (plain_model, plain_record), (offset_model, offset_record) = runs[0.0], runs[-1.0]
    assert offset_record.episodes == plain_record.episodes  # the same episodes, with the env's own rewards
    n_jobs = len(plain_record.episodes)
    assert offset_record.objective == pytest.approx(plain_record.objective - plain_model.num_timesteps / n_jobs)
    if algo is ZerothOrder:  # its step weighs R+ - R-, which the lengths change (PopulationES's argmax may not)
        assert not np.array_equal(plain_model.policy.parameters_vector(), offset_model.policy.parameters_vector())


# ------------------------------------------------------------------------------------------------ annealing on the centre
def test_annealing_on_the_centre_return(algo):
    kwargs = dict(elitism=True) if algo is PopulationES else dict(n_center_episodes=1)
    model = plain(algo, sigma=0.1, **kwargs)
    centre = []

    class Centre(Recorder):
        def _on_rollout_end(self) -> None:
            super()._on_rollout_end()
            centre.append(self.model.last_center_return)

    record = Centre()
    target = -1e9  # always reached: sigma shrinks every iteration
    model.learn(2_000, callback=[SigmaAnnealingCallback(decay=0.5, target=target, reward="center"), record])
    assert len(centre) == model.iteration >= 2 and all(np.isfinite(centre))
    assert model.sigma_factor == pytest.approx(max(0.5**model.iteration, 0.05))
    with pytest.raises(ValueError, match='reward="center"'):
        plain(algo).learn(100, callback=SigmaAnnealingCallback(reward="center"))
