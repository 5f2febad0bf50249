"""Mid-run checkpoints of one benchmark run: numbered folders, each complete or ignored.

A checkpoint is written into ``ckpt-N.tmp/``, gets a ``manifest.json`` (the SHA-256 and size of every file, and a key
that names the run's settings) written last, and only then is renamed to ``ckpt-N/``: a run killed while writing leaves
a ``.tmp`` folder, which is never read. On resume the newest checkpoint whose manifest matches its files and the run's
key is used; a corrupt, half-written or foreign one is reported, removed, and the one before it is tried, then none
(the run starts from scratch). The last ``keep`` checkpoints are kept, so a damaged newest one costs one interval.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from collections.abc import Callable
from pathlib import Path

MANIFEST = "manifest.json"


def sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as stream:
        for block in iter(lambda: stream.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def fsync_folder(folder: Path) -> None:
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)


class CheckpointStore:
    """The checkpoints of one run in ``folder`` (``key``: what the run is; a checkpoint of another key is not used).

    :param folder: the run's checkpoint folder
    :param key: a string that identifies the run's settings
    :param keep: how many checkpoints are kept
    :param report: where messages about skipped checkpoints go
    """

    def __init__(self, folder: Path, key: str, keep: int = 2, report: Callable[[str], None] = print) -> None:
        self.folder, self.key, self.keep, self.report = folder, key, keep, report

    def numbers(self) -> list[int]:
        """Numbers of the complete-looking checkpoints, newest first."""
        if not self.folder.is_dir():
            return []
        names = [path.name for path in self.folder.iterdir() if path.is_dir() and path.name.startswith("ckpt-")]
        return sorted((int(name[5:]) for name in names if name[5:].isdigit()), reverse=True)

    def save(self, write: Callable[[Path], None]) -> Path:
        """A new checkpoint: ``write(folder)`` puts its files in ``folder``; the manifest and the rename follow."""
        self.folder.mkdir(parents=True, exist_ok=True)
        for leftover in self.folder.glob("ckpt-*.tmp"):
            shutil.rmtree(leftover)
        number = (self.numbers() or [0])[0] + 1
        temporary = self.folder / f"ckpt-{number}.tmp"
        temporary.mkdir()
        write(temporary)
        files = {path.name: {"sha256": sha256(path), "bytes": path.stat().st_size} for path in sorted(temporary.iterdir())}
        for path in temporary.iterdir():
            with path.open("rb") as stream:
                os.fsync(stream.fileno())
        (temporary / MANIFEST).write_text(json.dumps({"key": self.key, "files": files}, indent=1))
        fsync_folder(temporary)
        final = self.folder / f"ckpt-{number}"
        os.replace(temporary, final)
        fsync_folder(self.folder)
        for old in self.numbers()[self.keep :]:
            shutil.rmtree(self.folder / f"ckpt-{old}")
        return final

    def problem(self, checkpoint: Path) -> str | None:
        """Why ``checkpoint`` cannot be used (None: it is complete, intact and of this run)."""
        try:
            manifest = json.loads((checkpoint / MANIFEST).read_text())
        except (OSError, ValueError):
            return "no readable manifest (half-written)"
        if not isinstance(manifest, dict) or not isinstance(files := manifest.get("files"), dict):
            return "a manifest without its files (corrupt)"
        if manifest.get("key") != self.key:
            return "made by other settings"
        present = {path.name for path in checkpoint.iterdir()} - {MANIFEST}
        if present != set(files):
            return f"files {sorted(present)} differ from the manifest's {sorted(files)}"
        for name, expected in files.items():
            path = checkpoint / name
            try:
                intact = path.stat().st_size == expected["bytes"] and sha256(path) == expected["sha256"]
            except (KeyError, TypeError):
                return f"the manifest's entry of {name} is not a size and checksum (corrupt)"
            if not intact:
                return f"{name} does not match its checksum (corrupt)"
        return None

    def candidates(self) -> list[Path]:
        """The usable checkpoints, newest first; unusable ones are reported and removed."""
        usable = []
        for number in self.numbers():
            checkpoint = self.folder / f"ckpt-{number}"
            problem = self.problem(checkpoint)
            if problem is None:
                usable.append(checkpoint)
                continue
            self.report(f"checkpoint {checkpoint} skipped: {problem}")
            self.discard(checkpoint)
        return usable

    def discard(self, checkpoint: Path) -> None:
        shutil.rmtree(checkpoint, ignore_errors=True)

    def clear(self) -> None:
        shutil.rmtree(self.folder, ignore_errors=True)
