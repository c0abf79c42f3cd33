"""The HuRIC reader and writer on small hand-written .hrc files (tests/data/hrc/)."""

from __future__ import annotations

from pathlib import Path

import pytest

from decomplex_bt.contract.errors import CorpusError
from decomplex_bt.contract.interpretation import Argument, Span, Task
from decomplex_bt.corpus import Example
from decomplex_bt.corpus.huric import HrcStats, read_hrc_dir, read_hrc_file, write_hrc_file
from decomplex_bt.graph import build_graph

DATA = Path(__file__).resolve().parents[1] / "data" / "hrc"


def summary(example: Example) -> list[tuple[str, str, list[tuple[str, str]]]]:
    return [(t.type, t.lexical_unit.text, [(a.role, a.text) for a in t.arguments]) for t in example.tasks]


def test_single_command_file_maps_frame_and_roles() -> None:
    [example] = read_hrc_file(DATA / "bring_cup.hrc")
    assert example.id == "bring_cup" and example.source == "hrc" and example.note == "bring_cup.hrc"
    assert example.text == "bring me the cup from the kitchen"
    assert summary(example) == [
        ("bringing", "bring", [("beneficiary", "me"), ("theme", "the cup"), ("source", "from the kitchen")])
    ]
    assert example.to_dict()["graph"] == [{"task": "t0"}]


def test_several_frames_in_textual_order_with_closure_and_particle_state() -> None:
    [example] = read_hrc_file(DATA / "kitchen_round.hrc")
    assert summary(example) == [
        ("motion", "go", [("goal", "to the kitchen")]),
        ("switching", "turn", [("state", "on"), ("theme", "the kettle")]),
        ("closing", "close", [("theme", "the fridge")]),
    ]
    # Frames listed out of order in the file still come out in textual order.
    [placing] = read_hrc_file(DATA / "placing_there.hrc")
    assert [(t.id, t.type) for t in placing.tasks] == [("t0", "taking"), ("t1", "placing")]
    assert all(t.dependency == "sequential" for t in placing.tasks)


def test_multi_command_file_gives_one_example_per_command_and_counts_drops() -> None:
    stats = HrcStats()
    examples = read_hrc_file(DATA / "two_commands.hrc", stats)
    assert [e.id for e in examples] == ["two_commands-1", "two_commands-2"]
    assert summary(examples[0]) == [("searching", "look", [("theme", "my keys"), ("location", "in the bedroom")])]
    assert summary(examples[1]) == [("opening", "open", [("theme", "the door")]), ("motion", "follow", [])]
    assert stats.dropped_frames == {"Being_in_category": 1}
    assert stats.dropped_roles == {"Manner": 1, "Cotheme": 1}
    assert (stats.files, stats.examples) == (1, 2)


def test_offsets_point_into_the_text() -> None:
    examples = read_hrc_dir(DATA)
    assert [e.id for e in examples] == ["bring_cup", "kitchen_round", "placing_there", "two_commands-1",
                                        "two_commands-2"]
    for example in examples:
        for task in example.tasks:
            lu = task.lexical_unit
            assert example.text[lu.start:lu.end] == lu.text
            for arg in task.arguments:
                assert example.text[arg.start:arg.end] == arg.text
    kettle = examples[1].tasks[1].argument("theme")
    assert (kettle.start, kettle.end) == (28, 38)


def test_round_trip_keeps_tasks_labels_resolution_and_graph(tmp_path: Path) -> None:
    for example in read_hrc_dir(DATA):
        write_hrc_file(example, tmp_path / f"{example.id}.hrc")
        [back] = read_hrc_file(tmp_path / f"{example.id}.hrc")
        assert back.note == f"{example.id}.hrc"  # the note names the file read
        back.note = example.note
        assert back.to_dict() == example.to_dict()

    text = "if you can find the pen bring it to me , otherwise open the drawer"

    def at(word: str) -> tuple[int, int]:
        start = text.index(word)
        return start, start + len(word)

    tasks = [
        Task("t0", "searching", Span("find", *at("find")), [Argument("theme", "the pen", *at("the pen"))],
             "conditional"),
        Task("t1", "bringing", Span("bring", *at("bring")),
             [Argument("theme", "it", *at("it"), resolved="the pen"), Argument("beneficiary", "me", *at("me"))],
             "dependent_positive"),
        Task("t2", "opening", Span("open", *at("open")), [Argument("theme", "the drawer", *at("the drawer"))],
             "dependent_negative"),
    ]
    example = Example(id="cond", text=text, tasks=tasks, graph=build_graph(tasks), source="hrc", note="cond.hrc")
    write_hrc_file(example, tmp_path / "cond.hrc")
    [back] = read_hrc_file(tmp_path / "cond.hrc")
    assert back.to_dict() == example.to_dict()
    assert back.graph.to_list() == [{"task": "t0", "then": [{"task": "t1"}], "else": [{"task": "t2"}]}]


