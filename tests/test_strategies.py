"""The search strategies' own updates (CEM, PGPE with ClipUp, CMA-ES through pycma), the candidate seam they share,
and the algorithm registry: saved zips name their algorithm."""

from __future__ import annotations

import pickle

import cma
import numpy as np
import pytest
from stable_baselines3.common.callbacks import BaseCallback

from sb3_gradfree import ALGORITHMS, CEM, CMAES, PGPE, PopulationES, SigmaAnnealingCallback, ZerothOrder
from sb3_gradfree.cli import main
from sb3_gradfree.cmaes.cmaes import SCORE_WINDOW, SeededNormal
from sb3_gradfree.common.fitness import elite_weights
from sb3_gradfree.engine import ExplicitCandidates, GaussianCandidates
from sb3_gradfree.pgpe.pgpe import clipup_velocity
from tests.conftest import ALGOS, ENV_ID, make_model
from tests.test_backends import train


def gaussian(center: np.ndarray, noise: np.ndarray, sigma, rows, signs) -> GaussianCandidates:
    return GaussianCandidates(
        center, sigma, 0, 0, len(noise), np.asarray(rows), np.asarray(signs, dtype=np.float32), noise.astype(np.float32)
    )


# ------------------------------------------------------------------------------------------------ the seam
def test_gaussian_candidates_are_seed_sized_on_the_wire():
    model = make_model(PopulationES, seed=0, n_perturbations=64)
    candidates = model._ask(model.policy.parameters_vector())
    candidates.params(np.arange(candidates.n_candidates))  # caches the (64, n_params) perturbations
    message = pickle.dumps(candidates)
    assert len(message) < 2 * candidates.center.nbytes  # theta and a few integers, not the perturbations
    again = pickle.loads(message)
    np.testing.assert_array_equal(again.params(np.arange(64)), candidates.params(np.arange(64)))


def test_explicit_candidates_send_their_matrix():
    model = make_model(CMAES, seed=0, n_perturbations=8)
    candidates = model._ask(model.policy.parameters_vector())
    assert isinstance(candidates, ExplicitCandidates)
    assert candidates.matrix.shape == (8, model.policy.n_params) and candidates.matrix.dtype == np.float32
    assert len(pickle.dumps(candidates)) < candidates.matrix.nbytes + candidates.center.nbytes + 1024  # + pickle's own
    with_center = candidates.with_center()
    np.testing.assert_array_equal(with_center.params(np.array([8])), candidates.center[None])
    assert with_center.center_candidates().tolist() == [8]


# ------------------------------------------------------------------------------------------------ CEM
def test_cem_refits_to_the_elites():
    model = CEM("MlpPolicy", ENV_ID, n_perturbations=4, top_k=2, extra_noise=0.25, sigma=1.0)
    center, noise = np.zeros(3, dtype=np.float32), np.array([[1, 0, 0], [0, 2, 0], [0, 0, 3], [1, 1, 1]], dtype=float)
    candidates = gaussian(center, noise, np.ones(3), [0, 1, 2, 3], [1, 1, 1, 1])
    update = model._tell(candidates, np.array([5.0, -1.0, 0.0, 7.0]))  # elites: candidates 3 and 0
    np.testing.assert_allclose(update.theta, [1.0, 0.5, 0.5])
    np.testing.assert_allclose(model.search_std, np.sqrt(np.array([0.0, 0.25, 0.25]) + 0.25))
    assert update.reward == 6.0 and update.logs["extra_noise"] == 0.25


def test_cem_log_weights_pull_the_refit_toward_the_best_elite():
    model = CEM("MlpPolicy", ENV_ID, n_perturbations=4, top_k=2, extra_noise=0.25, sigma=1.0, elite_weights="log")
    center, noise = np.zeros(3, dtype=np.float32), np.array([[1, 0, 0], [0, 2, 0], [0, 0, 3], [1, 1, 1]], dtype=float)
    candidates = gaussian(center, noise, np.ones(3), [0, 1, 2, 3], [1, 1, 1, 1])
    update = model._tell(candidates, np.array([5.0, -1.0, 0.0, 7.0]))  # elites: candidate 3, then candidate 0
    best, second = np.log(2.5), np.log(2.5) - np.log(2.0)
    w = best / (best + second)  # the best elite's weight, 0.80
    np.testing.assert_allclose(update.theta, [1.0, w, w], rtol=1e-6)
    np.testing.assert_allclose(model.search_std, np.sqrt(np.array([0.0, w * (1 - w), w * (1 - w)]) + 0.25))
    assert update.reward == 6.0  # the iteration reward stays the elites' plain mean


