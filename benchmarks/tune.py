"""Preset search with Optuna: for one env and one algorithm, trials drawn from the algorithm's search space
(sb3_gradfree/hyperparams/search_spaces.py), each trained under the benchmark protocol (benchmarks/harness) on one
search seed, pruned on its periodic evaluations; then the best trials again on every search seed.

Read top to bottom: settings (benchmarks/configs/tune.yml), one trial, the search, the confirmation, the summary.

- A trial trains on search seed ``seeds[trial.number % len(seeds)]`` (never a benchmark seed) for the env's
  ``budget_steps``. Its periodic evaluations (the protocol's fixed-seed episodes) go to the pruner (Optuna's median
  pruner, or where the env names it the margin pruner, which stops only trials far behind the best; both after the
  env's warm-up evaluations); its value is the mean return of the final policy over ``final_episodes``
  held-out episodes.
- The study lives in an SQLite file under ``--storage`` (outside the checkout): a killed search resumes with the
  next trial when started again (the trial that was running is marked failed and not counted). The summary is
  rewritten after every trial and every confirmation run, with what the study needs (each trial's parameters,
  value, pruner reports and confirmation runs): where the SQLite file is lost (a new machine), or its trials drew
  from a search space that has changed since (Optuna would refuse new trials; the file is kept beside), the study is
  rebuilt from the summary in the checkout and goes on from there. The sampler is seeded by the number of trials so
  far, so that a resumed search does not draw the parameters of its first start again.
- ``--confirm K`` runs the K best finished trials on the search seeds they have not played; the preset is the trial
  with the best mean over all search seeds (the cheaper in CPU seconds among equal ones; where an env's seeds grew
  after a confirmation, among the trials played on all of them). The summary (every
  trial's parameters, value, steps, CPU seconds, and the confirmation) goes to
  ``benchmarks/results/tune/<env>/<algo>.json``, a table of the trials to ``<algo>.md``.

- ``--rank FOLDER``: the grid searches that came before Optuna (benchmarks/configs/search*.yml, whose candidates
  ``python -m benchmarks.compare`` trained): their candidates ranked into the folder's SEARCH.md
  (benchmarks/report/ranking.py).

Usage (from the repository root)::

    python -m benchmarks.tune --env Swimmer-v5 --algo zeroth_order                   # tune.yml's plan: resumable
    python -m benchmarks.tune --env Pendulum-v1 --algo zeroth_order --trials 30        # a plan of its own
    python -m benchmarks.tune --env Pendulum-v1 --algo zeroth_order --confirm 3       # then the best 3 on all seeds
    python -m benchmarks.tune --env Pendulum-v1 --algo zeroth_order --summary         # rewrite the summary only
    python -m benchmarks.tune --env Pendulum-v1 --algo zeroth_order --summary --write-preset  # ship the choice
    python -m benchmarks.tune --rank benchmarks/results/search/stage1                # a grid search's SEARCH.md
"""

from __future__ import annotations

import argparse
import fcntl
import inspect
import json
import statistics
import textwrap
import time
from pathlib import Path
from typing import Any

import optuna
import yaml

from benchmarks.harness.provenance import provenance
from benchmarks.harness.records import write_atomically
from benchmarks.harness.run import run_one
from benchmarks.harness.settings import with_defaults_of
from benchmarks.report.ranking import search_markdown
from sb3_gradfree import ALGORITHMS
from sb3_gradfree.hyperparams.search_spaces import SEARCH_SPACES, trial_kwargs, with_added_params

ROOT = Path(__file__).resolve().parent
DEFAULT_CONFIG = ROOT / "configs" / "tune.yml"
RESULTS = ROOT / "results" / "tune"
PRESETS = ROOT.parent / "sb3_gradfree" / "hyperparams"


