"""``decomplex-bt plan``: the tree, the JSON, stored interpretations, rejections and --ask."""

from __future__ import annotations

import io
import json

import pytest

from decomplex_bt.cli import main
from decomplex_bt.planning import samples


@pytest.fixture
def pen_file(tmp_path):
    path = tmp_path / "pen.json"
    path.write_text(json.dumps(samples.pen_on_table().to_dict()), encoding="utf-8")
    return path


def test_plan_prints_the_tree_of_a_stored_interpretation(pen_file, capsys) -> None:
    assert main(["plan", "--world", "apartment", "--interpretation", str(pen_file)]) == 0
    out = capsys.readouterr().out
    assert "- t1 searching: look for the pen on the desk" in out
    assert "search(pen, desk)   <- outcome chooses the branch" in out
    assert "then:" in out and "else:" in out and "open(bedroom_drawer)" in out


def test_plan_json_is_an_execution_plan(pen_file, capsys) -> None:
    assert main(["plan", "--interpretation", str(pen_file), "--json"]) == 0
    plan = json.loads(capsys.readouterr().out)
    assert plan["world"] == "apartment"
    assert plan["nodes"][0]["condition"] == {"action": "search", "args": ["pen", "desk"]}
    assert [a["action"] for a in plan["nodes"][1]["actions"]] == ["navigate", "switch_off"]


def test_rejection_is_one_line_and_exit_2(tmp_path, capsys) -> None:
    path = tmp_path / "drawer.json"
    interp = samples.make_interpretation("Open the drawer", [{"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the drawer"}}])
    path.write_text(json.dumps(interp.to_dict()), encoding="utf-8")
    assert main(["plan", "--interpretation", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Which drawer do you mean" in err and "Traceback" not in err


def test_ask_reads_the_answer_from_the_terminal(tmp_path, capsys, monkeypatch) -> None:
    path = tmp_path / "drawer.json"
    interp = samples.make_interpretation("Open the drawer", [{"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the drawer"}}])
    path.write_text(json.dumps(interp.to_dict()), encoding="utf-8")
    monkeypatch.setattr("sys.stdin", io.StringIO("2\n"))
    assert main(["plan", "--ask", "--interpretation", str(path)]) == 0
    captured = capsys.readouterr()
    assert "Which drawer do you mean" in captured.err and "open(bedroom_drawer)" in captured.out


def test_bad_inputs_are_user_errors(tmp_path, capsys) -> None:
    assert main(["plan", "--interpretation", str(tmp_path / "missing.json")]) == 2
    assert "not found" in capsys.readouterr().err
    assert main(["plan", "--world", "nowhere", "--interpretation", str(tmp_path / "x.json")]) == 2
    assert "world 'nowhere' not found" in capsys.readouterr().err
    assert main(["plan"]) == 2


def test_plan_interprets_text_with_the_trained_models(capsys) -> None:
    assert main(["plan", "--json", "Take the milk out of the fridge and give it to Anna."]) == 0
    plan = json.loads(capsys.readouterr().out)
    steps = [a["action"] for n in plan["nodes"] for a in n["actions"]]
    assert steps[:3] == ["navigate", "open", "pick"] and steps[-1] == "hand_over"


def test_ask_with_nobody_answering_rejects(tmp_path, capsys, monkeypatch) -> None:
    path = tmp_path / "drawer.json"
    interp = samples.make_interpretation("Open the drawer", [{"id": "t0", "type": "opening", "lu": "Open", "args": {"theme": "the drawer"}}])
    path.write_text(json.dumps(interp.to_dict()), encoding="utf-8")
    monkeypatch.setattr("sys.stdin", io.StringIO(""))  # end of input
    assert main(["plan", "--ask", "--interpretation", str(path)]) == 2
    assert "no answer" in capsys.readouterr().err
