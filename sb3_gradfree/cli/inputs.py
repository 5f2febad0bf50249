"""What the command line checks before it starts: the env id, the saved model's file and algorithm, the optional
packages a command needs. Each problem ends the command with one line naming it (``SystemExit``)."""

from __future__ import annotations

import difflib
import importlib
import importlib.util
import json
import os
import zipfile
from typing import Any, cast

import gymnasium as gym
from gymnasium.envs.registration import find_highest_version, parse_env_id

from sb3_gradfree import algorithms
from sb3_gradfree.common.saved import saved_algorithm
from sb3_gradfree.hyperparams import env_presets, shipped_presets

#: the optional dependency of gymnasium's env families: (entry-point prefix, module to find, what to install)
ENV_DEPENDENCIES = [
    ("gymnasium.envs.mujoco", "mujoco", "MuJoCo", 'pip install "gymnasium[mujoco]"'),
    ("gymnasium.envs.box2d", "Box2D", "Box2D", 'pip install "gymnasium[box2d]"'),
]


def close_matches(env_id: str, n: int = 5) -> list[str]:
    """The registered env ids closest to ``env_id`` (compared without case)."""
    ids = {str(name).lower(): str(name) for name in gym.registry}
    return [ids[match] for match in difflib.get_close_matches(env_id.lower(), list(ids), n=n, cutoff=0.6)]


def installed(module: str) -> bool:
    return importlib.util.find_spec(module) is not None


def registered_spec(env_id: str, command: str) -> Any:
    """The EnvSpec ``gym.make(env_id)`` would use (``module:Env-v0`` imports the module first), else None."""
    module, _, name = env_id.rpartition(":")
    if module:
        try:
            importlib.import_module(module)
        except ImportError as error:
            raise SystemExit(f"sb3-gradfree {command}: unknown env {env_id!r}: cannot import {module!r} ({error})") from None
    if name in gym.registry:
        return gym.registry[name]
    try:
        namespace, base, version = parse_env_id(name)
    except gym.error.Error:
        return None
    latest = find_highest_version(namespace, base) if version is None else None
    return None if latest is None else gym.registry[f"{namespace + '/' if namespace else ''}{base}-v{latest}"]


def check_env_id(env_id: str, command: str) -> None:
    """Refuse an env id gymnasium does not know (naming the close ones) or whose simulator is not installed."""
    spec = registered_spec(env_id, command)
    if spec is None:
        matches = close_matches(env_id.rpartition(":")[2])
        preset_envs = sorted({env for algorithm in shipped_presets() for env in env_presets(algorithm)})
        hint = (
            f"close matches: {', '.join(matches)}"
            if matches
            else f"no close match; the shipped presets are for {', '.join(preset_envs)}"
        )
        raise SystemExit(f"sb3-gradfree {command}: unknown env {env_id!r}; {hint}")
    entry_point = spec.entry_point if isinstance(spec.entry_point, str) else ""
    for prefix, module, simulator, install in ENV_DEPENDENCIES:
        if entry_point.startswith(prefix) and not installed(module):
            raise SystemExit(f"sb3-gradfree {command}: env {env_id!r} needs {simulator}, which is not installed: {install}")


def check_installed(module: str, command: str, purpose: str, install: str) -> None:
    if not installed(module):
        raise SystemExit(f"sb3-gradfree {command}: {purpose} needs {module}, which is not installed: {install}")


def model_file(path: str, command: str) -> str:
    """``path`` if it is a model zip (or ``path.zip`` is: SB3 adds the suffix), else one line naming the problem."""
    found = path if os.path.exists(path) else f"{path}.zip" if os.path.isfile(f"{path}.zip") else None
    if found is None:
        raise SystemExit(f"sb3-gradfree {command}: no such file: {path}")
    try:
        with zipfile.ZipFile(found) as archive:
            json.loads(archive.read("data"))
    except (OSError, KeyError, ValueError, zipfile.BadZipFile):
        raise SystemExit(f"sb3-gradfree {command}: {found} is not a model zip (SB3 save)") from None
    return found


def load_saved(path: str, algo: Any, command: str) -> Any:
    """The model saved at ``path``, loaded with ``algo`` (a class, or None: the one its zip names)."""
    path = model_file(path, command)
    classes = algorithms.registered()
    accepted = ", ".join(classes)
    saved = saved_algorithm(path)
    if saved is not None and saved not in classes:
        raise SystemExit(
            f"sb3-gradfree {command}: {path} was saved by {saved!r}, an algorithm this version lacks ({accepted})"
        )
    if algo is None and saved is None:
        raise SystemExit(
            f"sb3-gradfree {command}: {path} does not say which algorithm saved it (a zip of an older version): "
            f"pass --algo, one of {accepted}"
        )
    if algo is not None and saved is not None and saved != algo.algorithm_name:
        raise SystemExit(
            f"sb3-gradfree {command}: {path} holds a {classes[saved].__name__} model, not a {algo.__name__} one: "
            f"use --algo {saved} (or leave --algo out)"
        )
    cls = algo if algo is not None else classes[cast(str, saved)]
    try:
        return cls.load(path, device="cpu")
    except (ValueError, KeyError, TypeError, RuntimeError, AttributeError) as error:
        message = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise SystemExit(f"sb3-gradfree {command}: cannot load {path} as a {cls.__name__} model: {message}") from None
