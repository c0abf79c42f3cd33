"""The task CRF's items: neighbours within two, a verb's clause and prepositions, the word-identity-free copy."""

from __future__ import annotations

from decomplex_bt.nlu.features import doc_features
from decomplex_bt.nlu.task_features import task_items, without_word_identity


def test_task_items_see_the_neighbours_within_two_and_padding_at_the_edges(nlp) -> None:
    df = doc_features(nlp("Switch off the lamp in the kitchen"))
    first = task_items(df)[0]
    assert set(df.own[0]) <= set(first)
    assert "1:l=off" in first and "2:l=the" in first
    assert "-1:pad" in first and "-2:pad" in first


def test_without_word_identity_drops_word_lemma_and_suffix_of_verbs_only(nlp) -> None:
    df = doc_features(nlp("Switch off the lamp"))
    items = task_items(df)
    stripped = without_word_identity(df, items)
    assert not any(a.startswith(("w=", "l=", "suf=")) for a in stripped[0]) and "lex:verb=switching" in stripped[0]
    assert stripped[3] == items[3]  # "lamp" is no verb


def test_task_items_of_a_verb_see_its_clause_cue_sentence_and_prepositions(nlp) -> None:
    df = doc_features(nlp("Provided the kids are in bed, take the basket to the laundry room."))
    are, take = df.words.index("are"), df.words.index("take")
    assert "clause_cue=provided" in task_items(df)[are] and "sent_cond" in task_items(df)[are]
    assert "cprep=to" in task_items(df)[take] and "clause_cue=none" in task_items(df)[take]
    basket = df.words.index("basket")
    assert not any(a.startswith(("clause_cue=", "cprep=")) for a in task_items(df)[basket])
    hedged = doc_features(nlp("The keys might be in the hall."))
    assert "sent_hedge" in task_items(hedged)[hedged.words.index("be")]


def test_a_sentence_with_a_copula_or_a_task_verb_is_not_verbless(nlp) -> None:
    for text in ("is the porch light on", "Is the porch light on?", "switch the porch light on"):
        assert not any("noverb" in item for item in task_items(doc_features(nlp(text)))), text
    for text in ("porch light on", "remote to the sofa please"):
        assert all("noverb" in item for item in task_items(doc_features(nlp(text)))), text
    df = doc_features(nlp("remote to the sofa please"))
    assert "noverb|l=to" in task_items(df)[1] and not any(a.startswith("noverb|") for a in task_items(df)[2])  # "the"


def test_a_verb_sees_what_kind_of_thing_its_object_is(nlp) -> None:
    for text, kind in (("put the kettle on", "appliance"), ("put the cup on the table", "object"),
                       ("if you get a minute", "other"), ("bring it here", "pron")):
        df = doc_features(nlp(text))
        verb = next(i for i, p in enumerate(df.pos) if p == "VERB")
        assert "cobj=" + kind in task_items(df)[verb], text
