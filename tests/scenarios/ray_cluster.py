"""Train on a real two-worker-node Ray cluster, undisturbed and with one worker node killed mid-iteration.

Run inside a loopback-only network namespace (tests/test_ray.py does that), so every Ray address is 127.0.0.1.
Usage: ``python -m tests.scenarios.ray_cluster OUT.json``; writes the final parameters and what happened.
"""

from __future__ import annotations

import hashlib
import json
import sys
import threading

import ray
from ray.cluster_utils import Cluster
from stable_baselines3.common.callbacks import BaseCallback

from tests.scenarios.settings import RAY_KWARGS, TIMESTEPS, make_reference_model


class KillNodeDuringIteration(BaseCallback):
    """At the start of iteration ``iteration``, remove ``node`` from the cluster shortly after its chunks were sent."""

    def __init__(self, cluster: Cluster, node, iteration: int, delay: float = 0.05) -> None:
        super().__init__()
        self.cluster, self.node, self.iteration, self.delay = cluster, node, iteration, delay
        self.killed = False

    def _on_rollout_start(self) -> None:
        if self.model.iteration == self.iteration and not self.killed:
            self.killed = True
            threading.Timer(self.delay, self.cluster.remove_node, args=(self.node,), kwargs={"allow_graceful": False}).start()

    def _on_step(self) -> bool:
        return True


def train(address: str, callback: BaseCallback | None = None) -> dict:
    model = make_reference_model(evaluator="ray", evaluator_kwargs={"address": address, **RAY_KWARGS})
    model.learn(TIMESTEPS, callback=callback)
    evaluator = model._evaluator
    node_ids = ray.get([actor.node_id.remote() for actor in evaluator.actors])
    theta = model.policy.parameters_vector()
    record = {
        "theta_sha256": hashlib.sha256(theta.tobytes()).hexdigest(),
        "iterations": model.iteration,
        "num_timesteps": model.num_timesteps,
        "episodes": len(model.ep_info_buffer),
        "lost_actors": evaluator.lost,
        "surviving_actor_nodes": node_ids,
    }
    model.close()
    return record


def main(out_path: str) -> None:
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 0, "include_dashboard": False})
    workers = [cluster.add_node(num_cpus=1) for _ in range(2)]
    cluster.wait_for_nodes()
    result = {"undisturbed": train(cluster.address)}
    result["node_addresses"] = sorted({node["NodeManagerAddress"] for node in ray.nodes()})
    result["n_alive_nodes"] = sum(node["Alive"] for node in ray.nodes())
    result["killed"] = train(cluster.address, KillNodeDuringIteration(cluster, workers[1], iteration=2))
    ray.shutdown()
    cluster.shutdown()
    with open(out_path, "w") as file:
        json.dump(result, file, indent=2)


if __name__ == "__main__":
    main(sys.argv[1])