def test_elite_weights_sum_to_one_and_fall_with_rank():
    np.testing.assert_array_equal(elite_weights(4, "equal"), [0.25] * 4)
    weights = elite_weights(6, "log")
    assert weights.sum() == pytest.approx(1.0) and (np.diff(weights) < 0).all() and weights[-1] > 0
    with pytest.raises(ValueError, match="elite_weights must be one of 'equal', 'log', got 'ranks'"):
        CEM("MlpPolicy", ENV_ID, elite_weights="ranks")


def test_cem_needs_two_elites():
    with pytest.raises(ValueError, match="top_k must be an int >= 2"):
        CEM("MlpPolicy", ENV_ID, n_perturbations=4, top_k=1)
    with pytest.raises(ValueError, match="top_k must be <= n_perturbations=4"):
        CEM("MlpPolicy", ENV_ID, n_perturbations=4, top_k=5)


@pytest.mark.parametrize(
    ("algo", "old", "new"),
    [
        (ZerothOrder, {"top_directions": 2}, {"top_k": 2}),
        (CEM, {"n_perturbations": 16, "elite_fraction": 0.396}, {"top_k": 6}),
    ],
)
def test_the_old_names_of_the_best_k_still_work_with_a_warning(algo, old, new, tmp_path):
    """One name for "how many of the best" (top_k): the old names are accepted with a DeprecationWarning, silently
    in presets, and a zip saved with an old name loads under the new one."""
    with pytest.warns(DeprecationWarning, match=f"renamed parameters {next(iter(set(old) - {'n_perturbations'}))} -> top_k"):
        model = algo("MlpPolicy", ENV_ID, **old)
    assert all(getattr(model, name) == value for name, value in new.items())
    with pytest.raises(TypeError, match="pass top_k only"):
        algo("MlpPolicy", ENV_ID, **old, top_k=2)
    model.save(tmp_path / "model.zip")  # a zip of the version before the rename: the old attribute instead
    model.__dict__.pop("top_k")
    model.__dict__.update({name: value for name, value in old.items()})
    model.save(tmp_path / "old.zip")
    assert algo.load(tmp_path / "old.zip").top_k == new["top_k"]


def test_cem_extra_noise_may_be_a_schedule():
    model = make_model(CEM, seed=0, extra_noise=lambda progress: 0.01 * progress).learn(2_000)
    assert 0 < model.last_update.logs["extra_noise"] < 0.01
    with pytest.raises(ValueError, match="extra_noise must be a finite number >= 0"):
        CEM("MlpPolicy", ENV_ID, extra_noise=-1.0)


# ------------------------------------------------------------------------------------------------ PGPE
def test_clipup_normalises_the_step_and_clips_the_speed():
    velocity = clipup_velocity(np.zeros(2), np.array([30.0, 40.0]), step_size=0.1, momentum=0.9, max_speed=1.0)
    np.testing.assert_allclose(velocity, [0.06, 0.08])  # |step| = step_size, whatever |gradient|
    fast = clipup_velocity(np.array([10.0, 0.0]), np.array([1.0, 0.0]), step_size=0.1, momentum=0.9, max_speed=1.0)
    np.testing.assert_allclose(fast, [1.0, 0.0])


def test_pgpe_moves_toward_the_better_side_and_learns_sigma():
    model = PGPE(
        "MlpPolicy",
        ENV_ID,
        n_directions=2,
        sigma=1.0,
        learning_rate=0.1,
        stdev_learning_rate=0.1,
        stdev_max_change=None,
        fitness_shaping="none",
    )
    n = model.policy.n_params
    noise = np.zeros((2, n))
    noise[0, 0], noise[1, 1] = 2.0, 0.5  # direction 0 is wide along parameter 0, direction 1 narrow along 1
    candidates = gaussian(np.zeros(n, dtype=np.float32), noise, model.search_std, [0, 0, 1, 1], [1, -1, 1, -1])
    update = model._tell(candidates, np.array([3.0, 1.0, 0.0, 0.0]))  # + side of direction 0 is better
    assert update.theta[0] > 0 and np.count_nonzero(update.theta) == 1
    assert np.linalg.norm(model.velocity) == pytest.approx(0.1)  # ClipUp: one step of step_size from rest
    # g_s = mean_k (mean of pair k - mean of all) * (eps_k^2 - s^2) / s, with pair means 2 and 0 around 1:
    # parameter 0: (1 * 3 + (-1) * (-1)) / 2 = 2; parameter 1: (1 * (-1) + (-1) * (-0.75)) / 2 = -0.125; others 0
    np.testing.assert_allclose(model.search_std[:3], [1.0 + 0.1 * 2.0, 1.0 - 0.1 * 0.125, 1.0])


