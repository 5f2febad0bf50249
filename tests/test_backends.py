"""Every evaluation backend gives the same theta, counts the same steps, and its workers behave.

Ray is checked on a real multi-node cluster in tests/test_ray.py.
"""

from __future__ import annotations

import functools
import gc
import glob
import os
import signal
import subprocess
import sys
import time

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.callbacks import EvalCallback, StopTrainingOnMaxEpisodes
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_gradfree import NonFiniteError, PopulationES
from sb3_gradfree.common.policies import ObsNormalization
from sb3_gradfree.common.timeline import lockstep_timeline
from sb3_gradfree.engine import IterationTask, WorkerError, WorkerRestartWarning, run_jobs, worker_process
from tests.conftest import (
    ENV_ID,
    KillWorkers,
    Recorder,
    failing_env_factory,
    make_corrupt_env,
    make_model,
    make_raising_env,
)
from tests.netns import REPO_ROOT

TIMESTEPS = 8_000
KILL_TIMESTEPS = 20_000  # enough iterations for ten kills
#: backend name -> (env, evaluator, evaluator_kwargs)
BACKENDS = {
    "sequential": lambda: (ENV_ID, "batched", {}),
    "batched-3": lambda: (make_vec_env(ENV_ID, n_envs=3), "batched", {}),
    "processes-1": lambda: (ENV_ID, "processes", {"n_workers": 1}),
    "processes-2": lambda: (ENV_ID, "processes", {"n_workers": 2, "envs_per_worker": 2}),
}


def train(algo, backend: str, timesteps: int = TIMESTEPS, **kwargs):
    env, evaluator, evaluator_kwargs = BACKENDS[backend]()
    model = make_model(algo, env=env, evaluator=evaluator, evaluator_kwargs=evaluator_kwargs, seed=5, **kwargs)
    model.learn(timesteps)
    model.close()
    return model


def test_same_theta_on_every_backend(algo):
    models = {backend: train(algo, backend, n_eval_episodes=2, n_center_episodes=1) for backend in BACKENDS}
    reference = models["sequential"]
    assert reference.iteration > 3
    for backend, model in models.items():
        assert model.policy.parameters_vector().tobytes() == reference.policy.parameters_vector().tobytes(), backend
        assert (model.num_timesteps, model.iteration, model._episode_num) == (
            reference.num_timesteps,
            reference.iteration,
            reference._episode_num,
        ), backend


def test_vec_normalize_statistics_same_on_every_backend():
    """The engine normalises observations itself (VecNormalize's formula); statistics merge in job order."""
    factory = functools.partial(gym.make, ENV_ID)
    thetas, means = [], []
    for evaluator, kwargs in [("batched", {}), ("processes", {"n_workers": 2, "env_factory": factory})]:
        env = VecNormalize(make_vec_env(ENV_ID, n_envs=2), norm_reward=False)
        model = make_model(PopulationES, env=env, evaluator=evaluator, evaluator_kwargs=kwargs, seed=2).learn(4_000)
        model.close()
        thetas.append(model.policy.parameters_vector().tobytes())
        means.append(env.obs_rms.mean.copy())
        assert env.obs_rms.count > model.num_timesteps  # every observation the policy acted on was counted
    assert thetas[0] == thetas[1]
    np.testing.assert_array_equal(means[0], means[1])


def test_obs_normalization_is_sb3s_formula():
    venv = VecNormalize(DummyVecEnv([lambda: gym.make(ENV_ID)]), clip_obs=3.0)
    venv.obs_rms.mean, venv.obs_rms.var = np.linspace(-1, 1, 8), np.linspace(0.5, 2, 8)
    obs = np.random.default_rng(0).normal(0, 3, (5, 8)).astype(np.float32)
    ours = ObsNormalization(venv.obs_rms.mean, venv.obs_rms.var, venv.epsilon, venv.clip_obs, update=False)
    np.testing.assert_array_equal(ours(obs), venv.normalize_obs(obs))


def _task(model, **overrides) -> IterationTask:
    task = model._iteration_task(model._ask(model.policy.parameters_vector()))
    return IterationTask(**{**task.__dict__, **overrides})


