from __future__ import annotations

import inspect
import os
import signal
import time

import gymnasium as gym
import numpy as np
import pytest
import torch
from stable_baselines3.common.callbacks import BaseCallback

from sb3_gradfree import ALGORITHMS, CEM, CMAES, PGPE, PopulationES, ZerothOrder
from tests.scenarios.settings import KillAtRandomPoints

# pytest -n 2 runs two test processes on two cores: one torch thread each (as every benchmark run has), not two each
torch.set_num_threads(1)

ENV_ID = "LunarLanderContinuous-v3"
#: every algorithm of the package (the registry): the program-level tests run on each
ALGOS = list(ALGORITHMS.values())
#: those whose sigma SigmaAnnealingCallback may scale (the others adapt their distribution themselves)
ANNEALED_ALGOS = [algo for algo in ALGOS if algo.supports_sigma_annealing]
#: small, fast settings on top of the defaults: 2 to 4 candidates (an algorithm without an entry gets
#: :data:`GENERIC_FAST_KWARGS` for the parameters its constructor has)
FAST_KWARGS = {
    ZerothOrder: dict(sigma=0.1, n_directions=2, top_k=None),
    PopulationES: dict(sigma=0.1, n_perturbations=2, top_k=1),
    CEM: dict(sigma=0.1, n_perturbations=4, top_k=2),
    PGPE: dict(sigma=0.1, n_directions=1),
    CMAES: dict(sigma=0.1, n_perturbations=3, n_eval_episodes=2),
}


#: markers whose tests the default run leaves out: the long learning and pipeline tests, the tests of the repository's
#: committed results (records, searches, generated README and REPORT blocks) and of the docs site (mkdocs, Chromium),
#: which CI runs on their own
LEFT_OUT_BY_DEFAULT = ("slow", "results", "docs")


def pytest_collection_modifyitems(config, items):
    """The default run leaves out the tests marked slow or results, unless a ``-m`` expression selects, or the command
    line names them (``pytest tests/test_learning.py::test_preset_solves`` runs it)."""
    if config.option.markexpr:
        return
    named = [arg for arg in config.args if "::" in arg]
    slow = [
        item
        for item in items
        if any(item.get_closest_marker(marker) for marker in LEFT_OUT_BY_DEFAULT)
        and not any(item.nodeid.startswith(arg.split("[")[0]) for arg in named)
    ]
    if slow:
        config.hook.pytest_deselected(items=slow)
        items[:] = [item for item in items if item not in slow]


#: the fast settings of an algorithm without an entry in FAST_KWARGS, by constructor parameter
GENERIC_FAST_KWARGS = {"sigma": 0.1, "n_perturbations": 4, "n_directions": 2, "n_eval_episodes": 1}


def fast_kwargs(algo) -> dict:
    if algo in FAST_KWARGS:
        return FAST_KWARGS[algo]
    accepted = inspect.signature(algo.__init__).parameters
    return {name: value for name, value in GENERIC_FAST_KWARGS.items() if name in accepted}


def make_model(algo, env=ENV_ID, **kwargs):
    return algo("MlpPolicy", env, **{**fast_kwargs(algo), **kwargs})


@pytest.fixture(autouse=True, scope="session")
def sb3_log_folder(tmp_path_factory):
    """SB3's loggers (a model's, without tensorboard_log) write into this run's temporary folder, not a new
    /tmp/SB3-<time> each; the runs started in other processes inherit it."""
    os.environ["SB3_LOGDIR"] = str(tmp_path_factory.mktemp("sb3-logs"))


@pytest.fixture(params=ALGOS, ids=lambda algo: algo.__name__)
def algo(request):
    return request.param


@pytest.fixture(params=ANNEALED_ALGOS, ids=lambda algo: algo.__name__)
def annealed_algo(request):
    return request.param


class Recorder(BaseCallback):
    """Records theta and sigma at each iteration's start, reward/sigma factor/logged values at its end, progress per step."""

    def __init__(self) -> None:
        super().__init__()
        self.thetas: list[np.ndarray] = []
        self.sigmas: list[float] = []
        self.rewards: list[float] = []
        self.factors: list[float] = []
        self.learning_rates: list[float] = []
        self.progress: list[float] = []

    def _on_rollout_start(self) -> None:
        self.thetas.append(self.model.policy.parameters_vector())
        self.sigmas.append(self.model.current_sigma)

    def _on_rollout_end(self) -> None:
        self.rewards.append(self.model.last_iteration_reward)
        self.factors.append(getattr(self.model, "sigma_factor", None))  # a Gaussian algorithm's (annealing)
        self.learning_rates.append(self.logger.name_to_value.get("train/learning_rate"))

    def _on_step(self) -> bool:
        self.progress.append(self.model._current_progress_remaining)
        return True


class CorruptAfter(gym.Wrapper):
    """The real env, but from its ``after``-th step on the reward (or observation) is replaced by ``value``."""

    def __init__(self, env: gym.Env, after: int, value: float = float("nan"), target: str = "reward") -> None:
        super().__init__(env)
        self.after, self.value, self.target, self.steps = after, value, target, 0

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.steps += 1
        if self.steps >= self.after:
            if self.target == "reward":
                reward = self.value
            else:
                obs = np.full_like(obs, self.value)
        return obs, reward, terminated, truncated, info


def make_corrupt_env(after: int, value: float = float("nan"), target: str = "reward") -> gym.Env:
    """A fresh corrupted env (a picklable factory for worker processes: ``functools.partial(make_corrupt_env, ...)``)."""
    return CorruptAfter(gym.make(ENV_ID), after=after, value=value, target=target)


def failing_env_factory() -> gym.Env:
    raise RuntimeError("no such simulator here")


class TwoPartError(Exception):
    """An exception whose pickled form cannot be rebuilt (its __init__ takes two arguments)."""

    def __init__(self, part: str, other: str) -> None:
        super().__init__(f"{part}/{other}")


class RaiseOnStep(gym.Wrapper):
    def step(self, action):
        raise TwoPartError("broken", "simulator")


def make_raising_env() -> gym.Env:
    return RaiseOnStep(gym.make(ENV_ID))


class KillWorkers(KillAtRandomPoints):
    """SIGKILLs a random worker process at random points."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.killed: list[float] = []
        self.killed_pids: set[int] = set()

    def kill(self) -> None:
        # a worker killed at the end of an iteration is replaced only when the next one starts: spare it meanwhile
        pids = [pid for pid in self.model._evaluator.pids if pid not in self.killed_pids]
        pid = pids[int(self.rng.integers(len(pids)))]
        os.kill(pid, signal.SIGKILL)
        self.killed_pids.add(pid)
        self.killed.append(time.monotonic())


def stopped_by(pruner, finished: list[dict[int, float]], running: dict[int, float]) -> bool:
    """Whether ``pruner`` stops a trial that reports ``running`` (env step -> mean return) beside the ``finished``."""
    import optuna

    study = optuna.create_study(direction="maximize", pruner=pruner)
    unit = optuna.distributions.FloatDistribution(0.0, 1.0)
    for reports in finished:
        study.add_trial(
            optuna.trial.create_trial(params={"x": 0.5}, distributions={"x": unit}, value=0.0, intermediate_values=reports)
        )
    trial = study.ask()
    for step in sorted(running):
        trial.report(running[step], step=step)
        if trial.should_prune():
            return True
    return False