def test_pgpe_sigma_change_is_limited():
    model = make_model(PGPE, seed=0, n_directions=4, stdev_max_change=0.01, stdev_learning_rate=10.0).learn(1_000)
    ratio = model.search_std / 0.1
    assert model.iteration >= 1
    assert np.all(ratio <= 1.01**model.iteration + 1e-6) and np.all(ratio >= 0.99**model.iteration - 1e-6)
    assert np.abs(ratio - 1).max() > 0.005  # the limit was reached, not the gradient


# ------------------------------------------------------------------------------------------------ CMA-ES
def test_cmaes_drives_pycma_as_pycma_would():
    model = make_model(CMAES, seed=3, n_perturbations=6)
    x0 = model.policy.parameters_vector()
    reference = cma.CMAEvolutionStrategy(
        x0, 0.1, {"popsize": 6, "CMA_diagonal": model.separable, "verbose": -9, "seed": np.nan, "randn": SeededNormal(3)}
    )
    for iteration in range(3):
        candidates = model._ask(model.policy.parameters_vector())
        solutions = reference.ask()
        np.testing.assert_array_equal(candidates.matrix, np.asarray(solutions, dtype=np.float32))
        returns = -np.arange(6.0) * (iteration + 1)
        update = model._tell(candidates, returns)
        reference.tell(solutions, list(-returns))
        np.testing.assert_array_equal(update.theta, np.asarray(reference.mean, dtype=np.float32))
        model.policy.load_parameters_vector(update.theta)


def test_cmaes_options_are_checked():
    with pytest.raises(ValueError, match=r"cma_options \['not_an_option'\] are not pycma options"):
        CMAES("MlpPolicy", ENV_ID, cma_options={"not_an_option": 1})
    with pytest.raises(ValueError, match="set by CMAES itself"):
        CMAES("MlpPolicy", ENV_ID, cma_options={"popsize": 10})
    assert CMAES("MlpPolicy", ENV_ID, cma_options={"CMA_elitist": True}).strategy.opts["CMA_elitist"] is True


def tell_bests(model, bests):
    """One iteration per best return: candidate returns up to it, told for what the model asked."""
    for best in bests:
        candidates = model._ask(model.policy.parameters_vector())
        returns = best - np.linspace(2.0, 0.0, candidates.n_candidates)
        update = model._tell(candidates, returns)
        model.policy.load_parameters_vector(update.theta)
    return update


def test_cmaes_restarts_a_stalled_run_with_more_candidates_and_keeps_the_better_run():
    model = make_model(CMAES, seed=0, n_perturbations=6, restarts=2, restart_patience=2, restart_popsize_factor=2.0)
    x0 = model.policy.parameters_vector()
    update = tell_bests(model, [5.0, 3.0])
    assert model.restarts_done == 0 and update.logs["restarts"] == 0
    stalled = model.strategy
    update = tell_bests(model, [4.0])  # two iterations without a reward above 5: a new run, 12 candidates
    stalled_mean = np.asarray(stalled.mean, dtype=np.float32)
    assert model.strategy is not stalled and model.restarts_done == 1 and update.logs["restarts"] == 1
    assert model.n_candidates == 12 and model.incumbent[0] == 4.0  # scored by its mean reward, (5 + 3 + 4) / 3
    np.testing.assert_array_equal(update.theta, stalled_mean)  # the new run has no score yet
    candidates = model._ask(model.policy.parameters_vector())
    assert candidates.matrix.shape == (12, len(x0)) and model.incumbent is not None  # not taken as theta set from outside
    assert np.abs(candidates.matrix.mean(axis=0) - x0).max() < np.abs(candidates.matrix.mean(axis=0) - stalled_mean).max()
    model._tell(candidates, np.full(12, 9.0))
    update = tell_bests(model, [9.0 + i for i in range(1, SCORE_WINDOW - 1)])
    np.testing.assert_array_equal(update.theta, stalled_mean)  # 19 iterations: still no score
    update = tell_bests(model, [3.0])  # 20 iterations, a mean reward above 4: theta is the new run's mean
    np.testing.assert_array_equal(update.theta, np.asarray(model.strategy.mean, dtype=np.float32))
    update = tell_bests(model, [0.0])  # its second stall: it is kept, with 24 candidates (6 * 2 ** 2), not 12 * 2
    assert model.restarts_done == 2 and model.n_candidates == 24 and model.incumbent[0] > 4.0
    tell_bests(model, [100.0, 1.0, 1.0, 1.0])  # no restart left
    assert model.restarts_done == 2 and model.n_candidates == 24


