"""The report's statistics, tables and README block, on made-up records (none of them reads a committed result)."""

from __future__ import annotations

import numpy as np
import pytest

from benchmarks.report.machines import (
    MIXED,
    machine_conditions,
    machine_label,
    machine_of,
    seconds_records,
    split_by_machine,
)
from benchmarks.report.main_comparison import crowding_lines, ratio_lines
from benchmarks.report.readme import headline_lines, headline_returns_lines, headline_sentences
from benchmarks.report.statistics import (
    bootstrap_bands,
    bootstrap_ci,
    iqm,
    median_ratio_ci,
    rows_pooled_and_per_machine,
    summary_row,
    threshold,
)
from benchmarks.report.studies import verdict
from benchmarks.report.suite import OTHER_MACHINE, pending_suite_lines, suite_cpu_share
from benchmarks.report.tables import fmt_ratio, machine_cell, table_lines


def study_record(seed: int, rewards: list[float], final: float = 0.0) -> dict:
    curve = [{"iteration": i + 1, "steps": 100 * (i + 1), "reward": r} for i, r in enumerate(rewards)]
    return {"seed": seed, "train_curve": curve, "final_returns": [final] * 4, "curve": [{"steps": 0, "mean": -100.0}]}


def label(build: str) -> str:
    """The table name of the made-up machine ``2 cores, Xeon, Linux BUILD``."""
    return machine_label(f"2 cores, Xeon, Linux {build}")


def test_claim_verdicts_refuse_what_the_runs_cannot_tell():

    claim = {"better": "adaptive", "worse": "base", "metric": "first_success"}
    # identical until both first reach 200 (iteration 3), different afterwards: equal by construction
    base = [study_record(seed, [0.0, 100.0, 250.0 + seed, 10.0]) for seed in range(5)]
    adaptive = [study_record(seed, [0.0, 100.0, 250.0 + seed, 20.0]) for seed in range(5)]
    measured, result = verdict(claim, {"adaptive": adaptive, "base": base})
    assert result == "not tested" and "by construction" in measured
    # no seed gets there
    never = [study_record(seed, [0.0, 100.0, 150.0, 10.0 + seed]) for seed in range(5)]
    measured, result = verdict(claim, {"adaptive": never, "base": [study_record(s, [1.0] * 4) for s in range(5)]})
    assert result == "not tested" and "within its budget" in measured
    # a real difference: adaptive first succeeds later on every seed
    later = [study_record(seed, [0.0, 100.0, 150.0, 250.0 + seed]) for seed in range(5)]
    assert verdict(claim, {"adaptive": later, "base": base})[1] == "agrees"
    # a single run of the seed against the range of 20 of ours: a 90 % prediction interval
    runs = {"ours": [study_record(seed, [float(seed)] * 100) for seed in range(20)]}
    level = {"run": "ours", "metric": "last100_mean", "relation": "in_range", "value": 25.0}
    measured, result = verdict(level, runs)
    assert result == "disagrees" and "90% coverage" in measured
    assert verdict({**level, "value": 7.5}, runs)[1] == "agrees"


def test_thresholds_per_env():
    """Solving is gymnasium's reward_threshold, the ARS paper's for the MuJoCo tasks, and undefined for Pendulum."""

    assert [threshold(env) for env in ("LunarLanderContinuous-v3", "CartPole-v1", "Hopper-v5", "Pendulum-v1")] == [
        200.0,
        475.0,
        3120.0,
        None,
    ]
    curve = [{"steps": 0, "mean": -900.0, "train_wall_s": 0.0, "train_cpu_s": 0.0}]
    record = {"final_mean": -150.0, "final_returns": [-150.0], "curve": curve, "env_steps": 1, "train_cpu_s": 1.0,
              "train_wall_s": 1.0, "machine": "2 cores, Xeon, Linux 6.1"}  # fmt: skip
    row = summary_row("pendulum", [record], threshold("Pendulum-v1"))
    assert row["solved"] is None and row["success_rate"] is None and row["solve_steps"] is None
    assert summary_row("pendulum", [record], -200.0)["solved"] == 1


