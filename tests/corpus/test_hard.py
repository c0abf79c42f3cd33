"""The hard kinds of dependency (issue 16): composed in many wordings, labelled to the conventions, and counted."""

from __future__ import annotations

import re
from collections import Counter

import pytest

from decomplex_bt.corpus import load_examples
from decomplex_bt.corpus.generator import generate_hard
from decomplex_bt.corpus.validate import validate_corpus
from decomplex_bt.nlu.phenomena import TAGS, phenomena


@pytest.fixture(scope="module")
def hard(nlp):
    return generate_hard(nlp, n=80, seed=5)


def test_hard_examples_validate_are_deterministic_and_have_their_own_ids(hard, nlp):
    assert validate_corpus(hard, nlp) == []
    ids = [e.id for e in hard]
    assert len(ids) >= 75 and len(set(ids)) == len(ids) and all(re.fullmatch(r"gh-[0-9a-f]{8}", i) for i in ids)
    assert [e.to_dict() for e in generate_hard(nlp, n=80, seed=5)] == [e.to_dict() for e in hard]


def test_hard_examples_show_the_hard_kinds(hard):
    counts = Counter(t for e in hard for t in phenomena(e.interpretation()))
    for tag in ("negative", "implicit", "out_of_order", "retroactive_else", "unmarked", "merge", "statement", "branch_end"):
        assert counts[tag] >= 5, (tag, counts)


def test_no_negative_branch_handles_what_was_not_found(hard):
    from decomplex_bt.corpus.generator import acts_on_what_was_not_found

    assert not any(acts_on_what_was_not_found(e) for e in hard)


def test_a_failure_clause_makes_the_command_before_it_the_conditional(hard):
    text = " ".join(e.text.lower() for e in hard)
    assert "if that fails" in text or "if you can't" in text
    failed = [e for e in hard if any(w in e.text.lower() for w in ("if that fails", "if you can't,", "if it doesn't work"))]
    assert failed
    for e in failed:
        assert any(t.dependency == "conditional" and t.type != "check_state" for t in e.tasks), e.text


def test_a_task_after_either_way_is_sequential(hard):
    ended = [e for e in hard if ". either way, " in e.text.lower() or ". in any case, " in e.text.lower()]
    assert ended
    for e in ended:
        assert e.tasks[-1].dependency == "sequential", e.text


def test_the_test_split_has_sixty_instructions_of_every_tag():
    counts = Counter(t for e in load_examples("test") for t in phenomena(e.interpretation()))
    assert {t: counts[t] for t in TAGS if counts[t] < 60} == {}