def test_cmaes_restarts_on_pycmas_criteria_but_not_at_a_return_cap():
    capped = make_model(CMAES, seed=0, n_perturbations=8, restarts=1)
    for _ in range(5):
        candidates = capped._ask(capped.policy.parameters_vector())
        capped._tell(candidates, np.array([500.0] * 7 + [480.0]))  # pycma's tolflatfitness holds: not a stall
    assert capped.restarts_done == 0
    tolx = make_model(CMAES, seed=0, n_perturbations=8, restarts=1, cma_options={"tolx": 1e9})
    tell_bests(tolx, [1.0])  # pycma's tolx holds at once
    assert tolx.restarts_done == 1 and tolx.n_candidates == 16


def test_cmaes_restarts_survive_save_and_load(tmp_path):
    model = make_model(CMAES, seed=0, n_perturbations=6, restarts=2, restart_patience=1)
    model.learn(3_000)
    assert model.restarts_done >= 1 and model.incumbent is not None
    model.save(tmp_path / "cmaes.zip")
    loaded = CMAES.load(tmp_path / "cmaes.zip", env=model.get_env())
    for name in ("restarts_done", "run_best", "stalled_iterations", "recent_rewards", "n_candidates"):
        assert getattr(loaded, name) == getattr(model, name), name
    np.testing.assert_array_equal(loaded.incumbent[1], model.incumbent[1])
    np.testing.assert_array_equal(loaded.start_theta, model.start_theta)
    for trained in (model, loaded):
        trained.learn(1_000, reset_num_timesteps=False)
    np.testing.assert_array_equal(loaded.policy.parameters_vector(), model.policy.parameters_vector())


def test_cmaes_restarts_from_theta_set_from_outside():
    model = make_model(CMAES, seed=0, n_perturbations=6, restarts=2, restart_patience=1)
    tell_bests(model, [5.0, 4.0])
    assert model.restarts_done == 1 and model.incumbent is not None
    model.policy.load_parameters_vector(np.full(model.policy.n_params, 5.0, dtype=np.float32))
    candidates = model._ask(model.policy.parameters_vector())
    assert model.incumbent is None and abs(candidates.matrix.mean() - 5.0) < 0.5
    model.policy.load_parameters_vector(model._tell(candidates, np.arange(12.0)).theta)
    tell_bests(model, [1.0])  # a stall: the new run starts where theta was set
    assert model.restarts_done == 2 and abs(model._ask(model.policy.parameters_vector()).matrix.mean() - 5.0) < 0.5


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"restarts": -1}, "restarts must be an int >= 0, got -1"),
        ({"restart_patience": 0}, "restart_patience must be an int >= 1, got 0"),
        ({"restart_popsize_factor": 0.5}, "restart_popsize_factor must be a finite number >= 1, got 0.5"),
        ({"restart_popsize_factor": True}, "restart_popsize_factor must be a finite number >= 1, got True"),
    ],
)
def test_cmaes_restart_settings_are_checked(kwargs, message):
    with pytest.raises(ValueError, match=message):
        CMAES("MlpPolicy", ENV_ID, **kwargs)


# ------------------------------------------------------------------------------------------------ adaptive sigma
@pytest.mark.parametrize("algo", [algo for algo in ALGOS if not algo.supports_sigma_annealing], ids=lambda algo: algo.__name__)
def test_sigma_annealing_is_refused_where_the_algorithm_adapts_sigma(algo):
    with pytest.raises(TypeError, match=r"works with PopulationES, ZerothOrder models, got .*adapts"):
        make_model(algo, seed=0).learn(100, callback=SigmaAnnealingCallback())
    with pytest.raises(TypeError, match="no Schedule"):
        algo("MlpPolicy", ENV_ID, sigma=lambda progress: 0.1)


