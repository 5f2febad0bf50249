"""Benchmark records on disk: one gzip'd JSON file a run (``NAME__seedS.json.gz``, compact; a few hundred KB of
curves shrink about fourfold), written atomically; plain ``.json`` records of earlier versions are read too."""

from __future__ import annotations

import gzip
import json
import os
from pathlib import Path

SUFFIX = ".json.gz"


def record_path(out: Path, name: str, seed: int) -> Path:
    return out / f"{name}__seed{seed}{SUFFIX}"


def existing_record(out: Path, name: str, seed: int) -> Path | None:
    """The run's record in ``out``, gzip'd or plain (None: not finished)."""
    for path in (record_path(out, name, seed), out / f"{name}__seed{seed}.json"):
        if path.exists():
            return path
    return None


def record_files(folder: Path) -> list[Path]:
    return sorted([*folder.glob("*__seed*.json"), *folder.glob(f"*__seed*{SUFFIX}")])


def read_record(path: Path) -> dict:
    data = path.read_bytes()
    return json.loads(gzip.decompress(data) if path.name.endswith(".gz") else data)


def write_record(path: Path, record: dict) -> None:
    """Write atomically (a killed run leaves no half-written record); the same record gives the same bytes."""
    payload = json.dumps(record, separators=(",", ":")).encode()
    write_atomically(path, gzip.compress(payload, mtime=0) if path.name.endswith(".gz") else payload)


def write_study(folder: Path, name: str, record: dict, text: str) -> None:
    """A study's outputs: its record as ``folder/name.json`` and its table as ``folder/name.md``, printed too."""
    write_atomically(folder / f"{name}.json", (json.dumps(record, indent=1) + "\n").encode())
    write_atomically(folder / f"{name}.md", text.encode())
    print(text)


def write_atomically(path: Path, data: bytes) -> None:
    """A kill mid-write leaves the previous file (or none), never half of one."""
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f"{path.name}.tmp{os.getpid()}")
    temporary.write_bytes(data)
    os.replace(temporary, path)