# ------------------------------------------------------------------------------------------------ settings
def load_settings(path: Path, env_id: str, algo: str, budget_steps: int | None = None) -> dict:
    """The search's settings; ``budget_steps`` overrides the env's trial budget (a search of its own: its study and
    summary files are named after the budget)."""
    config = yaml.safe_load(path.read_text())
    if env_id not in config["envs"]:
        raise SystemExit(f"--env: {env_id} is not in {path}; its envs: {', '.join(config['envs'])}")
    if algo not in SEARCH_SPACES:
        raise SystemExit(f"--algo: {algo!r} has no search space; accepted: {', '.join(SEARCH_SPACES)}")
    if budget_steps is not None and budget_steps < 1:
        raise SystemExit(f"--budget-steps must be a positive number of env steps, got {budget_steps}")
    env = env_config(config, env_id, budget_steps, path)
    name = algo if budget_steps is None else f"{algo}-{budget_steps}steps"
    return {
        "env": env_id,
        "algo": algo,
        "name": name,  # of the study (with the env) and of the summary files
        "seeds": env.get("seeds", config["seeds"]),  # an env may confirm on more (where 3 seeds cannot tell luck)
        "budget_steps": env["budget_steps"] if budget_steps is None else budget_steps,
        "n_timesteps": env["n_timesteps"],
        "hyperparams": env.get("hyperparams", {}),  # fixed for every trial (e.g. the survival-bonus offset)
        "engine": engine_settings(env.get("engine", {}), env_id),  # what trials train on; not part of the preset
        "first_trials": env.get("first_trials", {}).get(algo, []),  # known settings, tried before the sampler's
        "evaluation": {**config["evaluation"], **env.get("evaluation", {})},  # key by key
        "warmup_evaluations": env.get("warmup_evaluations", config["warmup_evaluations"]),
        "startup_trials": env.get("startup_trials", config["startup_trials"]),
        "pruner": pruner_settings(env.get("pruner", config.get("pruner", {"kind": "median"})), f"{path} ({env_id})"),
    }


#: what an env's search of its own (``--budget-steps N``, the env's ``searches: {N: ...}``) may set apart from its
#: env's search
OWN_SEARCH_SETTINGS = ("evaluation", "warmup_evaluations", "startup_trials", "pruner", "plan", "engine", "first_trials")


def env_config(config: dict, env_id: str, budget_steps: int | None, path: Path) -> dict:
    """The env's entry of tune.yml, with what its search at ``budget_steps`` sets apart where it has its own
    (``evaluation`` and ``plan`` key by key; the others in place of the env's)."""
    env = config["envs"][env_id]
    searches = env.get("searches", {})
    if not all(isinstance(steps, int) and not isinstance(steps, bool) for steps in searches):
        raise SystemExit(f"{path} envs.{env_id}.searches: keys are budgets in env steps (integers), got {list(searches)}")
    if budget_steps is not None and searches and budget_steps not in searches:
        print(f"{env_id} has searches of their own at {list(searches)} env steps, not {budget_steps}: the env's settings")
    own = searches.get(budget_steps) or {}
    unknown = sorted(set(own) - set(OWN_SEARCH_SETTINGS))
    if unknown:
        raise SystemExit(
            f"{path} envs.{env_id}.searches.{budget_steps}: {unknown} are not a search's own; accepted: "
            f"{', '.join(OWN_SEARCH_SETTINGS)}"
        )
    merged = {**env, **own}
    merged["evaluation"] = {**env.get("evaluation", {}), **own.get("evaluation", {})}
    plans = env.get("plan", {}), own.get("plan", {})
    merged["plan"] = {key: {**plans[0].get(key, {}), **plans[1].get(key, {})} for key in ("trials", "confirm")}
    return merged


#: the pruners a search may use, and the settings each takes besides ``kind``
PRUNERS = {"median": (), "margin": ("margin",)}


def pruner_settings(pruner: Any, where: str) -> dict:
    """The pruner that tune.yml names (the most specific of its own search's, the env's, the file's), checked."""
    if not isinstance(pruner, dict) or pruner.get("kind") not in PRUNERS:
        kind = pruner.get("kind") if isinstance(pruner, dict) else pruner
        raise SystemExit(f"{where} pruner.kind: {kind!r} is not a pruner; accepted: {', '.join(PRUNERS)}")
    kind = pruner["kind"]
    given, accepted = set(pruner) - {"kind"}, set(PRUNERS[kind])
    if given != accepted:
        raise SystemExit(f"{where} pruner: the {kind} pruner takes {sorted(accepted)}, got {sorted(given)}")
    margin = pruner.get("margin")
    if kind == "margin" and (isinstance(margin, bool) or not isinstance(margin, (int, float)) or not 0 < margin < 1):
        raise SystemExit(f"{where} pruner.margin: a fraction of the leader's progress, between 0 and 1, got {margin!r}")
    return pruner


def load_plan(path: Path, env_id: str, algo: str, budget_steps: int | None = None) -> dict[str, int]:
    """How many trials a search of the algorithm runs, and how many of its best it confirms: tune.yml's plan, where
    the env's own ``plan`` (or that of its search at ``budget_steps``) may change a count."""
    config = yaml.safe_load(path.read_text())
    env_plan = env_config(config, env_id, budget_steps, path)["plan"] if env_id in config.get("envs", {}) else {}
    counts = {}
    for key in ("trials", "confirm"):
        named = {**config.get("plan", {}).get(key, {}), **env_plan.get(key, {})}
        if algo not in named:
            raise SystemExit(f"{path} plan.{key}: {algo!r} has no count; it names {', '.join(named) or 'none'}")
        counts[key] = named[algo]
    return counts


