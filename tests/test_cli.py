"""The command line trains, saves, evaluates, rejects bad hyperparameters, and names each bad input in one line."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import zipfile

import pytest
from PIL import Image

from sb3_gradfree import ALGORITHMS, PopulationES, cli
from sb3_gradfree.cli import build_parser, engine_arguments, inputs, main
from sb3_gradfree.hyperparams import NoPresetWarning


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sb3_gradfree", *args], capture_output=True, text=True, timeout=300)


def test_train_then_evaluate(tmp_path):
    path = tmp_path / "model.zip"
    trained = run(
        "train",
        "--timesteps",
        "3000",
        "--hp",
        "sigma=0.1",
        "n_perturbations=2",
        "top_k=1",
        "--output",
        str(path),
        "--eval-episodes",
        "3",
        "--tensorboard-log",
        str(tmp_path / "tb"),
        "--no-progress-bar",
    )
    assert trained.returncode == 0, trained.stderr
    assert re.search(r"trained PopulationES on LunarLanderContinuous-v3 for \d+ env steps", trained.stdout)
    assert re.search(r"evaluation over 3 episodes: mean return -?\d+\.\d \+/- \d+\.\d", trained.stdout)
    assert path.exists()
    assert (tmp_path / "tb" / "PopulationES_1").is_dir()
    evaluated = run("evaluate", str(path), "--episodes", "3")
    assert evaluated.returncode == 0, evaluated.stderr
    assert re.search(r"evaluation over 3 episodes: mean return", evaluated.stdout)
    gif = tmp_path / "lander.gif"
    recorded = run("record", str(path), "--output", str(gif), "--episodes", "2", "--seed", "5")
    assert recorded.returncode == 0, recorded.stderr
    frames = re.search(r"wrote (\d+) frames to .*; returns seed 5: -?\d+\.\d, seed 6: -?\d+\.\d", recorded.stdout)
    assert frames, recorded.stdout
    with Image.open(gif) as image:
        assert 10 < image.n_frames <= int(frames.group(1))  # the GIF optimiser may merge identical frames
        assert image.size == (300, 200)  # half the env's 600 x 400 render


def test_train_uses_the_env_preset_and_accepts_others(capsys):
    main(["train", "--timesteps", "500", "--eval-episodes", "0", "--no-progress-bar", "--hp", "n_perturbations=4"])
    assert "preset LunarLanderContinuous-v3: {'n_perturbations': 16" in capsys.readouterr().out
    main(["train", "--preset", "seminar-report", "--timesteps", "500", "--eval-episodes", "0", "--no-progress-bar"])
    assert "preset seminar-report: {'n_perturbations': 10, 'sigma': 0.5" in capsys.readouterr().out
    with pytest.warns(DeprecationWarning, match="'seed-report' is now 'seminar-report'"):  # the old name still loads
        main(["train", "--preset", "seed-report", "--timesteps", "500", "--eval-episodes", "0", "--no-progress-bar"])
    with pytest.warns(NoPresetWarning, match="population_es has no preset for MountainCar-v0"):
        main(["train", "--env", "MountainCar-v0", "--timesteps", "500", "--eval-episodes", "0", "--no-progress-bar"])
    assert "preset None: the constructor defaults" in capsys.readouterr().out
    with pytest.raises(SystemExit, match="unknown preset 'fast' of PopulationES; accepted: auto, none, seminar-report"):
        main(["train", "--preset", "fast"])


def test_train_runs_for_the_preset_budget_unless_told(capsys):
    main(["train", "--algo", "cem", "--env", "CartPole-v1", "--eval-episodes", "0", "--no-progress-bar"])
    steps = int(re.search(r"for (\d+) env steps", capsys.readouterr().out).group(1))
    assert 50_000 <= steps <= 50_000 + 32 * 500  # the preset's n_timesteps, to the end of an iteration (32 candidates)
    main(["train", "--algo", "cem", "--env", "CartPole-v1", "--timesteps", "600", "--eval-episodes", "0", "--no-progress-bar"])
    assert int(re.search(r"for (\d+) env steps", capsys.readouterr().out).group(1)) <= 32 * 500


def test_train_zeroth_order_in_process(tmp_path, capsys):
    main(
        [
            "train",
            "--algo",
            "zeroth_order",
            "--timesteps",
            "1000",
            "--eval-episodes",
            "1",
            "--anneal",
            "3",
            "0.95",
            "100",
            "--no-progress-bar",
            "--verbose",
            "0",
        ]
    )
    assert "trained ZerothOrder" in capsys.readouterr().out


def test_bad_hyperparameter_name():
    with pytest.raises(SystemExit, match=r"NAME one of .*n_perturbations"):
        main(["train", "--hp", "learning_rat=0.1"])


def test_bad_algorithm_name(capsys):
    with pytest.raises(SystemExit):
        main(["train", "--algo", "ppo"])
    assert f"accepted: {', '.join(ALGORITHMS)}" in capsys.readouterr().err


@pytest.mark.parametrize(
    "flags",
    [
        ["--evaluator", "processes", "--n-workers", "2"],
        ["--subproc", "--n-envs", "2"],
        ["--evaluator", "envpool"],
        ["--evaluator", "processes", "--n-workers", "2", "--simulator", "envpool"],
    ],
)
def test_train_on_other_evaluators(flags):
    trained = run(
        "train", "--timesteps", "2000", "--hp", "sigma=0.1", "n_perturbations=2", "top_k=1", "--eval-episodes", "1",
        "--no-progress-bar", "--verbose", "0", *flags,
    )  # fmt: skip
    assert trained.returncode == 0, trained.stderr
    assert re.search(r"trained PopulationES on LunarLanderContinuous-v3 for \d+ env steps", trained.stdout)


def test_anneal_is_refused_for_algorithms_that_adapt_sigma(capsys):
    with pytest.raises(SystemExit, match="--anneal works with zeroth_order, population_es; PGPE adapts its sigma itself"):
        main(["train", "--algo", "pgpe", "--anneal", "3", "0.9", "100", "--timesteps", "100"])


def test_counts_are_checked_and_the_engine_keeps_its_own_defaults(capsys):
    for argv, error in [
        (["train", "--n-envs", "0"], "argument --n-envs: an integer >= 1, not 0"),
        (["train", "--eval-episodes", "-1"], "argument --eval-episodes: an integer >= 0, not -1"),
        (["evaluate", "lander.zip", "--episodes", "0"], "argument --episodes: an integer >= 1, not 0"),
        (["record", "lander.zip", "--frame-skip", "0"], "argument --frame-skip: an integer >= 1, not 0"),
    ]:
        with pytest.raises(SystemExit):
            main(argv)
        assert error in capsys.readouterr().err
    env, kwargs = engine_arguments(build_parser().parse_args(["train"]), "batched")
    env.close()
    assert "envs_per_worker" not in kwargs and "env_factory" in kwargs  # the engine's default: 32 in this process
    env, kwargs = engine_arguments(build_parser().parse_args(["train", "--n-envs", "4"]), "processes")
    env.close()
    assert kwargs["envs_per_worker"] == 4


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    """A saved PopulationES zip, the same zip as an older version wrote it (no algorithm_name), and a text file."""
    folder = tmp_path_factory.mktemp("saved")
    path = folder / "pes.zip"
    PopulationES("MlpPolicy", "CartPole-v1", n_perturbations=2, top_k=1, seed=0).save(path)
    old = folder / "old.zip"
    with zipfile.ZipFile(path) as source, zipfile.ZipFile(old, "w") as target:
        for item in source.infolist():
            content = source.read(item)
            if item.filename == "data":
                data = json.loads(content)
                del data["algorithm_name"]
                content = json.dumps(data).encode()
            target.writestr(item, content)
    text = folder / "notes.txt"
    text.write_text("not a model\n")
    return {"zip": path, "old": old, "text": text, "missing": folder / "nosuch.zip"}


def one_line_error(*args: str) -> str:
    """The command's stderr, checked to be a single line (no traceback) after a non-zero exit."""
    result = run(*args)
    assert result.returncode != 0, result.stdout
    assert "Traceback" not in result.stderr, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    return lines[0]


