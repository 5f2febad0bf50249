"""RL Zoo (rl_zoo3, https://github.com/DLR-RM/rl-baselines3-zoo) for the package's algorithms: its ``train`` (with
``--optimize``, its Optuna search), ``enjoy`` and plotting scripts, with our algorithms registered under their
names (``population_es``, ``zeroth_order``, ``cem``, ``pgpe``, ``cmaes``) and our presets as the zoo's
hyperparameter file. Install with ``pip install "sb3_gradfree[zoo]"``.

::

    python -m sb3_gradfree.zoo train --algo zeroth_order --env Pendulum-v1 -n 200000 --seed 0
    python -m sb3_gradfree.zoo train --algo population_es --env CartPole-v1 --optimize --n-trials 20 --n-jobs 1
    python -m sb3_gradfree.zoo enjoy --algo zeroth_order --env Pendulum-v1 -f logs --no-render -n 1000
    python -m sb3_gradfree.zoo plot_train --algo zeroth_order --env Pendulum-v1 -f logs

``train`` reads the hyperparameters of ``--env`` from the algorithm's presets (``sb3_gradfree.hyperparams``,
written in the zoo's format into the log folder) unless ``--conf-file`` is given; an env without a preset gets the
constructor defaults (the zoo's ``default`` entry); a preset's ``lin_X`` schedule of any hyperparameter (the zoo itself
reads it only for ``learning_rate``) becomes SB3's linear schedule. ``--optimize`` samples the search space of
``sb3_gradfree.hyperparams.search_spaces``, the one ``benchmarks/tune.py`` searched the presets with.
"""

from __future__ import annotations

import functools
import sys
from pathlib import Path
from typing import Any

import yaml

from sb3_gradfree.algorithms import ALGORITHMS
from sb3_gradfree.common.population import PopulationBasedAlgorithm
from sb3_gradfree.hyperparams import DEFAULT_TIMESTEPS, env_presets, load_preset, schedule_value
from sb3_gradfree.hyperparams.search_spaces import search_space, trial_kwargs

#: the zoo's scripts that this entry point runs
SCRIPTS = ("train", "enjoy", "plot_train", "plot_from_file", "all_plots")


def import_zoo() -> Any:
    try:
        import rl_zoo3
    except ImportError as error:
        raise ImportError('the RL Zoo entry point needs rl_zoo3: pip install "sb3_gradfree[zoo]"') from error
    return rl_zoo3


def register() -> None:
    """Add our algorithms to rl_zoo3's registry (``ALGOS``) and their samplers to its Optuna search."""
    import_zoo()
    from rl_zoo3 import hyperparams_opt, utils

    for name, algorithm in ALGORITHMS.items():
        utils.ALGOS[name] = zoo_algorithm(algorithm)
        hyperparams_opt.HYPERPARAMS_SAMPLER[name] = zoo_sampler(name)
        hyperparams_opt.HYPERPARAMS_CONVERTER[name] = zoo_converter(name)


@functools.cache
def zoo_algorithm(algorithm: type[PopulationBasedAlgorithm]) -> type[PopulationBasedAlgorithm]:
    """``algorithm`` as the zoo builds it from a hyperparameter file: a ``lin_X`` string of any hyperparameter becomes
    SB3's linear schedule (rl_zoo3 converts only its own few, such as ``learning_rate``, and passes others as they
    are), and a preset's renamed parameters take their current names. The same class otherwise: its models save and
    load as the algorithm's own."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs = algorithm.with_current_names({key: schedule_value(value) for key, value in kwargs.items()})
        algorithm.__init__(self, *args, **kwargs)

    return type(algorithm.__name__, (algorithm,), {"__init__": __init__, "__doc__": algorithm.__doc__})


def zoo_sampler(algorithm: str) -> Any:
    def sample(trial: Any, n_actions: int, n_envs: int, additional_args: dict) -> dict[str, Any]:
        return search_space(algorithm)(trial)

    return sample


def zoo_converter(algorithm: str) -> Any:
    def convert(params: dict[str, Any]) -> dict[str, Any]:
        return trial_kwargs(algorithm, params)

    return convert


def zoo_entry(preset: dict[str, Any]) -> dict[str, Any]:
    """One preset as an entry of the zoo's hyperparameter file (``policy`` and ``n_timesteps`` first)."""
    preset = dict(preset)
    return {
        "policy": preset.pop("policy", "MlpPolicy"),
        "n_timesteps": preset.pop("n_timesteps", DEFAULT_TIMESTEPS),
        **preset,
    }


def zoo_hyperparams(algorithm: str) -> dict[str, dict[str, Any]]:
    """The zoo's hyperparameter file of ``algorithm``: one entry per env preset, and ``default`` (the constructor
    defaults) for the other envs."""
    entries = {env_id: zoo_entry(load_preset(algorithm, env_id)) for env_id in env_presets(algorithm)}
    return {**entries, "default": {"policy": "MlpPolicy", "n_timesteps": DEFAULT_TIMESTEPS}}


def option_value(argv: list[str], *names: str) -> str | None:
    """The value of a command-line option (``--name value`` or ``--name=value``), or None."""
    for index, arg in enumerate(argv):
        for name in names:
            if arg == name and index + 1 < len(argv):
                return argv[index + 1]
            if arg.startswith(name + "="):
                return arg.split("=", 1)[1]
    return None


def with_presets_file(argv: list[str]) -> list[str]:
    """``train``'s arguments, with our presets as ``--conf-file`` unless one is given."""
    if option_value(argv, "-conf", "--conf-file") is not None:
        return argv
    algorithm = option_value(argv, "--algo")
    if algorithm not in ALGORITHMS:
        return argv  # the zoo's own algorithms read the zoo's own files
    folder = Path(option_value(argv, "-f", "--log-folder") or "logs")
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"sb3_gradfree_{algorithm}.yml"
    path.write_text(yaml.safe_dump(zoo_hyperparams(algorithm), sort_keys=False))
    return [*argv, "--conf-file", str(path)]


def script_function(script: str) -> Any:
    """The zoo's function of ``script`` (the plotting ones need its ``plots`` extra: seaborn, pandas)."""
    if script == "train":
        from rl_zoo3.train import train

        return train
    if script == "enjoy":
        from rl_zoo3.enjoy import enjoy

        return enjoy
    from rl_zoo3 import plots

    return getattr(plots, script)


def main(argv: list[str] | None = None) -> None:
    """``python -m sb3_gradfree.zoo SCRIPT [ARGS]``: rl_zoo3's script with our algorithms registered."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] not in SCRIPTS:
        raise SystemExit(f"usage: python -m sb3_gradfree.zoo SCRIPT [ARGS]; SCRIPT is one of {', '.join(SCRIPTS)}")
    register()
    script, args = argv[0], argv[1:]
    if script == "train":
        args = with_presets_file(args)
    saved_argv = sys.argv
    sys.argv = [f"rl_zoo3 {script}", *args]
    try:
        script_function(script)()
    finally:
        sys.argv = saved_argv


if __name__ == "__main__":
    main()
