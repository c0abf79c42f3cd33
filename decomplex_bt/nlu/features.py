"""CRF features over one spaCy parse, computed once per instruction and shared by all stages.

Attributes are plain strings (weight 1.0). :class:`DocFeatures` holds what does
not depend on a task: each token's own attributes (word, lemma, POS, fine
tag, dependency relation, head, is-root, aux / particle / negation / mark
children, the governing preposition, lexicon classes) and the items of the
task CRF (own attributes plus neighbours ±2). The task-association feature g
of the argument stage (:func:`association_items`) and the Table II features of
the dependency stage (:func:`dependency_items`) are built from it per task.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from spacy.attrs import DEP, HEAD, IDX, IS_TITLE, LEMMA, LENGTH, LOWER, ORTH, POS, SENT_START, SPACY, TAG
from spacy.errors import Errors
from spacy.strings import StringStore
from spacy.tokens import Doc

from decomplex_bt.nlu.lexicon import (
    ALTERNATIVES,
    CONDITION_MARKS,
    CONDITION_OPENERS,
    CONDITION_PHRASES,
    HEDGES,
    NEGATIONS,
    REQUEST_WORDS,
    lexicon_features,
)

NEIGHBOUR_OFFSETS: tuple[int, ...] = (-2, -1, 1, 2)
"""Positions (relative to a token) whose attributes the task CRF also sees."""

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
    for child in c.children[i]:
        dep = c.deps[child]
        if dep in ("aux", "auxpass"):
            attrs.append("aux=" + c.lemmas[child])
        elif dep == "prt":
            attrs.append("prt=" + c.words[child])
        elif dep == "neg":
            attrs.append("neg")
        elif dep == "mark":
            attrs.append("mark=" + c.words[child])
        elif dep in _SUBJECT_DEPS:
            attrs.append("subj=" + _subject_class(c.words[child], c.pos[child]))
        elif dep in ("dobj", "dative", "acomp", "attr", "prep", "advmod"):
            attrs.append("has_" + dep)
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


_PAD_VIEW: dict[int, tuple[str, ...]] = {off: (f"{off}:pad",) for off in NEIGHBOUR_OFFSETS}
"""What the task CRF sees of a neighbour beyond the edge of the text."""


@dataclass
class DocFeatures:
    """The task-independent features of one parsed instruction, computed once."""

    doc: Doc
    text: str
    """``doc.text`` (spaCy joins the tokens anew on every access)."""
    own: list[list[str]]
    """Each token's own attributes."""
    task_items: list[list[str]]
    """Items of the task CRF: own attributes plus the neighbours' (prefixed by offset)."""
    base_items: list[list[str]]
    """Items of the argument CRF without association: own attributes, neighbours' lemma and POS."""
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


def _ancestors(heads: list[int], i: int) -> tuple[int, ...]:
    out = []
    while heads[i] != i and len(out) < 32:
        i = heads[i]
        out.append(i)
    return tuple(out)


CLAUSE_BREAKS = frozenset({",", ";", ".", "and", "then", "but", "or", "so"})
"""Words after which a new clause starts, for finding what opens a task's clause."""

_INVERSION_SUBJECTS = frozenset({"you", "it", "i", "we", "they", "he", "she", "there", "that", "this"})
_INVERSION_FOLLOWERS = _INVERSION_SUBJECTS | {"the", "my", "your", "a", "an", "his", "her", "our", "their", "any"}

WORDS_BEFORE = 10
"""How many words before a lexical unit (back to the previous task) the dependency CRF sees."""
WORDS_AFTER = 12
"""How many words after a lexical unit (up to the next task) the dependency CRF sees."""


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


def _clause_view(words: list[str], i: int, sentence_start: int, sentence: set[str]) -> list[str]:
    """What a verb's clause and sentence say about it being a condition or a plain statement.

    A copula is a check_state task in "provided the kids are in bed" or "the
    keys might be in the hall" but not in "the keys are in the hall"; the cue
    opening the clause (:func:`condition_cue`) and the hedges, condition words
    and question marks of the sentence tell these apart.
    """
    cue = condition_cue(words, sentence_start, i)
    view = ["clause_cue=" + (cue or "none")]
    if sentence & HEDGES:
        view.append("sent_hedge")
    if sentence & CONDITION_MARKS:
        view.append("sent_cond")
    if "?" in sentence:
        view.append("sent_question")
    return view


