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

from collections.abc import Sequence
from dataclasses import dataclass

from spacy.tokens import Doc, Token

from decomplex_bt.nlu.lexicon import ALTERNATIVES, CONDITION_MARKS, HEDGES, NEGATIONS, lexicon_features

NEIGHBOUR_OFFSETS: tuple[int, ...] = (-2, -1, 1, 2)
"""Positions (relative to a token) whose attributes the task CRF also sees."""

_SUBJECT_DEPS = frozenset({"nsubj", "nsubjpass", "expl"})


def _subject_class(child: Token) -> str:
    w = child.lower_
    if w in ("you", "i", "we", "it", "there", "he", "she", "they"):
        return w
    return "noun" if child.pos_ in ("NOUN", "PROPN") else "other"


def _governing_preposition(token: Token) -> str | None:
    """The preposition whose phrase ``token`` stands in ("the table" in "on the table": on)."""
    node = token
    for _ in range(4):
        if node.dep_ == "prep" or node.dep_ == "agent":
            return node.lower_
        if node.head is node or node.pos_ in ("VERB", "AUX"):
            return None
        node = node.head
    return None


def token_attributes(token: Token) -> list[str]:
    """One token's own attributes (the seed's word-level features plus lexicon classes)."""
    lemma = token.lemma_.lower()
    attrs = [
        "w=" + token.lower_,
        "l=" + lemma,
        "p=" + token.pos_,
        "t=" + token.tag_,
        "d=" + token.dep_,
        "hl=" + token.head.lemma_.lower(),
        "hp=" + token.head.pos_,
        "suf=" + token.lower_[-3:],
    ]
    if token.dep_ == "ROOT":
        attrs.append("root")
    if token.is_sent_start:
        attrs.append("sent_start")
    if token.is_title:
        attrs.append("title")
    for child in token.children:
        dep = child.dep_
        if dep in ("aux", "auxpass"):
            attrs.append("aux=" + child.lemma_.lower())
        elif dep == "prt":
            attrs.append("prt=" + child.lower_)
        elif dep == "neg":
            attrs.append("neg")
        elif dep == "mark":
            attrs.append("mark=" + child.lower_)
        elif dep in _SUBJECT_DEPS:
            attrs.append("subj=" + _subject_class(child))
        elif dep in ("dobj", "dative", "acomp", "attr", "prep", "advmod"):
            attrs.append("has_" + dep)
    prep = _governing_preposition(token)
    if prep:
        attrs.append("pp=" + prep)
    attrs.extend(lexicon_features(lemma))
    return attrs


_NEIGHBOUR_KEYS = ("l=", "p=", "d=", "lex:", "prt=")


@dataclass
class DocFeatures:
    """The task-independent features of one parsed instruction."""

    doc: Doc
    own: list[list[str]]
    """Each token's own attributes."""
    task_items: list[list[str]]
    """Items of the task CRF: own attributes plus the neighbours' (prefixed by offset)."""
    heads: list[int]
    """Index of each token's head (the root points at itself)."""
    sentence_of: list[int]
    """Index of each token's sentence in ``doc.sents``."""

    def ancestors(self, i: int) -> list[int]:
        """Indices of the heads above token ``i``, nearest first."""
        out = []
        while self.heads[i] != i and len(out) < 32:
            i = self.heads[i]
            out.append(i)
        return out


def doc_features(doc: Doc) -> DocFeatures:
    """Compute the task-independent features of ``doc`` once."""
    own = [token_attributes(t) for t in doc]
    short = [[a for a in attrs if a.startswith(_NEIGHBOUR_KEYS)] for attrs in own]
    n = len(own)
    task_items = []
    for i in range(n):
        item = list(own[i])
        for off in NEIGHBOUR_OFFSETS:
            j = i + off
            if 0 <= j < n:
                item.extend(f"{off}:{a}" for a in short[j])
            else:
                item.append(f"{off}:pad")
        task_items.append(item)
    sentence_of = [0] * n
    for k, sent in enumerate(doc.sents):
        for i in range(sent.start, sent.end):
            sentence_of[i] = k
    return DocFeatures(doc=doc, own=own, task_items=task_items, heads=[t.head.i for t in doc], sentence_of=sentence_of)


