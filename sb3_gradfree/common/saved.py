"""What a saved model zip says about the algorithm that saved it."""

from __future__ import annotations

import json
import os
import zipfile
from typing import Any


def saved_algorithm(path: Any) -> str | None:
    """The ``algorithm_name`` a model zip was saved by (None: a zip of an older version, which did not record it, a
    file object, or no readable zip, which SB3's ``load`` then reports)."""
    if not isinstance(path, (str, os.PathLike)):
        return None  # a file object: not read twice
    for candidate in (path, f"{os.fspath(path)}.zip"):  # SB3 adds the suffix when it is missing
        try:
            with zipfile.ZipFile(candidate) as archive:
                return json.loads(archive.read("data")).get("algorithm_name")
        except (OSError, KeyError, ValueError, zipfile.BadZipFile):
            continue
    return None


def check_saved_algorithm(path: Any, cls: type, class_names: dict[str, str]) -> None:
    """Refuse a zip that another algorithm saved (``cls.algorithm_name`` differs from the one it records);
    ``class_names``: the class name of each algorithm name, for the message."""
    saved = saved_algorithm(path)
    if saved is not None and saved != cls.algorithm_name:  # type: ignore[attr-defined]
        other = class_names.get(saved, saved)
        raise ValueError(f"{path} holds a {other} model, not a {cls.__name__} one: load it with {other}.load")