def test_a_zip_of_another_algorithm_is_named(saved):
    line = one_line_error("evaluate", str(saved["zip"]), "--algo", "cem", "--env", "CartPole-v1", "--episodes", "1")
    assert line == (
        f"sb3-gradfree evaluate: {saved['zip']} holds a PopulationES model, not a CEM one: "
        "use --algo population_es (or leave --algo out)"
    )


def test_a_zip_of_an_older_version_lists_the_accepted_algorithms(saved, capsys):
    line = one_line_error("evaluate", str(saved["old"]), "--env", "CartPole-v1", "--episodes", "1")
    assert line == (
        f"sb3-gradfree evaluate: {saved['old']} does not say which algorithm saved it (a zip of an older version): "
        f"pass --algo, one of {', '.join(ALGORITHMS)}"
    )
    main(["evaluate", str(saved["old"]), "--algo", "population_es", "--env", "CartPole-v1", "--episodes", "1"])
    assert "evaluation over 1 episodes" in capsys.readouterr().out


@pytest.mark.parametrize("algo", [[], ["--algo", "cem"]])
def test_a_missing_file_is_named(saved, algo):
    missing = str(saved["missing"])
    assert one_line_error("evaluate", missing, *algo) == f"sb3-gradfree evaluate: no such file: {missing}"
    assert one_line_error("record", missing, *algo) == f"sb3-gradfree record: no such file: {missing}"