def token_span(doc: Doc, start: int, end: int) -> tuple[int, int] | None:
    """The token range [first, last + 1) covering characters [start, end), or None if it is empty."""
    span = doc.char_span(start, end, alignment_mode="expand")
    if span is None or len(span) == 0:
        return None
    return span.start, span.end


def _distance_bucket(d: int) -> str:
    return str(d) if d <= 3 else ("4-6" if d <= 6 else "7+")


def association_items(df: DocFeatures, lu: int, task_type: str, task_lus: Sequence[int]) -> list[list[str]]:
    """Argument-CRF items for the task whose lexical unit is token ``lu``: the seed's g feature.

    Each token gets its own attributes, its neighbours' lemma and POS, and
    where it stands relative to this task: the lexical unit itself, before or
    after it (with distance), whether another task's word lies between, whether
    it hangs under the lexical unit in the parse, plus the task's type and
    lexical-unit lemma in conjunction with its position and tags.
    """
    doc = df.doc
    lu_lemma = doc[lu].lemma_.lower()
    others = [x for x in task_lus if x != lu]
    items = []
    for i, attrs in enumerate(df.own):
        tok = doc[i]
        if i == lu:
            rel = "LU"
        else:
            rel = "B" if i < lu else "A"
        lo, hi = (i, lu) if i < lu else (lu, i)
        between = any(lo < o < hi for o in others)
        anc = df.ancestors(i)
        item = list(attrs)
        p = "p=" + tok.pos_
        item += [
            "rel=" + rel,
            "dist=" + rel + _distance_bucket(abs(i - lu)),
            "tt=" + task_type,
            f"tt={task_type}|rel={rel}",
            f"tt={task_type}|rel={rel}|{p}",
            f"tt={task_type}|l={tok.lemma_.lower()}",
            f"lul={lu_lemma}|rel={rel}",
        ]
        if between:
            item.append("other_task_between")
        if anc and anc[0] == lu:
            item.append("lu_child=" + tok.dep_)
            item.append(f"tt={task_type}|lu_child={tok.dep_}")
        if lu in anc:
            item.append("under_lu")
            # the nearest task word above the token: is it this task's?
            nearest = next((a for a in anc if a in task_lus), None)
            if nearest == lu:
                item.append("own_clause")
        elif i != lu and any(o in anc for o in others):
            item.append("other_clause")
        if i > 0:
            item.append("-1:" + df.own[i - 1][1])
            item.append("-1:" + df.own[i - 1][2])
        if i + 1 < len(df.own):
            item.append("1:" + df.own[i + 1][1])
            item.append("1:" + df.own[i + 1][2])
        items.append(item)
    return items


def plain_items(df: DocFeatures) -> list[list[str]]:
    """Argument-CRF items without any association feature (the "none" variant)."""
    items = []
    n = len(df.own)
    for i, attrs in enumerate(df.own):
        item = list(attrs)
        if i > 0:
            item += ["-1:" + df.own[i - 1][1], "-1:" + df.own[i - 1][2]]
        if i + 1 < n:
            item += ["1:" + df.own[i + 1][1], "1:" + df.own[i + 1][2]]
        items.append(item)
    return items


def _clause_tokens(df: DocFeatures, lu: int, lo: int, hi: int) -> list[Token]:
    """Tokens in [lo, hi) that hang under the lexical unit ``lu`` (its clause), plus its own children."""
    doc = df.doc
    return [doc[i] for i in range(lo, hi) if i == lu or lu in df.ancestors(i)]