#: the engine settings a search may train its trials with (evaluations are always on gymnasium's env)
ENGINE_SETTINGS = ("evaluator", "evaluator_kwargs")


def engine_settings(engine: dict, env_id: str) -> dict:
    unknown = sorted(set(engine) - set(ENGINE_SETTINGS))
    if unknown:
        raise SystemExit(f"tune.yml envs.{env_id}.engine: {unknown} are not engine settings; accepted: {ENGINE_SETTINGS}")
    return engine


# ------------------------------------------------------------------------------------------------ one trial
def train_trial(settings: dict, kwargs: dict, seed: int, trial: optuna.Trial | None = None) -> dict:
    """One training run under the benchmark protocol; with ``trial``, its periodic evaluations before the budget's
    end are reported to the pruner, which may stop it (``optuna.TrialPruned``). The evaluation at the end is not:
    the run is over, its held-out final ranks it, and at that step (past the budget by a batch) other trials may
    have no report to compare with."""
    spec = {
        "algo": settings["algo"],
        "budget_steps": settings["budget_steps"],
        "hyperparams": {**settings["hyperparams"], **settings.get("engine", {}), **kwargs},
    }
    config = {"env": settings["env"], "evaluation": settings["evaluation"], "runs": {"trial": spec}}

    def report(entry: dict) -> None:
        if trial is None or entry["steps"] >= settings["budget_steps"]:
            return
        trial.report(entry["mean"], step=entry["steps"])  # step 0 too: the untrained return the margin pruner needs
        if trial.should_prune():
            raise optuna.TrialPruned(f"pruned at {entry['steps']} env steps: {entry['mean']:.1f}")

    record = run_one(config, "trial", seed, None, on_evaluation=report)
    return {
        "seed": seed,
        "final_mean": record["final_mean"],
        "final_std": record["final_std"],
        "env_steps": record["env_steps"],
        "train_cpu_s": record["train_cpu_s"],
        "curve": [[entry["steps"], round(entry["mean"], 1)] for entry in record["curve"]],
    }


def objective(settings: dict):
    def run(trial: optuna.Trial) -> float:
        kwargs = SEARCH_SPACES[settings["algo"]](trial)
        seed = settings["seeds"][trial.number % len(settings["seeds"])]
        trial.set_user_attr("seed", seed)
        trial.set_user_attr("pruning", pruning(settings))
        result = train_trial(settings, kwargs, seed, trial)
        for key in ("final_std", "env_steps", "train_cpu_s", "curve"):
            trial.set_user_attr(key, result[key])
        return result["final_mean"]

    return run


# ------------------------------------------------------------------------------------------------ the search
def hold_study_lock(settings: dict, storage: Path) -> Any:
    """An exclusive lock on the study for this process's life: a second process would mark the first one's running
    trial failed. Keep the returned file open."""
    storage.mkdir(parents=True, exist_ok=True)
    lock = (storage / f"{settings['env']}__{settings['name']}.lock").open("w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise SystemExit(
            f"another tune.py runs the study {settings['env']}__{settings['name']} ({lock.name} is locked)"
        ) from None
    return lock


def study(settings: dict, storage: Path, summary_file: Path | None = None) -> optuna.Study:
    """The study from its SQLite file; where the file is new, or its trials were drawn from an older search space
    (Optuna refuses new trials then; the file is kept beside), rebuilt from ``summary_file`` where it exists."""
    storage.mkdir(parents=True, exist_ok=True)
    database = storage / f"{settings['env']}__{settings['name']}.db"
    summary_file = summary_file if summary_file is not None and summary_file.exists() else None
    the_study = open_study(settings, database)
    if change := space_change(the_study, settings["algo"]):
        if summary_file is None:
            raise SystemExit(f"{database}: {change}; there is no summary to rebuild it from: move the file away")
        kept = database.with_name(f"{database.name}.before-space-change-{time.strftime('%Y%m%dT%H%M%S')}")
        database.rename(kept)
        print(f"{change}: the study is rebuilt on the search space now ({database.name} kept as {kept.name})", flush=True)
        the_study = open_study(settings, database)
    if summary_file is not None and not the_study.trials:  # a new machine, or the space changed
        rebuild(the_study, settings["algo"], json.loads(summary_file.read_text()))
    # a sampler seeded by the trials so far: seeded alike at every start, it would draw the same parameters again
    the_study.sampler = optuna.samplers.TPESampler(
        n_startup_trials=settings["startup_trials"], seed=len(the_study.trials), multivariate=True
    )
    return the_study


