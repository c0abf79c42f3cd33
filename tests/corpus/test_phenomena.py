"""Phenomenon tags read from gold annotations: each kind of hard dependency, and plain instructions with none."""

from __future__ import annotations

import pytest

from decomplex_bt.corpus import load_examples
from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.language import load_nlp
from decomplex_bt.corpus.markup import example_from_entry
from decomplex_bt.corpus.phenomena import TAGS, phenomena


@pytest.fixture(scope="module")
def nlp():
    return load_nlp()


def tags(nlp, text: str, *tasks: str) -> frozenset[str]:
    """The tags of one instruction written in the hand markup, its graph built as the corpus builds it."""
    example = example_from_entry({"id": "x-1", "text": text, "tasks": list(tasks)}, nlp)
    example.graph = gold_graph(example.tasks)
    return phenomena(example.interpretation())


def test_a_plain_sequence_has_no_tag(nlp) -> None:
    assert tags(nlp, "Go to the kitchen and turn on the kettle.",
                "motion Go s | goal=to the kitchen", "switching turn s | state=on | theme=the kettle") == frozenset()


def test_a_condition_stated_after_its_dependent_is_out_of_order(nlp) -> None:
    found = tags(nlp, "Bring me the remote if it is on the sofa.",
                 "bringing Bring dp | beneficiary=me | theme=the remote",
                 "check_state is c | theme=it->the remote | location=on the sofa")
    assert found == {"out_of_order", "coref"}


def test_a_negative_branch_in_the_next_sentence_is_negative_and_implicit(nlp) -> None:
    found = tags(nlp, "Look for my keys on the shelf. If you can't find them, check the car.",
                 "searching Look c | theme=my keys | location=on the shelf",
                 "searching check dn | theme=them->my keys | location=the car")
    assert {"negative", "implicit", "unmarked"} <= found
    assert "out_of_order" not in found


def test_a_later_condition_that_makes_an_earlier_task_its_else_branch_is_retroactive(nlp) -> None:
    found = tags(nlp, "Put the flowers on the table, but if the vase is broken, leave them in the sink instead.",
                 "placing Put dn | theme=the flowers | goal=on the table",
                 "check_state is c | theme=the vase | state=broken",
                 "placing leave dp | theme=them->the flowers | goal=in the sink")
    assert {"retroactive_else", "negative", "out_of_order"} <= found


def test_unless_is_a_negative_dependent_but_not_a_retroactive_else(nlp) -> None:
    found = tags(nlp, "Turn on the fan unless the window is open.",
                 "switching Turn dn | state=on | theme=the fan",
                 "check_state is c | theme=the window | state=open")
    assert "negative" in found and "retroactive_else" not in found


def test_a_restated_condition_merges_and_a_task_after_the_branches_ends_them(nlp) -> None:
    found = tags(nlp, "See whether the oven is on. If it is not, switch it on. Either way, close the window.",
                 "check_state See c | theme=the oven | state=on",
                 "check_state is@2 c | theme=it->the oven",
                 "switching switch dn | theme=it->the oven | state=on",
                 "closing close s | theme=the window")
    assert {"merge", "branch_end", "negative"} <= found


def test_a_context_sentence_and_a_hedge_are_statements(nlp) -> None:
    assert "statement" in tags(nlp, "I left my keys in the car. Bring me my phone.",
                               "bringing Bring s | beneficiary=me | theme=my phone")
    assert "statement" in tags(nlp, "The iron might still be on, so switch it off.",
                               "check_state be c | theme=The iron | state=on",
                               "switching switch dp | theme=it->The iron | state=off")


def test_the_test_split_has_every_tag_but_the_ones_the_corpus_lacks() -> None:
    found = {t for e in load_examples("test") for t in phenomena(e.interpretation())}
    assert found <= set(TAGS)
    assert {"negative", "implicit", "out_of_order", "merge", "statement", "branch_end", "coref", "long"} <= found