def dependency_items(
    df: DocFeatures, lus: Sequence[int], task_types: Sequence[str], with_type: bool = True
) -> list[list[str]]:
    """Dependency-CRF items, one per task (lexical units ``lus`` in textual order).

    The seed's Table II features of the lexical unit (pos, dep, has_mark,
    advmod child, advcl child, conj length, task type) plus: negation in the
    clause, "otherwise"/"else" and condition words between the previous task
    and this one, hedges ("might", "I think"), and sentence position relative
    to the neighbouring tasks. ``with_type=False`` is the paper's "-TF" model.
    """
    doc = df.doc
    items = []
    for k, lu in enumerate(lus):
        tok = doc[lu]
        prev_lu = lus[k - 1] if k > 0 else -1
        next_lu = lus[k + 1] if k + 1 < len(lus) else len(doc)
        item = ["p=" + tok.pos_, "t=" + tok.tag_, "d=" + tok.dep_, "hp=" + tok.head.pos_]
        marks = [c.lower_ for c in tok.children if c.dep_ == "mark"]
        # "if you can find and bring it": the mark hangs on the first conjunct
        if not marks and tok.dep_ == "conj":
            marks = [c.lower_ for c in tok.head.children if c.dep_ == "mark"]
            if marks:
                item.append("conj_mark")
        item += ["mark=" + m for m in marks] or ["mark=none"]
        item += ["advmod=" + c.lower_ for c in tok.children if c.dep_ == "advmod"]
        if any(c.dep_ == "advcl" for c in tok.children):
            item.append("has_advcl")
        n_conj = sum(1 for c in tok.children if c.dep_ == "conj")
        item.append("conj_len=" + str(min(n_conj, 2)))
        if tok.dep_ == "advcl":
            item.append("advcl_of=" + tok.head.pos_)
        sent_start = tok.sent.start
        lo = max(prev_lu + 1, sent_start)
        clause = _clause_tokens(df, lu, lo, next_lu)
        words = {t.lower_ for t in clause} | {t.lemma_.lower() for t in clause}
        if words & NEGATIONS or any(c.dep_ == "neg" for t in clause for c in t.children):
            item.append("neg")
        gap = {doc[i].lower_ for i in range(prev_lu + 1, lu)}
        for w in gap & (ALTERNATIVES | CONDITION_MARKS):
            item.append("gap=" + w)
        if gap & NEGATIONS:
            item.append("gap_neg")
        if (words | {t.lower_ for t in doc[sent_start:lu]}) & HEDGES:
            item.append("hedge")
        governor = tok.head
        if governor.lemma_.lower() in ("think", "guess", "believe", "suppose", "reckon"):
            item.append("hedge_verb")
        same_prev = k > 0 and doc[prev_lu].sent.start == sent_start
        same_next = k + 1 < len(lus) and doc[next_lu].sent.start == sent_start
        item.append("sent_prev=" + ("same" if same_prev else ("new" if k else "first")))
        item.append("sent_next=" + ("same" if same_next else ("new" if k + 1 < len(lus) else "last")))
        if any(t.lower_ == "?" for t in tok.sent):
            item.append("question")
        if tok.tag_ in ("VBD", "VBN") and not any(c.dep_ in ("aux", "auxpass") for c in tok.children):
            item.append("past")
        if with_type:
            tt = task_types[k]
            item += ["tt=" + tt, "tt=" + tt + "|" + (marks[0] if marks else "none")]
            if k > 0:
                item.append("prev_tt=" + task_types[k - 1])
            if k + 1 < len(lus):
                item.append("next_tt=" + task_types[k + 1])
        items.append(item)
    # neighbours' marks: whether a condition is next to this task
    marks_of = [[a for a in it if a.startswith(("mark=", "gap=", "neg"))] for it in items]
    for k, item in enumerate(items):
        if k > 0:
            item.extend("-1:" + a for a in marks_of[k - 1])
        if k + 1 < len(items):
            item.extend("1:" + a for a in marks_of[k + 1])
    return items
