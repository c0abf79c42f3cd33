"""Tokens and sentences for the corpus tools, from the interpreter's own spaCy pipeline.

Sentence indices and token boundaries of the gold annotation must come from
the model the interpreter parses with, so the tools take their pipeline from
:func:`decomplex_bt.nlu.language.load_language`; here they only parse.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from spacy.language import Language
from spacy.tokens import Doc

# The corpus tools need tokens and sentences only; the parser sets both and does
# not depend on these components (checked: identical boundaries on the whole corpus).
_NOT_NEEDED = ("tagger", "attribute_ruler", "lemmatizer", "ner")


def parse(nlp: Language, text: str) -> Doc:
    """Tokens and sentences of ``text`` (the components that cannot change them are skipped)."""
    return next(parse_all(nlp, [text]))


def parse_all(nlp: Language, texts: Iterable[str]) -> Iterator[Doc]:
    """:func:`parse` for many texts, batched (about four times faster than the full pipeline)."""
    return nlp.pipe(texts, disable=[p for p in _NOT_NEEDED if p in nlp.pipe_names])


def sentence_index(doc: Doc, char: int) -> int:
    """Index of the sentence of ``doc`` (``doc.sents``) that contains character ``char``."""
    for i, sent in enumerate(doc.sents):
        if sent.start_char <= char < sent.end_char:
            return i
    return max(0, len(list(doc.sents)) - 1)
