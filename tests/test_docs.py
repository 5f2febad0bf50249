"""The docs site: it builds strictly, its pages render in headless Chromium with the parameter tables generated from the
docstrings, and no internal link of the built HTML is broken. Marker ``docs``, not in the default run (needs mkdocs
and chromium: ``.ci/docs`` installs both; run with ``python -m pytest tests/test_docs.py -m docs``)."""

from __future__ import annotations

import html.parser
import os
import shutil
import subprocess
import sys
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

from sb3_gradfree.algorithms import REGISTRY

pytestmark = pytest.mark.docs

REPO_ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = next((shutil.which(name) for name in ("chromium", "chromium-browser", "google-chrome") if shutil.which(name)), None)


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The site, built with ``mkdocs build --strict`` (any warning fails) from this checkout's docs and docstrings."""
    pytest.importorskip("mkdocs", reason="the docs tests need requirements/docs.txt (bash .ci/docs installs it)")
    out = tmp_path_factory.mktemp("site")
    env = {**os.environ, "PYTHONPATH": str(REPO_ROOT), "NO_MKDOCS_2_WARNING": "1"}
    result = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(out)],
        cwd=REPO_ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, f"mkdocs build --strict failed:\n{result.stdout}\n{result.stderr}"
    return out


def dump_dom(page: Path) -> str:
    """The DOM of ``page`` after Chromium rendered it (scripts run)."""
    if CHROMIUM is None:
        pytest.fail("no chromium on PATH: apt-get install chromium (bash .ci/docs does)")
    result = subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--dump-dom", page.as_uri()],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    return result.stdout


class Links(html.parser.HTMLParser):
    """Every ``href``/``src`` of a page, and every ``id`` (the anchors a link may point to)."""

    def __init__(self) -> None:
        super().__init__()
        self.links: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("href", "src") and value is not None:
                self.links.append(value)
            if name in ("id", "name") and value:
                self.ids.add(value)


def parse(page: Path) -> Links:
    parser = Links()
    parser.feed(page.read_text(encoding="utf-8"))
    return parser


def table_rows(dom: str) -> list[str]:
    """The first cell of every row of the page's tables, as text."""

    class Rows(html.parser.HTMLParser):
        def __init__(self):
            super().__init__()
            self.rows: list[str] = []
            self.cell = None
            self.first = False

        def handle_starttag(self, tag, attrs):
            if tag == "tr":
                self.first = True
            elif tag == "td" and self.first:
                self.cell = ""

        def handle_endtag(self, tag):
            if tag == "td" and self.cell is not None:
                self.rows.append(self.cell.strip())
                self.cell = None
                self.first = False

        def handle_data(self, data):
            if self.cell is not None:
                self.cell += data

    parser = Rows()
    parser.feed(dom)
    return parser.rows


def test_home_page_renders(site):
    dom = dump_dom(site / "index.html")
    assert "<h1" in dom and "sb3_gradfree" in dom
    assert 'src="lander.gif"' in dom and (site / "lander.gif").is_file()
    assert "algorithms/pgpe/" in dom  # the algorithm table links the pages


@pytest.mark.parametrize(
    ("page", "own", "shared"),
    [
        ("algorithms/pgpe/index.html", ["n_directions", "stdev_learning_rate", "max_speed"], "common_random_numbers"),
        ("algorithms/zeroth_order/index.html", ["n_directions", "top_k", "normalize_step"], "evaluator"),
    ],
)
def test_algorithm_page_has_generated_parameter_table(site, page, own, shared):
    """The algorithm's parameter table is generated from its docstring, with its own parameters only (the shared ones
    are on the base classes page)."""
    dom = dump_dom(site / page)
    rows = table_rows(dom)
    for name in own:
        assert name in rows, f"{page}: no parameter row for {name} (rows: {rows})"
    assert shared not in rows, f"{page}: the shared parameter {shared} belongs on the base classes page"
    base_rows = table_rows((site / "algorithms/base_classes/index.html").read_text(encoding="utf-8"))
    assert shared in base_rows


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_every_registered_algorithm_has_a_page_with_its_parameters(site, name):
    """The docs' algorithm list is the registry's (docs/hooks/algorithms.py): each algorithm's page is in the navigation
    and its parameter table has every parameter its docstring documents."""
    import importlib
    import re

    algorithm = getattr(importlib.import_module(REGISTRY[name]), name)
    page = site / "algorithms" / REGISTRY[name].rsplit(".", 1)[-1] / "index.html"
    documented = re.findall(r":param (\w+):", algorithm.__doc__)
    rows = table_rows(page.read_text(encoding="utf-8"))
    assert documented and all(parameter in rows for parameter in documented), (documented, rows)
    home = (site / "index.html").read_text(encoding="utf-8")
    assert f"algorithms/{REGISTRY[name].rsplit('.', 1)[-1]}/" in home  # in the navigation of every page


def test_no_broken_internal_link(site):
    """Every internal ``href``/``src`` of every built page (relative, or from the site root) names a file of the site, and
    its ``#anchor`` an id there."""
    pages = sorted(site.rglob("*.html"))
    assert len(pages) > 10
    ids = {page: parse(page).ids for page in pages}
    broken = []
    for page in pages:
        for link in parse(page).links:
            parts = urlsplit(link)
            if parts.scheme or parts.netloc or link.startswith(("mailto:", "javascript:", "data:")):
                continue  # external
            path = unquote(parts.path)
            if not path:
                target = page
            elif path.startswith("/"):  # site-root relative (the 404 page's links)
                target = (site / path.lstrip("/")).resolve()
            else:
                target = (page.parent / path).resolve()
            if target.is_dir():
                target = target / "index.html"
            if not target.is_file():
                broken.append(f"{page.relative_to(site)}: {link} (no {target})")
                continue
            if parts.fragment and target.suffix == ".html":
                anchors = ids.get(target) if target in ids else parse(target).ids
                if unquote(parts.fragment) not in anchors:
                    broken.append(f"{page.relative_to(site)}: {link} (no #{parts.fragment})")
    assert not broken, "broken internal links:\n" + "\n".join(broken)
