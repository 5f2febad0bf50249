"""Train on a real Ray cluster (a head without CPUs, two worker nodes for the two actors and one spare), undisturbed,
with the node of one actor removed mid-iteration (Ray restarts the actor on the spare node), with actors killed at four
random points, and with EnvPool as the simulator.

Run inside a loopback-only network namespace (tests/test_ray.py does that), so every Ray address is 127.0.0.1.
Usage: ``python -m tests.scenarios.ray_cluster OUT.json``; writes the final parameters and what happened.
"""

from __future__ import annotations

import hashlib
import json
import sys
import threading
import warnings

import ray
from ray.cluster_utils import Cluster
from stable_baselines3.common.callbacks import BaseCallback

from sb3_gradfree import WorkerRestartWarning
from tests.scenarios.settings import KILLS, RAY_KWARGS, TIMESTEPS, KillAtRandomPoints, make_reference_model


class KillNodeDuringIteration(BaseCallback):
    """At the start of iteration ``iteration``, remove the node of actor 1 shortly after its chunks were sent."""

    def __init__(self, cluster: Cluster, iteration: int, delay: float = 0.05) -> None:
        super().__init__()
        self.cluster, self.iteration, self.delay = cluster, iteration, delay
        self.killed = False

    def _on_rollout_start(self) -> None:
        if self.model.iteration == self.iteration and not self.killed:
            self.killed = True
            node_id = ray.get(self.model._evaluator.actors[1].node_id.remote())
            (node,) = [node for node in self.cluster.worker_nodes if node.node_id == node_id]
            threading.Timer(self.delay, self.cluster.remove_node, args=(node,), kwargs={"allow_graceful": False}).start()

    def _on_step(self) -> bool:
        return True


class KillActors(KillAtRandomPoints):
    """Kills a random actor (Ray restarts it) at random points."""

    def kill(self) -> None:
        actors = self.model._evaluator.actors
        ray.kill(actors[int(self.rng.integers(len(actors)))], no_restart=False)


def train(address: str, callback: BaseCallback | None = None, **options) -> dict:
    model = make_reference_model(evaluator="ray", evaluator_kwargs={"address": address, **RAY_KWARGS, **options})
    with warnings.catch_warnings(record=True) as warned:
        warnings.simplefilter("always", WorkerRestartWarning)
        model.learn(TIMESTEPS, callback=callback)
    if isinstance(callback, KillAtRandomPoints):
        callback.join()
    evaluator = model._evaluator
    node_ids = ray.get([actor.node_id.remote() for actor in evaluator.actors])
    theta = model.policy.parameters_vector()
    record = {
        "theta_sha256": hashlib.sha256(theta.tobytes()).hexdigest(),
        "iterations": model.iteration,
        "num_timesteps": model.num_timesteps,
        "episodes": len(model.ep_info_buffer),
        "lost_actors": evaluator.lost,
        "worker_restarts": evaluator.worker_restarts,
        "restart_warnings": sum(issubclass(warning.category, WorkerRestartWarning) for warning in warned),
        "surviving_actor_nodes": node_ids,
    }
    model.close()
    return record


def main(out_path: str) -> None:
    # a dead node is noticed after 3 failed health checks 1 s apart (Ray's defaults: 5, 3 s apart)
    health_checks = {"health_check_period_ms": 1000, "health_check_failure_threshold": 3}
    head = {"num_cpus": 0, "include_dashboard": False, "_system_config": health_checks}
    cluster = Cluster(initialize_head=True, head_node_args=head)
    for _ in range(3):
        cluster.add_node(num_cpus=1)
    cluster.wait_for_nodes()
    result = {"undisturbed": train(cluster.address)}
    result["node_addresses"] = sorted({node["NodeManagerAddress"] for node in ray.nodes()})
    result["n_alive_nodes"] = sum(node["Alive"] for node in ray.nodes())
    result["envpool"] = train(cluster.address, simulator="envpool")
    kills = KillActors(KILLS, last_iteration=12, max_delay=0.03)
    result["actors_killed"] = train(cluster.address, kills, max_worker_restarts=KILLS)
    result["node_removed"] = train(cluster.address, KillNodeDuringIteration(cluster, iteration=2))
    ray.shutdown()
    cluster.shutdown()
    with open(out_path, "w") as file:
        json.dump(result, file, indent=2)


if __name__ == "__main__":
    main(sys.argv[1])
