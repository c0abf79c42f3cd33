"""The Interpreter: docs/interpretation.md JSON shape, stages one by one, batches, robustness."""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from decomplex_bt import Interpreter
from decomplex_bt.contract.errors import InputError, ModelError
from decomplex_bt.contract.interpretation import DEPENDENCY_LABELS, TASK_TYPES, Interpretation
from decomplex_bt.contract.limits import MAX_INSTRUCTION_CHARS

DOCS_EXAMPLE_TEXT = "Bring me some coffee if it is hot"


@pytest.fixture(scope="module")
def interpreter() -> Interpreter:
    return Interpreter.load()


def test_contract_example_exactly(interpreter) -> None:
    d = interpreter.interpret(DOCS_EXAMPLE_TEXT).to_dict()
    # the JSON form reads back into the same Interpretation
    assert Interpretation.from_dict(json.loads(json.dumps(d))).to_dict() == d
    assert set(d) == {"instruction", "tasks", "graph"}
    assert d["instruction"] == DOCS_EXAMPLE_TEXT
    for task in d["tasks"]:
        assert set(task) >= {"id", "type", "lexical_unit", "arguments", "dependency", "confidence"}
        assert set(task["confidence"]) == {"type", "dependency"}
        assert all(0.0 <= p <= 1.0 for p in task["confidence"].values())
        task.pop("confidence")
        task.pop("sentence")
    assert d["tasks"] == [
        {"id": "t0", "type": "bringing", "lexical_unit": {"text": "Bring", "start": 0, "end": 5},
         "arguments": [{"role": "beneficiary", "text": "me", "start": 6, "end": 8},
                       {"role": "theme", "text": "some coffee", "start": 9, "end": 20}],
         "dependency": "dependent_positive"},
        {"id": "t1", "type": "check_state", "lexical_unit": {"text": "is", "start": 27, "end": 29},
         "arguments": [{"role": "theme", "text": "it", "start": 24, "end": 26, "resolved": "some coffee"},
                       {"role": "state", "text": "hot", "start": 30, "end": 33}],
         "dependency": "conditional"},
    ]
    assert d["graph"] == [{"task": "t1", "then": [{"task": "t0"}], "else": []}]


def test_offsets_point_into_the_instruction(interpreter) -> None:
    text = "Bring me a pen if you can find it on the table; if you cannot, search the drawer. Then switch off the lamp."
    interp = interpreter.interpret(text)
    assert [t.type for t in interp.tasks] == ["bringing", "searching", "searching", "switching"]
    for t in interp.tasks:
        assert text[t.lexical_unit.start : t.lexical_unit.end] == t.lexical_unit.text
        assert t.type in TASK_TYPES and t.dependency in DEPENDENCY_LABELS
        for a in t.arguments:
            assert text[a.start : a.end] == a.text
    assert [t.lexical_unit.start for t in interp.tasks] == sorted(t.lexical_unit.start for t in interp.tasks)
    assert interp.tasks[3].sentence == 1


def test_stages_one_by_one_equal_the_whole(interpreter) -> None:
    text = "Open the fridge and take the milk, then close it."
    df = interpreter.features(interpreter.nlp(text))
    tasks = interpreter.tag_tasks(df)
    assert [t.arguments for t in tasks] == [[], [], []]
    tasks = interpreter.label_dependencies(df, interpreter.tag_arguments(df, tasks))
    whole = interpreter.interpret(text)
    assert [t.to_dict() for t in tasks] == [t.to_dict() for t in whole.tasks]
    assert interpreter.graph(tasks).to_list() == whole.graph.to_list()


def test_merging_can_be_switched_off() -> None:
    text = "If you find a pen, bring it to me; if you cannot find one, search the drawer."
    merged = Interpreter.load(merge=True).interpret(text)
    assert merged.graph.nodes[0].merged
    plain = Interpreter.load(merge=False).interpret(text)
    assert not any(n.merged for n in plain.graph.walk())
    assert len(plain.graph.nodes) > len(merged.graph.nodes)


def test_batch_equals_one_by_one_in_order(interpreter) -> None:
    texts = ["Go to the kitchen", "", "Turn off the tv if it is on", "   ", "Close the door."]
    batch = interpreter.interpret_batch(texts)
    assert [b.to_dict() for b in batch] == [interpreter.interpret(t).to_dict() for t in texts]
    assert batch[1].to_dict() == {"instruction": "", "tasks": [], "graph": []}


