"""Settings shared by the scenarios that run in other processes and the tests that check them."""

from __future__ import annotations

from sb3_gradfree import PopulationES

ENV_ID = "LunarLanderContinuous-v3"
TIMESTEPS = 12_000
RAY_KWARGS = {"n_workers": 2, "envs_per_worker": 2}


def make_reference_model(**kwargs) -> PopulationES:
    """A small PopulationES (4 candidates and the elitist theta x 2 episodes, plus theta once more) with a fixed seed,
    the preset's options otherwise; it keeps every episode."""
    return PopulationES(
        "MlpPolicy",
        ENV_ID,
        n_perturbations=4,
        top_k=2,
        sigma=0.1,
        n_eval_episodes=2,
        n_center_episodes=1,
        seed=7,
        stats_window_size=10_000,
        **kwargs,
    )
