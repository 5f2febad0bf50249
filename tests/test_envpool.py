"""The EnvPool simulator: the engine on EnvPool's C++ envs, in this process and in worker processes.

(Ray actors with EnvPool are checked on the real cluster in tests/test_ray.py.)
"""

from __future__ import annotations

import sys

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.envs.box2d.lunar_lander import LunarLander
from stable_baselines3.common.evaluation import evaluate_policy
from stable_baselines3.common.vec_env import DummyVecEnv

from sb3_gradfree import PopulationES, WorkerRestartWarning, ZerothOrder
from sb3_gradfree.engine import ExplicitCandidates, IterationTask, NonFiniteError
from sb3_gradfree.engine.envpool_batch import PoolRunner, PoolStep
from sb3_gradfree.engine.jobs import ListSource
from tests.conftest import ENV_ID, KillWorkers, Recorder, make_model

TIMESTEPS = 6_000
BACKENDS = {
    "envpool": ("envpool", {}),
    "processes-2": ("processes", {"n_workers": 2, "simulator": "envpool"}),
    "envpool-2-threads": ("envpool", {"pool_threads": 2}),  # EnvPool's threads step the pool's envs in parallel
    "processes-1-2-threads": ("processes", {"n_workers": 1, "simulator": "envpool", "pool_threads": 2}),
}


def train(algo, backend: str, timesteps: int = TIMESTEPS, **kwargs):
    evaluator, evaluator_kwargs = BACKENDS[backend]
    model = make_model(algo, evaluator=evaluator, evaluator_kwargs=evaluator_kwargs, seed=3, **kwargs)
    model.learn(timesteps)
    model.close()
    return model


def pool_returns(task: IterationTask, jobs: np.ndarray, env_id: str = ENV_ID) -> np.ndarray:
    model = make_model(ZerothOrder, env=env_id)
    source = ListSource(jobs, None)
    PoolRunner(env_id, {}, model.policy.batched_forward()).run(task, source)
    return source.results.returns


def same_params_task(common_random_numbers: bool, n_candidates: int = 3, n_episodes: int = 2) -> IterationTask:
    center = make_model(ZerothOrder, seed=0).policy.parameters_vector()
    candidates = ExplicitCandidates(center, np.repeat(center[None], n_candidates, axis=0))
    return IterationTask(candidates, np.full(n_candidates, n_episodes), 11, 4, None, common_random_numbers)


def test_same_theta_on_every_envpool_backend(algo):
    models = {backend: train(algo, backend, n_eval_episodes=2) for backend in BACKENDS}
    reference = models["envpool"]
    assert reference.iteration > 3
    for backend, model in models.items():
        assert model.policy.parameters_vector().tobytes() == reference.policy.parameters_vector().tobytes(), backend
        assert (model.num_timesteps, model._episode_num) == (reference.num_timesteps, reference._episode_num), backend


def test_envpool_workers_killed_at_random_points_change_nothing():
    reference = train(PopulationES, "processes-2", 25_000)
    kill = KillWorkers(5, last_iteration=reference.iteration - 8)  # well before the end: every kill lands in learn
    evaluator, kwargs = BACKENDS["processes-2"]
    kwargs = {**kwargs, "max_worker_restarts": 5}
    model = make_model(PopulationES, evaluator=evaluator, evaluator_kwargs=kwargs, seed=3)
    with pytest.warns(WorkerRestartWarning):
        model.learn(25_000, callback=kill)
    kill.join()
    assert len(kill.killed) == model._evaluator.worker_restarts == 5
    model.close()
    assert model.policy.parameters_vector().tobytes() == reference.policy.parameters_vector().tobytes()
    assert model.num_timesteps == reference.num_timesteps


def test_deterministic_for_a_seed_and_seed_dependent():
    first, second = train(PopulationES, "envpool"), train(PopulationES, "envpool")
    assert first.policy.parameters_vector().tobytes() == second.policy.parameters_vector().tobytes()
    other = make_model(PopulationES, evaluator="envpool", seed=4).learn(TIMESTEPS)
    assert other.policy.parameters_vector().tobytes() != first.policy.parameters_vector().tobytes()


