"""TensorBoard: the event file holds the documented tags."""

from __future__ import annotations

import glob
import re

from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from sb3_gradfree import SigmaAnnealingCallback
from tests.conftest import ALGOS, make_model
from tests.netns import REPO_ROOT

DOCS = REPO_ROOT / "docs" / "tensorboard.md"


def documented_tags() -> tuple[set[str], dict[str, set[str]]]:
    """The keys docs/tensorboard.md lists: those of every algorithm (its first table; ``_mean`` after a key ending in
    ``_best`` is that key's sibling) and each algorithm's own (the last column of its second table)."""
    tables = [block for block in DOCS.read_text().split("\n\n") if block.lstrip().startswith("|")]
    common: set[str] = set()
    for row in tables[0].splitlines()[2:]:
        key = ""
        for token in re.findall(r"`([^`]+)`", row.split("|")[1]):
            key = key.rsplit("_", 1)[0] + token if token.startswith("_") else token
            common.add(key)
    own = {}
    for row in tables[1].splitlines()[2:]:
        cells = [cell.strip() for cell in row.strip("|").split("|")]
        own[cells[0]] = {token for token in re.findall(r"`([^`]+)`", cells[-1]) if "/" in token}
    return common, own


def test_the_docs_list_every_algorithm_and_the_keys_an_iteration_logs():
    common, own = documented_tags()
    assert {"train/candidate_return_mean", "train/candidate_return_std", "time/fps"} <= common
    assert set(own) == {algo.__name__ for algo in ALGOS}
    assert own["PGPE"] == {"train/learning_rate", "train/speed"}


def test_tensorboard_tags(algo, tmp_path):
    """The event file holds every key docs/tensorboard.md lists for the algorithm, and logs no train/ or engine/ key
    that the page leaves out."""
    optional = {"PopulationES": {"elitism": True}, "CMAES": {"restarts": 1}}.get(algo.__name__, {})  # their own keys
    model = make_model(algo, seed=0, tensorboard_log=str(tmp_path), n_center_episodes=1, **optional)
    callback = SigmaAnnealingCallback() if algo.supports_sigma_annealing else None
    model.learn(2_000, tb_log_name="run", callback=callback)
    (event_file,) = glob.glob(str(tmp_path / "run_1" / "events.out.tfevents.*"))
    accumulator = EventAccumulator(event_file)
    accumulator.Reload()
    tags = set(accumulator.Tags()["scalars"])
    common, own = documented_tags()
    annealed = {"train/sigma_rolling_reward"} if callback else set()
    documented = common | own[algo.__name__] | annealed
    assert documented <= tags
    logged = {tag for tag in tags if tag.split("/")[0] in ("train", "engine")}
    assert logged <= documented, f"logged but not in docs/tensorboard.md: {sorted(logged - documented)}"
    sigma_events = accumulator.Scalars("train/sigma")
    assert len(sigma_events) == model.iteration
    assert sigma_events[-1].step == model.num_timesteps


def test_default_run_name_is_the_algorithm(algo, tmp_path):
    make_model(algo, seed=0, tensorboard_log=str(tmp_path)).learn(500)
    assert glob.glob(str(tmp_path / f"{algo.__name__}_1" / "events.out.tfevents.*"))
