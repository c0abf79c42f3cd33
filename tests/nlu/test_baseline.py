"""The rule-based dependency baseline on a few sentences parsed by spaCy."""

from __future__ import annotations

import re

import pytest
from spacy.language import Language

from decomplex_bt.contract.interpretation import Span, Task
from decomplex_bt.graph import build_graph
from decomplex_bt.nlu.baseline import baseline_dependencies


def tasks_of(text: str, words: list[tuple[str, str]]) -> list[Task]:
    """Tasks on the given (word, type) pairs, each word searched after the previous one."""
    tasks, pos = [], 0
    for k, (word, type_) in enumerate(words):
        start = re.compile(rf"(?<!\w){re.escape(word)}(?!\w)").search(text, pos).start()
        pos = start + 1
        tasks.append(Task(f"t{k}", type_, Span(word, start, start + len(word))))
    return tasks


CASES = [
    ("Bring me a pen if you can find it on the table, if you cannot find one then search in the drawer",
     [("Bring", "bringing"), ("find", "searching"), ("find", "searching"), ("search", "searching")],
     ["dependent_positive", "conditional", "conditional", "dependent_negative"]),
    ("When you find the keys, bring them to me. Then switch off the lamp.",
     [("find", "searching"), ("bring", "bringing"), ("switch", "switching")],
     ["conditional", "dependent_positive", "sequential"]),
    ("Search the table for a pen. If not, look in the drawer.",
     [("Search", "searching"), ("look", "searching")],
     ["sequential", "dependent_negative"]),
    ("Find the remote. If you can't, look under the sofa.",
     [("Find", "searching"), ("look", "searching")],
     ["sequential", "dependent_negative"]),
    ("Turn on the fan unless the window is open",
     [("Turn", "switching"), ("is", "check_state")],
     ["dependent_negative", "conditional"]),
    ("If the coffee is hot bring me some, otherwise turn on the kettle",
     [("is", "check_state"), ("bring", "bringing"), ("turn", "switching")],
     ["conditional", "dependent_positive", "dependent_negative"]),
    ("If you are able to find my phone bring it to me",
     [("find", "searching"), ("bring", "bringing")],
     ["conditional", "dependent_positive"]),
    ("Go to the kitchen and take the mug from the shelf",
     [("Go", "motion"), ("take", "taking")],
     ["sequential", "sequential"]),
]


@pytest.mark.parametrize(("text", "words", "expected"), CASES, ids=[c[0][:30] for c in CASES])
def test_baseline_labels(nlp: Language, text: str, words: list[tuple[str, str]], expected: list[str]) -> None:
    assert baseline_dependencies(nlp(text), tasks_of(text, words)) == expected


def test_baseline_labels_build_the_contract_graph(nlp: Language) -> None:
    text, words, _ = CASES[0]
    tasks = tasks_of(text, words)
    for task, label in zip(tasks, baseline_dependencies(nlp(text), tasks)):
        task.dependency = label
    assert build_graph(tasks).to_list() == [
        {"task": "t1", "then": [{"task": "t0"}], "else": [{"task": "t3"}], "merged": ["t2"]}
    ]


def test_no_tasks_no_labels(nlp: Language) -> None:
    assert baseline_dependencies(nlp("Hello there."), []) == []
