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
from tests.scenarios.settings import KILLS, TIMESTEPS, make_reference_model

#: the whole cluster scenario (start, runs, node removal, actor kills): about 4 minutes on a slow machine here
pytestmark = pytest.mark.timeout(1200)


@pytest.fixture(scope="module")
def ray_result(tmp_path_factory):
    out = tmp_path_factory.mktemp("ray") / "result.json"
    with loopback_namespace(f"sb3gf-ray-{os.getpid()}") as namespace:
        completed = run_in_namespace(namespace, "tests.scenarios.ray_cluster", str(out), timeout=1000)
    assert completed.returncode == 0, completed.stdout[-3000:] + completed.stderr[-5000:]
    return json.loads(out.read_text())


def summary(evaluator: str) -> dict:
    model = make_reference_model(evaluator=evaluator).learn(TIMESTEPS)
    theta = model.policy.parameters_vector()
    return {
        "theta_sha256": hashlib.sha256(theta.tobytes()).hexdigest(),
        "iterations": model.iteration,
        "num_timesteps": model.num_timesteps,
        "episodes": len(model.ep_info_buffer),
    }


@pytest.fixture(scope="module")
def reference():
    return summary("batched")


def test_ray_cluster_is_multi_node_on_loopback(ray_result):
    assert ray_result["node_addresses"] == ["127.0.0.1"]
    assert ray_result["n_alive_nodes"] == 4
    assert len(set(ray_result["undisturbed"]["surviving_actor_nodes"])) == 2  # the two actors on two worker nodes


def test_ray_matches_in_process_engine(ray_result, reference):
    undisturbed = ray_result["undisturbed"]
    assert undisturbed["lost_actors"] == 0
    assert {key: undisturbed[key] for key in reference} == reference


def test_ray_node_failure_changes_nothing(ray_result, reference):
    """The node of an actor removed during an iteration: Ray restarts the actor on the spare node, the lost jobs are
    re-run, none is counted twice."""
    killed = ray_result["node_removed"]
    assert (killed["lost_actors"], killed["worker_restarts"], killed["restart_warnings"]) == (0, 1, 1)
    assert len(set(killed["surviving_actor_nodes"])) == 2
    assert {key: killed[key] for key in reference} == reference
    n_episodes_per_iteration = (4 + 1) * 2 + 1  # 4 candidates and the elitist theta, 2 episodes each; the centre
    assert killed["episodes"] == killed["iterations"] * n_episodes_per_iteration


def test_ray_actors_killed_at_random_points_change_nothing(ray_result, reference):
    killed = ray_result["actors_killed"]
    assert (killed["lost_actors"], killed["worker_restarts"], killed["restart_warnings"]) == (0, KILLS, KILLS)
    assert {key: killed[key] for key in reference} == reference


def test_ray_with_envpool_matches_in_process_envpool(ray_result):
    assert ray_result["envpool"]["lost_actors"] == 0
    expected = summary("envpool")
    assert {key: ray_result["envpool"][key] for key in expected} == expected
