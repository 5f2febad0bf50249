"""The engine's forward pass: K copies of one MLP in numpy, each with its own parameter vector, and VecNormalize's
observation normalisation with frozen statistics. Numpy only (no torch), so that worker processes start quickly."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from itertools import pairwise

import numpy as np
from gymnasium import spaces


@dataclass(frozen=True)
class ObsNormalization:
    """VecNormalize's observation normalisation with statistics frozen for one iteration (SB3's formula:
    ``clip((obs - mean) / sqrt(var + epsilon), -clip_obs, clip_obs)`` as float32)."""

    mean: np.ndarray
    var: np.ndarray
    epsilon: float
    clip_obs: float
    #: whether the engine must return the moments of the observations it saw (VecNormalize's ``training``)
    update: bool

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return self.into(obs, np.empty(np.shape(obs)), np.empty(np.shape(obs), dtype=np.float32))

    @functools.cached_property
    def std(self) -> np.ndarray:
        return np.sqrt(self.var + self.epsilon)

    def into(self, obs: np.ndarray, scratch: np.ndarray, out: np.ndarray) -> np.ndarray:
        """The normalised ``obs`` written into ``out`` (float32), through ``scratch`` (float64, obs's shape), without
        temporaries (the engine calls it once per step)."""
        np.subtract(obs, self.mean, out=scratch)
        np.divide(scratch, self.std, out=scratch)
        np.maximum(scratch, -self.clip_obs, out=scratch)  # = np.clip for finite numbers, without its Python wrapper
        np.minimum(scratch, self.clip_obs, out=scratch)
        out[...] = scratch
        return out


class BatchedMlp:
    """Numpy forward pass of K copies of one MLP, each copy with its own flat parameter vector.

    The parameter layout is torch's ``parameters_to_vector`` order: for each ``nn.Linear``, weight (out, in) then bias.

    :param layer_sizes: input size, hidden sizes, output size
    :param activation: ``"relu"``, ``"tanh"`` or ``"identity"`` (hidden layers)
    :param action_space: Box (tanh output rescaled onto the bounds) or Discrete (argmax of the outputs)
    :param bias: whether each layer has a bias (after its weight in the layout)
    """

    def __init__(self, layer_sizes: list[int], activation: str, action_space: spaces.Space, bias: bool = True) -> None:
        self.layer_sizes = layer_sizes
        self.activation = activation
        self.bias = bias
        self.discrete = isinstance(action_space, spaces.Discrete)
        if isinstance(action_space, spaces.Discrete):
            self.start = int(action_space.start)
        if isinstance(action_space, spaces.Box):
            self.low = action_space.low.reshape(1, -1).astype(np.float32)
            self.scale = (0.5 * (action_space.high - action_space.low)).reshape(1, -1).astype(np.float32)
            self.action_shape: tuple[int, ...] = action_space.shape
        self.n_params = sum((n_in + bias) * n_out for n_in, n_out in pairwise(layer_sizes))

    def bind(self, params: np.ndarray) -> list[tuple[np.ndarray, np.ndarray | None]]:
        """Views of ``params`` (K, n_params) as per-layer weights (K, out, in) and biases (K, out, 1; None without).

        They stay valid while ``params`` is written in place (a slot that takes a new candidate).
        """
        layers: list[tuple[np.ndarray, np.ndarray | None]] = []
        offset = 0
        for n_in, n_out in pairwise(self.layer_sizes):
            weight = params[:, offset : offset + n_in * n_out].reshape(len(params), n_out, n_in)
            offset += n_in * n_out
            bias = params[:, offset : offset + n_out, None] if self.bias else None
            offset += n_out if self.bias else 0
            layers.append((weight, bias))
        return layers

    def __call__(self, obs: np.ndarray, layers: list[tuple[np.ndarray, np.ndarray | None]]) -> np.ndarray:
        """Actions (in the env's action space) for a batch of K flat observations, one parameter set per row."""
        hidden = obs.reshape(len(obs), -1, 1).astype(np.float32, copy=False)
        for weight, bias in layers[:-1]:
            hidden = np.matmul(weight, hidden)
            if bias is not None:
                hidden += bias
            if self.activation == "relu":
                np.maximum(hidden, 0.0, out=hidden)
            elif self.activation == "tanh":
                np.tanh(hidden, out=hidden)
        weight, bias = layers[-1]
        out = np.matmul(weight, hidden)
        if bias is not None:
            out += bias
        out = out[:, :, 0]
        if self.discrete:
            return out.argmax(axis=1) + self.start
        np.tanh(out, out=out)
        out += 1.0
        out *= self.scale
        out += self.low
        return out.reshape(len(obs), *self.action_shape)
