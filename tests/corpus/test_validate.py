"""The validator finds each kind of inconsistency, and passes a sound example."""

from __future__ import annotations

import dataclasses

import pytest

from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, GraphNode, Span
from decomplex_bt.corpus import Example
from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.markup import example_from_entry
from decomplex_bt.corpus.validate import validate_corpus, validate_example

TEXT = "Bring me a pen if you can find it on the table; if you cannot, search the drawer."


@pytest.fixture
def sound(nlp) -> Example:
    entry = {
        "id": "v-1",
        "text": TEXT,
        "tasks": [
            "bringing Bring dp | beneficiary=me | theme=a pen",
            "searching find c | theme=it->a pen | location=on the table",
            "searching search dn | location=the drawer",
        ],
    }
    ex = example_from_entry(entry, nlp)
    ex.graph = gold_graph(ex.tasks)
    return ex


def with_argument(ex: Example, task: int, index: int, **changes) -> Example:
    args = list(ex.tasks[task].arguments)
    args[index] = dataclasses.replace(args[index], **changes)
    ex.tasks[task].arguments = args
    return ex


def test_a_sound_example_has_no_problem(sound, nlp):
    assert validate_example(sound, nlp) == []
    assert sound.graph.to_list() == [{"task": "t1", "then": [{"task": "t0"}], "else": [{"task": "t2"}]}]


def test_offsets_that_do_not_read_the_text(sound, nlp):
    with_argument(sound, 0, 1, start=11, end=17)
    assert any("reads 'pen if'" in p for p in validate_example(sound, nlp))


def test_offsets_outside_the_text(sound, nlp):
    sound.tasks[2].lexical_unit = Span("search", 500, 506)
    assert any("outside the text" in p for p in validate_example(sound, nlp))


def test_unknown_labels(sound, nlp):
    sound.tasks[0].type = "fetching"
    sound.tasks[1].dependency = "maybe"
    with_argument(sound, 0, 0, role="recipient")
    problems = validate_example(sound, nlp, check_graph=False)
    assert any("unknown task type 'fetching'" in p for p in problems)
    assert any("unknown dependency 'maybe'" in p for p in problems)
    assert any("unknown role 'recipient'" in p for p in problems)


def test_lexical_unit_must_be_one_token_and_arguments_on_token_boundaries(sound, nlp):
    sound.tasks[0].lexical_unit = Span("Bring me", 0, 8)
    with_argument(sound, 0, 1, text="a pe", start=9, end=13)
    problems = validate_example(sound, nlp, check_graph=False)
    assert any("not exactly one spaCy token" in p for p in problems)
    assert any("token boundaries" in p for p in problems)


def test_overlapping_arguments_of_one_task(sound, nlp):
    sound.tasks[0].arguments.append(Argument("goal", "me a pen", 6, 14))
    assert any("overlap" in p for p in validate_example(sound, nlp))


def test_resolved_must_name_an_earlier_argument(sound, nlp):
    with_argument(sound, 1, 0, resolved="the red mug")
    assert any("resolves to 'the red mug'" in p for p in validate_example(sound, nlp))


def test_tasks_in_textual_order_with_unique_ids_and_sentence(sound, nlp):
    sound.tasks[0], sound.tasks[1] = sound.tasks[1], sound.tasks[0]
    sound.tasks[2].id = "t0"
    sound.tasks[2].sentence = 3
    problems = validate_example(sound, nlp, check_graph=False)
    assert any("not in textual order" in p for p in problems)
    assert any("task id t0 is used 2 times" in p for p in problems)
    assert any("sentence is 3" in p for p in problems)


def test_stored_graph_must_equal_the_rules_and_name_each_task_once(sound, nlp):
    sound.graph = ControlFlowGraph([GraphNode("t1", then=[GraphNode("t0"), GraphNode("t0")], else_=[])])
    problems = validate_example(sound, nlp)
    assert any("differs from build_graph" in p for p in problems)
    assert any("task t0 appears 2 times" in p for p in problems)
    assert any("task t2 appears 0 times" in p for p in problems)


def test_corpus_ids_must_be_unique(sound, nlp):
    twin = Example.from_dict({**sound.to_dict(), "instruction": sound.text.replace("drawer", "cupboard")})
    problems = [p for p in validate_corpus([sound, twin], nlp) if "offset" not in p and "does not read" not in p]
    assert problems[0] == "v-1: example id is used 2 times"


def test_one_wording_only_once_whatever_its_punctuation(sound, nlp):
    twin = Example.from_dict({**sound.to_dict(), "id": "v-2", "instruction": TEXT.replace(";", ",")})
    problems = validate_corpus([sound, twin], nlp)
    assert problems == ["v-2: says the same as v-1 (case and punctuation aside)"]
