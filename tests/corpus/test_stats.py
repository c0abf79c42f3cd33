"""Statistics: each phenomenon detector fires on the example that shows it and not on a plain one."""

from __future__ import annotations

import pytest

from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.markup import example_from_entry
from decomplex_bt.corpus.stats import PHENOMENA, corpus_stats, format_stats, size_class

CASES = {
    "plain": ("Go to the kitchen and open the fridge.", ["motion Go s | goal=to the kitchen", "opening open s | theme=the fridge"]),
    "out_of_order": ("Bring me the pen if you find it.", ["bringing Bring dp | beneficiary=me | theme=the pen", "searching find c | theme=it->the pen"]),
    "cross_sentence": ("Check whether the tv is on. If so, turn it off.", ["check_state Check c | theme=the tv | state=on", "switching turn dp | theme=it->the tv | state=off"]),
    "merged_restatement": (
        "If you find the keys, bring them to me. If you can't find them, search the car.",
        ["searching find c | theme=the keys", "bringing bring dp | theme=them->the keys | beneficiary=to me", "searching find c | theme=them->the keys", "searching search dn | location=the car"],
    ),
    "unless": ("Switch on the fan unless the window is open.", ["switching Switch dn | state=on | theme=the fan", "check_state is c | theme=the window | state=open"]),
    "hedged_statement": ("I think the milk is in the fridge, bring it to me.", ["check_state is c | theme=the milk | location=in the fridge", "bringing bring dp | theme=it->the milk | beneficiary=to me"]),
    "no_task_context": ("I left my keys in the car this morning.", []),
    "polite_indirect": ("Could you close the door?", ["closing close s | theme=the door"]),
    "person_name": ("Give the book to Anna.", ["bringing Give s | theme=the book | beneficiary=to Anna"]),
}


@pytest.fixture(scope="module")
def examples(nlp):
    out = {}
    for name, (text, tasks) in CASES.items():
        ex = example_from_entry({"id": name, "text": text, "tasks": tasks}, nlp)
        ex.graph = gold_graph(ex.tasks)
        out[name] = ex
    return out


@pytest.mark.parametrize("name", [n for n in CASES if n != "plain"])
def test_detector_fires_on_its_example_and_not_on_a_plain_sequence(examples, name):
    assert PHENOMENA[name](examples[name])
    assert not PHENOMENA[name](examples["plain"])


def test_negative_branch_and_coreference(examples):
    assert PHENOMENA["negative_branch"](examples["merged_restatement"])
    assert PHENOMENA["negative_branch"](examples["unless"])
    assert PHENOMENA["coreference"](examples["out_of_order"])
    assert not PHENOMENA["negative_branch"](examples["out_of_order"])
    assert not PHENOMENA["coreference"](examples["plain"])


def test_a_condition_with_if_is_not_a_hedge(examples):
    assert not PHENOMENA["hedged_statement"](examples["unless"])
    assert not PHENOMENA["hedged_statement"](examples["merged_restatement"])


def test_counts(examples):
    stats = corpus_stats(examples.values())
    assert stats["source"]["hand"] == len(CASES)
    assert stats["size"]["no_task"] == 1 and stats["size"]["complex"] == 6 and stats["size"]["single"] == 2
    assert stats["task_type"]["searching"] == 4
    assert stats["dependency"]["dependent_negative"] == 2
    assert stats["role"]["beneficiary"] == 4
    assert sum(stats["split"].values()) == len(CASES)
    assert stats["phenomenon_source"]["unless/hand"] == 1 and stats["phenomenon_source"]["unless/generated"] == 0
    assert size_class(examples["plain"]) == "complex"
    report = format_stats(stats)
    assert "merged_restatement" in report and "check_state" in report