# ------------------------------------------------------------------------------------------------ the registry
def test_a_zip_loads_only_with_its_own_class(tmp_path):
    path = tmp_path / "pes.zip"
    make_model(PopulationES, seed=0).save(path)
    with pytest.raises(ValueError, match="holds a PopulationES model, not a ZerothOrder one"):
        ZerothOrder.load(path)
    with pytest.raises(ValueError, match="holds a PopulationES model"):
        ZerothOrder.load(tmp_path / "pes")  # SB3 adds the suffix
    assert isinstance(PopulationES.load(path), PopulationES)


@pytest.mark.parametrize("name", list(ALGORITHMS))
def test_cli_finds_the_class_of_a_saved_model(tmp_path, capsys, name):
    path = tmp_path / "model.zip"
    make_model(ALGORITHMS[name], seed=0).save(path)
    main(["evaluate", str(path), "--episodes", "2"])
    assert "evaluation over 2 episodes" in capsys.readouterr().out
    if name != "population_es":
        with pytest.raises(SystemExit, match="not a PopulationES one"):
            main(["evaluate", str(path), "--algo", "population_es", "--episodes", "1"])


def test_cmaes_runs_an_abandoned_iteration_again_with_the_same_candidates():
    class StopSoon(BaseCallback):
        def _on_step(self) -> bool:
            return self.n_calls < 50

    undisturbed, stopped = make_model(CMAES, seed=0), make_model(CMAES, seed=0)
    undisturbed.learn(1).learn(1, reset_num_timesteps=False)
    stopped.learn(1).learn(10_000, callback=StopSoon(), reset_num_timesteps=False)
    assert stopped.iteration == 1 and stopped.asked is not None
    stopped.learn(1, reset_num_timesteps=False)
    assert stopped.iteration == undisturbed.iteration == 2
    np.testing.assert_array_equal(stopped.policy.parameters_vector(), undisturbed.policy.parameters_vector())


def test_cmaes_follows_theta_set_from_outside_and_reseeds():
    model = make_model(CMAES, seed=0)
    model.policy.load_parameters_vector(np.full(model.policy.n_params, 5.0, dtype=np.float32))
    candidates = model._ask(model.policy.parameters_vector())
    assert abs(candidates.matrix.mean() - 5.0) < 0.5
    first, second = make_model(CMAES, seed=None), make_model(CMAES, seed=None)
    for model in (first, second):
        model.policy.load_parameters_vector(np.zeros(model.policy.n_params, dtype=np.float32))
        model.set_random_seed(0)
    np.testing.assert_array_equal(
        first._ask(np.zeros(18, dtype=np.float32)).matrix, second._ask(np.zeros(18, dtype=np.float32)).matrix
    )


def test_non_finite_updates_leave_the_distribution_unchanged():
    model = make_model(PGPE, seed=0, n_directions=2, fitness_shaping=lambda returns: returns * np.nan)
    std = model.search_std.copy()
    with pytest.raises(ValueError, match="fitness_shaping must return finite values"):
        model.learn(1)
    np.testing.assert_array_equal(model.search_std, std)
    assert model.iteration == 0
    cem = make_model(CEM, seed=0, extra_noise=lambda progress: 0.01 if progress > 0.5 else -1.0)
    with pytest.raises(ValueError, match=r"extra_noise \(schedule value at this progress\) must be a finite number >= 0"):
        cem.learn(20_000)
    assert np.isfinite(cem.search_std).all() and cem.iteration >= 1
    with pytest.raises(ValueError, match="extra_noise must be a finite number >= 0"):
        CEM("MlpPolicy", ENV_ID, extra_noise=np.inf)


@pytest.mark.parametrize("algo", [CEM, PGPE], ids=lambda algo: algo.__name__)
def test_per_parameter_sigma_with_ar1_noise_is_the_same_on_every_backend(algo):
    """The diagonal Gaussians with the shared options (AR(1) noise carried in the task, weight decay, centre episodes):
    theta and the distribution are bit-identical in this process and on 2 worker processes."""
    options = (
        dict(noise_correlation=0.5, weight_decay=0.01, n_center_episodes=1, n_directions=2)
        if algo is PGPE
        else dict(noise_correlation=0.5, weight_decay=0.01, n_center_episodes=1)
    )
    models = [train(algo, backend, 3_000, **options) for backend in ("sequential", "processes-2")]
    assert models[0].iteration >= 2 and models[0].noise_state is not None
    assert models[0].policy.parameters_vector().tobytes() == models[1].policy.parameters_vector().tobytes()
    np.testing.assert_array_equal(models[0].search_std, models[1].search_std)
