"""Policies for the population-based algorithms.

The torch module (``MlpPolicy``) is what SB3 sees: ``predict``, ``save``/``load``, ``evaluate_policy``.
Candidate evaluation never calls it: it uses ``BatchedMlp``, a numpy view of the same network that computes
the actions of K environments at once, each with its own parameter vector.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from itertools import pairwise
from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.preprocessing import is_image_space
from stable_baselines3.common.running_mean_std import RunningMeanStd
from torch import nn

from sb3_gradfree.engine.forward import BatchedMlp, ObsNormalization

#: activation functions supported by both the torch module and the batched numpy forward pass
ACTIVATIONS: dict[type[nn.Module], str] = {nn.ReLU: "relu", nn.Tanh: "tanh", nn.Identity: "identity"}


def check_spaces(observation_space: spaces.Space, action_space: spaces.Space, algorithm: str) -> None:
    """Raise a ``ValueError`` naming the space and what is accepted, before anything is built."""
    if not isinstance(observation_space, spaces.Box) or is_image_space(observation_space):
        raise ValueError(
            f"{algorithm} supports flat (non-image) Box observation spaces only, got observation_space={observation_space}"
        )
    if isinstance(action_space, spaces.Box):
        if not (np.isfinite(action_space.low).all() and np.isfinite(action_space.high).all()):
            raise ValueError(
                f"{algorithm} maps tanh outputs onto the action Box, so its bounds must be finite, "
                f"got action_space={action_space}"
            )
    elif not isinstance(action_space, spaces.Discrete):
        raise ValueError(f"{algorithm} supports Box and Discrete action spaces, got action_space={action_space}")


class MlpPolicy(BasePolicy):
    """Deterministic MLP policy: ``obs -> [Linear -> activation] * len(net_arch) -> Linear -> tanh``.

    With ``normalize_obs`` the policy first normalises each observation with running statistics that it holds itself,
    ``clip((obs - mean) / sqrt(var + 1e-8), -clip_obs, clip_obs)`` as in SB3's VecNormalize. The statistics are torch
    buffers (saved and loaded with the policy); the algorithm updates them from every observation of the candidate
    episodes during ``learn`` and nowhere else, so ``predict``, ``evaluate_policy`` and a loaded model use them frozen.
    This is the observation normalisation of ARS V2 (Mania et al., 2018, https://arxiv.org/abs/1803.07055) and of
    OpenAI ES (Salimans et al., 2017, https://arxiv.org/abs/1703.03864), kept inside the policy as EvoTorch does.

    Box actions: the tanh output in [-1, 1] is rescaled onto the action bounds by SB3's ``unscale_action``.
    Discrete actions: the action is the argmax of the outputs (one per action), as in sb3-contrib's ARS.
    With the defaults on LunarLanderContinuous-v3 the network is 8 -> 128 ReLU -> 2 tanh: 1,410 parameters.

    :param observation_space: flat Box observation space
    :param action_space: Box (finite bounds) or Discrete action space
    :param net_arch: hidden layer sizes
    :param activation_fn: hidden activation, one of ``nn.ReLU``, ``nn.Tanh``, ``nn.Identity``
    :param normalize_obs: normalise observations with the policy's own running statistics (see above)
    :param clip_obs: bound of the normalised observations (with ``normalize_obs``)
    :param normalize_images: SB3's flag (image observations are rejected, so it has no effect)
    :param bias: whether every layer has a bias
    :param zero_output: start from the zero output (the midpoint of the action bounds; action 0 for Discrete): the
        output layer's weights and bias are zero, as sb3-contrib ARS's ``zero_policy`` starts its linear policy. The
        hidden layers keep their random initialisation, so the search starts from the same action everywhere whatever
        the seed (on MountainCarContinuous-v0 a seed's random output layer decides whether a run ever finds the flag)
    """

    #: added to the variance before the square root, as VecNormalize's default epsilon
    obs_epsilon = 1e-8

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Space,
        net_arch: list[int] | None = None,
        activation_fn: type[nn.Module] = nn.ReLU,
        normalize_obs: bool = False,
        clip_obs: float = 10.0,
        normalize_images: bool = True,
        bias: bool = True,
        zero_output: bool = False,
    ) -> None:
        check_spaces(observation_space, action_space, type(self).__name__)
        if activation_fn not in ACTIVATIONS:
            names = ", ".join(f"nn.{cls.__name__}" for cls in ACTIVATIONS)
            raise ValueError(f"activation_fn must be one of {names}, got {activation_fn}")
        net_arch = [128] if net_arch is None else list(net_arch)
        if not all(isinstance(size, int) and size > 0 for size in net_arch):
            raise ValueError(f"net_arch must be a list of positive ints (hidden layer sizes), got {net_arch}")
        if not isinstance(normalize_obs, bool):
            raise ValueError(f"normalize_obs must be True or False, got {normalize_obs!r}")
        if isinstance(clip_obs, bool) or not isinstance(clip_obs, (int, float)) or not clip_obs > 0:
            raise ValueError(f"clip_obs must be a number > 0, got {clip_obs!r}")
        if not isinstance(bias, bool):
            raise ValueError(f"bias must be True or False, got {bias!r}")
        if not isinstance(zero_output, bool):
            raise ValueError(f"zero_output must be True or False, got {zero_output!r}")
        super().__init__(
            observation_space,
            action_space,
            normalize_images=normalize_images,
            squash_output=isinstance(action_space, spaces.Box),
        )
        self.net_arch, self.activation_fn, self.bias = net_arch, activation_fn, bias
        n_out = int(action_space.n) if isinstance(action_space, spaces.Discrete) else spaces.flatdim(action_space)
        self.layer_sizes = [spaces.flatdim(observation_space), *net_arch, n_out]
        modules: list[nn.Module] = []
        for index, (n_in, n_hidden) in enumerate(pairwise(self.layer_sizes)):
            modules.append(nn.Linear(n_in, n_hidden, bias=bias))
            if index < len(net_arch):
                modules.append(activation_fn())
        self.net = nn.Sequential(*modules)
        self.zero_output = zero_output
        if zero_output:
            with th.no_grad():
                for parameter in modules[-1].parameters():
                    parameter.zero_()
        self.normalize_obs, self.clip_obs = normalize_obs, float(clip_obs)
        obs_dim = self.layer_sizes[0]
        # VecNormalize's initial statistics (mean 0, var 1, count 1e-4); float64 buffers are not parameters (theta)
        self.obs_mean: th.Tensor
        self.obs_var: th.Tensor
        self.obs_count: th.Tensor
        self.register_buffer("obs_mean", th.zeros(obs_dim, dtype=th.float64))
        self.register_buffer("obs_var", th.ones(obs_dim, dtype=th.float64))
        self.register_buffer("obs_count", th.tensor(1e-4, dtype=th.float64))

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(
            net_arch=self.net_arch,
            activation_fn=self.activation_fn,
            normalize_obs=self.normalize_obs,
            clip_obs=self.clip_obs,
            bias=self.bias,
            zero_output=self.zero_output,
        )
        return data

    def obs_normalization(self, update: bool) -> ObsNormalization | None:
        """The policy's observation normalisation for the evaluation engine (None without ``normalize_obs``)."""
        if not self.normalize_obs:
            return None
        mean, var = self.obs_mean.cpu().numpy().copy(), self.obs_var.cpu().numpy().copy()
        return ObsNormalization(mean, var, self.obs_epsilon, self.clip_obs, update)

    @contextlib.contextmanager
    def obs_statistics(self) -> Iterator[RunningMeanStd]:
        """The running observation statistics as SB3's RunningMeanStd, written back into the policy on exit."""
        statistics = RunningMeanStd(shape=self.obs_mean.shape)
        statistics.mean, statistics.var = self.obs_mean.cpu().numpy().copy(), self.obs_var.cpu().numpy().copy()
        statistics.count = float(self.obs_count)
        yield statistics
        with th.no_grad():
            self.obs_mean.copy_(th.as_tensor(statistics.mean))
            self.obs_var.copy_(th.as_tensor(statistics.var))
            self.obs_count.fill_(float(statistics.count))

    def forward(self, obs: th.Tensor) -> th.Tensor:
        obs = obs.reshape(len(obs), -1)
        if self.normalize_obs:  # in float64, then float32: the formula of the engine's ObsNormalization
            scale = th.sqrt(self.obs_var + self.obs_epsilon)
            obs = th.clamp((obs.double() - self.obs_mean) / scale, -self.clip_obs, self.clip_obs)
        out = self.net(obs.float())
        if isinstance(self.action_space, spaces.Discrete):
            return out.argmax(dim=1) + int(self.action_space.start)
        return th.tanh(out)

    def _predict(self, observation: th.Tensor, deterministic: bool = True) -> th.Tensor:  # type: ignore[override]
        # The policy is deterministic: ``deterministic`` is accepted for the SB3 interface and has no effect.
        return self(observation)

    @property
    def n_params(self) -> int:
        return sum(p.numel() for p in self.parameters())

    def parameters_vector(self) -> np.ndarray:
        """A float32 copy of all parameters as one flat vector (theta)."""
        return nn.utils.parameters_to_vector(self.parameters()).detach().cpu().numpy().astype(np.float32)

    def load_parameters_vector(self, theta: np.ndarray) -> None:
        """Write a flat vector (as returned by ``parameters_vector``) into the parameters."""
        if theta.shape != (self.n_params,):
            raise ValueError(f"theta must have shape ({self.n_params},), got {theta.shape}")
        with th.no_grad():
            nn.utils.vector_to_parameters(th.as_tensor(theta, dtype=th.float32, device=self.device), self.parameters())

    def batched_forward(self) -> BatchedMlp:
        """The numpy twin of this network used for candidate evaluation."""
        return BatchedMlp(self.layer_sizes, ACTIVATIONS[self.activation_fn], self.action_space, self.bias)


class LinearPolicy(MlpPolicy):
    """Deterministic linear policy: ``obs -> Linear -> tanh`` (Box actions; the argmax of the outputs for Discrete),
    ``MlpPolicy`` without a hidden layer. Linear policies suffice for the MuJoCo locomotion tasks (ARS, Mania et
    al., 2018, https://arxiv.org/abs/1803.07055); EvoTorch's LunarLanderContinuous recipe uses one without bias.

    :param observation_space: flat Box observation space
    :param action_space: Box (finite bounds) or Discrete action space
    :param bias: whether the layer has a bias
    :param normalize_obs: normalise observations with the policy's own running statistics (see ``MlpPolicy``)
    :param clip_obs: bound of the normalised observations (with ``normalize_obs``)
    :param normalize_images: SB3's flag (image observations are rejected, so it has no effect)
    :param zero_output: start from the zero policy (see ``MlpPolicy``), as sb3-contrib ARS's ``zero_policy``
    """

    def __init__(
        self,
        observation_space: spaces.Space,
        action_space: spaces.Space,
        bias: bool = True,
        normalize_obs: bool = False,
        clip_obs: float = 10.0,
        normalize_images: bool = True,
        net_arch: list[int] | None = None,
        zero_output: bool = False,
    ) -> None:
        if net_arch not in (None, []):
            raise ValueError(f"LinearPolicy has no hidden layer: net_arch must be [] or left out, got {net_arch!r}")
        super().__init__(
            observation_space, action_space, net_arch=[], activation_fn=nn.Identity, normalize_obs=normalize_obs,
            clip_obs=clip_obs, normalize_images=normalize_images, bias=bias, zero_output=zero_output,
        )  # fmt: skip

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        del data["activation_fn"]
        return data
