"""The keyword-and-rule tagger: the floor the CRF taggers are compared with in ``decomplex-bt eval``."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.interpretation import Span, Task
from decomplex_bt.nlu.keyword_baseline import keyword_arguments, keyword_tasks
from decomplex_bt.nlu.language import load_language


@pytest.fixture(scope="module")
def nlp():
    return load_language(None)


def _tasks(nlp, text: str) -> list[tuple[str, str]]:
    doc = nlp(text)
    return [(doc[m.token].text, m.type) for m in keyword_tasks(doc)]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Bring me the mug and switch off the lamp.", [("Bring", "bringing"), ("switch", "switching")]),
        ("Turn left and go to the kitchen.", [("Turn", "motion"), ("go", "motion")]),
        ("Shut the door, then turn the tv on.", [("Shut", "closing"), ("turn", "switching")]),
        ("If the oven is hot, take the tray from the shelf.", [("is", "check_state"), ("take", "taking")]),
        ("Look for my keys in the drawer.", [("Look", "searching")]),
    ],
)
def test_commands_get_the_type_their_verb_and_its_dependents_suggest(nlp, text, expected):
    assert _tasks(nlp, text) == expected


def test_context_someone_else_did_is_not_a_task(nlp):
    assert _tasks(nlp, "I left my keys in the car. Bring them to me.") == [("Bring", "bringing")]


def test_arguments_follow_the_verbs_dependents(nlp):
    text = "Take the book from the shelf to the kitchen."
    doc = nlp(text)
    task = Task("t0", "bringing", Span("Take", 0, 4))
    args = {(a.role, a.text) for a in keyword_arguments(doc, [task])[0]}
    assert args == {("theme", "the book"), ("source", "from the shelf"), ("goal", "to the kitchen")}


def test_a_person_after_the_verb_is_the_beneficiary(nlp):
    doc = nlp("Bring me a glass of water.")
    task = Task("t0", "bringing", Span("Bring", 0, 5))
    args = {(a.role, a.text) for a in keyword_arguments(doc, [task])[0]}
    assert ("beneficiary", "me") in args
    assert ("theme", "a glass of water") in args
