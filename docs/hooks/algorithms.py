"""MkDocs hook: the docs' algorithm list comes from the registry (``sb3_gradfree.algorithms.REGISTRY``).

The "Algorithms" section of the navigation lists one page per registered algorithm, ``algorithms/<package>.md``, between
its overview and its base classes; an algorithm without a page of its own gets one generated from its docstring, so
that a new algorithm (one folder and one registry line) is on the site with its parameter table.
"""

from __future__ import annotations

from typing import Any

from mkdocs.structure.files import File, Files

from sb3_gradfree.algorithms import REGISTRY

SECTION = "Algorithms"


def page_path(module: str) -> str:
    return f"algorithms/{module.rsplit('.', 1)[-1]}.md"


def on_config(config: Any) -> Any:
    for entry in config["nav"]:
        if isinstance(entry, dict) and SECTION in entry:
            pages = entry[SECTION]
            kept = [page for page in pages if not any(page_path(module) in page.values() for module in REGISTRY.values())]
            algorithms = [{name: page_path(module)} for name, module in REGISTRY.items()]
            entry[SECTION] = [kept[0], *algorithms, *kept[1:]]  # the overview first, the base classes last
    return config


def on_files(files: Files, config: Any) -> Files:
    for name, module in REGISTRY.items():
        path = page_path(module)
        if files.get_file_from_path(path) is None:
            content = (
                f"# {name}\n\nGenerated from the class docstring (this algorithm has no page of its own yet); the "
                f"shared parameters are on [the base classes](base_classes.md).\n\n::: {module}.{name}\n"
            )
            files.append(File.generated(config, path, content=content))
    return files