def test_the_report_names_the_suite_envs_without_runs_of_ours():

    runs = {
        "A.zo": {"env": "A", "algo": "zeroth_order", "preset": "auto"},
        "A.pes": {"env": "A", "algo": "population_es", "preset": "auto"},
        "B.zo": {"env": "B", "algo": "zeroth_order", "preset": "auto"},
        "C.ars": {"env": "C", "algo": "ars", "budget_steps": 10},  # the zoo's ARS is no run of ours
        # runs that name no preset: one where the algorithm ships a preset for the env (it may train it), one where not
        "Swimmer-v5.cem": {"env": "Swimmer-v5", "algo": "cem", "budget_steps": 10, "hyperparams": {}},
        "Reacher-v5.cem": {"env": "Reacher-v5", "algo": "cem", "budget_steps": 10, "hyperparams": {}},
    }
    line = pending_suite_lines({"envs": ["A", "B", "C", "Swimmer-v5", "Reacher-v5"], "runs": runs})[0]
    assert line.endswith(
        ": A (cem); B (population_es, cem); C (every algorithm); Swimmer-v5 (zeroth_order, population_es);"
        " Reacher-v5 (every algorithm)."
    )
    del runs["Swimmer-v5.cem"]
    assert pending_suite_lines({"envs": ["A"], "runs": runs}) == []


def test_the_report_compares_cpu_seconds_of_a_trajectory_run_crowded_and_alone():

    def record(seed, returns, cpu, wall, build):
        return {"seed": seed, "final_returns": returns, "train_cpu_s": cpu, "train_wall_s": wall,
                "machine": f"2 cores, Xeon, Linux {build}"}  # fmt: skip

    crowded = {"ars": [record(0, [1.0], 110.0, 300.0, "a"), record(1, [2.0], 100.0, 250.0, "a")]}
    alone = {"ars": [record(0, [1.0], 100.0, 100.0, "b"), record(1, [2.5], 50.0, 50.0, "b")]}  # seed 1: another run
    lines = crowding_lines(crowded, alone)
    expected = (
        f"- ars, 1 seeds: 110 training CPU s here (training wall / CPU s 2.73-2.73; {label('a')}) against 100 in the "
        f"other records (1.00-1.00; {label('b')}): +10.0%."
    )
    assert lines[2] == expected
    assert crowding_lines(crowded, {}) == []


def test_iqm_is_rliables_mean_after_trimming_a_quarter_at_each_end():
    assert iqm(np.array([0.0, 10.0, 20.0, 30.0, 1000.0])) == 20.0  # one of five trimmed at each end
    assert iqm(np.array([1.0, 4.0])) == 2.5  # a quarter of two is none: the mean, not NaN
    assert iqm(np.arange(10.0)) == 4.5 and iqm(np.array([0.0, 1.0, 8.0, 9.0, 9.0, 100.0, 100.0, 100.0])) == 31.5


def test_bootstrap_cis_are_rliables_percentile_intervals_and_reproducible():
    values = np.array([1.0, 2.0, 3.0, 10.0, 20.0])
    low, high = bootstrap_ci(values, np.mean)
    assert values.min() <= low < values.mean() < high <= values.max() and (low, high) == bootstrap_ci(values, np.mean)
    assert np.isnan(bootstrap_ci(values[:1], np.mean)).all()  # one seed: no interval
    table = np.stack([values, values + 100.0], axis=1)  # two points of a curve: a band of each
    lows, highs = bootstrap_bands(table)
    assert lows[1] - lows[0] == pytest.approx(100.0, abs=20.0) and (highs > lows).all()


def test_rows_carry_the_machine_speed_and_load_of_their_records():
    """A row's machine cell: medians over the records that store the yardstick and the load; '-' for older ones."""

    old = {"final_mean": 1.0, "machine": "2 cores, Xeon, Linux 6.1-a"}
    slow = {
        "machine_speed": {"python_ms": 80.0, "matmul_gflops": 20.0},
        "load_1min_median": 2.5,
        "machine": "2 cores, Xeon, Linux 6.1-b",
    }
    fast = {
        "machine_speed": {"python_ms": 26.0, "matmul_gflops": 40.0},
        "load_1min_median": 1.5,
        "machine": "2 cores, Xeon, Linux 6.1-a",
    }
    assert machine_conditions([old, slow, fast]) == {
        "machines": sorted([label("6.1-a"), label("6.1-b")]),
        "python_ms": 53.0,
        "load_1min": 2.0,
    }
    assert machine_cell(machine_conditions([old, fast])) == f"{label('6.1-a')}: 26 / 1.5"
    assert machine_cell(machine_conditions([old])) == f"{label('6.1-a')}: - / -"


