"""Peer implementations run by the benchmark harness under its protocol, beside ours and SB3's: EvoTorch's PGPE.

An adapter gives the harness what it uses of an SB3 model: ``num_timesteps``, ``learn(total, callback)`` (the protocol's
SB3 callbacks are called once per generation: its evaluations then fall on generation boundaries) and ``predict``.
EvoTorch's GymNE takes no seed for its envs: its episodes draw their own start states, so a run is not reproducible
bit for bit (torch and numpy are seeded). Runs are short (about a minute): no mid-run checkpoints.
"""

from __future__ import annotations

from typing import Any

import numpy as np


class EvoTorchPGPE:
    """EvoTorch's PGPE (``evotorch.algorithms.PGPE``) on its own ``GymNE`` problem, evaluated in this process.

    :param env_id: the gymnasium env id
    :param seed: seeds torch and numpy
    :param problem: keyword arguments of ``GymNE`` (e.g. ``network``, ``observation_normalization``, ``num_episodes``)
    :param hyperparams: keyword arguments of ``PGPE`` (e.g. ``popsize``, ``radius_init``, ``center_learning_rate``)
    """

    algorithm_name = "evotorch_pgpe"

    def __init__(self, env_id: str, seed: int, problem: dict[str, Any], hyperparams: dict[str, Any]) -> None:
        import torch
        from evotorch.algorithms import PGPE
        from evotorch.neuroevolution import GymNE

        torch.manual_seed(seed)
        np.random.seed(seed)
        self.problem = GymNE(env=env_id, num_actors=0, **problem)
        self.searcher = PGPE(self.problem, **hyperparams)
        self.logger = None
        self._policy: Any = None

    @property
    def num_timesteps(self) -> int:
        return int(self.searcher.status.get("total_interaction_count", 0)) if self.searcher.step_count else 0

    def get_env(self) -> None:
        return None

    def get_vec_normalize_env(self) -> None:
        return None

    def learn(self, total_timesteps: int, callback: Any = None, **_: Any) -> EvoTorchPGPE:
        from stable_baselines3.common.callbacks import CallbackList

        callbacks = CallbackList(list(callback or []))
        callbacks.init_callback(self)  # type: ignore[arg-type]
        callbacks.on_training_start({}, {})
        target = self.num_timesteps + total_timesteps
        while self.num_timesteps < target:
            callbacks.on_rollout_start()
            self.searcher.step()
            self._policy = None
            callbacks.update_locals({"dones": None})
            if not callbacks.on_step():
                break
            callbacks.on_rollout_end()
        callbacks.on_training_end()
        return self

    def predict(self, obs: np.ndarray, deterministic: bool = True) -> tuple[np.ndarray, None]:
        import torch

        if self._policy is None:
            self._policy = self.problem.to_policy(self.searcher.status["center"])
        with torch.no_grad():
            action = self._policy(torch.as_tensor(obs, dtype=torch.float32)).numpy()
        return action, None
