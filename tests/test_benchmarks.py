"""The benchmark pipeline end to end in quick mode: runs, atomic records, resuming, report and figures."""

from __future__ import annotations

import json
import subprocess
import sys

import yaml

from tests.netns import REPO_ROOT

COMPARE, REPORT = REPO_ROOT / "benchmarks" / "compare.py", REPO_ROOT / "benchmarks" / "report.py"


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=600, cwd=REPO_ROOT)


def test_quick_mode_runs_every_algorithm_resumes_and_reports(tmp_path):
    records, report = tmp_path / "records", tmp_path / "report"
    first = run(str(COMPARE), "--quick", "--jobs", "2", "--out", str(records))
    assert first.returncode == 0, first.stdout + first.stderr
    names = yaml.safe_load((REPO_ROOT / "benchmarks" / "configs" / "compare.yml").read_text())["runs"]
    assert sorted(path.name for path in records.glob("*.json")) == sorted(f"{name}__seed0.json" for name in names)
    for path in records.glob("*.json"):
        record = json.loads(path.read_text())
        assert len(record["final_returns"]) == 3 and record["curve"][0]["steps"] == 0
        assert record["env_steps"] >= record["settings"]["budget_steps"]
        assert record["train_wall_s"] <= record["total_wall_s"] and record["versions"]["stable_baselines3"]
    (records / "sac-zoo__seed0.json").unlink()  # as if that run had been killed: only it runs again
    again = run(str(COMPARE), "--quick", "--out", str(records))
    assert again.returncode == 0, again.stderr
    assert "1 runs to do" in again.stdout and "done sac-zoo seed 0" in again.stdout
    reported = run(str(REPORT), "--results", str(records), "--out", str(report))
    assert reported.returncode == 0, reported.stderr
    text = (report / "REPORT.md").read_text()
    assert all(f"| {name} |" in text for name in names)
    for figure in ("curves_steps.png", "curves_wall.png", "curves_cpu.png", "final_returns.png"):
        assert (report / figure).stat().st_size > 1_000