def test_a_ratio_bound_is_infinite_where_too_many_baseline_seeds_never_solved():

    ours = np.array([6e5, 7e5, 6.5e5, 8e5, 5e5])
    assert fmt_ratio(*median_ratio_ci(np.array([2e5, 2.2e5, 2.5e5, np.inf]), ours)) == "0.36 [0.29, ∞]"
    assert fmt_ratio(*median_ratio_ci(np.array([np.inf]), ours)) == "∞ [∞, ∞]"


def test_seconds_are_compared_only_between_records_of_one_machine():
    """A run measured on two machines has a row per machine, a run resumed on another machine compares with
    nothing, CPU-second ratios pair a baseline's seeds with ours on the same machine (env steps: all seeds), the
    suite's CPU share is taken on a machine that ran both, and a suite row's seconds on one machine."""

    def record(name: str, build: str, steps: int, cpu: float, machines: list[str] | None = None) -> dict:
        curve = [{"steps": 0, "mean": -200.0, "train_cpu_s": 0.0}, {"steps": steps, "mean": 250.0, "train_cpu_s": cpu}]
        return {"name": name, "machine": f"2 cores, Xeon, Linux {build}", "curve": curve, "train_cpu_s": 2 * cpu,
                **({"machines": [f"2 cores, Xeon, Linux {m}" for m in machines]} if machines else {})}  # fmt: skip

    runs = {
        "population_es": [record("population_es", "fast", 1000, 10.0), record("population_es", "slow", 1000, 40.0)],
        "sac-zoo": [
            record("sac-zoo", "fast", 100, 300.0),
            record("sac-zoo", "slow", 100, 400.0),
            record("sac-zoo", "slow", 400, 400.0, machines=["fast", "slow"]),
        ],
    }
    fast, slow = label("fast"), label("slow")
    assert [machine_of(r) for r in runs["sac-zoo"]] == [fast, slow, MIXED]
    assert machine_of({**runs["sac-zoo"][0], "torch_threads": 2}) == f"{fast}, 2 torch threads"  # its own yardstick
    split = split_by_machine(runs)
    assert {name: len(records) for name, records in split.items()} == {
        f"population_es, machine {fast}": 1,
        f"population_es, machine {slow}": 1,
        f"sac-zoo, machine {fast}": 1,
        "sac-zoo, machine mixed machines": 1,
        f"sac-zoo, machine {slow}": 1,
    }
    lines = ratio_lines(runs)
    assert "| sac-zoo (3 seeds) | 0.1 [0.1, 0.4] |" in lines  # env steps: median 100 of all three seeds over 1000
    cpu = {line.split(" | ")[0]: line.split(" | ")[1].rstrip(" |") for line in lines if ", machine " in line}
    assert cpu[f"| sac-zoo, machine {fast} (1 seed)"] == "30 [30, 30] (1)"  # 300 / 10, not over the slow seed
    assert cpu[f"| sac-zoo, machine {slow} (1 seed)"] == "10 [10, 10] (1)"  # 400 / 40
    assert cpu["| sac-zoo, machine mixed machines (1 seed)"] == "resumed on another machine: compares with nothing"
    ours = [
        record("zeroth_order", "fast", 1, 5.0),
        record("zeroth_order", "slow", 1, 30.0),
        record("zeroth_order", "slow", 1, 50.0),
    ]
    assert suite_cpu_share(ours, runs["population_es"][:1]) == "0.50"  # on the one machine ARS ran on: 10 / 20
    assert suite_cpu_share(ours, runs["population_es"]) == "1.00"  # the machine with most of ours: 80 / 80
    assert suite_cpu_share(ours[:1], runs["population_es"][1:]) == OTHER_MACHINE
    timed, where = seconds_records(ours)  # a suite row's seconds: the machine of most of its seeds
    assert [record["train_cpu_s"] for record in timed] == [60.0, 100.0] and where == f" (2 of 3 seeds, machine {slow})"
    assert seconds_records(ours[1:]) == (ours[1:], "")
    assert seconds_records(runs["sac-zoo"][2:]) == ([], " (mixed machines)")


