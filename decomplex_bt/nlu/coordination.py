"""Coordinated arguments become one task each: "bring me my keys, my phone and the remote" is three bringings.

Applied by the Interpreter after argument tagging and co-reference, before
the graph is built. For every role (theme, goal, source, beneficiary,
location; ``state`` is a word, not a thing) a task's arguments of that role
are split into conjuncts:

- several arguments of one role ("my keys", "my phone"): one conjunct each;
- one argument that coordinates ("the tv and the radio", or an "it" resolved
  to "the book and the pen"): split at the commas and at "and"/"or";
- a noun phrase the parse coordinates with the last argument of a role but
  the tagger left out ("..., and the remote" tagged O): added as a conjunct.

A task with several conjuncts is copied once per conjunct, in textual order,
right where it stands: each copy keeps the verb (its lexical unit), the
type, the dependency label and the sentence, so the graph puts it in the
same branch; copies carry ``copy_of`` (the id of the first one) and the
tasks are numbered anew (docs/interpretation.md). The condition of a
conditional is not split: "if the tv and the radio are on" is one test.
"""

from __future__ import annotations

import re
from bisect import bisect_left
from collections.abc import Sequence
from dataclasses import replace

import numpy as np
from spacy.attrs import HEAD, IDX, LENGTH
from spacy.tokens import Doc, Token

from decomplex_bt.contract.interpretation import Argument, Task
from decomplex_bt.nlu.features import DocFeatures

#: roles that name things and can be coordinated
SPLIT_ROLES: tuple[str, ...] = ("theme", "goal", "source", "beneficiary", "location")

_SEPARATOR = re.compile(r"\s*,\s*(?:and\s+|or\s+)?|\s+and\s+|\s+or\s+", re.IGNORECASE)


def split_coordination(tasks: Sequence[Task], doc: Doc | DocFeatures | None = None) -> list[Task]:
    """``tasks`` with every task of coordinated arguments copied once per conjunct, renumbered ``t0``, ``t1``...

    ``doc`` (the instruction's parse, or its :class:`DocFeatures`) finds
    conjuncts the argument tagger left untagged; without it only the tagged
    arguments are split.
    """
    expanded: list[tuple[Task, int]] = []  # (task, index in expanded of the task it copies, or -1)
    tokens = _Tokens.of(doc) if doc is not None else None
    for task in tasks:
        found = _with_untagged_conjuncts(task, tasks, tokens) if tokens is not None else task
        copies = _copies(found)
        first = len(expanded)
        expanded.append((copies[0], -1))
        expanded.extend((c, first) for c in copies[1:])
    if len(expanded) == len(tasks):
        return list(tasks)
    ids = [f"t{k}" for k in range(len(expanded))]
    return [replace(task, id=ids[k], copy_of=ids[origin] if origin >= 0 else None)
            for k, (task, origin) in enumerate(expanded)]


def _copies(task: Task) -> list[Task]:
    """The task once per combination of conjuncts of its roles (itself when nothing is coordinated)."""
    if task.dependency == "conditional" or task.copy_of is not None:
        return [task]
    for role in SPLIT_ROLES:
        args = [a for a in task.arguments if a.role == role]
        pieces = [p for a in args for p in _conjuncts(a)]
        if len(pieces) < 2:
            continue
        others = [a for a in task.arguments if a.role != role]
        at = next(i for i, a in enumerate(task.arguments) if a.role == role)
        out: list[Task] = []
        for piece in pieces:
            arguments = [*others[:at], piece, *others[at:]]
            out.extend(_copies(replace(task, arguments=sorted(arguments, key=lambda a: (a.start, a.end)))))
        return out
    return [task]


