"""Turn the records of ``python -m benchmarks.compare`` into REPORT.md with PNG figures, README's results table and
the headline block of docs/benchmarks.md.

Usage (from the repository root)::

    python -m benchmarks.report          # benchmarks/results/*/ -> REPORT.md + PNGs, README.md's and docs' blocks
    python -m benchmarks.report --results /tmp/quick --studies /tmp/quick-studies --out /tmp/quick-report  # no blocks

The statistics are benchmarks/report/statistics.py's; each benchmark's section is a module of benchmarks/report.
"""

from __future__ import annotations

import argparse
import shutil
from pathlib import Path

import yaml

from benchmarks.report.document import Benchmarks, shown, write_report
from benchmarks.report.readme import README_END, README_START, headline_lines
from benchmarks.report.results_table import RESULTS_END, RESULTS_START, results_lines, write_between
from benchmarks.report.statistics import load, planned_seeds
from benchmarks.report.suite import SUITE_CURVES, SUITE_END, SUITE_START, suite_block

ROOT = Path(__file__).resolve().parents[1]
RESULTS, CONFIGS = ROOT / "results", ROOT / "configs"
README, BENCHMARKS_PAGE = ROOT.parent / "README.md", ROOT.parent / "docs" / "benchmarks.md"


def parse_args() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description="REPORT.md with PNG figures from the benchmark records.")
    parser.add_argument("--results", type=Path, default=RESULTS / "compare")
    parser.add_argument("--out", type=Path, default=RESULTS)
    parser.add_argument("--config", type=Path, default=CONFIGS / "compare.yml", help="to list runs not done yet")
    parser.add_argument("--studies", type=Path, default=RESULTS / "studies", help="records of studies.yml")
    parser.add_argument("--studies-config", type=Path, default=CONFIGS / "studies.yml")
    parser.add_argument("--presets", type=Path, default=RESULTS / "presets", help="records of presets.yml")
    parser.add_argument("--presets-config", type=Path, default=CONFIGS / "presets.yml")
    parser.add_argument("--main", type=Path, default=RESULTS / "main", help="records of main.yml")
    parser.add_argument("--main-config", type=Path, default=CONFIGS / "main.yml")
    parser.add_argument("--suite", type=Path, default=RESULTS / "suite", help="records of suite.yml")
    parser.add_argument("--suite-config", type=Path, default=CONFIGS / "suite.yml")
    parser.add_argument("--zoo", type=Path, default=CONFIGS / "zoo_ars.yml", help="the zoo's published ARS")
    parser.add_argument("--claims", type=Path, default=CONFIGS / "claims.yml")
    parser.add_argument("--notes", type=Path, default=CONFIGS / "report_notes.md", help="discussion, appended")
    parser.add_argument("--readme", type=Path, help="the README whose results table to rewrite (default: README.md "
                        "when --out is the default)")  # fmt: skip
    parser.add_argument("--docs", type=Path, help="the docs page whose headline block to rewrite from --main's records "
                        "(default: docs/benchmarks.md when --out is the default)")  # fmt: skip
    return parser.parse_args()


def in_config_order(runs: dict[str, list[dict]], config: dict) -> dict[str, list[dict]]:
    """The runs in their config's order, where the config names every one (else as found)."""
    if not set(runs) <= set(config["runs"]):
        return runs
    return {name: runs[name] for name in sorted(runs, key=list(config["runs"]).index)}


def read_yaml(path: Path) -> dict:
    return yaml.safe_load(path.read_text())


def load_benchmarks(args: argparse.Namespace) -> Benchmarks:
    """Every benchmark's records (a missing folder: none), in their configs' order."""
    history = load(args.results)
    if not history:
        raise SystemExit(f"no records in {args.results}: run python -m benchmarks.compare first")
    configs = {name: read_yaml(getattr(args, f"{name}_config")) for name in ("studies", "presets", "main", "suite")}
    found = {name: load(getattr(args, name)) if getattr(args, name).is_dir() else {} for name in configs}
    config = read_yaml(args.config)
    main = {name: found["main"][name] for name in configs["main"]["runs"] if name in found["main"]}
    return Benchmarks(
        history=in_config_order(history, config),
        history_planned=planned_seeds(config),
        main=main,
        main_planned=planned_seeds(configs["main"]),
        presets=in_config_order(found["presets"], configs["presets"]),
        presets_planned=planned_seeds(configs["presets"]),
        suite=found["suite"],
        suite_config=configs["suite"],
        zoo=read_yaml(args.zoo),
        studies=in_config_order(found["studies"], configs["studies"]),
        studies_planned=planned_seeds(configs["studies"]),
        claims=read_yaml(args.claims)["claims"],
        notes=args.notes.read_text() if args.notes.exists() else None,
    )


def main() -> None:
    args = parse_args()
    benchmarks = load_benchmarks(args)
    command = (
        f"python -m benchmarks.report --results {shown(args.results)} --studies {shown(args.studies)} "
        f"--presets {shown(args.presets)} --main {shown(args.main)} --suite {shown(args.suite)} --out {shown(args.out)}"
    )
    print(f"wrote {write_report(benchmarks, args.out, command)}")
    defaults = args.out.resolve() == RESULTS
    readme, docs = args.readme or (README if defaults else None), args.docs or (BENCHMARKS_PAGE if defaults else None)
    if docs and benchmarks.main:
        write_between(docs, README_START, README_END, headline_lines(benchmarks.main))
        print(f"wrote the headline block of {docs}")
    if docs and benchmarks.suite:  # the docs show the same figure (the site cannot link outside docs/)
        write_between(docs, SUITE_START, SUITE_END, suite_block(benchmarks.suite, benchmarks.suite_config, benchmarks.zoo))
        (docs.parent / "figures").mkdir(exist_ok=True)
        shutil.copyfile(args.out / SUITE_CURVES, docs.parent / "figures" / SUITE_CURVES)
        print(f"wrote the suite block of {docs}")
    if readme and benchmarks.suite:
        write_between(readme, RESULTS_START, RESULTS_END, results_lines(benchmarks.suite, benchmarks.suite_config,
                                                                        benchmarks.zoo, benchmarks.main))  # fmt: skip
        print(f"wrote the results table of {readme}")


if __name__ == "__main__":
    main()