def test_a_file_that_is_no_model_zip_is_named(saved):
    text = str(saved["text"])
    expected = f"sb3-gradfree evaluate: {text} is not a model zip (SB3 save)"
    assert one_line_error("evaluate", text) == expected
    assert one_line_error("evaluate", text, "--algo", "cem") == expected
    with pytest.raises(SystemExit, match=re.escape(f"{saved['text'].parent} is not a model zip")):
        main(["evaluate", str(saved["text"].parent)])  # a folder


def test_a_path_without_its_zip_suffix_loads_as_sb3_does(saved, capsys):
    main(["evaluate", str(saved["zip"].with_suffix("")), "--env", "CartPole-v1", "--episodes", "1"])
    assert "evaluation over 1 episodes" in capsys.readouterr().out


def test_an_unknown_env_is_named_before_the_preset_lookup():
    line = one_line_error("train", "--env", "NoSuchEnv-v0")
    assert line.startswith("sb3-gradfree train: unknown env 'NoSuchEnv-v0'; no close match; the shipped presets are for ")
    assert "CartPole-v1" in line
    line = one_line_error("train", "--env", "lunarlander-v2", "--algo", "cem")
    assert line == "sb3-gradfree train: unknown env 'lunarlander-v2'; close matches: LunarLander-v3, LunarLanderContinuous-v3"
    with pytest.raises(SystemExit, match="unknown env 'Pendulum-v0'; close matches: Pendulum-v1"):
        main(["evaluate", "model.zip", "--env", "Pendulum-v0"])
    with pytest.raises(SystemExit, match="unknown env 'nosuchmodule:Env-v0': cannot import 'nosuchmodule'"):
        main(["train", "--env", "nosuchmodule:Env-v0"])


@pytest.mark.parametrize(
    ("env_id", "module", "message"),
    [
        ("HalfCheetah-v5", "mujoco", 'needs MuJoCo, which is not installed: pip install "gymnasium[mujoco]"'),
        ("LunarLanderContinuous-v3", "Box2D", 'needs Box2D, which is not installed: pip install "gymnasium[box2d]"'),
    ],
)
def test_an_env_whose_simulator_is_missing_names_the_install(monkeypatch, env_id, module, message):
    monkeypatch.setattr(inputs, "installed", lambda name: name != module)
    with pytest.raises(SystemExit, match=re.escape(f"sb3-gradfree train: env {env_id!r} {message}")):
        main(["train", "--env", env_id])


def test_help_describes_env_and_states_the_defaults():
    text = run("train", "--help").stdout
    assert re.search(r"--algo ALGO\s+zeroth_order, population_es, cem, pgpe, cmaes, snes\s+\(default: population_es\)", text)
    assert re.search(r"--env ENV\s+gymnasium env id", text)
    assert "(default: LunarLanderContinuous-v3)" in " ".join(text.split())
    assert "(default: None)" not in text
    assert "sb3-gradfree train --algo cem --env CartPole-v1" in run("--help").stdout


def test_record_makes_the_folder_of_its_gif(saved, tmp_path, capsys):
    gif = tmp_path / "new" / "pes.gif"
    main(["record", str(saved["zip"]), "--env", "CartPole-v1", "--output", str(gif), "--frame-skip", "50"])
    assert gif.is_file() and "wrote" in capsys.readouterr().out


def test_an_interrupt_ends_in_one_line(monkeypatch, capsys):
    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "evaluate_command", interrupted)
    with pytest.raises(SystemExit) as stopped:
        main(["evaluate", "model.zip"])
    assert stopped.value.code == 130
    assert capsys.readouterr().err == "sb3-gradfree evaluate: interrupted\n"