def test_engine_returns_and_moments_are_sb3s():
    """Returns and lengths equal SB3's Monitor on a DummyVecEnv with the same episode seed and policy; observation
    moment sums are those of the observations the policy acted on (what VecNormalize's RunningMeanStd is fed)."""
    model = make_model(PopulationES, seed=1)
    normalization = ObsNormalization(np.zeros(8), np.ones(8) * 2, 1e-8, 10.0, update=True)
    task = _task(model, obs_normalization=normalization)
    forward = model.policy.batched_forward()
    results = run_jobs([gym.make(ENV_ID), gym.make(ENV_ID)], forward, task, np.arange(task.n_jobs))
    params = task.candidates.params(task.job_candidates)
    for job, seed in enumerate(task.seeds_of(np.arange(task.n_jobs))):
        layers = forward.bind(params[job : job + 1])
        venv = make_vec_env(ENV_ID, n_envs=1)
        venv.seed(int(seed))
        obs, seen, done = venv.reset(), [], False
        while not done:
            seen.append(obs[0])
            obs, _, dones, infos = venv.step(forward(normalization(obs), layers))
            done = bool(dones[0])
        assert results.lengths[job] == infos[0]["episode"]["l"] == len(seen)
        assert round(results.returns[job], 6) == infos[0]["episode"]["r"]
        seen = np.array(seen, dtype=np.float64)
        np.testing.assert_allclose(results.obs_sum[job], seen.sum(axis=0), rtol=1e-12)
        np.testing.assert_allclose(results.obs_sq_sum[job], np.square(seen).sum(axis=0), rtol=1e-12)


def test_engine_results_do_not_depend_on_the_number_of_envs():
    """Rows swap envs as episodes end (the running ones stay a prefix); any env may run any job, so returns, lengths and
    observation moments are the same bits on 1 env as on many."""
    model = make_model(PopulationES, seed=3, n_eval_episodes=3, common_random_numbers=False)
    normalization = ObsNormalization(np.zeros(8), np.ones(8), 1e-8, 10.0, update=True)
    task = _task(model, obs_normalization=normalization)
    forward = model.policy.batched_forward()
    jobs = np.arange(task.n_jobs)
    outcomes = []
    for n_envs in (1, 3, 7, task.n_jobs + 2):
        results = run_jobs([gym.make(ENV_ID) for _ in range(n_envs)], forward, task, jobs)
        outcomes.append(
            [results.returns.tobytes(), results.lengths.tobytes(), results.obs_sum.tobytes(), results.obs_sq_sum.tobytes()]
        )
    assert task.n_jobs > 7 and len(set(results.lengths.tolist())) > 3  # episodes end at different steps
    assert all(outcome == outcomes[0] for outcome in outcomes)


def test_episode_seeds_depend_only_on_the_job():
    model = make_model(PopulationES, seed=1, n_eval_episodes=3, common_random_numbers=False)
    task = _task(model)
    seeds = task.seeds_of(np.arange(task.n_jobs))
    assert len(set(seeds.tolist())) == task.n_jobs
    np.testing.assert_array_equal(task.seeds_of(np.arange(task.n_jobs)[::-1]), seeds[::-1])
    assert not np.array_equal(_task(model, iteration=1).seeds_of(np.arange(task.n_jobs)), seeds)


@pytest.mark.parametrize("n_envs", [1, 2, 3, 7])
def test_lockstep_timeline_matches_stepping(n_envs):
    """The callback timeline equals a step-by-step simulation of K envs taking the next job when one ends."""
    lengths = np.random.default_rng(n_envs).integers(1, 40, size=17)
    n_active, ends, slots = lockstep_timeline(lengths, n_envs)
    remaining, slot_job, next_job, step = np.zeros(n_envs, int), np.full(n_envs, -1), 0, 0
    expected_active, expected_ends, expected_slots = [], np.zeros(17, int), np.zeros(17, int)
    for slot in range(n_envs):
        if next_job < len(lengths):
            slot_job[slot], remaining[slot], next_job = next_job, lengths[next_job], next_job + 1
    while (slot_job >= 0).any():
        step += 1
        expected_active.append(int((slot_job >= 0).sum()))
        remaining[slot_job >= 0] -= 1
        for slot in range(n_envs):
            if slot_job[slot] >= 0 and remaining[slot] == 0:
                expected_ends[slot_job[slot]], expected_slots[slot_job[slot]] = step, slot
                slot_job[slot] = -1
                if next_job < len(lengths):
                    slot_job[slot], remaining[slot], next_job = next_job, lengths[next_job], next_job + 1
    np.testing.assert_array_equal(n_active, expected_active)
    np.testing.assert_array_equal(ends, expected_ends)
    np.testing.assert_array_equal(slots, expected_slots)


