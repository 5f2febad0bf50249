"""Command line: ``sb3-gradfree train|evaluate|record ...`` (also ``python -m sb3_gradfree``)."""

from __future__ import annotations

import argparse
import ast
import sys
from collections.abc import Callable, Sequence

import gymnasium as gym

from sb3_gradfree import __version__, algorithms
from sb3_gradfree.algorithms import ALGORITHMS
from sb3_gradfree.cli import inputs
from sb3_gradfree.cli.commands import (
    EVAL_SEED_OFFSET,
    SUBPROC_ENVS,
    engine_arguments,
    evaluate_command,
    record_command,
    train,
)
from sb3_gradfree.common.population import PopulationBasedAlgorithm
from sb3_gradfree.engine import registry
from sb3_gradfree.hyperparams import DEFAULT_TIMESTEPS

__all__ = ["build_parser", "engine_arguments", "inputs", "main"]


def algorithm_class(name: str) -> type[PopulationBasedAlgorithm]:
    try:
        return algorithms.algorithm_class(name)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def at_least(minimum: int) -> Callable[[str], int]:
    """An argparse type: an integer of at least ``minimum`` (argparse names the option in its error)."""

    def count(text: str) -> int:
        value = int(text)
        if value < minimum:
            raise argparse.ArgumentTypeError(f"an integer >= {minimum}, not {value}")
        return value

    count.__name__ = f"integer >= {minimum}"  # argparse's word for a text that is no integer
    return count


def annealing_value(text: str) -> int | float:
    """WINDOW must stay an int (SigmaAnnealingCallback rejects 3.7); DECAY and TARGET are floats."""
    number = ast.literal_eval(text)
    if isinstance(number, bool) or not isinstance(number, (int, float)):
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}")
    return number


SAVED_ALGO_HELP = f"the algorithm that saved the model (default: the one its zip names): {', '.join(ALGORITHMS)}"
ENV_HELP = (
    "gymnasium env id, e.g. CartPole-v1, Pendulum-v1, LunarLanderContinuous-v3 (Box2D), HalfCheetah-v5 (MuJoCo); "
    "Box2D envs need gymnasium[box2d], MuJoCo ones gymnasium[mujoco]"
)
DEFAULT_ENV = "LunarLanderContinuous-v3"
DESCRIPTION = (
    "Gradient-free reinforcement learning for Stable-Baselines3: train, evaluate and record models of "
    f"{', '.join(algorithms.REGISTRY)}."
)
EXAMPLES = """examples:
  sb3-gradfree train --algo cem --env CartPole-v1 --output cem.zip
  sb3-gradfree evaluate cem.zip --env CartPole-v1 --episodes 10
  sb3-gradfree train --help"""


class HelpFormatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
    """Each option's default after its help, unless the help says it already or there is none to say (None, a flag)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        no_default = any(action.default is value for value in (None, False, True, argparse.SUPPRESS))
        if "default" in text or no_default or action.default == [] or not action.option_strings:
            return text
        return f"{text} (default: %(default)s)"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sb3-gradfree", description=DESCRIPTION, epilog=EXAMPLES, formatter_class=HelpFormatter
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="{train,evaluate,record}")

    train_parser = commands.add_parser(
        "train", help="train a model, save it, and print a final evaluation", formatter_class=HelpFormatter
    )
    train_parser.add_argument("--algo", type=algorithm_class, default="population_es", help=", ".join(ALGORITHMS))
    train_parser.add_argument("--env", default=DEFAULT_ENV, help=ENV_HELP)
    train_parser.add_argument(
        "--timesteps",
        type=at_least(1),
        help=f"training budget in env steps (default: the preset's n_timesteps, else {DEFAULT_TIMESTEPS:,})",
    )
    train_parser.add_argument("--seed", type=int, default=0, help="seed of the model and its envs")
    train_parser.add_argument(
        "--evaluator", choices=list(registry.EVALUATORS), default="auto", help="where candidate episodes run"
    )
    train_parser.add_argument(
        "--simulator", choices=["gymnasium", "envpool"], default="gymnasium", help="what processes / ray workers step"
    )
    train_parser.add_argument(
        "--n-envs",
        type=at_least(1),
        default=None,
        help=f"env copies each process steps in lockstep (default: the engine's, 32 in this process, 8 per worker; "
        f"{SUBPROC_ENVS} with --subproc)",
    )
    train_parser.add_argument("--n-workers", type=at_least(1), default=None, help="worker processes / Ray actors")
    train_parser.add_argument("--ray-address", default=None, help="Ray cluster address (default: RAY_ADDRESS or local)")
    train_parser.add_argument("--subproc", action="store_true", help="step a SubprocVecEnv of --n-envs envs instead")
    train_parser.add_argument(
        "--preset",
        default="auto",
        help="preset of sb3_gradfree/hyperparams (auto: the env's own if shipped; none: the constructor defaults)",
    )
    train_parser.add_argument("--hp", nargs="*", default=[], metavar="NAME=VALUE", help="hyperparameters, e.g. sigma=0.1")
    train_parser.add_argument(
        "--anneal", nargs=3, type=annealing_value, metavar=("WINDOW", "DECAY", "TARGET"), help="add SigmaAnnealingCallback"
    )
    train_parser.add_argument("--tensorboard-log", default=None, help="TensorBoard log directory (default: none)")
    train_parser.add_argument("--output", default=None, help="path of the saved model, .zip (default: not saved)")
    train_parser.add_argument(
        "--eval-episodes", type=at_least(0), default=100, help="episodes of the final evaluation (0: none)"
    )
    train_parser.add_argument("--log-interval", type=int, default=10, help="iterations between log dumps")
    train_parser.add_argument("--no-progress-bar", dest="progress_bar", action="store_false", help="no progress bar")
    train_parser.add_argument("--verbose", type=int, default=1, help="0: silent, 1: log table every --log-interval iterations")
    train_parser.set_defaults(func=train)

    eval_parser = commands.add_parser(
        "evaluate", help="load a saved model and print mean +/- std of its return", formatter_class=HelpFormatter
    )
    eval_parser.add_argument("path", help="saved model (.zip)")
    eval_parser.add_argument("--algo", type=algorithm_class, default=None, help=SAVED_ALGO_HELP)
    eval_parser.add_argument("--env", default=DEFAULT_ENV, help=ENV_HELP)
    eval_parser.add_argument("--episodes", type=at_least(1), default=100, help="evaluation episodes")
    eval_parser.add_argument("--seed", type=int, default=EVAL_SEED_OFFSET, help="env seed of the first episode")
    eval_parser.set_defaults(func=evaluate_command)

    record_parser = commands.add_parser(
        "record", help="play a saved model and write an animated GIF of its episodes", formatter_class=HelpFormatter
    )
    record_parser.add_argument("path", help="saved model (.zip)")
    record_parser.add_argument("--algo", type=algorithm_class, default=None, help=SAVED_ALGO_HELP)
    record_parser.add_argument("--env", default=DEFAULT_ENV, help=ENV_HELP)
    record_parser.add_argument("--output", default="lander.gif", help="path of the GIF")
    record_parser.add_argument("--episodes", type=at_least(1), default=1, help="episodes to play")
    record_parser.add_argument("--seed", type=int, default=EVAL_SEED_OFFSET, help="env seed of the first episode")
    record_parser.add_argument("--frame-skip", type=at_least(1), default=2, help="keep every n-th frame (smaller GIF)")
    record_parser.add_argument("--scale", type=float, default=0.5, help="size of the frames relative to the env's render")
    record_parser.set_defaults(func=record_command)
    return parser


def main(argv: Sequence[str] | None = None) -> None:
    args = build_parser().parse_args(argv)
    try:
        args.func(args)
    except gym.error.DependencyNotInstalled as error:  # e.g. pygame, which rendering an env needs
        raise SystemExit(f"sb3-gradfree {args.command}: {error}") from None
    except KeyboardInterrupt:
        print(f"sb3-gradfree {args.command}: interrupted", file=sys.stderr)
        raise SystemExit(130) from None
