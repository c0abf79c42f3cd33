"""``decomplex-bt worlds``: the worlds a bare --world NAME reaches, as text and as JSON."""

from __future__ import annotations

import json
from pathlib import Path

from decomplex_bt.cli import main
from decomplex_bt.contract.world import load_world, shipped_worlds_dir

REPO = Path(__file__).resolve().parents[2]


def test_worlds_lists_every_shipped_world_with_its_counts(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["worlds", "--json"]) == 0
    listing = json.loads(capsys.readouterr().out)
    by_name = {w["name"]: w for w in listing["worlds"]}
    assert set(by_name) == {p.stem for p in (REPO / "worlds").glob("*.yaml")}
    apartment = load_world(REPO / "worlds" / "apartment.yaml")
    entry = by_name["apartment"]
    assert entry["source"] == "shipped" and Path(entry["path"]) == shipped_worlds_dir() / "apartment.yaml"
    assert entry["rooms"] == len(apartment.rooms()) == 5
    assert entry["furniture"] + entry["rooms"] == len(apartment.places)
    assert entry["objects"] == len(apartment.objects) and entry["people"] == len(apartment.people)
    assert entry["robot_at"] == "living_room"
    assert listing["folders"] == [str(tmp_path / "worlds"), str(shipped_worlds_dir())]


def test_worlds_as_text_gives_one_summary_line_per_world(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["worlds"]) == 0
    out = capsys.readouterr().out
    line = next(line for line in out.splitlines() if line.startswith("apartment "))
    assert "5 rooms" in line and "objects" in line and "people" in line
    assert str(shipped_worlds_dir() / "office.yaml") in out
    assert "--world NAME" in out


def test_worlds_lists_the_current_worlds_folder_first_and_says_when_a_file_does_not_load(capsys, tmp_path,
                                                                                          monkeypatch):
    local = tmp_path / "worlds"
    local.mkdir()
    (local / "garage.yaml").write_text("name: garage\nrobot: {at: garage}\nplaces:\n  - {name: garage, type: room}\n")
    (local / "broken.yaml").write_text("name: broken\nplaces: [\n")
    monkeypatch.chdir(tmp_path)
    assert main(["worlds", "--json"]) == 0
    worlds = json.loads(capsys.readouterr().out)["worlds"]
    assert [w["name"] for w in worlds[:2]] == ["broken", "garage"]
    assert worlds[0]["source"] == "local" and "not valid YAML" in worlds[0]["error"]
    assert worlds[1]["rooms"] == 1 and worlds[1]["objects"] == 0
    assert {w["name"] for w in worlds if w["source"] == "shipped"} >= {"apartment", "office"}
    assert main(["worlds"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split()[:4] == ["broken", "does", "not", "load:"]
    assert "--world apartment" in lines[-1]
