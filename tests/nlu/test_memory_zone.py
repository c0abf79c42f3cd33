"""Interpretation in spaCy memory zones: new words do not stay in spaCy, the Interpretation is plain data."""

from __future__ import annotations

import dataclasses
import random
import string

from decomplex_bt.nlu.interpreter import Interpreter
from decomplex_bt.nlu.language import parsing_zone

PLAIN = (str, int, float, bool, type(None))


def plain(value: object) -> bool:
    """True when ``value`` is made of plain data only (no spaCy object anywhere inside)."""
    if isinstance(value, PLAIN):
        return True
    if dataclasses.is_dataclass(value):
        return all(plain(getattr(value, f.name)) for f in dataclasses.fields(value))
    if isinstance(value, dict):
        return all(plain(k) and plain(v) for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return all(plain(v) for v in value)
    return False


def test_new_words_do_not_stay_in_spacy_s_string_store(interpreter: Interpreter) -> None:
    rng = random.Random(7)
    interpreter.interpret("bring the mug to the kitchen")  # warm
    before = len(interpreter.nlp.vocab.strings)
    for _ in range(50):
        words = " ".join("".join(rng.choices(string.ascii_lowercase, k=9)) for _ in range(20))
        interpreter.interpret(f"bring me the {words} and turn on the tv")
    interpreter.interpret_batch([f"put the {w} on the table" for w in ("qzxvbn", "wplkjh")])
    assert len(interpreter.nlp.vocab.strings) == before


def test_the_interpretation_is_plain_data_that_outlives_the_zone(interpreter: Interpreter) -> None:
    interpretation = interpreter.interpret("If the door is open close it, then bring the mug to the kitchen")
    assert plain(interpretation)
    assert interpretation.to_dict()["tasks"]  # usable after the zone ended


def test_a_zone_entered_again_on_the_same_thread_is_the_one_already_open(interpreter: Interpreter) -> None:
    with parsing_zone(interpreter.nlp):
        inner = interpreter.interpret("turn on the tv")  # interpret opens its own zone: nested, not a second one
    assert [t.type for t in inner.tasks]


def test_warmed_words_stay_cached_and_parse_as_before(interpreter: Interpreter) -> None:
    """A word tokenized by warm_tokenizer outlives a zone; one first seen inside a zone does not; tokens are the same."""
    from decomplex_bt.nlu.language import warm_tokenizer

    nlp = interpreter.nlp
    text = "Put the qwzvase and the xkrjug on the shelf."
    with parsing_zone(nlp):
        before = [(t.text, t.idx) for t in nlp.make_doc(text)]
    assert "qwzvase" not in nlp.vocab.strings
    warm_tokenizer(nlp, ["qwzvase"])
    with parsing_zone(nlp):
        warm_tokenizer(nlp, ["xkrjug"])  # inside a zone: nothing is kept
        after = [(t.text, t.idx) for t in nlp.make_doc(text)]
    assert after == before
    assert "qwzvase" in nlp.vocab.strings and "Qwzvase" in nlp.vocab.strings
    assert "xkrjug" not in nlp.vocab.strings