def test_a_jobs_episode_depends_only_on_its_seed():
    """Each job's return is the same whatever batch it runs in (one env per job, seeded by the job)."""
    task = same_params_task(common_random_numbers=False)
    everything = pool_returns(task, np.arange(task.n_jobs))
    reordered = pool_returns(task, np.array([5, 0, 3]))
    np.testing.assert_array_equal(reordered, everything[[5, 0, 3]])
    assert len(set(everything.tolist())) == task.n_jobs  # distinct seeds: distinct starts


def test_raw_pool_steps_give_what_public_steps_give(monkeypatch):
    """The engine's raw EnvPool steps (``_send`` / ``_recv``) play the same episodes as EnvPool's public ``step``."""
    import envpool

    assert PoolStep(envpool.make(ENV_ID, env_type="gymnasium", num_envs=1)).raw  # the path the engine takes here
    task = same_params_task(common_random_numbers=False)
    raw = pool_returns(task, np.arange(task.n_jobs))
    monkeypatch.setattr(PoolStep, "RAW_ACTIONS", ["a layout this EnvPool does not have"])
    public = pool_returns(task, np.arange(task.n_jobs))
    np.testing.assert_array_equal(raw, public)


def test_common_random_numbers_give_equal_starts():
    task = same_params_task(common_random_numbers=True)
    returns = pool_returns(task, np.arange(task.n_jobs)).reshape(3, 2)
    np.testing.assert_array_equal(returns, np.repeat(returns[:1], 3, axis=0))  # same parameters, same starts
    assert returns[0, 0] != returns[0, 1]


def test_non_finite_observations_raise():
    model = make_model(ZerothOrder, env="Pendulum-v1")
    center = np.full(model.policy.n_params, np.nan, dtype=np.float32)
    task = IterationTask(ExplicitCandidates(center, center[None]), np.array([1]), 0, 0)
    with pytest.raises(NonFiniteError):
        PoolRunner("Pendulum-v1", {}, model.policy.batched_forward()).run(task, ListSource(np.arange(1), None))


def test_timesteps_callbacks_and_obs_statistics_as_on_every_backend():
    record = Recorder()
    policy_kwargs = {"normalize_obs": True}
    model = make_model(PopulationES, evaluator="envpool", seed=0, stats_window_size=10_000, policy_kwargs=policy_kwargs)
    model.learn(TIMESTEPS, callback=record)
    assert record.n_calls == model.num_timesteps == sum(episode["l"] for episode in model.ep_info_buffer)
    assert float(model.policy.obs_count) > model.num_timesteps  # every observation the policy acted on was counted
    assert np.abs(model.policy.obs_mean.numpy()).max() > 0


def test_final_evaluation_is_on_gymnasiums_env():
    model = train(ZerothOrder, "envpool")
    assert isinstance(model.env, DummyVecEnv) and isinstance(model.env.envs[0].unwrapped, LunarLander)
    mean, _ = evaluate_policy(model, gym.make(ENV_ID), n_eval_episodes=2)
    assert np.isfinite(mean)


def test_an_env_id_envpool_lacks_names_the_ones_it_has():
    entry_point = "gymnasium.envs.box2d.lunar_lander:LunarLander"
    gym.register("sb3gf/WindyLander-v0", entry_point=entry_point, kwargs={"continuous": True, "enable_wind": True})
    match = r"EnvPool has no env 'sb3gf/WindyLander-v0'; its env ids: .*LunarLanderContinuous-v3"
    with pytest.raises(ValueError, match=match):
        make_model(ZerothOrder, env="sb3gf/WindyLander-v0", evaluator="envpool")