def test_a_run_on_several_machines_gets_a_pooled_row_without_seconds_then_a_row_per_machine():

    def record(build: str, final: float, solve_steps: int) -> dict:
        curve = [{"steps": solve_steps, "mean": 250.0, "train_cpu_s": 9.0, "train_wall_s": 9.0}]
        return {"machine": f"2 cores, Xeon, Linux {build}", "curve": curve, "final_mean": final,
                "final_returns": [final] * 4, "env_steps": 1000, "train_cpu_s": 10.0, "train_wall_s": 10.0}  # fmt: skip

    runs = {"sac-zoo": [record("fast", 260.0, 100), record("slow", 240.0, 300), record("slow", 150.0, 500)]}
    rows = rows_pooled_and_per_machine(runs)
    fast, slow = label("fast"), label("slow")
    per_machine = [f"sac-zoo, machine {machine}" for machine in sorted([fast, slow])]
    assert [row["name"] for row in rows] == ["sac-zoo, all machines", *per_machine]
    pooled = rows[0]
    assert (pooled["seeds"], pooled["solved"], pooled["solve_steps"]) == (3, 2, 300)
    assert pooled["final_mean"] == pytest.approx(650.0 / 3) and pooled["train_cpu_s"] is None
    assert rows[1 + sorted([fast, slow]).index(fast)]["train_cpu_s"] == 10.0
    line = table_lines(rows)[2]
    assert line.endswith(f"| 300 / - / - | - | - | - | {', '.join(sorted([fast, slow]))}: see each machine's row |")
    single = rows_pooled_and_per_machine({"ars": runs["sac-zoo"][1:]})
    assert [row["name"] for row in single] == ["ars"]


def test_the_headline_says_who_needs_fewer_env_steps_and_who_fewer_cpu_seconds_per_machine():
    """The headline's sentences and tables from made-up records: ratios per machine, a machine where the baseline
    never got to 200 (∞), a one-seed run (no CI), a run resumed on another machine (in no column), no DDPG records."""

    def record(build: str, solve: tuple[int, float] | None, final: float = 250.0, machines: list[str] | None = None):
        curve = [{"steps": 0, "mean": -100.0, "train_cpu_s": 0.0, "train_wall_s": 0.0}]
        if solve:
            curve.append({"steps": solve[0], "mean": 210.0, "train_cpu_s": solve[1], "train_wall_s": solve[1]})
        return {"machine": f"2 cores, Xeon, Linux {build}", "curve": curve, "final_mean": final,
                "final_returns": [final] * 2, "env_steps": 10_000, "train_cpu_s": 100.0, "train_wall_s": 100.0,
                **({"machines": [f"2 cores, Xeon, Linux {m}" for m in machines]} if machines else {})}  # fmt: skip

    ours = [record("a", (1000, 10.0)), record("a", (1000, 10.0)), record("b", (1000, 20.0))]
    runs = {
        "population_es": ours,
        "zeroth_order": [record("a", (500, 5.0)), record("b", (500, 10.0))],
        "sac-zoo": [record("a", (100, 300.0)), record("b", None, 150.0), record("a", (100, 300.0), machines=["a", "b"])],
    }
    lines = headline_lines(runs)
    assert len([line for line in lines if line.startswith("- **")]) == 1  # SAC's; no DDPG, no ARS
    sac = lines[1]
    assert "(3 seeds, 2 with a final mean ≥ 200) needs fewer env steps and more training CPU seconds" in sac
    assert "env steps (medians over all seeds) 0.1× PopulationES's, 0.2× ZerothOrder's" in sac
    a, b = label("a"), label("b")
    assert f"its seeds: 1 on `{a}`, 1 on `{b}`) 30× (∞ on `{b}`, where half its seeds or more never got there)" in sac
    assert f"60× (∞ on `{b}`, where half its seeds or more never got there) ZerothOrder's." in sac
    returns = next(line for line in lines if line.startswith("| SB3 SAC"))
    assert returns.endswith("| 3 | 216.7 ± 47.1 | 216.7 [150.0, 250.0] | 2/3 | 67% | 100 (2 of 3) |")
    seconds = [line for line in lines if line.startswith("| SB3 SAC")][1]
    assert seconds == "| SB3 SAC (zoo settings, 500k env steps) | 300 / 100 (1) | - / 100 (0 of 1) |"
    assert (
        "Seeds resumed on another machine than they started on are in no column: SB3 SAC (zoo settings, 500k env steps) 1."
        in lines
    )
    one_seed = headline_returns_lines({"random": [record("a", None, -200.0)]})[2]
    assert "| -200.0 [-] (one seed) |" in one_seed
    assert headline_sentences({"sac-zoo": runs["sac-zoo"]}) == []  # ours missing: nothing to compare with