@pytest.mark.parametrize("backend", ["sequential", "processes-2"])
def test_callbacks_on_backends(algo, backend, tmp_path):
    """The core contract holds whatever runs the episodes: n_calls == num_timesteps, EvalCallback frequency, stopping."""
    env, evaluator, kwargs = BACKENDS[backend]()
    record = Recorder()
    evaluation = EvalCallback(make_vec_env(ENV_ID, seed=100), eval_freq=500, n_eval_episodes=1, log_path=str(tmp_path))
    model = make_model(algo, env=env, evaluator=evaluator, evaluator_kwargs=kwargs, seed=0, stats_window_size=10_000)
    model.learn(3_000, callback=[record, evaluation])
    assert record.n_calls == model.num_timesteps == sum(episode["l"] for episode in model.ep_info_buffer)
    assert len(np.load(tmp_path / "evaluations.npz")["timesteps"]) == model.num_timesteps // 500
    stop = StopTrainingOnMaxEpisodes(max_episodes=5)
    model.learn(100_000, callback=stop)
    assert model._episode_num == 5
    model.close()


def test_workers_killed_at_random_points_are_replaced_and_change_nothing(tmp_path):
    reference = train(PopulationES, "processes-2", KILL_TIMESTEPS)
    kill = KillWorkers(10, last_iteration=reference.iteration - 8)  # well before the end: every kill lands in learn
    env, evaluator, kwargs = BACKENDS["processes-2"]()
    kwargs = {**kwargs, "max_worker_restarts": 10}
    model = make_model(
        PopulationES, env=env, evaluator=evaluator, evaluator_kwargs=kwargs, seed=5, tensorboard_log=str(tmp_path)
    )
    with pytest.warns(WorkerRestartWarning, match="replaced by a fresh one") as warned:
        model.learn(KILL_TIMESTEPS, callback=kill, tb_log_name="run")
    kill.join()
    assert len(kill.killed) == 10
    assert model._evaluator.worker_restarts == len(warned) == 10
    (event_file,) = glob.glob(str(tmp_path / "run_1" / "events.out.tfevents.*"))
    accumulator = EventAccumulator(event_file)
    accumulator.Reload()
    assert accumulator.Scalars("engine/worker_restarts")[-1].value == 10
    model.close()
    assert model.policy.parameters_vector().tobytes() == reference.policy.parameters_vector().tobytes()
    assert (model.num_timesteps, model._episode_num) == (reference.num_timesteps, reference._episode_num)


def test_worker_loss_beyond_the_restart_budget_raises_and_training_resumes():
    reference = train(PopulationES, "processes-2")
    env, evaluator, kwargs = BACKENDS["processes-2"]()
    kwargs = {**kwargs, "max_worker_restarts": 1}
    model = make_model(PopulationES, env=env, evaluator=evaluator, evaluator_kwargs=kwargs, seed=5)
    kill = KillWorkers(0, last_iteration=1)
    kill.kills = {2: 0.0, 4: 0.0}  # at the start of iterations 2 and 4
    with pytest.warns(WorkerRestartWarning), pytest.raises(WorkerError, match=r"died (before|during) iteration 4"):
        model.learn(TIMESTEPS, callback=kill)
    assert time.monotonic() - kill.killed[-1] < 5  # raised at once, not after a timeout
    assert model.iteration == 4  # the interrupted iteration was not applied
    model.learn(TIMESTEPS - model.num_timesteps, reset_num_timesteps=False)  # fresh workers, same result
    model.close()
    assert model.policy.parameters_vector().tobytes() == reference.policy.parameters_vector().tobytes()
    assert model.num_timesteps == reference.num_timesteps