def open_study(settings: dict, database: Path) -> optuna.Study:
    return optuna.create_study(
        study_name=f"{settings['env']}__{settings['name']}",
        storage=f"sqlite:///{database}",
        load_if_exists=True,
        direction="maximize",
        pruner=pruner(settings),
    )


def pruning(settings: dict) -> dict:
    """What decides a trial's pruning: the pruner and its warm-ups (stored with each trial, as a search resumed with
    other settings prunes its later trials by those)."""
    return {**settings["pruner"], "startup_trials": settings["startup_trials"], "warmup_steps": warmup_steps(settings)}


def warmup_steps(settings: dict) -> int:
    return settings["warmup_evaluations"] * settings["evaluation"]["every_steps"]


def pruner(settings: dict) -> optuna.pruners.BasePruner:
    waits = {
        "n_startup_trials": settings["startup_trials"],
        "n_warmup_steps": warmup_steps(settings),
    }
    if settings["pruner"]["kind"] == "margin":
        return MarginPruner(settings["pruner"]["margin"], **waits)
    return optuna.pruners.MedianPruner(**waits)


class MarginPruner(optuna.pruners.BasePruner):
    """Stops a trial whose best report so far is behind the best finished trial's report at the same env step by
    more than ``margin`` of that trial's progress (its report there less its report at step 0, the untrained
    policy's return). Where many trials are near the ceiling, the median pruner stops half of them by chance; this
    one stops only the trials far behind the leader, and a trial judged by its best report is not stopped for a dip.

    :param margin: how far below the leader a trial may be, as a fraction of the leader's progress since step 0
    :param n_startup_trials: finished trials before any trial is pruned
    :param n_warmup_steps: the first step at which a trial may be pruned
    """

    def __init__(self, margin: float, n_startup_trials: int, n_warmup_steps: int):
        self.margin, self.n_startup_trials, self.n_warmup_steps = margin, n_startup_trials, n_warmup_steps

    def prune(self, study: optuna.Study, trial: optuna.trial.FrozenTrial) -> bool:
        step = trial.last_step
        if step is None or step < self.n_warmup_steps:
            return False
        finished = study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
        if len(finished) < self.n_startup_trials:
            return False
        reported = [other.intermediate_values for other in finished if {0, step} <= set(other.intermediate_values)]
        if not reported:
            return False
        leader = max(reported, key=lambda reports: reports[step])
        progress = leader[step] - leader[0]
        best_so_far = max(value for at, value in trial.intermediate_values.items() if at <= step)
        return progress > 0 and best_so_far < leader[step] - self.margin * progress


def space_change(the_study: optuna.Study, algo: str) -> str | None:
    """Where a trial of the study drew a parameter from a distribution that the search space no longer has (other
    choices of a categorical, another kind): which; None where the space still holds every trial's."""
    for trial in the_study.get_trials(deepcopy=False):
        try:
            now = search_space_distributions(algo, with_added_params(trial.params))
        except ValueError:  # a trial that failed before it drew every parameter
            continue
        for name, drawn in trial.distributions.items():
            try:
                if name in now:
                    optuna.distributions.check_distribution_compatibility(drawn, now[name])
            except ValueError as error:
                return f"trial {trial.number} drew {name} from {drawn}, the space now from {now[name]} ({error})"
    return None


def search_space_distributions(algo: str, params: dict) -> dict[str, optuna.distributions.BaseDistribution]:
    replay = optuna.trial.FixedTrial(params)
    SEARCH_SPACES[algo](replay)
    return replay.distributions


def reports(trial: dict) -> dict[int, float]:
    if "intermediate_values" in trial:
        return {int(step): value for step, value in trial["intermediate_values"].items()}
    return {trial["pruned_at"]: trial["value"]} if trial["state"] == "PRUNED" else {}


#: the per-trial fields of a summary that go back into a rebuilt trial's user attributes
TRIAL_ATTRS = ("seed", "final_std", "env_steps", "train_cpu_s", "curve", "pruning")


