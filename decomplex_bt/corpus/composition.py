"""The pieces a generated instruction is composed of, and how they become an Example.

An instruction is a list of items: plain strings, and :class:`Piece` objects
that are a task's lexical unit or one of its arguments. :func:`render` joins
them and counts character offsets while it joins, so every span is exact by
construction (no string is searched afterwards). Each :class:`TaskSpec`
remembers the graph structure it was composed for, and :func:`expected_graph`
builds that graph, so the generator can check that the docs/interpretation.md rules
read the labels the same way.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from spacy.tokens import Doc

from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, GraphNode, Span, Task
from decomplex_bt.corpus import Example
from decomplex_bt.corpus import vocabulary as V
from decomplex_bt.corpus.parsing import sentence_index


@dataclass(eq=False)
class TaskSpec:
    """A task being composed: its labels and the graph structure it is meant to have."""

    type: str
    dependency: str = "sequential"
    host: TaskSpec | None = None  # the conditional a dependent task belongs to
    merges_into: TaskSpec | None = None  # the conditional a restatement folds into


@dataclass(eq=False)
class Piece:
    """A span of the instruction that belongs to a task: its lexical unit (role None) or an argument."""

    text: str
    task: TaskSpec
    role: str | None = None
    antecedent: Piece | None = None


@dataclass(eq=False)
class Mention:
    """Something named in the instruction that a later pronoun ("it", "them", "one", "there") can refer to."""

    thing: V.Thing
    piece: Piece
    indefinite: bool = False


Item = str | Piece

ATTACHED = (",", ".", ";", "?", "!", "'s", "n't", "'ve", "'d", "'m", "'re", "'ll")
"""Items written without a space before them (punctuation, clitics: "it's", "isn't")."""

SENTENCE_END = (".", "?", "!")


@dataclass
class Clause:
    """Items of one clause plus what it names (for later co-reference)."""

    items: list[Item]
    theme: Mention | None = None
    place: Mention | None = None

    @property
    def task(self) -> TaskSpec:
        """The task whose lexical unit this clause holds."""
        return next(p.task for p in self.items if isinstance(p, Piece) and p.role is None)


QUESTION = "\x00?"
"""Marker put where a question frame ("could you ...") starts: its sentence ends in '?'."""


def _questions(items: list[Item]) -> list[Item]:
    """End every sentence that a question frame opened with '?', and drop the markers."""
    out: list[Item] = []
    open_question = False
    for item in items:
        if item == QUESTION:
            open_question = True
            continue
        if item in SENTENCE_END and open_question:
            item, open_question = "?", False
        out.append(item)
    return out


def _capitalise(items: list[Item]) -> None:
    """Upper-case the first letter of every sentence, in place (pieces keep their identity)."""
    start = True
    for k, item in enumerate(items):
        text = item.text if isinstance(item, Piece) else item
        if text in SENTENCE_END:
            start = True
            continue
        if text in ATTACHED:
            continue
        if start:
            cap = text[:1].upper() + text[1:]
            if isinstance(item, Piece):
                item.text = cap
            else:
                items[k] = cap
            start = False


_STRENGTH = {",": 1, ";": 2, ".": 3, "?": 4, "!": 4}


def _tidy(items: list[Item]) -> list[Item]:
    """Where two punctuation marks meet (', .' or ', ,'), keep only the stronger one."""
    out: list[Item] = []
    for item in items:
        if isinstance(item, str) and item in _STRENGTH and out and isinstance(out[-1], str) and out[-1] in _STRENGTH:
            if _STRENGTH[item] > _STRENGTH[out[-1]]:
                out[-1] = item
            continue
        out.append(item)
    return out


def finish(items: list[Item]) -> list[Item]:
    """Question marks where a question frame opened the sentence, tidy punctuation, capitals."""
    items = _tidy(_questions(items))
    _capitalise(items)
    return items


def same_wording(text: str) -> str:
    """A text reduced to its words (case and punctuation ignored), to spot repeats across sources."""
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))


def render(items: list[Item]) -> tuple[str, dict[int, tuple[int, int]]]:
    """The text and the character span of every Piece (by id), counted while joining."""
    text = ""
    spans: dict[int, tuple[int, int]] = {}
    for item in items:
        s = item.text if isinstance(item, Piece) else item
        if text and not (s in ATTACHED or s.startswith(("'", "n'"))):
            text += " "
        start = len(text)
        text += s
        if isinstance(item, Piece):
            spans[id(item)] = (start, len(text))
    return text, spans


def expected_graph(specs: list[TaskSpec], ids: dict[int, str]) -> ControlFlowGraph:
    """The graph the instruction was composed to mean (specs in textual order)."""
    nodes: dict[int, GraphNode] = {}
    top: list[GraphNode] = []
    for s in specs:
        if s.dependency == "conditional" and s.merges_into is not None:
            nodes[id(s.merges_into)].merged.append(ids[id(s)])
        elif s.dependency == "conditional":
            nodes[id(s)] = GraphNode(ids[id(s)], then=[], else_=[])
            top.append(nodes[id(s)])
        elif s.dependency == "sequential":
            top.append(GraphNode(ids[id(s)]))
    for s in specs:
        if s.dependency in ("dependent_positive", "dependent_negative"):
            host = nodes[id(s.host)]
            (host.then if s.dependency == "dependent_positive" else host.else_).append(GraphNode(ids[id(s)]))  # type: ignore[union-attr]
    return ControlFlowGraph(top)


def assemble(items: list[Item], doc_of: Callable[[str], Doc]) -> Example:
    """Turn composed items into an Example: offsets, resolved co-reference, ids in textual order.

    ``doc_of`` parses the text (for sentence indices).
    """
    text, spans = render(items)
    doc = doc_of(text)
    pieces = [i for i in items if isinstance(i, Piece)]
    by_spec: dict[int, list[Piece]] = {}
    for p in pieces:
        by_spec.setdefault(id(p.task), []).append(p)
    lus = sorted((p for p in pieces if p.role is None), key=lambda p: spans[id(p)][0])
    ids = {id(p.task): f"t{i}" for i, p in enumerate(lus)}
    tasks = []
    for p in lus:
        start, end = spans[id(p)]
        arguments = []
        for a in by_spec[id(p.task)]:
            if a.role is None:
                continue
            resolved = None
            if a.antecedent is not None:
                resolved = a.antecedent.text
            s, e = spans[id(a)]
            arguments.append(Argument(a.role, a.text, s, e, resolved))
        arguments.sort(key=lambda a: a.start)
        tasks.append(Task(ids[id(p.task)], p.task.type, Span(p.text, start, end), arguments, p.task.dependency, sentence_index(doc, start)))
    example = Example(id="", text=text, tasks=tasks, source="generated")
    example.graph = expected_graph([p.task for p in lus], ids)
    return example