def test_writer_respaces_attached_punctuation_consistently(tmp_path: Path) -> None:
    text = "Go to the kitchen, then switch the fan off."
    go, switch = text.index("Go"), text.index("switch")
    tasks = [Task("t0", "motion", Span("Go", go, go + 2), [Argument("goal", "to the kitchen", 3, 17)]),
             Task("t1", "switching", Span("switch", switch, switch + 6),
                  [Argument("theme", "the fan", 31, 38), Argument("state", "off", 39, 42)])]
    write_hrc_file(Example(id="respaced", text=text, tasks=tasks), tmp_path / "r.hrc")
    [back] = read_hrc_file(tmp_path / "r.hrc")
    assert back.text == "Go to the kitchen , then switch the fan off ."
    assert [[(a.role, back.text[a.start:a.end]) for a in t.arguments] for t in back.tasks] == [
        [("goal", "to the kitchen")], [("theme", "the fan"), ("state", "off")]]


def test_malformed_xml_names_the_file_and_the_place() -> None:
    with pytest.raises(CorpusError, match=r"malformed\.hrc: malformed XML \(mismatched tag: line 9"):
        read_hrc_file(DATA / "bad" / "malformed.hrc")


def test_unknown_token_reference_is_reported() -> None:
    with pytest.raises(CorpusError, match=r"bad_ids\.hrc, command 1: frame element Theme of frame Taking "
                                          r"names token 4, but token ids run 1\.\.3"):
        read_hrc_file(DATA / "bad" / "bad_ids.hrc")


HEADER = '<huricExample id="x"><commands><command><sentence>go</sentence>'


@pytest.mark.parametrize(("body", "message"), [
    (HEADER + '<tokens><token id="2" surface="go"/></tokens></command></commands></huricExample>',
     "token ids must run 1, 2, 3, ... in order; found id 2 where 1 was expected"),
    (HEADER + '<tokens><token id="1" surface="go"/></tokens><dependencies><dep from="0" to="5" type="root"/>'
     '</dependencies></command></commands></huricExample>',
     r'<dep to="5"> names no token'),
    (HEADER + '<tokens><token id="1" surface="go"/></tokens><semantics><frames><frame name="Motion">'
     '<lexicalUnit/></frame></frames></semantics></command></commands></huricExample>',
     "lexical unit of frame Motion has no <token id=...> elements"),
    (HEADER + '<tokens><token id="1" surface="go"/></tokens><semantics><frames><frame name="Motion" '
     'dependency="maybe"><lexicalUnit><token id="1"/></lexicalUnit></frame></frames></semantics></command>'
     '</commands></huricExample>',
     "frame Motion has dependency 'maybe'; use one of conditional"),
    ('<example id="x"/>', r"root element must be <huricExample"),
    ('<huricExample id="x"><commands/></huricExample>', "no <commands><command> element"),
])
def test_inconsistent_files_raise_corpus_errors(tmp_path: Path, body: str, message: str) -> None:
    path = tmp_path / "x.hrc"
    path.write_text(body, encoding="utf-8")
    with pytest.raises(CorpusError, match=message):
        read_hrc_file(path)


def test_directory_errors(tmp_path: Path) -> None:
    with pytest.raises(CorpusError, match=r"no \.hrc files"):
        read_hrc_dir(tmp_path)
    with pytest.raises(CorpusError, match="not a directory"):
        read_hrc_dir(tmp_path / "missing")
    with pytest.raises(CorpusError, match="cannot be read"):
        read_hrc_file(tmp_path / "missing.hrc")
    with pytest.raises(CorpusError, match=r"bad_ids\.hrc"):  # the first bad file, by name
        read_hrc_dir(DATA / "bad")