def _conjuncts(arg: Argument) -> list[Argument]:
    """The argument split at its commas and "and"/"or" (its resolved text when co-reference gave one)."""
    if arg.resolved is not None:
        parts = [p for p in _SEPARATOR.split(arg.resolved) if p.strip()]
        return [replace(arg, resolved=p.strip()) for p in parts] if len(parts) > 1 else [arg]
    pieces: list[Argument] = []
    pos = 0
    bounds = [(m.start(), m.end()) for m in _SEPARATOR.finditer(arg.text)] + [(len(arg.text), len(arg.text))]
    for start, end in bounds:
        text = arg.text[pos:start]
        lead = len(text) - len(text.lstrip())
        text = text.strip()
        if text:
            pieces.append(Argument(arg.role, text, arg.start + pos + lead, arg.start + pos + lead + len(text)))
        pos = end
    return pieces if len(pieces) > 1 else [arg]


def _with_untagged_conjuncts(task: Task, tasks: Sequence[Task], tokens: _Tokens) -> Task:
    """The task with the noun phrases the parse coordinates with its arguments but no one tagged."""
    if task.dependency == "conditional" or not tokens.coordinated:
        return task
    taken = [(a.start, a.end) for t in tasks for a in t.arguments]
    taken += [(t.lexical_unit.start, t.lexical_unit.end) for t in tasks]
    added: list[Argument] = []
    for role in SPLIT_ROLES:
        args = [a for a in task.arguments if a.role == role and a.resolved is None]
        if not args:
            continue
        last = args[-1]
        head = tokens.head(last.start, last.end)
        if head is None:
            continue
        for conj in head.conjuncts:
            if conj.idx < last.end or conj.pos_ not in ("NOUN", "PROPN"):
                continue
            span = _own_phrase(conj)
            start, end = span[0].idx, span[-1].idx + len(span[-1].text)
            if any(s < end and start < e for s, e in taken):
                continue
            added.append(Argument(role, tokens.doc.text[start:end], start, end))
            taken.append((start, end))
    if not added:
        return task
    return replace(task, arguments=sorted([*task.arguments, *added], key=lambda a: (a.start, a.end)))


class _Tokens:
    """Where the tokens of a parse start and end and where their heads are, as plain lists
    (iterating a Doc makes a Token object per token)."""

    def __init__(self, doc: Doc, starts: list[int], ends: list[int], heads: list[int], coordinated: bool = True):
        """``coordinated``: whether the parse may coordinate anything (False: it has no ``conj`` at all)."""
        self.doc = doc
        self.starts = starts
        self.ends = ends
        self.heads = heads
        self.coordinated = coordinated

    @classmethod
    def of(cls, parsed: Doc | DocFeatures) -> _Tokens:
        """The token columns of a parse (read off its :class:`DocFeatures` when given those)."""
        if isinstance(parsed, DocFeatures):
            heads = [a[0] if a else i for i, a in enumerate(parsed.ancestors)]
            # without a conj relation no token has a conjunct (Token.conjuncts follows conj only)
            return cls(parsed.doc, parsed.token_starts, parsed.token_ends, heads, "conj" in parsed.deps)
        if not len(parsed):
            return cls(parsed, [], [], [])
        starts, lengths, offsets = parsed.to_array([IDX, LENGTH, HEAD]).astype(np.int64).T.tolist()
        return cls(parsed, starts, [a + n for a, n in zip(starts, lengths)], [i + o for i, o in enumerate(offsets)])

    def head(self, start: int, end: int) -> Token | None:
        """The token of a character span whose head lies outside it (the span's syntactic head).

        The span's tokens are those wholly inside [start, end); the first of
        them whose head is not one of them (a root inside is its own head, so never).
        """
        lo = bisect_left(self.starts, start)
        hi = lo
        while hi < len(self.ends) and self.ends[hi] <= end:
            hi += 1
        for i in range(lo, hi):
            if not lo <= self.heads[i] < hi:
                return self.doc[i]
        return None


def _own_phrase(token: Token) -> list[Token]:
    """A conjunct's noun phrase: its left dependents and itself, not what it coordinates further."""
    left = [t for t in token.lefts if t.dep_ not in ("cc", "punct", "conj", "preconj")]
    return sorted([t for child in left for t in child.subtree] + [token], key=lambda t: t.i)
