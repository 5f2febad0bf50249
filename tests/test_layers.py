"""The layers, as the code has them: the algorithm folders of the registry apart from each other and above common, and
the engine's worker side free of torch and SB3 (pyproject.toml's import-linter contracts check the fixed layers)."""

from __future__ import annotations

import itertools
import subprocess
import sys

import grimp
import pytest

from sb3_gradfree import ALGORITHMS

#: the package of each registered algorithm (its folder), e.g. ``sb3_gradfree.cem``
ALGORITHM_PACKAGES = sorted({algo.__module__.rsplit(".", 1)[0] for algo in ALGORITHMS.values()})
#: the layers below the algorithms
BELOW = ["sb3_gradfree.common", "sb3_gradfree.hyperparams", "sb3_gradfree.engine", "sb3_gradfree.checks"]


@pytest.fixture(scope="module")
def graph():
    return grimp.build_graph("sb3_gradfree")


def test_every_algorithm_is_a_folder_of_its_own():
    assert all(package.count(".") == 1 for package in ALGORITHM_PACKAGES), ALGORITHM_PACKAGES
    assert len(ALGORITHM_PACKAGES) == len(ALGORITHMS)


@pytest.mark.parametrize(("one", "other"), list(itertools.permutations(ALGORITHM_PACKAGES, 2)))
def test_algorithm_folders_do_not_import_each_other(graph, one, other):
    assert graph.find_shortest_chain(importer=one, imported=other, as_packages=True) is None


@pytest.mark.parametrize("algorithm", ALGORITHM_PACKAGES)
@pytest.mark.parametrize("lower", BELOW)
def test_lower_layers_do_not_import_an_algorithm(graph, algorithm, lower):
    assert graph.find_shortest_chain(importer=lower, imported=algorithm, as_packages=True) is None


WORKER_SIDE = ["sb3_gradfree.engine.worker_process", "sb3_gradfree.engine.processes", "sb3_gradfree.engine.ray_actors"]


@pytest.mark.parametrize("module", [*WORKER_SIDE, "sb3_gradfree.checks"])
def test_the_worker_side_starts_without_torch_and_sb3(module):
    """What a worker process or Ray actor imports loads neither torch nor SB3 (nor the algorithms)."""
    code = (
        f"import sys, {module}; "
        "print(sorted(name for name in ('torch', 'stable_baselines3', 'sb3_gradfree.common') if name in sys.modules))"
    )
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert loaded == "[]"
