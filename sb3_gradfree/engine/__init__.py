"""The evaluation engine: where and how candidate episodes run, apart from any algorithm (as SB3's ``vec_env``).

- ``candidates``: how an iteration's candidates are formed from a search distribution;
- ``jobs``: the job protocol (``IterationTask``, ``JobResults``) and the engine
  loop, K raw envs stepped in lockstep with one batched forward pass;
- ``noise``: the iteration's randomness, a pure function of a few integers;
- the backends, one module each (``batched``, ``vecenv``, ``processes``, ``ray_actors``, ``envpool_batch``), and
  ``registry``, which selects them by name.

Every backend but ``"vecenv"`` and ``"envpool"`` (another simulator) runs the same engine loop on the same job seeds,
so on one CPU model theta after N iterations is bit-identical on them, whatever the number of workers or envs, and
after a resume.
"""

from sb3_gradfree.engine.base import Evaluator, WorkerError, WorkerRestartWarning
from sb3_gradfree.engine.candidates import Candidates, ExplicitCandidates, GaussianCandidates
from sb3_gradfree.engine.jobs import IterationTask, JobResults, NonFiniteError, run_jobs

__all__ = [
    "Candidates",
    "Evaluator",
    "ExplicitCandidates",
    "GaussianCandidates",
    "IterationTask",
    "JobResults",
    "NonFiniteError",
    "WorkerError",
    "WorkerRestartWarning",
    "run_jobs",
]