def rebuild(the_study: optuna.Study, algo: str, record: dict) -> None:
    """Every trial of a summary back into an empty study, in order (so trial numbers, and with them search seeds,
    stay), with its confirmation runs; a trial that failed, ran or waited comes back failed, without parameters. The
    parameters' distributions are the search space's now (replayed on the trial's parameters); the pruner's reports
    are the summary's (a summary written before it kept them has only a pruned trial's last one)."""
    for trial in sorted(record["trials"], key=lambda trial: trial["number"]):
        state = optuna.trial.TrialState[trial["state"]]
        finished = state in (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)
        params = with_added_params(trial["params"]) if finished else {}  # a failed one only keeps the numbering
        frozen = optuna.trial.create_trial(
            state=state if finished else optuna.trial.TrialState.FAIL,
            value=trial["value"] if finished else None,  # a pruned one: its last report
            params=params,
            distributions=search_space_distributions(algo, params) if finished else {},
            user_attrs={key: trial[key] for key in TRIAL_ATTRS if trial.get(key) is not None} | raised_with(trial),
            intermediate_values=reports(trial),
        )
        the_study.add_trial(frozen)
        if trial["confirmation"]:
            the_study.set_user_attr(f"confirmation-{trial['number']}", trial["confirmation"])
    print(f"study rebuilt from its summary: {len(record['trials'])} trials", flush=True)


def raised_with(trial: dict) -> dict:
    """A failed trial's parameters, as a user attribute, so that it counts as tried (a first trial is not enqueued
    again where it raised); a trial that was running or waiting was killed, and is tried again."""
    return {"given_params": trial["params"]} if trial["state"] == "FAIL" and trial["params"] else {}


def search(the_study: optuna.Study, settings: dict, n_trials: int, after_each=lambda: None) -> None:
    """Run trials until the study has ``n_trials`` finished or pruned ones; ``after_each`` after every trial."""
    killed = [trial.number for trial in the_study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,))]
    for number in killed:
        the_study.tell(number, state=optuna.trial.TrialState.FAIL)  # its process was killed
    tried = [
        with_added_params(given_params(trial)) for trial in the_study.get_trials(deepcopy=False) if trial.number not in killed
    ]
    for params in settings["first_trials"]:  # once per study, and again where its run was killed (not where it raised)
        if with_added_params(params) not in tried:
            the_study.enqueue_trial(params)
    done = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)
    remaining = n_trials - len(the_study.get_trials(deepcopy=False, states=done))
    if remaining > 0:
        the_study.optimize(objective(settings), n_trials=remaining, gc_after_trial=True, callbacks=[lambda *_: after_each()])


def given_params(trial: optuna.trial.FrozenTrial) -> dict:
    """A trial's parameters; those it was enqueued with where it has none (waiting, or failed before it drew them), or
    those it raised with before its study was rebuilt."""
    return trial.params or trial.system_attrs.get("fixed_params") or trial.user_attrs.get("given_params", {})


# ------------------------------------------------------------------------------------------------ confirmation
def confirmation(the_study: optuna.Study, trial: optuna.trial.FrozenTrial) -> list[dict]:
    """The trial's runs on the other search seeds (a study attribute: a finished trial's own cannot change)."""
    return the_study.user_attrs.get(f"confirmation-{trial.number}", [])


def confirm(the_study: optuna.Study, settings: dict, k: int, after_each=lambda: None) -> None:
    """The ``k`` best finished trials on every search seed they have not played; ``after_each`` after every run."""
    for trial in best_trials(the_study, k):
        runs = confirmation(the_study, trial)
        played = {trial.user_attrs["seed"], *(run["seed"] for run in runs)}
        for seed in settings["seeds"]:
            if seed in played:
                continue
            result = train_trial(settings, trial_kwargs(settings["algo"], trial.params), seed)
            result.pop("curve")
            runs.append(result)
            the_study.set_user_attr(f"confirmation-{trial.number}", runs)
            print(f"trial {trial.number} seed {seed}: {result['final_mean']:.1f}", flush=True)
            after_each()


def best_trials(the_study: optuna.Study, k: int) -> list[optuna.trial.FrozenTrial]:
    complete = the_study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,))
    return sorted(complete, key=lambda trial: -float(trial.value or 0.0))[:k]  # (a complete trial has a value)


def preference(the_study: optuna.Study, trial: optuna.trial.FrozenTrial, seeds: list[int]) -> tuple[bool, float, float]:
    """The best trial: of those played on every search seed (where an env's seeds grew after a confirmation, a trial
    not yet rerun on the new ones comes after), the highest mean final; among equal ones (e.g. CartPole's cap of
    500), the one that trained in the fewest CPU seconds."""
    cpu = [trial.user_attrs["train_cpu_s"], *(run["train_cpu_s"] for run in confirmation(the_study, trial))]
    every_seed = set(seeds) <= set(played_seeds(the_study, trial))
    return every_seed, statistics.mean(all_seed_finals(the_study, trial)), -statistics.mean(cpu)