def suite_records(algo: str, budget: int, finals: list[float], hyperparams: dict | None = None, **made) -> list[dict]:
    """Records of a Swimmer-v5 suite run of ``algo``, made with its shipped preset updated by ``made``."""
    from sb3_gradfree.hyperparams import load_preset

    settings = {"budget_steps": budget, "hyperparams": hyperparams or {}, "preset": "auto"}
    preset = {**load_preset(algo, "Swimmer-v5"), **made}
    return [
        {"algo": algo, "env": "Swimmer-v5", "settings": settings, "final_mean": final, "preset_hyperparams": preset}
        for final in finals
    ]


def test_a_variant_of_a_preset_never_stands_for_it_in_readme_the_recommendation_or_the_curves():
    from benchmarks.report.figures import curve_runs
    from benchmarks.report.results_table import as_shipped, longest_run, recommended_by_records
    from benchmarks.report.suite import variant
    from sb3_gradfree.hyperparams import load_preset

    shipped = suite_records("zeroth_order", 1_000_000, [350.0] * 5, {"evaluator": "envpool"})
    longer = suite_records("zeroth_order", 2_000_000, [352.0] * 5)
    better = suite_records("zeroth_order", 2_000_000, [360.0] * 5, {"learning_rate": "lin_0.4", "evaluator": "envpool"})
    older = suite_records("zeroth_order", 3_000_000, [370.0] * 5, sigma=0.01)  # made before the preset's sigma changed
    tuned = suite_records("cem", 1_000_000, [400.0] * 5, {"n_eval_episodes": 2})
    runs = {"zo": shipped, "zo.variant": better, "zo.long": longer, "zo.older": older, "cem.variant": tuned}
    assert [as_shipped(records) for records in runs.values()] == [True, False, True, False, False]
    assert longest_run(runs, "zeroth_order") is longer  # the longest run of the preset as shipped, not a variant
    assert recommended_by_records(runs) == "zeroth_order"  # CEM's only run is a variant
    # only runs at their preset's budget are candidates, not longer ones nor shorter ones (a budget that grew since)
    cem_steps = load_preset("cem", "Swimmer-v5")["n_timesteps"]
    cem_longer = suite_records("cem", 2 * cem_steps, [400.0] * 5)
    assert as_shipped(cem_longer) and recommended_by_records({**runs, "cem.long": cem_longer}) == "zeroth_order"
    cem_shorter = suite_records("cem", cem_steps // 2, [400.0] * 5)
    assert as_shipped(cem_shorter) and recommended_by_records({**runs, "cem.short": cem_shorter}) == "zeroth_order"
    cem_at_budget = suite_records("cem", cem_steps, [400.0] * 5)
    assert recommended_by_records({**runs, "cem": cem_at_budget}) == "cem"
    assert variant(better) == ", with learning_rate lin_0.4" and variant(older) == ", with sigma 0.01"
    assert curve_runs({**runs, "cem.long": cem_longer}) == {"zeroth_order": longer, "cem": cem_longer}  # the figure's
    assert variant(longer) == ""


def test_a_preset_that_spells_a_renamed_parameter_by_its_old_name_is_the_same_preset():
    """A record's preset may spell a parameter by the name it had then (ZerothOrder's top_directions, now top_k):
    under the current names the same values are the preset as shipped, and other values a variant."""
    from benchmarks.report.results_table import as_shipped
    from benchmarks.report.suite import variant

    records = suite_records("zeroth_order", 2_000_000, [355.0] * 5)
    current = records[0]["preset_hyperparams"]
    old = {key: value for key, value in current.items() if key != "top_k"}
    same = [{**record, "preset_hyperparams": {**old, "top_directions": current["top_k"]}} for record in records]
    other = [{**record, "preset_hyperparams": {**old, "top_directions": 1}} for record in records]
    assert as_shipped(records) and as_shipped(same)
    assert not as_shipped(other) and variant(other) == ", with top_k 1"


def test_a_record_made_before_a_parameter_existed_trained_its_default():
    """A parameter added to an algorithm since a record was made (CEM's elite_weights) is not in the record's preset:
    the run trained what the parameter's default does, so it is the preset as shipped where the shipped preset spells
    that default, and a variant where the run set another value."""
    from benchmarks.report.results_table import as_shipped
    from benchmarks.report.suite import variant

    records = suite_records("cem", 1_000_000, [350.0] * 5)
    assert records[0]["preset_hyperparams"]["elite_weights"] == "equal"
    before = [{**record, "preset_hyperparams": {**record["preset_hyperparams"]}} for record in records]
    for record in before:
        del record["preset_hyperparams"]["elite_weights"]
    assert as_shipped(before)
    weighted = [{**record, "settings": {**record["settings"], "hyperparams": {"elite_weights": "log"}}} for record in before]
    assert not as_shipped(weighted) and variant(weighted) == ", with elite_weights log"


def test_a_run_that_names_no_preset_is_its_envs_preset_where_its_hyperparameters_are_the_presets():
    from benchmarks.report.results_table import as_shipped, at_preset_budget, recommended_by_records
    from benchmarks.report.suite import variant
    from sb3_gradfree.hyperparams import load_preset

    preset = load_preset("zeroth_order", "Swimmer-v5")
    budget, spelled = preset.pop("n_timesteps"), dict(preset)

    def explicit(hyperparams: dict, steps: int = budget, env: str = "Swimmer-v5") -> list[dict]:
        settings = {"budget_steps": steps, "hyperparams": hyperparams}  # no "preset": the constructor with these
        return [{"algo": "zeroth_order", "env": env, "settings": settings, "final_mean": 350.0}] * 5

    same = explicit({**spelled, "evaluator": "envpool"})
    assert as_shipped(same) and at_preset_budget(same) and recommended_by_records({"zo": same}) == "zeroth_order"
    assert not at_preset_budget(explicit(spelled, 2 * budget))  # the preset at a longer budget: not a candidate
    other = explicit({**spelled, "sigma": 0.5})
    assert not as_shipped(other) and variant(other) == ", with sigma 0.5"
    flipped = not spelled["policy_kwargs"]["normalize_obs"]
    other_policy = explicit({**spelled, "policy_kwargs": {**spelled["policy_kwargs"], "normalize_obs": flipped}})
    assert variant(other_policy) == f", with policy_kwargs.normalize_obs {flipped}"  # the entry that differs
    missing = {key: value for key, value in spelled.items() if key != "policy_kwargs"}
    assert not as_shipped(explicit(missing))  # the constructor's default policy where the preset sets its own
    nowhere = explicit(spelled, env="Reacher-v5")  # an env the algorithm ships no preset for
    assert not at_preset_budget(nowhere) and recommended_by_records({"zo": nowhere}) is None
    # the preset twice (once by name, once spelled out): the run with more seeds stands for ZerothOrder, whichever
    # comes last
    cem = suite_records("cem", load_preset("cem", "Swimmer-v5")["n_timesteps"], [355.0] * 5)
    more = suite_records("zeroth_order", budget, [340.0] * 6)
    assert recommended_by_records({"zo": more, "zo.spelled": same, "cem": cem}) == "cem"
    assert recommended_by_records({"zo.spelled": same, "zo": more, "cem": cem}) == "cem"
