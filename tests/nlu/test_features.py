"""The features every stage shares: the parse's columns, token attributes, lexicon classes, condition cues."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.errors import ModelError
from decomplex_bt.nlu.features import condition_cue, doc_features, token_span
from decomplex_bt.nlu.language import load_language
from decomplex_bt.nlu.lexicon import lexicon_features


def test_pipeline_has_no_ner_and_parses(nlp) -> None:
    assert "ner" not in nlp.pipe_names
    doc = nlp("Bring me a pen.")
    assert [t.dep_ for t in doc][0] == "ROOT"


def test_unknown_spacy_model_is_a_model_error() -> None:
    with pytest.raises(ModelError, match="pip install"):
        load_language("no_such_spacy_model_xyz")


def test_token_attributes_carry_the_seed_features(nlp) -> None:
    df = doc_features(nlp("Switch off the lamp in the kitchen"))
    switch = df.own[0]
    assert {"w=switch", "l=switch", "p=VERB", "t=VB", "d=ROOT", "root", "prt=off", "has_dobj"} <= set(switch)
    assert "lex:verb=switching" in switch
    kitchen = df.own[6]
    assert "pp=in" in kitchen and "lex:place" in kitchen
    # what a token shows its neighbours: its lemma and POS first, prefixed by the offset
    assert df.views[1][-1][:2] == ("-1:l=off", "-1:p=ADP") and df.views[1][2][:2] == ("2:l=off", "2:p=ADP")


def test_lexicon_reaches_words_by_class() -> None:
    assert "lex:verb=taking" in lexicon_features("snatch")
    assert "lex:verb=bringing" in lexicon_features("Fetch")
    assert "lex:appliance" in lexicon_features("heater")
    assert "lex:mark" in lexicon_features("unless")
    assert lexicon_features("zyzzyva") == ()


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
