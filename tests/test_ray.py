"""The Ray backend on a real multi-node Ray cluster (head + 2 worker nodes), inside a loopback-only netns.

The cluster runs in a subprocess in its own network namespace (tests/scenarios/ray_cluster.py); this process checks
its results against a run of the same model with the in-process engine.
"""

from __future__ import annotations

import hashlib
import json
import os

import pytest

from tests.netns import loopback_namespace, run_in_namespace
from tests.scenarios.settings import TIMESTEPS, make_reference_model


@pytest.fixture(scope="module")
def ray_result(tmp_path_factory):
    out = tmp_path_factory.mktemp("ray") / "result.json"
    with loopback_namespace(f"sb3gf-ray-{os.getpid()}") as namespace:
        completed = run_in_namespace(namespace, "tests.scenarios.ray_cluster", str(out), timeout=400)
    assert completed.returncode == 0, completed.stdout[-3000:] + completed.stderr[-5000:]
    return json.loads(out.read_text())


@pytest.fixture(scope="module")
def reference():
    model = make_reference_model(evaluator="batched").learn(TIMESTEPS)
    theta = model.policy.parameters_vector()
    return {
        "theta_sha256": hashlib.sha256(theta.tobytes()).hexdigest(),
        "iterations": model.iteration,
        "num_timesteps": model.num_timesteps,
        "episodes": len(model.ep_info_buffer),
    }


def test_ray_cluster_is_multi_node_on_loopback(ray_result):
    assert ray_result["node_addresses"] == ["127.0.0.1"]
    assert ray_result["n_alive_nodes"] == 3
    assert len(set(ray_result["undisturbed"]["surviving_actor_nodes"])) == 2  # one actor on each worker node


def test_ray_matches_in_process_engine(ray_result, reference):
    undisturbed = ray_result["undisturbed"]
    assert undisturbed["lost_actors"] == 0
    assert {key: undisturbed[key] for key in reference} == reference


def test_ray_node_failure_changes_nothing(ray_result, reference):
    """A worker node killed during an iteration: its jobs are re-run elsewhere, none is counted twice."""
    killed = ray_result["killed"]
    assert killed["lost_actors"] == 1
    assert len(killed["surviving_actor_nodes"]) == 1
    assert {key: killed[key] for key in reference} == reference
    n_episodes_per_iteration = (4 + 1) * 2 + 1  # 4 candidates and the elitist theta, 2 episodes each; the centre
    assert killed["episodes"] == killed["iterations"] * n_episodes_per_iteration