def test_non_finite_data_from_a_worker_leaves_theta_unchanged():
    factory = functools.partial(make_corrupt_env, after=300)  # each env copy reaches it well within the budget
    model = make_model(PopulationES, evaluator="processes", evaluator_kwargs={"n_workers": 2, "env_factory": factory}, seed=0)
    record = Recorder()
    with pytest.raises(NonFiniteError):
        model.learn(5_000, callback=record)
    assert model.iteration == len(record.thetas) - 1  # the iteration that met the NaN was not applied
    np.testing.assert_array_equal(model.policy.parameters_vector(), record.thetas[-1])
    pids = model._evaluator.pids
    with pytest.raises(NonFiniteError):  # the workers survive a failed iteration and keep to the protocol
        model.learn(5_000)
    assert model._evaluator.pids == pids
    model.close()


@pytest.mark.parametrize("max_worker_restarts", [0, 3])
def test_worker_lost_between_learn_calls(max_worker_restarts):
    """Replaced at the next iteration while the budget lasts (a new learn call has the whole budget again)."""
    kwargs = {"n_workers": 2, "max_worker_restarts": max_worker_restarts}
    model = make_model(PopulationES, evaluator="processes", evaluator_kwargs=kwargs, seed=5).learn(2_000)
    for _ in range(2):
        os.kill(model._evaluator.pids[1], signal.SIGKILL)
        assert _wait_dead(model._evaluator.pids[1:])
        if max_worker_restarts:
            with pytest.warns(WorkerRestartWarning, match=r"worker process 1 .* died before iteration"):
                model.learn(2_000, reset_num_timesteps=False)
            assert model._evaluator.worker_restarts == 1
        else:
            with pytest.raises(WorkerError, match=r"worker process 1 .* died before iteration"):
                model.learn(2_000, reset_num_timesteps=False)
            model.learn(2_000, reset_num_timesteps=False)  # fresh workers
    model.close()


def test_worker_that_cannot_build_its_envs_says_why():
    model = make_model(PopulationES, evaluator="processes", evaluator_kwargs={"env_factory": failing_env_factory})
    with pytest.raises(WorkerError, match=r"could not build its envs.*no such simulator here"):
        model.learn(1_000)
    model.close()


def env_with_ballast(ballast: np.ndarray) -> gym.Env:
    return gym.make(ENV_ID)


def test_a_worker_that_dies_before_reading_its_runner_is_a_lost_worker(monkeypatch):
    """A runner too big for the socket's buffer, sent to a worker interpreter that exits at once: a WorkerError after
    the restart budget, not the broken pipe of the send."""
    monkeypatch.setattr(worker_process, "WORKER_BOOTSTRAP", "import os; os._exit(3)")
    factory = functools.partial(env_with_ballast, np.zeros(2_000_000))
    model = make_model(PopulationES, evaluator="processes", evaluator_kwargs={"env_factory": factory, "n_workers": 1})
    with pytest.warns(WorkerRestartWarning), pytest.raises(WorkerError, match=r"exit code 3"):
        model.learn(1_000)
    model.close()


@pytest.mark.parametrize("how", ["set_env", "load"])
def test_a_new_env_replaces_the_env_id(how, tmp_path):
    """A model made from an env id builds its envs from it, until set_env / load(env=...) gives it other envs."""
    model = make_model(PopulationES, seed=0, stats_window_size=10_000).learn(1_000)
    assert max(episode["l"] for episode in model.ep_info_buffer) > 20
    short = DummyVecEnv([lambda: gym.make(ENV_ID, max_episode_steps=20)])
    if how == "set_env":
        model.set_env(short)
    else:
        model.save(tmp_path / "model.zip")
        model = PopulationES.load(tmp_path / "model.zip", env=short)
    model.ep_info_buffer.clear()
    model.learn(1_000)
    assert max(episode["l"] for episode in model.ep_info_buffer) == 20


def test_worker_backends_refuse_an_env_object_they_cannot_rebuild():
    model = make_model(PopulationES, evaluator="processes")
    with pytest.raises(ValueError, match="pass env as an env id"):
        model.set_env(DummyVecEnv([lambda: gym.make(ENV_ID)]))
    assert model.env_id == ENV_ID  # unchanged by the refused env


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().split()[2] != "Z"
    except FileNotFoundError:
        return False


