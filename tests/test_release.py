"""What a release ships: its metadata, its package-index description, its license, the files the wheel needs, and the
checkout's ignores of what the quick start writes (``.ci/release`` builds, installs and uses the wheel itself)."""

from __future__ import annotations

import configparser
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from sb3_gradfree import __version__
from sb3_gradfree.algorithms import REGISTRY

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def metadata():
    config = configparser.ConfigParser()
    config.read(ROOT / "setup.cfg")
    return config


def test_the_version_is_a_release_version():
    assert re.fullmatch(r"\d+\.\d+\.\d+((a|b|rc)\d+)?", __version__), __version__


def test_the_metadata_names_every_algorithm_and_the_license(metadata):
    description = metadata["metadata"]["description"]
    for words in ("zeroth-order", "population ES", "CEM", "PGPE", "CMA-ES", "SNES"):
        assert words in description, words
    assert len(REGISTRY) == 6, "a new algorithm: name it in setup.cfg's description and PYPI.md"
    assert metadata["metadata"]["license_files"].strip() == "LICENSE"
    assert metadata["metadata"]["license_expression"] == "MIT"  # SPDX (setuptools deprecates license classifiers)
    assert "License ::" not in metadata["metadata"]["classifiers"]
    license_text = (ROOT / "LICENSE").read_text()
    assert license_text.startswith("MIT License") and "the sb3_gradfree authors" in license_text


def test_the_package_index_description_renders_there(metadata):
    """No relative links or images (they break on a package index), and every algorithm of the registry named."""
    long_description = metadata["metadata"]["long_description"].strip()
    assert long_description == "file: PYPI.md"
    text = (ROOT / "PYPI.md").read_text()
    assert "![" not in text
    links = re.findall(r"\]\(([^)]+)\)", text)
    assert all(link.startswith("https://") for link in links), links
    for class_name in REGISTRY:
        assert f"`{class_name}`" in text, class_name


def test_the_wheel_ships_the_package_data(metadata):
    package_data = metadata["options.package_data"]["sb3_gradfree"]
    for pattern in ("version.txt", "py.typed", "hyperparams/*.yml"):
        assert pattern in package_data, pattern
    for path in ("version.txt", "py.typed"):
        assert (ROOT / "sb3_gradfree" / path).is_file(), path


def test_the_release_check_is_an_executable_strict_script():
    script = ROOT / ".ci" / "release"
    assert os.access(script, os.X_OK)
    assert "set -euo pipefail" in script.read_text()


@pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(), reason="not a git checkout")
def test_what_the_quick_start_writes_is_ignored():
    def ignored(path: str) -> bool:
        return subprocess.run(["git", "check-ignore", "-q", path], cwd=ROOT).returncode == 0

    for path in ("lander.zip", "zo.zip", "lander.gif", "zo.gif", "logs/", "runs/", "sb3_gradfree.egg-info/", "dist/"):
        assert ignored(path), path
    assert not ignored("docs/lander.gif")  # the README's image stays tracked
