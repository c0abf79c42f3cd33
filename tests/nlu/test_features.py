"""Features over one spaCy parse: the shared token attributes and lexicon, each stage's items (task, g, dependency)."""

from __future__ import annotations

import pytest

from decomplex_bt.nlu.argument_features import association_features, association_items, base_items
from decomplex_bt.nlu.dependency_features import dependency_items
from decomplex_bt.nlu.features import condition_cue, doc_features, token_span
from decomplex_bt.nlu.language import load_language
from decomplex_bt.nlu.lexicon import lexicon_features
from decomplex_bt.nlu.task_features import task_items


@pytest.fixture(scope="module")
def nlp():
    return load_language()


def test_pipeline_has_no_ner_and_parses(nlp) -> None:
    assert "ner" not in nlp.pipe_names
    doc = nlp("Bring me a pen.")
    assert [t.dep_ for t in doc][0] == "ROOT"


def test_unknown_spacy_model_is_a_model_error() -> None:
    from decomplex_bt.contract.errors import ModelError

    with pytest.raises(ModelError, match="pip install"):
        load_language("no_such_spacy_model_xyz")


def test_token_attributes_carry_the_seed_features(nlp) -> None:
    df = doc_features(nlp("Switch off the lamp in the kitchen"))
    switch = df.own[0]
    assert {"w=switch", "l=switch", "p=VERB", "t=VB", "d=ROOT", "root", "prt=off", "has_dobj"} <= set(switch)
    assert "lex:verb=switching" in switch
    kitchen = df.own[6]
    assert "pp=in" in kitchen and "lex:place" in kitchen
    # neighbours ±2 in the task CRF's items, and padding at the edges
    assert "1:l=off" in task_items(df)[0] and "2:l=the" in task_items(df)[0]
    assert "-1:pad" in task_items(df)[0] and "-2:pad" in task_items(df)[0]


def test_lexicon_reaches_words_by_class() -> None:
    assert "lex:verb=taking" in lexicon_features("snatch")
    assert "lex:verb=bringing" in lexicon_features("Fetch")
    assert "lex:appliance" in lexicon_features("heater")
    assert "lex:mark" in lexicon_features("unless")
    assert lexicon_features("zyzzyva") == ()


def test_association_feature_marks_position_relative_to_the_task(nlp) -> None:
    doc = nlp("Bring me a pen if you can find it on the table")
    df = doc_features(doc)
    lus = [0, 7]  # Bring, find
    g_bring = association_features(df, 0, "bringing", lus)
    assert "rel=LU" in g_bring[0]
    assert "rel=A" in g_bring[3] and "lu_child=dobj" in g_bring[3]  # pen
    assert "other_task_between" in g_bring[8]  # "it" lies past find
    assert "other_clause" in g_bring[8] and "own_clause" not in g_bring[8]
    g_find = association_features(df, 7, "searching", lus)
    assert "rel=B" in g_find[5] and "own_clause" in g_find[5]  # "you" is in find's clause
    assert all("tt=searching" in g for g in g_find)
    items = association_items(df, 7, "searching", lus)
    assert items[3] == base_items(df)[3] + g_find[3]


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


@pytest.mark.parametrize(
    "text, lu_word, cue",
    [
        ("provided the kids are in bed, switch off the tv", "are", "provided"),
        ("in case the guests are here already, open the door", "are", "in_case"),
        ("as long as the oven is off, go to bed", "is", "as_long_as"),
        ("Should you find my earbuds, leave them on my desk", "find", "should_inv"),
        ("bring me the keys should you see them", "see", "should_inv"),
        ("you should find the keys in the hall", "find", None),
        ("open the window and then close the door", "close", None),
        ("If the tv is on, turn it off", "turn", None),
    ],
)
def test_condition_cue_reads_the_words_the_parser_does_not_mark(nlp, text: str, lu_word: str, cue) -> None:
    df = doc_features(nlp(text))
    assert condition_cue(df.words, 0, df.words.index(lu_word.lower())) == cue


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


def test_token_span_maps_characters_to_tokens(nlp) -> None:
    doc = nlp("Put the red mug on the table")
    assert token_span(doc, 4, 15) == (1, 4)  # "the red mug"
    assert token_span(doc, 5, 9) == (1, 3)  # partial words expand to whole tokens
    assert token_span(doc, 3, 3) is None


def test_columns_read_from_the_array_match_the_tokens(nlp) -> None:
    """The per-token lists (read with one ``to_array`` and cached strings) are the Token attributes."""
    from decomplex_bt.nlu.features import _Columns

    for text in ("Switch off the lamp. Then bring Anna's Mug here!", "  two  spaces ", "Ünïcödé wörds", ""):
        doc = nlp(text)
        c = _Columns.of(doc)
        assert c.words == [t.lower_ for t in doc] and c.lemmas == [t.lemma_.lower() for t in doc]
        assert (c.pos, c.tags, c.deps) == ([t.pos_ for t in doc], [t.tag_ for t in doc], [t.dep_ for t in doc])
        assert c.heads == [t.head.i for t in doc]
        assert c.children == [[x.i for x in t.children] for t in doc]
        assert c.sent_starts == [bool(t.is_sent_start) for t in doc] and c.titles == [t.is_title for t in doc]
        assert (c.starts, c.ends) == ([t.idx for t in doc], [t.idx + len(t) for t in doc])


def test_task_items_of_a_verb_see_its_clause_cue_sentence_and_prepositions(nlp) -> None:
    df = doc_features(nlp("Provided the kids are in bed, take the basket to the laundry room."))
    are, take = df.words.index("are"), df.words.index("take")
    assert "clause_cue=provided" in task_items(df)[are] and "sent_cond" in task_items(df)[are]
    assert "cprep=to" in task_items(df)[take] and "clause_cue=none" in task_items(df)[take]
    basket = df.words.index("basket")
    assert not any(a.startswith(("clause_cue=", "cprep=")) for a in task_items(df)[basket])
    hedged = doc_features(nlp("The keys might be in the hall."))
    assert "sent_hedge" in task_items(hedged)[hedged.words.index("be")]