def played_seeds(the_study: optuna.Study, trial: optuna.trial.FrozenTrial) -> list[int]:
    return [trial.user_attrs["seed"], *(run["seed"] for run in confirmation(the_study, trial))]


def all_seed_finals(the_study: optuna.Study, trial: optuna.trial.FrozenTrial) -> list[float]:
    return [float(trial.value or 0.0), *(run["final_mean"] for run in confirmation(the_study, trial))]


# ------------------------------------------------------------------------------------------------ summary
def rounded(value: Any) -> Any:
    """Floats to 3 significant digits (what the preset file ships), recursively."""
    if isinstance(value, float):
        return float(f"{value:.3g}")
    if isinstance(value, dict):
        return {key: rounded(item) for key, item in value.items()}
    return value


#: constructor arguments that are not hyperparameters (a preset leaves them to the user)
NOT_HYPERPARAMETERS = {"self", "policy", "env", "evaluator", "evaluator_kwargs", "policy_kwargs", "stats_window_size",
                       "tensorboard_log", "verbose", "seed", "device", "_init_setup_model", "cma_options"}  # fmt: skip


def preset_entry(settings: dict, kwargs: dict) -> dict:
    """The chosen trial as an entry of the presets file: the env's budget, the policy, every hyperparameter of the
    algorithm spelled out (the trial's, rounded; the env's fixed ones; the constructor defaults for the others, so
    that the preset does not change when a default does), the policy's settings last."""
    signature = inspect.signature(ALGORITHMS[settings["algo"]].__init__).parameters
    defaults = {name: parameter.default for name, parameter in signature.items() if name not in NOT_HYPERPARAMETERS}
    chosen = {**defaults, **settings["hyperparams"], **rounded(kwargs)}
    policy, policy_kwargs = chosen.pop("policy"), chosen.pop("policy_kwargs")
    return {"n_timesteps": settings["n_timesteps"], "policy": policy, **chosen, "policy_kwargs": policy_kwargs}


def summary(the_study: optuna.Study, settings: dict) -> dict:
    trials = []
    for trial in the_study.get_trials(deepcopy=False):
        attrs = trial.user_attrs
        trials.append(
            {
                "number": trial.number,
                "state": trial.state.name,
                "params": given_params(trial),
                "seed": attrs.get("seed"),
                "value": trial.value,
                "final_std": attrs.get("final_std"),
                "env_steps": attrs.get("env_steps"),
                "train_cpu_s": attrs.get("train_cpu_s"),
                "pruned_at": max(trial.intermediate_values, default=None) if trial.state.name == "PRUNED" else None,
                "confirmation": confirmation(the_study, trial),
                "curve": attrs.get("curve"),
                "pruning": attrs.get("pruning"),
                "intermediate_values": {str(step): value for step, value in trial.intermediate_values.items()},
            }
        )
    confirmed = [trial for trial in the_study.get_trials(deepcopy=False) if confirmation(the_study, trial)]
    chosen = max(confirmed, key=lambda trial: preference(the_study, trial, settings["seeds"]), default=None)
    return {
        "command": f"python -m benchmarks.tune --env {settings['env']} --algo {settings['algo']}"
        + ("" if settings["name"] == settings["algo"] else f" --budget-steps {settings['budget_steps']}"),
        "settings": settings,
        "trials": trials,
        "chosen": None
        if chosen is None
        else {
            "number": chosen.number,
            "finals": all_seed_finals(the_study, chosen),
            "seeds": played_seeds(the_study, chosen),
            "kwargs": trial_kwargs(settings["algo"], chosen.params),
            "preset": preset_entry(settings, trial_kwargs(settings["algo"], chosen.params)),
        },
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        **provenance(),
    }


def write_summary(record: dict, folder: Path, presets: Path = PRESETS) -> None:
    """The search's record as ``<name>.json`` and :func:`summary_markdown` as ``<name>.md``."""
    folder.mkdir(parents=True, exist_ok=True)
    name = record["settings"].get("name", record["settings"]["algo"])  # (summaries of before budget variants: none)
    write_atomically(folder / f"{name}.json", (json.dumps(record, indent=1, default=str) + "\n").encode())
    write_atomically(folder / f"{name}.md", summary_markdown(record, presets).encode())


