"""The per-document features every stage reads, computed once per parsed instruction.

Attributes are plain strings (weight 1.0). :class:`DocFeatures` holds what does
not depend on a task or a stage: the columns of the parse (words, lemmas, tags,
dependencies, heads, sentences, character offsets), each token's own
attributes (word, lemma, POS, fine tag, dependency relation, head, is-root,
aux / particle / negation / mark children, the governing preposition, the
lexicon classes of :mod:`~decomplex_bt.nlu.lexicon`) and what each token shows
its neighbours. :func:`condition_cue` reads a clause's opener for the task and
dependency stages alike. Each stage builds its own items from these:
:mod:`~decomplex_bt.nlu.task_features`, :mod:`~decomplex_bt.nlu.argument_features`
and :mod:`~decomplex_bt.nlu.dependency_features`.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from spacy.attrs import DEP, HEAD, IDX, IS_TITLE, LEMMA, LENGTH, LOWER, ORTH, POS, SENT_START, SPACY, TAG
from spacy.errors import Errors
from spacy.strings import StringStore
from spacy.tokens import Doc

from decomplex_bt.graph import CONDITION_OPENERS, CONDITION_PHRASES
from decomplex_bt.nlu.lexicon import lexicon_features

NEIGHBOUR_OFFSETS: tuple[int, ...] = (-2, -1, 1, 2)
"""Positions (relative to a token) whose attributes the task CRF also sees (the argument CRF: ±1)."""


_SUBJECT_DEPS = frozenset({"nsubj", "nsubjpass", "expl"})


def _subject_class(word: str, pos: str) -> str:
    if word in ("you", "i", "we", "it", "there", "he", "she", "they"):
        return word
    return "noun" if pos in ("NOUN", "PROPN") else "other"


class _Strings:
    """spaCy string ids to Python strings, kept across docs (bounded: cleared at ``limit`` entries).

    spaCy's StringStore decodes a new ``str`` on every lookup; this hands out
    the same objects every time, whose hashes Python has already computed
    (the features are looked up in dicts many times). The ids are hashes of the
    strings, so they mean the same in every vocabulary. ``transform`` is
    applied once to each new string (lower-casing lemmas).
    """

    def __init__(self, transform: Callable[[str], str] | None = None, limit: int = 1 << 16):
        self._by_id: dict[int, str] = {}
        self._transform = transform
        self._limit = limit

    def _add(self, key: int, store: StringStore) -> str:
        """Look ``key`` (a signed 64-bit id, as ``Doc.to_array`` reads as int64) up in ``store`` and keep it."""
        text = store[key & 0xFFFF_FFFF_FFFF_FFFF]  # the id as spaCy's unsigned 64-bit hash
        if self._transform is not None:
            text = self._transform(text)
        if len(self._by_id) >= self._limit:
            self._by_id.clear()
        self._by_id[key] = text
        return text

    def __call__(self, keys: list[int], store: StringStore) -> list[str]:
        """The strings of ``keys`` (string ids of ``store``'s vocabulary), in order."""
        get = self._by_id.get
        return [text if (text := get(key)) is not None else self._add(key, store) for key in keys]


_STRINGS = _Strings()
_LEMMAS = _Strings(str.lower)
_ARRAY_ATTRIBUTES = [ORTH, SPACY, LOWER, LEMMA, POS, TAG, DEP, HEAD, SENT_START, IS_TITLE, IDX, LENGTH]


@dataclass(frozen=True)
class _Columns:
    """What the features read of each token, read out of the parse once (spaCy makes a new
    Token object on every access, so the features work on these lists instead)."""

    text: str
    """The text of the doc, as ``doc.text`` (which makes a Token object per token to join them)."""
    words: list[str]
    """Lower-case forms."""
    lemmas: list[str]
    """Lower-case lemmas."""
    pos: list[str]
    tags: list[str]
    deps: list[str]
    heads: list[int]
    sent_starts: list[bool]
    titles: list[bool]
    children: list[list[int]]
    """Indices of each token's children, in textual order (as ``Token.children``)."""
    starts: list[int]
    """Character offset where each token starts."""
    ends: list[int]
    """Character offset where each token ends (its trailing whitespace excluded)."""

    @classmethod
    def of(cls, doc: Doc) -> _Columns:
        # one numpy array of all the attributes, signed so that the head offsets come out negative
        if len(doc):
            columns = doc.to_array(_ARRAY_ATTRIBUTES).astype(np.int64).T.tolist()
        else:
            columns = [[] for _ in _ARRAY_ATTRIBUTES]
        orth, space, lower, lemma, pos, tag, dep, head_offsets, sent_start, title, idx, length = columns
        store = doc.vocab.strings
        # each token's verbatim text and its trailing space, as Token.text_with_ws
        text = "".join([word + " " if flag else word for word, flag in zip(_STRINGS(orth, store), space)])
        heads = [i + offset for i, offset in enumerate(head_offsets)]
        children: list[list[int]] = [[] for _ in heads]
        for i, h in enumerate(heads):
            if h != i:
                children[h].append(i)
        return cls(
            text=text,
            words=_STRINGS(lower, store),
            lemmas=_LEMMAS(lemma, store),
            pos=_STRINGS(pos, store),
            tags=_STRINGS(tag, store),
            deps=_STRINGS(dep, store),
            heads=heads,
            sent_starts=[flag > 0 for flag in sent_start],  # 1 starts a sentence, -1 does not, 0 unknown
            titles=[flag != 0 for flag in title],
            children=children,
            starts=idx,
            ends=[start + n for start, n in zip(idx, length)],
        )


def _governing_preposition(c: _Columns, i: int) -> str | None:
    """The preposition whose phrase token ``i`` stands in ("the table" in "on the table": on)."""
    for _ in range(4):
        if c.deps[i] == "prep" or c.deps[i] == "agent":
            return c.words[i]
        if c.heads[i] == i or c.pos[i] in ("VERB", "AUX"):
            return None
        i = c.heads[i]
    return None


_CHILD_ATTRIBUTES: dict[str, str] = {
    "neg": "neg", **{dep: "has_" + dep for dep in ("dobj", "dative", "acomp", "attr", "prep", "advmod")}
}
"""The attribute a child of each of these relations gives its head, whatever the child."""


def token_attributes(c: _Columns, i: int) -> list[str]:
    """Token ``i``'s own attributes (the seed's word-level features plus lexicon classes)."""
    word, lemma, dep, head = c.words[i], c.lemmas[i], c.deps[i], c.heads[i]
    attrs = [
        "w=" + word,
        "l=" + lemma,
        "p=" + c.pos[i],
        "t=" + c.tags[i],
        "d=" + dep,
        "hl=" + c.lemmas[head],
        "hp=" + c.pos[head],
        "suf=" + word[-3:],
    ]
    if dep == "ROOT":
        attrs.append("root")
    if c.sent_starts[i]:
        attrs.append("sent_start")
    if c.titles[i]:
        attrs.append("title")
    deps = c.deps
    for child in c.children[i]:
        dep = deps[child]
        if dep in _CHILD_ATTRIBUTES:
            attrs.append(_CHILD_ATTRIBUTES[dep])
        elif dep in ("aux", "auxpass"):
            attrs.append("aux=" + c.lemmas[child])
        elif dep == "prt":
            attrs.append("prt=" + c.words[child])
        elif dep == "mark":
            attrs.append("mark=" + c.words[child])
        elif dep in _SUBJECT_DEPS:
            attrs.append("subj=" + _subject_class(c.words[child], c.pos[child]))
    prep = _governing_preposition(c, i)
    if prep:
        attrs.append("pp=" + prep)
    attrs.extend(lexicon_features(lemma))
    return attrs


_NEIGHBOUR_KEYS = ("l=", "p=", "d=", "lex:", "prt=")


@lru_cache(maxsize=16384)
def _neighbour_view(attrs: tuple[str, ...]) -> dict[int, tuple[str, ...]]:
    """What a token shows its neighbours, prefixed by their offset (cached: tokens repeat).

    In the order of ``attrs``: its lemma and POS (the 2nd and 3rd attributes) come first.
    """
    short = [a for a in attrs if a.startswith(_NEIGHBOUR_KEYS)]
    return {off: tuple(f"{off}:{a}" for a in short) for off in NEIGHBOUR_OFFSETS}


@dataclass
class DocFeatures:
    """The task-independent features of one parsed instruction, computed once."""

    doc: Doc
    text: str
    """``doc.text`` (spaCy joins the tokens anew on every access)."""
    own: list[list[str]]
    """Each token's own attributes."""
    views: list[dict[int, tuple[str, ...]]]
    """What each token shows the token at each offset of :data:`NEIGHBOUR_OFFSETS` from it
    (its lemma and POS first, each attribute prefixed by the offset)."""
    words: list[str]
    lemmas: list[str]
    pos: list[str]
    tags: list[str]
    deps: list[str]
    children: list[list[int]]
    ancestors: list[tuple[int, ...]]
    """Indices of the heads above each token, nearest first."""
    sentence_of: list[int]
    """Index of each token's sentence in ``doc.sents``."""
    sentence_starts: list[int]
    """First token of each sentence."""
    sentence_ends: list[int]
    """One past the last token of each sentence."""
    questions: set[int]
    """Indices of the sentences that contain a question mark."""
    char_to_token: dict[int, int]
    """Token index by the character offset where the token starts."""
    token_starts: list[int]
    """Character offset where each token starts."""
    token_ends: list[int]
    """Character offset where each token ends (its trailing whitespace excluded)."""

    def span_text(self, start: int, end: int) -> str:
        """The text of tokens [start, end), as ``doc[start:end].text``."""
        return self.text[self.token_starts[start] : self.token_ends[end - 1]]

    def tokens_of(self, start: int, end: int) -> tuple[int, int] | None:
        """:func:`token_span` of characters [start, end), read off the columns when they are token bounds."""
        first = self.char_to_token.get(start)
        if first is not None:
            last = bisect_left(self.token_ends, end, first)
            if last < len(self.token_ends) and self.token_ends[last] == end:
                return first, last + 1
        return token_span(self.doc, start, end)


def _ancestors(heads: list[int], i: int) -> tuple[int, ...]:
    out: list[int] = []
    while heads[i] != i and len(out) < 32:
        i = heads[i]
        out.append(i)
    return tuple(out)


CLAUSE_BREAKS = frozenset({",", ";", ".", "and", "then", "but", "or", "so"})
"""Words after which a new clause starts, for finding what opens a task's clause."""

_INVERSION_SUBJECTS = frozenset({"you", "it", "i", "we", "they", "he", "she", "there", "that", "this"})
_INVERSION_FOLLOWERS = _INVERSION_SUBJECTS | {"the", "my", "your", "a", "an", "his", "her", "our", "their", "any"}


_PHRASES_BY_FIRST_WORD: dict[str, list[tuple[tuple[str, ...], str]]] = {}
for _phrase, _cue in CONDITION_PHRASES.items():  # in the order of CONDITION_PHRASES
    _PHRASES_BY_FIRST_WORD.setdefault(_phrase[0], []).append((_phrase, _cue))


def condition_cue(words: Sequence[str], lo: int, lu: int) -> str | None:
    """What opens the clause of the lexical unit at ``lu`` as a condition (``lo``: where its text starts).

    spaCy attaches "if" and "when" as ``mark``, but parses "provided", "in
    case" and "as long as" as verbs, prepositions or nouns, and the inverted
    "should you find it" has no subordinator at all; so the clause (the words
    after its last break) is read as words. Returns the cue ("if", "in_case",
    "should_inv", ...) or None.
    """
    start = lo
    for i in range(lo, lu):
        if words[i] in CLAUSE_BREAKS:
            start = i + 1
    window = words[start:lu]
    for i, w in enumerate(window):
        for phrase, cue in _PHRASES_BY_FIRST_WORD.get(w, ()):
            if tuple(window[i : i + len(phrase)]) == phrase:
                return cue
        if w in CONDITION_OPENERS:
            return w
        if w == "should" and (i == 0 or window[i - 1] not in _INVERSION_SUBJECTS):
            following = window[i + 1] if i + 1 < len(window) else words[lu]
            if following in _INVERSION_FOLLOWERS:
                return "should_inv"
    return None


def _sentences(doc: Doc, c: _Columns) -> tuple[list[int], list[int]]:
    """The first token and one past the last of each sentence, as ``doc.sents`` has them.

    Read off the sentence-start column (``doc.sents`` makes a Span per sentence
    from Token objects); ValueError, as ``doc.sents``, if the doc has no sentence boundaries.
    """
    if not doc.has_annotation("SENT_START"):
        raise ValueError(Errors.E030)
    n = len(c.words)
    if not n:
        return [], []
    starts = [0, *(i for i in range(1, n) if c.sent_starts[i])]
    return starts, [*starts[1:], n]


def doc_features(doc: Doc) -> DocFeatures:
    """Compute the task-independent features of ``doc`` once."""
    c = _Columns.of(doc)
    n = len(c.words)
    own = [token_attributes(c, i) for i in range(n)]
    sentence_starts, sentence_ends = _sentences(doc, c)
    sentence_of = [0] * n
    for k, (lo, hi) in enumerate(zip(sentence_starts, sentence_ends)):
        for i in range(lo, hi):
            sentence_of[i] = k
    return DocFeatures(
        doc=doc,
        text=c.text,
        own=own,
        views=[_neighbour_view(tuple(attrs)) for attrs in own],
        words=c.words,
        lemmas=c.lemmas,
        pos=c.pos,
        tags=c.tags,
        deps=c.deps,
        children=c.children,
        ancestors=[_ancestors(c.heads, i) for i in range(n)],
        sentence_of=sentence_of,
        sentence_starts=sentence_starts,
        sentence_ends=sentence_ends,
        questions={sentence_of[i] for i, w in enumerate(c.words) if w == "?"},
        char_to_token={start: i for i, start in enumerate(c.starts)},
        token_starts=c.starts,
        token_ends=c.ends,
    )


def token_span(doc: Doc, start: int, end: int) -> tuple[int, int] | None:
    """The token range [first, last + 1) covering characters [start, end), or None if it is empty."""
    span = doc.char_span(start, end, alignment_mode="expand")
    if span is None or len(span) == 0:
        return None
    return span.start, span.end

