"""The step-by-step timeline of an evaluated iteration, from which the model calls its callbacks.

Backends run whole episodes (in other processes or on other machines) and return only their lengths and returns.
The callbacks then see exactly what K envs stepped in lockstep would have produced (the layout of the batched engine:
each env takes the next pending episode when its episode ends): how many env steps each VecEnv step counts, and which
env finishes which episode at which step. So ``num_timesteps``, ``n_calls``, done flags and episode infos are the
same on every backend, and no callback code runs inside the hot loop.
"""

from __future__ import annotations

import heapq
import time
from typing import TYPE_CHECKING, Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CallbackList, ConvertCallback, ProgressBarCallback
from stable_baselines3.common.type_aliases import MaybeCallback

from sb3_gradfree.engine.jobs import JobResults

if TYPE_CHECKING:
    from sb3_gradfree.common.base import PopulationBasedAlgorithm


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


def replay_steps(model: PopulationBasedAlgorithm, results: JobResults, callback: BaseCallback) -> bool:
    """Count an iteration's steps and episodes on ``model`` and call the callback at each step of the lockstep timeline.

    Callbacks see ``dones`` and ``infos`` (``info["episode"]`` with return ``r``, length ``l``, time ``t``, as from
    SB3's Monitor, at the step an episode ends); ``rewards`` are zeros: per-step rewards are not sent back by the
    workers. Returns False as soon as the callback does.
    """
    n_envs = model.n_envs
    n_active, ends, slots = lockstep_timeline(results.lengths, n_envs)
    elapsed = round(time.time() - model.start_time / 1e9, 6)
    episodes = [
        {"r": round(float(r), 6), "l": int(length), "t": elapsed} for r, length in zip(results.returns, results.lengths)
    ]
    order = np.lexsort((slots, ends)).tolist()
    if is_noop_callback(callback):  # nothing to call per step: count in one go
        model.num_timesteps += int(results.lengths.sum())
        model._update_info_buffer([{"episode": episodes[job]} for job in order], np.ones(len(order), dtype=bool))
        model._episode_num += len(order)
        return True
    no_dones, zero_rewards = np.zeros(n_envs, dtype=bool), np.zeros(n_envs)
    no_infos: list[dict[str, Any]] = [{} for _ in range(n_envs)]
    position, passed = 0, None
    for step, count in enumerate(n_active.tolist(), start=1):
        model.num_timesteps += count
        dones, infos = no_dones, no_infos
        if position < len(order) and ends[order[position]] == step:
            dones, infos = np.zeros(n_envs, dtype=bool), [{} for _ in range(n_envs)]
            while position < len(order) and ends[order[position]] == step:
                job = order[position]
                dones[slots[job]], infos[slots[job]] = True, {"episode": episodes[job]}
                position += 1
            model._update_info_buffer(infos, dones)
            model._episode_num += int(dones.sum())
        if dones is not passed:  # the callbacks hold these very objects until they change (most steps end nothing)
            callback.update_locals({"dones": dones, "infos": infos, "rewards": zero_rewards})
            passed = dones
        if not callback.on_step():
            return False
    return True


class TimestepProgressBarCallback(ProgressBarCallback):
    """SB3's progress bar, advanced by the model's ``num_timesteps`` instead of ``num_envs`` per VecEnv step."""

    def _on_training_start(self) -> None:
        self.start_timesteps = self.model.num_timesteps
        super()._on_training_start()

    def _on_step(self) -> bool:
        self.pbar.update(self.model.num_timesteps - self.start_timesteps - self.pbar.n)
        return True


def init_callback(model: PopulationBasedAlgorithm, callback: MaybeCallback, progress_bar: bool) -> BaseCallback:
    """SB3's ``_init_callback``, with a progress bar that follows ``num_timesteps`` (SB3's adds num_envs per VecEnv
    step)."""
    if isinstance(callback, list):
        callback = CallbackList(callback)
    if not isinstance(callback, BaseCallback):
        callback = ConvertCallback(callback)
    if progress_bar:
        callback = CallbackList([callback, TimestepProgressBarCallback()])
    callback.init_callback(model)
    return callback