def summary_markdown(record: dict, presets: Path) -> str:
    """A table of the search's trials, its choice as a preset entry, and whether that choice is the env's preset in
    ``presets`` now (a choice can be overruled, e.g. by the benchmark seeds)."""
    algo = record["settings"]["algo"]
    lines = [
        f"# Preset search: {algo} on {record['settings']['env']}",
        "",
        f"Command: `{record['command']}` (settings in benchmarks/configs/tune.yml)  ",
        f"Budget {record['settings']['budget_steps']:,} env steps per trial, search seeds {record['settings']['seeds']}."
        + engine_line(record["settings"].get("engine", {}))
        + pruner_line(record["settings"].get("pruner", {"kind": "median"})),
        "",
        "| trial | state | seed | final (held-out) | CPU s | confirmation finals | parameters |",
        "|---:|---|---:|---:|---:|---|---|",
    ]
    ranked = sorted(record["trials"], key=lambda trial: -(trial["value"] if trial["value"] is not None else -1e18))
    for trial in ranked:
        value = "-" if trial["value"] is None else f"{trial['value']:.1f}"
        if trial["state"] == "PRUNED":
            value = f"pruned at {trial['pruned_at']:,}"
        cpu = "-" if trial["train_cpu_s"] is None else f"{trial['train_cpu_s']:.0f}"
        confirmation = ", ".join(f"{run['final_mean']:.1f}" for run in trial["confirmation"]) or "-"
        lines.append(
            f"| {trial['number']} | {trial['state']} | {trial['seed']} | {value} | {cpu} | {confirmation} | "
            f"{json.dumps(trial['params'], default=str)} |"
        )
    lines += other_pruning_lines(record)
    if record["chosen"] is not None:
        chosen = record["chosen"]
        finals = ", ".join(f"{value:.1f}" for value in chosen["finals"])
        lines += ["", f"Chosen: trial {chosen['number']} (finals on the search seeds: {finals}); as a preset:", "", "```yaml"]
        lines += [yaml.safe_dump({record["settings"]["env"]: chosen["preset"]}, sort_keys=False).strip(), "```", ""]
        lines.append(shipped_line(record, presets))
    return "\n".join(lines) + "\n"


def other_pruning_lines(record: dict) -> list[str]:
    """The trials that ran under other pruning settings than the summary's (a search resumed with changed settings);
    none for trials of summaries that did not store them."""
    now = pruning(record["settings"]) if "pruner" in record["settings"] else None
    other = [trial for trial in record["trials"] if trial.get("pruning") not in (None, now)]
    return [
        "",
        *(f"Trial {trial['number']} ran under other pruning settings: {json.dumps(trial['pruning'])}." for trial in other),
    ] if other else []  # fmt: skip


def pruner_line(pruner: dict) -> str:
    if pruner["kind"] != "margin":
        return ""  # the default
    return (
        f" Pruned only where a trial's best report is behind the best finished trial's by more than {pruner['margin']:.0%}"
        " of that trial's progress since step 0."
    )


def engine_line(engine: dict) -> str:
    if not engine:
        return ""
    return f" Trials train with {json.dumps(engine)} (evaluations on gymnasium's env); the preset leaves the engine out."


#: the most hyperparameters a shipped preset may change in a search's choice and still be called that choice, changed
MAX_SHIPPED_CHANGES = 2


def shipped_line(record: dict, presets: Path) -> str:
    env, algo = record["settings"]["env"], record["settings"]["algo"]
    path = presets / f"{algo}.yml"
    shipped = (yaml.safe_load(path.read_text()) or {}).get(env) if path.exists() else None
    where = f"`{path.relative_to(ROOT.parent) if path.is_relative_to(ROOT.parent) else path}`"
    if shipped is None:
        return f"{where} ships no `{env}` preset."
    current = ALGORITHMS[algo].with_current_names  # a preset may spell a renamed parameter by its old name
    shipped, chosen = current(shipped), current(record["chosen"]["preset"])
    chosen = with_defaults_of(algo, chosen, shipped)
    changed = {key: shipped.get(key) for key in sorted(set(shipped) | set(chosen)) if shipped.get(key) != chosen.get(key)}
    if not changed:
        return f"This is the `{env}` preset that {where} ships."
    if len(changed) <= MAX_SHIPPED_CHANGES:
        with_ = ", ".join(f"no `{key}`" if value is None else f"`{key}` {value}" for key, value in changed.items())
        return f"{where} ships this choice with {with_} (see docs/presets.md)."
    return f"{where} ships another `{env}` preset, not this choice (see docs/presets.md)."


