"""The dependency CRF's items: marks, negation, alternatives, cues, connectives and hedges per task."""

from __future__ import annotations

import pytest

from decomplex_bt.nlu.dependency_features import dependency_items
from decomplex_bt.nlu.features import doc_features


def test_dependency_items_see_marks_negation_and_alternatives(nlp) -> None:
    doc = nlp("If the door is not open, open it. Otherwise go to the kitchen.")
    df = doc_features(doc)
    lus = [3, 7, 11]  # is, open, go
    items = dependency_items(df, lus, ["check_state", "opening", "motion"])
    assert "mark=if" in items[0] and "neg" in items[0]
    assert "gap=otherwise" in items[2] and "sent_prev=new" in items[2]
    assert "tt=check_state" in items[0] and "-1:mark=if" in items[1]
    tf = dependency_items(df, lus, ["check_state", "opening", "motion"], with_type=False)
    assert not any(a.startswith(("tt=", "prev_tt=", "next_tt=", "lu=")) for item in tf for a in item)


def test_dependency_items_carry_the_polarity_of_a_condition_stated_after_its_tasks(nlp) -> None:
    text = "Switch the lights on and shut the blinds, unless the charger is on the shelf."
    df = doc_features(nlp(text))
    lus = [df.words.index(w) for w in ("switch", "shut", "is")]
    switch, shut, is_ = dependency_items(df, lus, ["switching", "closing", "check_state"])
    assert "later_cue=neg" in switch and "later_cue=neg" in shut
    assert "cue=unless" in is_ and "1:cue=unless" in shut
    assert "aw=blinds" in shut and "gw=and" in shut and "lu=shut" in shut


def test_dependency_items_see_the_connective_before_a_task_in_order(nlp) -> None:
    text = "If the tv is on, turn it off and then close the door, and then could you please open the window."
    df = doc_features(nlp(text))
    lus = [df.words.index(w) for w in ("is", "turn", "close", "open")]
    is_, turn, close, open_ = dependency_items(df, lus, ["check_state", "switching", "closing", "opening"])
    assert "lead3=if the tv" in is_ and "lead1=," in turn
    # "and then" continues the branch, ", and then" ends it; the request words are skipped
    assert "lead3=off and then" in close and "conj_prev" in close
    assert "lead3=, and then" in open_ and "conj_prev" not in open_  # spaCy hangs "open" on "turn"
    assert not any(a.startswith("lead") and "please" in a for a in open_)


def test_hedge_is_a_feature(nlp) -> None:
    df = doc_features(nlp("I think the iron might still be on."))
    (item,) = dependency_items(df, [6], ["check_state"])
    assert "hedge" in item and "hedge_verb" in item


def test_dependency_items_see_a_bare_failure_clause_after_a_plain_command(nlp) -> None:
    df = doc_features(nlp("Try to open the shed door. If that fails, bring me the spare key."))
    lus = [df.words.index(w) for w in ("open", "bring")]
    open_, bring = dependency_items(df, lus, ["opening", "bringing"])
    assert "attempt" in open_ and "bare_next=neg|new" in open_ and "bare_next=failure" in open_
    assert "bare_prev=neg|new" in bring and "opens_sentence=yes" in bring


@pytest.mark.parametrize("text", ["Have a go at unlocking the shed, otherwise fetch the spare key.",
                                  "see if you can unlock the shed or else fetch the spare key"])
def test_an_attempt_phrase_governs_the_task_after_it_and_not_the_next_one(nlp, text: str) -> None:
    df = doc_features(nlp(text))
    lus = [next(i for i, w in enumerate(df.words) if w.startswith("unlock")), df.words.index("fetch")]
    unlock, fetch = dependency_items(df, lus, ["opening", "bringing"])
    assert "attempt" in unlock and "attempt" not in fetch


def test_dependency_items_see_instead_and_the_end_of_a_branch(nlp) -> None:
    text = "Put the plates on the table, but if it is dirty, leave them on the counter instead. Either way, close the cupboard."
    df = doc_features(nlp(text))
    lus = [df.words.index(w) for w in ("put", "is", "leave", "close")]
    put, _is, leave, close = dependency_items(df, lus, ["placing", "check_state", "placing", "closing"])
    assert "replaced_later|same" in put and "replaces" in leave and "replaces" not in put
    assert "ends_branch" in close and "ends_branch" not in leave
    trailing = doc_features(nlp("If the hose is in the shed, bring it here, and close the shed either way."))
    lus = [trailing.words.index(w) for w in ("is", "bring", "close")]
    assert "ends_branch_after" in dependency_items(trailing, lus, ["check_state", "bringing", "closing"])[2]
