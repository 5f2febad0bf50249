"""CMA-ES through pycma, the reference implementation, with this package's engine evaluating its candidates."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.type_aliases import GymEnv

from sb3_gradfree.checks import check_bool, check_constant_positive_float, check_positive_int
from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.common.population import PopulationBasedAlgorithm, Update
from sb3_gradfree.engine.candidates import Candidates, ExplicitCandidates

#: iterations whose mean iteration reward scores a run, against the best stalled one
SCORE_WINDOW = 20
#: pycma's termination criteria of flat returns, which a return cap meets: they do not stall a run
FLAT_RETURNS_CRITERIA = ("tolfun", "tolflatfitness")


def check_restart_popsize_factor(value: float) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)) or not 1 <= value < math.inf:
        raise ValueError(f"restart_popsize_factor must be a finite number >= 1, got {value!r}")


class SeededNormal:
    """Standard-normal draws from an RNG of its own: pycma's ``randn`` option, so that pycma's samples depend on the
    model's seed only, and its state is pickled with the strategy (it survives save/load)."""

    def __init__(self, seed: int) -> None:
        self.rng = np.random.Generator(np.random.PCG64(seed))

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


def import_cma() -> Any:
    try:
        import cma
    except ImportError as error:
        raise ImportError("CMAES needs pycma: pip install cma") from error
    return cma