def _wait_dead(pids: list[int], timeout: float = 15.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if not any(_alive(pid) for pid in pids):
            return True
        time.sleep(0.1)
    return False


def test_workers_persist_are_single_threaded_and_close():
    model = make_model(PopulationES, evaluator="processes", evaluator_kwargs={"n_workers": 2}, seed=0).learn(2_000)
    pids = model._evaluator.pids
    model.learn(2_000)
    assert model._evaluator.pids == pids  # started once per model, not per iteration or learn call
    for pid in pids:
        with open(f"/proc/{pid}/environ", "rb") as environ:
            assert b"OMP_NUM_THREADS=1" in environ.read().split(b"\0")
    model.close()
    assert _wait_dead(pids)
    model.learn(1_000)  # a closed model starts new workers
    pids = model._evaluator.pids
    del model
    gc.collect()
    assert _wait_dead(pids)  # garbage collection stops them


ORPHAN_SCRIPT = """
import sys, time
from sb3_gradfree import PopulationES
if __name__ == "__main__":
    model = PopulationES("MlpPolicy", "LunarLanderContinuous-v3", n_perturbations=2, top_k=1, evaluator="processes",
                         evaluator_kwargs={"n_workers": 2}).learn(1_000)
    print(*model._evaluator.pids, flush=True)
    time.sleep(600)
"""


def test_workers_exit_when_the_main_process_is_killed(tmp_path):
    script = tmp_path / "orphans.py"
    script.write_text(ORPHAN_SCRIPT)
    parent = subprocess.Popen([sys.executable, str(script)], cwd=REPO_ROOT, stdout=subprocess.PIPE, text=True)
    assert parent.stdout is not None
    pids = [int(pid) for pid in parent.stdout.readline().split()]
    assert len(pids) == 2 and all(_alive(pid) for pid in pids)
    parent.kill()
    parent.wait()
    assert _wait_dead(pids)


LIGHT_WORKERS_SCRIPT = """
import sys
from pathlib import Path
from sb3_gradfree import PopulationES
with open(sys.argv[1], "a") as imports:  # each interpreter that runs this script's top level adds a line
    imports.write(__name__ + "\\n")
if __name__ == "__main__":
    model = PopulationES("MlpPolicy", "LunarLanderContinuous-v3", n_perturbations=2, top_k=1, evaluator="processes",
                         evaluator_kwargs={"n_workers": 2}).learn(1_000)
    for pid in model._evaluator.pids:
        print(pid, "libtorch" in Path(f"/proc/{pid}/maps").read_text(), flush=True)
    model.close()
"""


def test_workers_load_neither_torch_nor_the_main_script(tmp_path):
    script, imports = tmp_path / "light.py", tmp_path / "imports.txt"
    script.write_text(LIGHT_WORKERS_SCRIPT)
    done = subprocess.run([sys.executable, str(script), str(imports)], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    workers = [line.split() for line in done.stdout.splitlines()]
    assert len(workers) == 2 and all(loaded == "False" for _, loaded in workers)  # torch's library is not mapped
    assert imports.read_text() == "__main__\n"  # the workers did not run the script again


def test_an_error_that_cannot_be_pickled_still_reaches_the_user():
    model = make_model(PopulationES, evaluator="processes", evaluator_kwargs={"n_workers": 1, "env_factory": make_raising_env})
    with pytest.raises(WorkerError, match=r"TwoPartError: broken/simulator \(raised in a worker\)"):
        model.learn(1_000)
    model.close()


def test_refused_set_env_leaves_the_model_as_it_was():
    model = make_model(PopulationES, seed=0)
    with pytest.raises(ValueError, match="Observation spaces do not match"):
        model.set_env("Pendulum-v1")
    assert model.env_id == ENV_ID
    model.learn(500)


def test_load_with_an_env_id_and_without_env(tmp_path):
    make_model(PopulationES, evaluator="processes", evaluator_kwargs={"n_workers": 1}, seed=0).save(tmp_path / "m.zip")
    model = PopulationES.load(tmp_path / "m.zip", env=ENV_ID)
    assert model.env_id == ENV_ID and model.evaluator == "processes"
    model.learn(500)
    model.close()
    with pytest.raises(ValueError, match="has no env to learn on"):
        PopulationES.load(tmp_path / "m.zip").learn(500)