@pytest.mark.parametrize("kwargs", [{"render_mode": "rgb_array"}, {"enable_wind": True}])
def test_env_kwargs_envpool_cannot_honour(kwargs):
    match = r"cannot be honoured by EnvPool's LunarLanderContinuous-v3 \(its settings: .*max_episode_steps"
    with pytest.raises(ValueError, match=match):
        make_model(ZerothOrder, evaluator="envpool", evaluator_kwargs={"env_kwargs": kwargs})


def test_env_kwargs_it_honours():
    kwargs = {"env_kwargs": {"max_episode_steps": 30}}
    model = make_model(ZerothOrder, evaluator="envpool", evaluator_kwargs=kwargs, seed=0, stats_window_size=1_000)
    model.learn(1_000)
    assert max(episode["l"] for episode in model.ep_info_buffer) == 30


def test_mujoco_envs_train_on_envpool_whose_actions_are_float64():
    """EnvPool's MuJoCo action spaces are float64 where gymnasium's are float32: the same task."""
    model = ZerothOrder("LinearPolicy", "Hopper-v5", evaluator="envpool", n_directions=2, top_k=None, seed=0)
    start = model.policy.parameters_vector().copy()
    model.learn(2_000)
    assert model.num_timesteps >= 2_000
    assert np.isfinite(model.policy.parameters_vector()).all()
    assert not np.array_equal(model.policy.parameters_vector(), start)


@pytest.mark.parametrize("env_id", ["Hopper-v5", "Walker2d-v5"])
def test_envpool_mujoco_is_gymnasiums_task_step_for_step(env_id):
    """From the same start with the same actions, EnvPool's episode is gymnasium's (benchmarks/studies/envpool_parity.py)."""
    from benchmarks.studies.envpool_parity import same_start

    run = same_start(env_id, policy_seed=0)
    assert run["start_obs_diff"] == 0.0 and run["first_step_apart"] is None
    assert run["gymnasium"]["end"] == run["envpool"]["end"] and run["gymnasium"]["end"][1] == "terminated"
    assert run["gymnasium"]["return"] == pytest.approx(run["envpool"]["return"], rel=1e-6)  # EnvPool: float32 rewards


def test_envpool_needs_an_env_id():
    with pytest.raises(ValueError, match="makes its envs from an env id"):
        make_model(ZerothOrder, env=DummyVecEnv([lambda: gym.make(ENV_ID)]), evaluator="envpool")


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"simulator": "mujoco"}, r"evaluator_kwargs\['simulator'\] must be one of \('gymnasium', 'envpool'\)"),
        ({"simulator": "envpool", "env_factory": gym.make}, r"env_factory.*builds gymnasium envs"),
        ({"env_kwargs": {"max_episode_steps": 5}}, r"env_kwargs.*are EnvPool settings"),
        ({"max_worker_restarts": -1}, r"max_worker_restarts'\] must be an integer >= 0, got -1"),
        ({"pool_threads": 2}, r"pool_threads'\] are EnvPool's threads \(with simulator=\"envpool\"\)"),
        ({"simulator": "envpool", "pool_threads": 0}, r"pool_threads'\] must be an integer >= 1, got 0"),
    ],
)
def test_bad_simulator_settings(kwargs, match):
    with pytest.raises(ValueError, match=match):
        make_model(ZerothOrder, evaluator="processes", evaluator_kwargs=kwargs)


@pytest.mark.parametrize("threads", [0, 1.5, True, "2"])
def test_bad_pool_threads(threads):
    with pytest.raises(ValueError, match=rf"evaluator_kwargs\['pool_threads'\] must be an integer >= 1, got {threads!r}"):
        make_model(ZerothOrder, evaluator="envpool", evaluator_kwargs={"pool_threads": threads})


def test_envpool_not_installed_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "envpool", None)  # what `import envpool` meets when it is not installed
    with pytest.raises(ImportError, match=r'pip install "sb3_gradfree\[envpool\]"'):
        make_model(ZerothOrder, evaluator="envpool")