def write_preset(record: dict, presets: Path) -> None:
    """The chosen trial as the env's entry of the algorithm's presets file (replacing an earlier one): a comment that
    says where it comes from, then the entry."""
    settings, chosen = record["settings"], record["chosen"]
    if chosen is None:
        raise SystemExit("--write-preset: no trial is confirmed yet (run with --confirm K first)")
    missing = sorted(set(settings["seeds"]) - set(chosen.get("seeds", [])))
    if missing:
        raise SystemExit(
            f"--write-preset: trial {chosen['number']} has not played search seeds {missing}: finish its confirmation "
            "first (--confirm K)"
        )
    env, algo = settings["env"], settings["algo"]
    finals = ", ".join(f"{value:.1f}" for value in chosen["finals"])
    counted = [trial for trial in record["trials"] if trial["state"] in ("COMPLETE", "PRUNED")]
    trial_seeds = sorted({trial["seed"] for trial in counted})  # an env's seeds may have grown during its search
    comment = (
        textwrap.fill(
            f"{env}: the preset search's choice (python -m benchmarks.tune, configs/tune.yml: {len(counted)} Optuna trials of "
            f"{settings['budget_steps']:,} env steps, each on one of search seeds {trial_seeds}, the best rerun on every "
            f"search seed {settings['seeds']}; trial {chosen['number']}, finals {finals}; "
            f"benchmarks/results/tune/{env}/{settings['name']}.md). "
            "n_timesteps: the env's preset budget in configs/tune.yml.",
            width=118,
            initial_indent="# ",
            subsequent_indent="# ",
            break_on_hyphens=False,
        )
        + "\n"
    )
    entry = comment + yaml.safe_dump({env: chosen["preset"]}, sort_keys=False, default_flow_style=None)
    path = presets / f"{algo}.yml"
    blocks = path.read_text().rstrip("\n").split("\n\n")
    shipped = next((i for i, block in enumerate(blocks) if f"\n{env}:" in f"\n{block}"), len(blocks))
    blocks[shipped : shipped + 1] = [entry.rstrip("\n")]  # in the place of the entry it replaces
    path.write_text("\n\n".join(blocks) + "\n")


def parse_args() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", type=Path, default=DEFAULT_CONFIG)
    parser.add_argument("--env")
    parser.add_argument("--algo")
    parser.add_argument("--budget-steps", type=int, help="env steps per trial, in place of the env's (a search of its own)")
    parser.add_argument("--trials", type=int, help="finished or pruned trials the study should have")
    parser.add_argument("--confirm", type=int, help="the best K trials on every search seed")
    parser.add_argument("--summary", action="store_true", help="only rewrite the summary")
    parser.add_argument("--write-preset", action="store_true", help="put the chosen trial into the presets file")
    parser.add_argument("--presets", type=Path, default=PRESETS, help="folder of the presets files")
    parser.add_argument("--storage", type=Path, default=Path("/work/bench-state/tune"), help="folder of the studies")
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--rank", nargs="+", type=Path, metavar="FOLDER", help="rank a grid search's records (no study)")
    args = parser.parse_args()
    if args.rank is None and (args.env is None or args.algo is None):
        parser.error("--env and --algo name the search (or --rank FOLDER ranks a grid search)")
    for name in ("trials", "confirm"):
        if getattr(args, name) is not None and getattr(args, name) < 0:
            parser.error(f"--{name} is a count of trials, 0 or more, not {getattr(args, name)}")
    return args


def rank_grid_searches(folders: list[Path]) -> None:
    for folder in folders:
        text = search_markdown(folder)
        (folder / "SEARCH.md").write_text(text)
        print(text)


def main() -> None:
    args = parse_args()
    if args.rank:
        rank_grid_searches(args.rank)
        return
    optuna.logging.set_verbosity(optuna.logging.INFO)
    settings = load_settings(args.config, args.env, args.algo, args.budget_steps)
    folder = args.out / args.env
    _lock = hold_study_lock(settings, args.storage)  # held until the process ends
    the_study = study(settings, args.storage, folder / f"{settings['name']}.json")

    def write() -> None:
        write_summary(summary(the_study, settings), folder, args.presets)

    if not args.summary:
        given = {"trials": args.trials or 0, "confirm": args.confirm or 0}  # one count given: the other is none
        counts = (
            load_plan(args.config, args.env, args.algo, args.budget_steps)
            if args.trials is None and args.confirm is None
            else given
        )
        search(the_study, settings, counts["trials"], after_each=write)
        confirm(the_study, settings, counts["confirm"], after_each=write)
    record = summary(the_study, settings)
    if args.write_preset:
        write_preset(record, args.presets)
    write_summary(record, folder, args.presets)


if __name__ == "__main__":
    main()