class CMAES(PopulationBasedAlgorithm):
    """Covariance matrix adaptation evolution strategy (Hansen & Ostermeier, 2001,
    https://doi.org/10.1162/106365601750190398; Hansen, 2016, https://arxiv.org/abs/1604.00772), through pycma
    (``cma``, https://github.com/CMA-ES/pycma), the reference implementation.

    Each iteration pycma's ``ask`` samples ``n_perturbations`` candidates (lambda) from N(m, sigma^2 C), the engine
    evaluates them on ``n_eval_episodes`` episodes each, and ``tell`` updates the mean m, the step size sigma (CMA's
    own cumulative step-size adaptation) and the covariance C. Theta is m (with restarts, see below). With
    ``separable`` C stays diagonal (sep-CMA-ES, Ros & Hansen, 2008, https://doi.org/10.1007/978-3-540-87700-4_30):
    linear cost per candidate instead of quadratic, for large theta (an MLP). pycma samples from an RNG seeded by the
    model's seed, pickled with the strategy, so results depend on the seed only and survive save/load.

    Candidates cannot be regenerated from seeds by the workers: each iteration sends the candidate matrix,
    n_perturbations * n_params * 4 bytes, to each worker. An iteration that a callback or Ctrl-C abandons is run
    again with the same candidates (pycma expects to be told the solutions it sent), as every algorithm here does.

    The defaults are the ``LunarLanderContinuous-v3`` preset, from ``benchmarks/configs/search-strategies-4.yml``:
    full CMA-ES on a linear policy (18 parameters), lambda = 24 (twice pycma's default), sigma0 0.5, eight episodes per
    candidate (with two, noisy ranks left 3 of 10 benchmark seeds below 200).

    With ``restarts`` CMA-ES starts again from the first theta (the initial policy, or one set from outside) and sigma0
    when a run stalls, with lambda times ``restart_popsize_factor`` per restart so far (IPOP-CMA-ES, Auger & Hansen,
    2005, https://doi.org/10.1109/CEC.2005.1554902; pycma's ``fmin`` with ``incpopsize`` restarts this way). A run
    stalls when the iteration reward (the best candidate's return) has not passed the run's best for
    ``restart_patience`` iterations (a return plateau, which pycma's criteria, made for noiseless functions, take
    thousands of iterations to see), or when pycma's own termination criteria hold, except those of flat returns
    (``tolfun``, ``tolflatfitness``: candidates that score alike have reached a return cap, not stalled). A run's score
    is its mean iteration reward over its last 20 iterations. Theta is the best stalled run's mean while no new run
    scores higher over 20 iterations, so a restart does not replace a walking policy with a new run's first steps.

    The iteration reward (``train/iteration_reward``) is the best candidate's return; ``train/sigma`` is CMA's sigma
    (``train/restarts`` counts the restarts where they are allowed). The step size is CMA's own, so
    SigmaAnnealingCallback does not apply.

    The other parameters are those of ``PopulationBasedAlgorithm``.

    :param n_perturbations: lambda, candidates per iteration of the first run (None: pycma's default 4 + 3
        ln(n_params))
    :param sigma: sigma0, the initial step size (a float)
    :param separable: keep C diagonal (sep-CMA-ES)
    :param cma_options: more pycma options (``cma.CMAOptions()`` lists them), e.g. ``{"CMA_elitist": True}``
    :param restarts: how many times a stalled run may start again (0: never; the two settings below then do nothing)
    :param restart_patience: iterations without a new best iteration reward that stall a run (None: pycma's
        termination criteria only)
    :param restart_popsize_factor: lambda's factor per restart (IPOP's 2, pycma's ``incpopsize``; 1 keeps lambda), a
        number >= 1
    :param n_eval_episodes: m, episodes per candidate
    """

    algorithm_name = "cmaes"
    #: a linear policy (on normalised observations): small enough for a full covariance
    default_policy_kwargs = {"net_arch": []}

    def __init__(
        self,
        policy: str | type[MlpPolicy],
        env: GymEnv | str,
        n_perturbations: int | None = 24,
        sigma: float = 0.5,
        separable: bool = False,
        cma_options: dict[str, Any] | None = None,
        restarts: int = 0,
        restart_patience: int | None = None,
        restart_popsize_factor: float = 2.0,
        n_eval_episodes: int = 8,
        n_center_episodes: int = 0,
        common_random_numbers: bool = True,
        reward_offset: float = 0.0,
        evaluator: str = "auto",
        evaluator_kwargs: dict[str, Any] | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "cpu",
        _init_setup_model: bool = True,
    ) -> None:
        if n_perturbations is not None:
            check_positive_int("n_perturbations", n_perturbations, minimum=2)
        check_constant_positive_float("sigma", sigma)
        check_bool("separable", separable)
        cma = import_cma()
        unknown = sorted(set(cma_options or {}) - set(cma.CMAOptions()))
        if unknown:
            raise ValueError(f"cma_options {unknown} are not pycma options (cma.CMAOptions() lists them)")
        reserved = sorted(set(cma_options or {}) & {"popsize", "popsize_factor", "seed", "randn", "CMA_diagonal", "verbose"})
        if reserved:
            raise ValueError(
                f"cma_options {reserved} are set by CMAES itself: use n_perturbations, seed (set_random_seed), separable"
            )
        self.n_perturbations, self.separable, self.cma_options = n_perturbations, bool(separable), dict(cma_options or {})
        check_positive_int("restarts", restarts, minimum=0)
        if restart_patience is not None:
            check_positive_int("restart_patience", restart_patience)
        check_restart_popsize_factor(restart_popsize_factor)
        self.sigma = sigma
        self.restarts, self.restart_patience, self.restart_popsize_factor = restarts, restart_patience, restart_popsize_factor
        #: the restarts so far, the current run's best iteration reward, the iterations since it and its last
        #: SCORE_WINDOW iteration rewards, the best stalled run as (its score, its mean), and the theta that restarts
        #: start from, saved with the model
        self.restarts_done, self.run_best, self.stalled_iterations = 0, -math.inf, 0
        self.recent_rewards: list[float] = []
        self.incumbent: tuple[float, np.ndarray] | None = None
        self.start_theta: np.ndarray | None = None
        #: pycma's strategy (with its RNG) and the solutions it sent that were not told yet, saved with the model
        self.strategy: Any = None
        self.asked: list[np.ndarray] | None = None
        super().__init__(
            policy,
            env,
            n_eval_episodes=n_eval_episodes,
            n_center_episodes=n_center_episodes,
            common_random_numbers=common_random_numbers,
            reward_offset=reward_offset,
            evaluator=evaluator,
            evaluator_kwargs=evaluator_kwargs,
            policy_kwargs=policy_kwargs,
            stats_window_size=stats_window_size,
            tensorboard_log=tensorboard_log,
            verbose=verbose,
            seed=seed,
            device=device,
            _init_setup_model=_init_setup_model,
        )

    @property
    def n_candidates(self) -> int:
        """Lambda of the current run: the first run's times ``restart_popsize_factor`` per restart so far."""
        first = self.n_perturbations
        if first is None:
            first = 4 + int(3 * math.log(self.policy.n_params))  # pycma's default popsize
        return first if self.restarts_done == 0 else round(first * self.restart_popsize_factor**self.restarts_done)

    def _setup_model(self) -> None:
        super()._setup_model()
        if self.strategy is None:  # not loaded: a new strategy around the initial policy
            self.start_theta = self.policy.parameters_vector()
            self.strategy = self._new_strategy(SeededNormal(self.noise_seed))
        elif self.start_theta is None:  # saved before restarts existed
            self.start_theta = np.asarray(self.strategy.x0, dtype=np.float32)

    def _new_strategy(self, randn: SeededNormal) -> Any:
        """A run from ``start_theta`` and sigma0 with ``n_candidates`` candidates."""
        options = {
            **self.cma_options,
            "popsize": self.n_candidates,
            "CMA_diagonal": self.separable,
            "verbose": -9,
            "seed": math.nan,
            "randn": randn,
        }
        return import_cma().CMAEvolutionStrategy(self.start_theta, self.sigma, options)

    @property
    def current_sigma(self) -> float:
        """CMA's step size sigma of the next iteration."""
        return float(self.strategy.sigma) if self.strategy is not None else float(self.sigma)

    def set_random_seed(self, seed: int | None = None) -> None:
        """As every algorithm's; also reseeds the RNG pycma samples from."""
        super().set_random_seed(seed)
        if seed is not None and self.strategy is not None:
            self.strategy.opts["randn"].rng = np.random.Generator(np.random.PCG64(seed))

    def _ask(self, theta: np.ndarray) -> ExplicitCandidates:
        if self.asked is None:  # else an abandoned iteration (a callback stopped it, Ctrl-C): run its candidates again
            if not np.array_equal(theta, self._theta()):  # the policy's parameters were set from outside: go on from there
                self.strategy.mean, self.start_theta, self.incumbent = theta.astype(np.float64), theta.copy(), None
                self.run_best, self.stalled_iterations, self.recent_rewards = -math.inf, 0, []
            self.asked = self.strategy.ask()
        return ExplicitCandidates(theta, np.asarray(self.asked, dtype=np.float32))

    def _tell(self, candidates: Candidates, candidate_returns: np.ndarray) -> Update:
        assert self.asked is not None and len(self.asked) == len(candidate_returns)
        self.strategy.tell(self.asked, list(-candidate_returns))  # pycma minimises
        self.asked = None
        reward = float(candidate_returns.max())
        if reward > self.run_best:
            self.run_best, self.stalled_iterations = reward, 0
        else:
            self.stalled_iterations += 1
        self.recent_rewards = [*self.recent_rewards, reward][-SCORE_WINDOW:]
        logs = {"sigma": float(self.strategy.sigma)}
        if self.restarts > 0:
            if self.restarts_done < self.restarts and self._stalled():
                self._restart()
            logs["restarts"] = self.restarts_done
        return Update(self._theta(), reward, logs)

    def _run_score(self) -> float:
        """The current run's mean iteration reward over its last SCORE_WINDOW iterations (-inf before it has them)."""
        return float(np.mean(self.recent_rewards)) if len(self.recent_rewards) == SCORE_WINDOW else -math.inf

    def _theta(self) -> np.ndarray:
        """The policy's theta: the current run's mean, or the best stalled run's while no new run scores higher."""
        if self.incumbent is not None and self.incumbent[0] >= self._run_score():
            return self.incumbent[1].copy()
        return np.asarray(self.strategy.mean, dtype=np.float32)

    def _stalled(self) -> bool:
        patience = self.restart_patience
        if patience is not None and self.stalled_iterations >= patience:
            return True
        return bool(self.strategy.stop(ignore_list=FLAT_RETURNS_CRITERIA))

    def _restart(self) -> None:
        """A new run from ``start_theta`` and sigma0 with more candidates; the stalled run is kept if it scores best."""
        score = float(np.mean(self.recent_rewards))  # over fewer iterations where a run stalls sooner
        if self.incumbent is None or score > self.incumbent[0]:
            self.incumbent = (score, np.asarray(self.strategy.mean, dtype=np.float32))
        self.restarts_done += 1
        self.run_best, self.stalled_iterations, self.recent_rewards = -math.inf, 0, []
        self.strategy = self._new_strategy(self.strategy.opts["randn"])