def _verb_view(c: _Columns, i: int) -> list[str]:
    """The prepositions and adverbs a verb governs.

    "take the basket to the laundry room" is bringing but "take the basket out"
    is taking: the destination ("to", "into") tells the two apart.
    """
    view = []
    for child in c.children[i]:
        dep = c.deps[child]
        if dep == "prep":
            view.append("cprep=" + c.words[child])
        elif dep == "advmod":
            view.append("cadv=" + c.words[child])
    return view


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
    # what each token shows its neighbours, with the padding views beyond the edges
    reach = max(map(abs, NEIGHBOUR_OFFSETS))
    views = [_PAD_VIEW] * reach + [_neighbour_view(tuple(attrs)) for attrs in own] + [_PAD_VIEW] * reach
    sentence_starts, sentence_ends = _sentences(doc, c)
    sentence_of = [0] * n
    for k, (lo, hi) in enumerate(zip(sentence_starts, sentence_ends)):
        for i in range(lo, hi):
            sentence_of[i] = k
    sentence_words = [set(c.words[lo:hi]) for lo, hi in zip(sentence_starts, sentence_ends)]
    task_items = []
    base_items = []
    for i in range(n):
        item = own[i].copy()
        for off in NEIGHBOUR_OFFSETS:
            item += views[reach + i + off][off]
        if c.pos[i] in ("AUX", "VERB"):
            item.extend(_clause_view(c.words, i, sentence_starts[sentence_of[i]], sentence_words[sentence_of[i]]))
            item.extend(_verb_view(c, i))
        task_items.append(item)
        # the argument CRF sees the neighbours' lemma and POS: the first two of their views
        base = own[i].copy()
        if i > 0:
            base += views[reach + i - 1][-1][:2]
        if i + 1 < n:
            base += views[reach + i + 1][1][:2]
        base_items.append(base)
    return DocFeatures(
        doc=doc,
        text=c.text,
        own=own,
        task_items=task_items,
        base_items=base_items,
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


_IDENTITY_KEYS = ("w=", "l=", "suf=")


def without_word_identity(df: DocFeatures, items: list[list[str]]) -> list[list[str]]:
    """``items`` with the word, lemma and suffix of every verb and auxiliary removed.

    A training copy of this kind makes the CRF learn task words from their
    lexicon class and syntax too, not only from their identity (with L1
    regularisation a class feature that always co-occurs with a known word
    gets no weight), so verbs the corpus lacks ("unlock", "snatch") are found.
    """
    return [
        [a for a in item if not a.startswith(_IDENTITY_KEYS)] if df.pos[i] in ("VERB", "AUX") else item
        for i, item in enumerate(items)
    ]


def token_span(doc: Doc, start: int, end: int) -> tuple[int, int] | None:
    """The token range [first, last + 1) covering characters [start, end), or None if it is empty."""
    span = doc.char_span(start, end, alignment_mode="expand")
    if span is None or len(span) == 0:
        return None
    return span.start, span.end


def _distance_bucket(d: int) -> str:
    return str(d) if d <= 3 else ("4-6" if d <= 6 else "7+")


_DISTANCE_ATTRIBUTES: dict[str, tuple[str, ...]] = {
    rel: tuple(f"dist={rel}{_distance_bucket(d)}" for d in range(8)) for rel in ("LU", "B", "A")
}
"""``dist=`` attribute by relation and distance (distances from 7 on share one bucket)."""


def _nearest_task_word(ancestors: tuple[int, ...], task_lus: set[int]) -> int | None:
    """The first task word above a token in the parse, or None."""
    for a in ancestors:
        if a in task_lus:
            return a
    return None


def association_features(
    df: DocFeatures, lu: int, task_type: str, task_lus: Sequence[int], lo: int = 0, hi: int | None = None
) -> list[list[str]]:
    """The seed's task-association feature g of tokens [lo, hi), for the task with lexical unit ``lu``.

    Where the token stands relative to this task: the lexical unit itself,
    before or after it (with distance), whether another task's word lies
    between, whether it hangs under the lexical unit in the parse (and under
    which task word first), plus the task's type and lexical-unit lemma in
    conjunction with its position and tags. The argument CRF's item of a token
    is its base item plus these (:func:`association_items`).
    """
    lu_lemma = df.lemmas[lu]
    lu_set = set(task_lus)
    # another task's word lies between token i and the lexical unit iff i is
    # before the last one before the lexical unit, or after the first one after it
    before = max((x for x in lu_set if x < lu), default=-1)
    after = min((x for x in lu_set if x > lu), default=len(df.lemmas))
    tt = "tt=" + task_type
    # the attributes that depend on the relation only (rel=, tt|rel=, lul=|rel=)
    by_relation = {rel: ("rel=" + rel, f"{tt}|rel={rel}", f"lul={lu_lemma}|rel={rel}") for rel in ("LU", "B", "A")}
    with_pos: dict[tuple[str, str], str] = {}  # tt|rel=|p= by relation and POS
    out = []
    for i in range(lo, len(df.lemmas) if hi is None else hi):
        rel = "LU" if i == lu else ("B" if i < lu else "A")
        rel_attr, tt_rel, lu_rel = by_relation[rel]
        pos = df.pos[i]
        tt_rel_pos = with_pos.get((rel, pos))
        if tt_rel_pos is None:
            tt_rel_pos = with_pos[rel, pos] = f"{tt_rel}|p={pos}"
        anc = df.ancestors[i]
        g = [
            rel_attr,
            _DISTANCE_ATTRIBUTES[rel][min(abs(i - lu), 7)],
            tt,
            tt_rel,
            tt_rel_pos,
            f"{tt}|l={df.lemmas[i]}",
            lu_rel,
        ]
        if i < before or i > after:
            g.append("other_task_between")
        if anc and anc[0] == lu:
            g.append("lu_child=" + df.deps[i])
            g.append(f"{tt}|lu_child={df.deps[i]}")
        if lu in anc:
            g.append("under_lu")
        nearest = _nearest_task_word(anc, lu_set)
        if nearest is not None and i != lu:
            g.append("own_clause" if nearest == lu else "other_clause")
        out.append(g)
    return out


def association_items(df: DocFeatures, lu: int, task_type: str, task_lus: Sequence[int]) -> list[list[str]]:
    """Argument-CRF items (base + g) for the task whose lexical unit is token ``lu``."""
    g = association_features(df, lu, task_type, task_lus)
    return [base + extra for base, extra in zip(df.base_items, g)]


def _clause(df: DocFeatures, lu: int, lo: int, hi: int) -> list[int]:
    """Tokens in [lo, hi) that are the lexical unit ``lu`` or hang under it (its clause)."""
    return [i for i in range(lo, hi) if i == lu or lu in df.ancestors[i]]


def _add_condition_cues(df: DocFeatures, lus: Sequence[int], items: list[list[str]]) -> None:
    """Each task's own cue and its neighbours', and the branch polarity they imply.

    The polarity of the nearest cued condition before a task (flipped by
    "otherwise") and of the first one after it in the same sentence ("switch
    the lights on and shut the blinds, unless ...": both negative).
    """
    sent = df.sentence_of
    cues = [
        condition_cue(df.words, max(lus[k - 1] + 1 if k else 0, df.sentence_starts[sent[lu]]), lu)
        for k, lu in enumerate(lus)
    ]
    negated = [("neg" in item or "gap_neg" in item) != (cue == "unless") for item, cue in zip(items, cues)]
    opens = [cue is not None and cue != "whether" for cue in cues]
    for k, item in enumerate(items):
        item.append("cue=" + (cues[k] or "none"))
        if k > 0:
            item.append("-1:cue=" + (cues[k - 1] or "none"))
        if k + 1 < len(items):
            item.append("1:cue=" + (cues[k + 1] or "none"))
    before: bool | None = None
    flipped = False
    for k, item in enumerate(items):
        if before is not None:
            flipped = flipped or "gap=otherwise" in item or "gap=else" in item
            item.append("cue_branch=" + ("neg" if before != flipped else "pos"))
        if opens[k]:
            before, flipped = negated[k], False
    for k, item in enumerate(items):
        for j in range(k + 1, len(items)):
            if sent[lus[j]] != sent[lus[k]]:
                break
            if opens[j]:
                item.append("later_cue=" + ("neg" if negated[j] else "pos"))
                break


def _add_word_window(df: DocFeatures, lus: Sequence[int], items: list[list[str]], with_lemma: bool) -> None:
    """The words just before and after each lexical unit, bounded by the neighbouring tasks.

    They carry the connectives that decide a branch's scope (", and then" ends
    a branch, "and" continues it) and the words of a condition stated after
    its dependents. ``with_lemma`` adds the lexical unit's lemma (not in -TF:
    it gives the task type away).
    """
    words, n = df.words, len(df.words)
    for k, lu in enumerate(lus):
        lo = lus[k - 1] + 1 if k else 0
        hi = lus[k + 1] if k + 1 < len(lus) else n
        items[k].extend(sorted({"gw=" + w for w in words[max(lo, lu - WORDS_BEFORE) : lu]}))
        items[k].extend(sorted({"aw=" + w for w in words[lu + 1 : min(hi, lu + WORDS_AFTER)]}))
        if with_lemma:
            items[k].append("lu=" + df.lemmas[lu])


def _add_connective(df: DocFeatures, lus: Sequence[int], items: list[list[str]]) -> None:
    """The connective right before each task (its last one to three words, in order) and its coordination.

    The word window is a bag; here order counts: ", and then" ends a branch
    where "and then" continues it. Request words ("could you please") between
    the connective and the verb are skipped. ``conj_prev``: spaCy coordinates
    the task's verb with the previous task's ("close it and switch ...").
    """
    words, deps = df.words, df.deps
    for k, lu in enumerate(lus):
        lo = lus[k - 1] + 1 if k else 0
        if k and deps[lu] == "conj" and df.ancestors[lu][:1] == (lus[k - 1],):
            items[k].append("conj_prev")
        end = lu
        while end > lo and words[end - 1] in REQUEST_WORDS:
            end -= 1
        lead = words[max(lo, end - 3) : end]
        if not lead:
            items[k].append("lead=" + ("none" if k else "start"))
        for n in range(1, len(lead) + 1):
            items[k].append(f"lead{n}=" + " ".join(lead[-n:]))


_GAP_WORDS = ALTERNATIVES | CONDITION_MARKS
"""Words between two tasks that the dependency CRF sees by name."""


def dependency_items(
    df: DocFeatures, lus: Sequence[int], task_types: Sequence[str], with_type: bool = True
) -> list[list[str]]:
    """Dependency-CRF items, one per task (lexical units ``lus`` in textual order).

    The seed's Table II features of the lexical unit (pos, dep, has_mark,
    advmod child, advcl child, conj length, task type) plus: negation in the
    clause, "otherwise"/"else" and condition words between the previous task
    and this one, hedges ("might", "I think"), sentence position relative
    to the neighbouring tasks, the condition cue of the clause
    (:func:`condition_cue`), the words around the lexical unit and the
    connective right before it. ``with_type=False`` is the paper's "-TF" model.
    """
    words, lemmas, deps, sent = df.words, df.lemmas, df.deps, df.sentence_of
    lu_set = set(lus)
    heads = [a[0] if a else i for i, a in enumerate(df.ancestors)]
    n = len(words)
    cond_words = [i for i, w in enumerate(words) if w in CONDITION_MARKS]
    sentences = list(zip(df.sentence_starts, df.sentence_ends))
    opens_cond = [bool(set(words[lo : min(lo + 3, hi)]) & CONDITION_MARKS) for lo, hi in sentences]
    hedged = [bool(set(words[lo:hi]) & HEDGES) for lo, hi in sentences]
    items = []
    for k, lu in enumerate(lus):
        children = df.children[lu]
        head = heads[lu]
        prev_lu = lus[k - 1] if k > 0 else -1
        next_lu = lus[k + 1] if k + 1 < len(lus) else n
        item = ["p=" + df.pos[lu], "t=" + df.tags[lu], "d=" + deps[lu], "hp=" + df.pos[head]]
        marks = [words[c] for c in children if deps[c] == "mark"]
        # "if you can find and bring it": the mark hangs on the first conjunct
        if not marks and deps[lu] == "conj":
            marks = [words[c] for c in df.children[head] if deps[c] == "mark"]
            if marks:
                item.append("conj_mark")
        item += ["mark=" + m for m in marks] or ["mark=none"]
        # "if you are able to find it": the mark sits on a verb above the lexical unit
        for a in df.ancestors[lu][:3]:
            if a in lu_set:
                break
            item.extend("anc_mark=" + words[c] for c in df.children[a] if deps[c] == "mark")
        sent_start, sent_end = sentences[sent[lu]]
        if any(lu < i < sent_end for i in cond_words):
            item.append("cond_after")
        if any(sent_start <= i < lu for i in cond_words):
            item.append("cond_before")
        item += ["advmod=" + words[c] for c in children if deps[c] == "advmod"]
        if any(deps[c] == "advcl" for c in children):
            item.append("has_advcl")
        item.append("conj_len=" + str(min(sum(1 for c in children if deps[c] == "conj"), 2)))
        if deps[lu] == "advcl":
            item.append("advcl_of=" + df.pos[head])
        clause = _clause(df, lu, max(prev_lu + 1, sent_start), next_lu)
        clause_words = {words[i] for i in clause} | {lemmas[i] for i in clause}
        if clause_words & ALTERNATIVES:
            item.append("alt_in_clause")
        if clause_words & NEGATIONS or any(deps[c] == "neg" for i in clause for c in df.children[i]):
            item.append("neg")
        gap = set(words[prev_lu + 1 : lu])
        item.extend("gap=" + w for w in sorted(gap & _GAP_WORDS))
        if gap & NEGATIONS:
            item.append("gap_neg")
        if (clause_words | set(words[sent_start:lu])) & HEDGES:
            item.append("hedge")
        if lemmas[head] in ("think", "guess", "believe", "suppose", "reckon"):
            item.append("hedge_verb")
        same_prev = k > 0 and sent[prev_lu] == sent[lu]
        same_next = k + 1 < len(lus) and sent[next_lu] == sent[lu]
        item.append("sent_prev=" + ("same" if same_prev else ("new" if k else "first")))
        item.append("sent_next=" + ("same" if same_next else ("new" if k + 1 < len(lus) else "last")))
        # the next / previous sentence opens with a condition or is a guess ("It's probably
        # on the shelf"): this task may be the one it depends on
        k_sent = sent[lu]
        for rel, other in (("next", k_sent + 1), ("prev", k_sent - 1)):
            if 0 <= other < len(sentences):
                if opens_cond[other]:
                    item.append(rel + "_sent=cond")
                if hedged[other]:
                    item.append(rel + "_sent=hedge")
        if sent[lu] in df.questions:
            item.append("question")
        if df.tags[lu] in ("VBD", "VBN") and not any(deps[c] in ("aux", "auxpass") for c in children):
            item.append("past")
        if with_type:
            tt = task_types[k]
            item += ["tt=" + tt, "tt=" + tt + "|" + (marks[0] if marks else "none")]
            if k > 0:
                item.append("prev_tt=" + task_types[k - 1])
            if k + 1 < len(lus):
                item.append("next_tt=" + task_types[k + 1])
        items.append(item)
    # The branch a task would be in after the last condition: "if X is not on,
    # A; otherwise B, C" puts A in the negative and B, C in the positive one
    # ("otherwise" flips the polarity of the condition, "unless" is "if not").
    condition_negated: bool | None = None
    flipped = False
    for item in items:
        if condition_negated is not None:
            flipped = flipped or any(a.startswith("gap=") and a[4:] in ALTERNATIVES for a in item)
            polarity = "neg" if condition_negated else "pos"
            item.append("last_cond=" + polarity)
            item.append("branch=" + ("neg" if condition_negated != flipped else "pos"))
        marks = {a.split("=", 1)[1] for a in item if a.startswith(("mark=", "anc_mark="))} & CONDITION_MARKS
        if marks:
            condition_negated = ("neg" in item) != ("unless" in marks)
            flipped = False
    # neighbours' marks: whether a condition is next to this task
    marks_of = [[a for a in it if a.startswith(("mark=", "gap=", "neg"))] for it in items]
    for k, item in enumerate(items):
        if k > 0:
            item.extend("-1:" + a for a in marks_of[k - 1])
        if k + 1 < len(items):
            item.extend("1:" + a for a in marks_of[k + 1])
    _add_condition_cues(df, lus, items)
    _add_word_window(df, lus, items, with_lemma=with_type)
    _add_connective(df, lus, items)
    return items
