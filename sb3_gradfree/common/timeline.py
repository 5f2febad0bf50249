"""The step-by-step timeline of an evaluated iteration, from which the model calls its callbacks.

Backends run whole episodes (in other processes or on other machines) and return only their lengths and returns.
The callbacks then see exactly what K envs stepped in lockstep would have produced (the layout of the batched engine:
each env takes the next pending episode when its episode ends): how many env steps each VecEnv step counts, and which
env finishes which episode at which step. So ``num_timesteps``, ``n_calls``, done flags and episode infos are the
same on every backend, and no callback code runs inside the hot loop.
"""

from __future__ import annotations

import heapq

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, ConvertCallback, ProgressBarCallback
from stable_baselines3.common.type_aliases import MaybeCallback


def lockstep_timeline(lengths: np.ndarray, n_envs: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Lay jobs of the given episode lengths (in job order) onto ``n_envs`` envs stepped in lockstep.

    :return: ``n_active`` (number of envs running an episode at each VecEnv step, shape (T,)), and for each job the
        VecEnv step at which its episode ends (1-based) and the env slot that ran it
    """
    free = [(0, slot) for slot in range(min(n_envs, len(lengths)))]
    ends = np.zeros(len(lengths), dtype=np.int64)
    slots = np.zeros(len(lengths), dtype=np.int64)
    for job, length in enumerate(lengths.tolist()):
        free_at, slot = heapq.heappop(free)  # the env that finished first (lowest slot on ties) takes the next job
        ends[job], slots[job] = free_at + length, slot
        heapq.heappush(free, (free_at + length, slot))
    n_steps = int(ends.max()) if len(ends) else 0
    change = np.zeros(n_steps + 2, dtype=np.int64)
    np.add.at(change, ends - lengths + 1, 1)
    np.add.at(change, ends + 1, -1)
    return np.cumsum(change)[1 : n_steps + 1], ends, slots


def is_noop_callback(callback: BaseCallback) -> bool:
    """Whether calling the callback per step does nothing (what ``learn(callback=None)`` builds)."""
    if isinstance(callback, CallbackList):
        return all(is_noop_callback(child) for child in callback.callbacks)
    return isinstance(callback, ConvertCallback) and callback.callback is None


class TimestepProgressBarCallback(ProgressBarCallback):
    """SB3's progress bar, advanced by the model's ``num_timesteps`` instead of ``num_envs`` per VecEnv step."""

    def _on_training_start(self) -> None:
        self.start_timesteps = self.model.num_timesteps
        super()._on_training_start()

    def _on_step(self) -> bool:
        self.pbar.update(self.model.num_timesteps - self.start_timesteps - self.pbar.n)
        return True


def build_callback(callback: MaybeCallback, progress_bar: bool) -> BaseCallback:
    """SB3's ``_init_callback`` but for the model: the callback as one BaseCallback, with a progress bar that follows
    ``num_timesteps`` (SB3's adds num_envs per VecEnv step)."""
    if isinstance(callback, list):
        callback = CallbackList(callback)
    if not isinstance(callback, BaseCallback):
        callback = ConvertCallback(callback)
    if progress_bar:
        callback = CallbackList([callback, TimestepProgressBarCallback()])
    return callback
