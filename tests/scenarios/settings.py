"""Settings shared by the scenarios that run in other processes and the tests that check them."""

from __future__ import annotations

import threading

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from sb3_gradfree import PopulationES

ENV_ID = "LunarLanderContinuous-v3"
TIMESTEPS = 12_000
#: an actor's start (a new worker process importing torch) takes seconds, a minute and more on a loaded machine
RAY_KWARGS = {"n_workers": 2, "envs_per_worker": 2, "start_timeout": 300.0}
#: actors killed at random points of the run (each kill costs an actor restart)
KILLS = 4


def make_reference_model(**kwargs) -> PopulationES:
    """A small PopulationES (4 candidates and the elitist theta x 2 episodes, plus theta once more) with a fixed seed,
    the preset's options otherwise; it keeps every episode."""
    return PopulationES(
        "MlpPolicy",
        ENV_ID,
        n_perturbations=4,
        top_k=2,
        sigma=0.1,
        n_eval_episodes=2,
        n_center_episodes=1,
        seed=7,
        stats_window_size=10_000,
        **kwargs,
    )


class KillAtRandomPoints(BaseCallback):
    """Calls :meth:`kill` (a subclass's: kill a worker) a random delay (0 to ``max_delay`` s) after the start of
    ``n_kills`` random iterations below ``last_iteration``: at a random point of that iteration, of a later one, or
    between two."""

    def __init__(self, n_kills: int, last_iteration: int, max_delay: float = 0.1, seed: int = 0) -> None:
        super().__init__()
        self.rng = np.random.default_rng(seed)
        iterations = self.rng.choice(np.arange(1, last_iteration), n_kills, replace=False)
        self.kills = dict(zip(iterations.tolist(), self.rng.uniform(0.0, max_delay, n_kills).tolist()))
        self.timers: list[threading.Timer] = []

    def kill(self) -> None:
        raise NotImplementedError

    def join(self) -> None:
        """Wait for every kill that was started."""
        for timer in self.timers:
            timer.join()

    def _on_rollout_start(self) -> None:
        if self.model.iteration in self.kills:
            self.timers.append(threading.Timer(self.kills.pop(self.model.iteration), self.kill))
            self.timers[-1].start()

    def _on_step(self) -> bool:
        return True