@pytest.mark.parametrize("text", ["", "   ", "\n\t", "🙂🙂", "日本語のテキストです", "Привет, мир", "!!!???", "42"])
def test_odd_text_gives_a_valid_interpretation(interpreter, text) -> None:
    d = interpreter.interpret(text).to_dict()
    assert d["instruction"] == text
    assert isinstance(d["tasks"], list) and isinstance(d["graph"], list)


def test_too_long_text_names_the_length_and_the_cap(interpreter) -> None:
    text = "go to the kitchen " * 600
    with pytest.raises(InputError, match=rf"{len(text)}.*{MAX_INSTRUCTION_CHARS}"):
        interpreter.interpret(text)
    assert interpreter.interpret("x" * MAX_INSTRUCTION_CHARS).instruction  # exactly the cap is fine


@pytest.mark.parametrize("bad", [b"bring me a pen", None, 42, ["go"], "go\x00 home", "open\x1b[31m the door"])
def test_unusable_input_is_an_input_error(interpreter, bad) -> None:
    with pytest.raises(InputError):
        interpreter.interpret(bad)
    with pytest.raises(InputError):
        interpreter.interpret_batch(["go to the kitchen", bad])


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=80))
def test_any_text_gives_an_interpretation_or_an_input_error(interpreter, text) -> None:
    try:
        d = interpreter.interpret(text).to_dict()
    except InputError:
        return
    for t in d["tasks"]:
        assert text[t["lexical_unit"]["start"] : t["lexical_unit"]["end"]] == t["lexical_unit"]["text"]


def test_missing_models_are_a_model_error(tmp_path) -> None:
    with pytest.raises(ModelError, match="decomplex-bt train"):
        Interpreter.load(models_dir=tmp_path)


def test_bad_options_are_input_errors() -> None:
    with pytest.raises(InputError):
        Interpreter.load(association="sideways")
    with pytest.raises(InputError):
        Interpreter.load(dependency_model="bigger")


@pytest.mark.parametrize(
    ("text", "types"),
    [
        ("Kindly pick the laundry up off the floor.", ["taking"]),
        ("When you get a chance, switch the heater off and shut the window.", ["switching", "closing"]),
        ("If the front door is locked, unlock it.", ["check_state", "opening"]),
    ],
)
def test_instructions_unlike_the_corpus(interpreter, text, types) -> None:
    assert [t.type for t in interpreter.interpret(text).tasks] == types


def test_refused_characters_are_the_refused_categories() -> None:
    """The regex of refused characters holds exactly the code points of the refused categories."""
    import sys
    import unicodedata

    from decomplex_bt.contract.limits import REFUSED_CATEGORIES, REFUSED_CHARACTERS, check_instruction_text

    for cp in range(sys.maxunicode + 1):
        ch = chr(cp)
        refused = ch not in "\t\n\r" and unicodedata.category(ch) in REFUSED_CATEGORIES
        assert bool(REFUSED_CHARACTERS.match(ch)) == refused, f"U+{cp:04X}"
    with pytest.raises(InputError, match=r"U\+0007"):
        check_instruction_text("ring \x07 the bell \x01")
    assert check_instruction_text("tab\tnew\nline\r ok é 日本 🙂") == "tab\tnew\nline\r ok é 日本 🙂"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # a copula is the task of a question about a state; its "on" is no switching
        ("is the hallway lamp on", [("is", "check_state", "sequential")]),
        ("are the garden lights still on?", [("are", "check_state", "sequential")]),
        # verbless commands: the preposition of the where-to is the task word
        ("the newspaper to my armchair please", [("to", "bringing", "sequential")]),
        ("the wet umbrella in the stand please", [("in", "placing", "sequential")]),
        # an attempt, then a failure question or clause: the attempt is the condition
        ("have a go at opening the garden gate, otherwise fetch the spare key",
         [("opening", "opening", "conditional"), ("fetch", "bringing", "dependent_negative")]),
        ("switch the radiator on in the den. no joy? then bring me a blanket",
         [("switch", "switching", "conditional"), ("bring", "bringing", "dependent_negative")]),
    ],
)
def test_spoken_kinds_parse_as_a_person_means_them(interpreter, text, expected) -> None:
    interp = interpreter.interpret(text)
    assert [(t.lexical_unit.text, t.type, t.dependency) for t in interp.tasks] == expected
