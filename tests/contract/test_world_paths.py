"""Where world files are found: a path, ./worlds/, then the worlds that ship with decomplex_bt.

The last test builds a real wheel from a copy of the source tree, unpacks it
as pip would install it, and runs ``decomplex-bt`` from an unrelated
directory: the shipped worlds come from the installed package, not from the
checkout.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from decomplex_bt.contract.errors import WorldError
from decomplex_bt.contract.world import (
    load_world,
    resolve_world_path,
    shipped_worlds,
    shipped_worlds_dir,
    world_folders,
)

REPO = Path(__file__).resolve().parents[2]
SMALL_WORLD = """\
name: tiny
robot: {at: hall}
people:
  - {name: user, at: hall}
places:
  - {name: hall, type: room}
  - {name: shelf, type: shelf, in: hall, surface: true}
objects:
  - {name: cup, type: cup, on: shelf}
"""


def test_the_shipped_worlds_are_the_files_of_the_top_level_worlds_folder():
    assert [p.name for p in shipped_worlds()] == sorted(p.name for p in (REPO / "worlds").glob("*.yaml"))
    assert {"apartment.yaml", "apartment_moved.yaml", "office.yaml"} <= {p.name for p in shipped_worlds()}


def test_a_bare_name_finds_the_shipped_world_from_another_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for name in ("apartment", "apartment.yaml"):
        path = resolve_world_path(name)
        assert path == shipped_worlds_dir() / "apartment.yaml"
    assert load_world("office").name == "office"


def test_a_world_in_the_current_worlds_folder_comes_before_the_shipped_one(tmp_path, monkeypatch):
    (tmp_path / "worlds").mkdir()
    (tmp_path / "worlds" / "apartment.yaml").write_text(SMALL_WORLD.replace("tiny", "my_apartment"))
    monkeypatch.chdir(tmp_path)
    assert world_folders()[0] == tmp_path / "worlds"
    assert load_world("apartment").name == "my_apartment"
    assert load_world("apartment_moved").name == "apartment_moved"  # not shadowed: still the shipped one


def test_a_path_is_taken_as_it_is(tmp_path, monkeypatch):
    file = tmp_path / "somewhere" / "tiny.yaml"
    file.parent.mkdir()
    file.write_text(SMALL_WORLD)
    monkeypatch.chdir(tmp_path)
    assert resolve_world_path(file) == file
    assert load_world("somewhere/tiny.yaml").name == "tiny"


def test_an_unknown_world_says_where_it_looked_and_how_to_list_the_worlds(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(WorldError) as caught:
        resolve_world_path("castle")
    message = str(caught.value)
    assert "castle" in message and str(tmp_path / "worlds" / "castle.yaml") in message
    assert str(shipped_worlds_dir() / "castle.yaml") in message and "decomplex-bt worlds" in message


def _installed_copy(tmp_path: Path) -> Path:
    """The package as a wheel built from a copy of the source tree installs it: unpacked into a folder."""
    source = tmp_path / "source"
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info", "build")
    shutil.copytree(REPO / "decomplex_bt", source / "decomplex_bt", ignore=ignore)
    shutil.copytree(REPO / "worlds", source / "worlds", ignore=ignore)
    for name in ("pyproject.toml", "setup.py", "README.md"):
        shutil.copy(REPO / name, source / name)
    wheels = tmp_path / "wheels"
    # Built with the test environment's own setuptools and wheel (Python 3.11's venv has setuptools;
    # pyperplan, a dependency, requires wheel), so no package index is needed.
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
                    "--wheel-dir", str(wheels), str(source)], check=True, timeout=600, capture_output=True)
    [wheel] = wheels.glob("decomplex_bt-*.whl")
    site = tmp_path / "site"
    with zipfile.ZipFile(wheel) as archive:
        archive.extractall(site)
    return site


def test_an_installed_wheel_carries_the_worlds_and_finds_them_from_any_directory(tmp_path):
    site = _installed_copy(tmp_path)
    assert sorted(p.name for p in (site / "decomplex_bt" / "worlds").glob("*.yaml")) == \
        sorted(p.name for p in (REPO / "worlds").glob("*.yaml"))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {**os.environ, "PYTHONPATH": str(site)}

    def cli(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run([sys.executable, "-m", "decomplex_bt", *args], cwd=elsewhere, env=env,
                              capture_output=True, text=True, timeout=300)

    listed = cli("worlds", "--json")
    assert listed.returncode == 0, listed.stderr
    worlds = json.loads(listed.stdout)["worlds"]
    assert {w["name"] for w in worlds} == {p.stem for p in (REPO / "worlds").glob("*.yaml")}
    assert all(Path(w["path"]).parent == site / "decomplex_bt" / "worlds" for w in worlds)

    planned = cli("plan", "--world", "apartment", "turn on the tv")
    assert planned.returncode == 0, planned.stderr
    assert "switch" in planned.stdout and "tv" in planned.stdout
    assert not (elsewhere / "worlds").exists()
