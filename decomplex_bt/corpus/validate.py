"""Checks that an annotated example is consistent with its text and with docs/interpretation.md.

:func:`validate_example` lists every problem of one example (an empty list
means it is sound); :func:`validate_corpus` runs it over a whole corpus and
adds the corpus-wide checks. The build refuses to write a corpus that has any.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable

from spacy.language import Language
from spacy.tokens import Doc

from decomplex_bt.contract.extensions import extension_roles, task_types
from decomplex_bt.contract.interpretation import CORE_ROLES, DEPENDENCY_LABELS, MOTION_ROLES, Argument, Span
from decomplex_bt.corpus import Example
from decomplex_bt.corpus.composition import same_wording
from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.parsing import parse, parse_all

EXTRA_ROLES: tuple[str, ...] = (*MOTION_ROLES, "path", "manner")
"""Roles beyond the six core ones that the corpus may use."""

ROLES: tuple[str, ...] = CORE_ROLES + EXTRA_ROLES
"""The built-in roles; an installed extension pack adds its own (:func:`~decomplex_bt.contract.extensions.extension_roles`)."""


def _span_problems(text: str, what: str, span: Span | Argument) -> list[str]:
    if not (0 <= span.start < span.end <= len(text)):
        return [f"{what} {span.text!r} has offsets {span.start}:{span.end} outside the text (length {len(text)})"]
    if text[span.start : span.end] != span.text:
        return [f"{what} {span.text!r} at {span.start}:{span.end} reads {text[span.start:span.end]!r} in the text"]
    return []


def _graph_ids(example: Example) -> Counter[str]:
    ids: Counter[str] = Counter()
    for node in example.graph.walk():
        ids[node.task] += 1
        ids.update(node.merged)
    return ids


def validate_example(example: Example, nlp: Language, check_graph: bool = True, doc: Doc | None = None) -> list[str]:
    """Every problem of ``example``: offsets, labels, token boundaries, co-reference, order, graph.

    ``doc`` is the text's parse if the caller has it already.
    """
    text = example.text
    problems: list[str] = []
    doc = doc if doc is not None else parse(nlp, text)
    token_starts = {t.idx for t in doc}
    token_ends = {t.idx + len(t.text) for t in doc}
    token_spans = {(t.idx, t.idx + len(t.text)) for t in doc}
    sent_ranges = [(s.start_char, s.end_char) for s in doc.sents]

    ids = [t.id for t in example.tasks]
    for ident, n in Counter(ids).items():
        if n > 1:
            problems.append(f"task id {ident} is used {n} times")
    earlier_values: list[tuple[int, str]] = []  # (start, value) of every argument, to check co-reference
    for task in example.tasks:
        for arg in task.arguments:
            earlier_values.append((arg.start, arg.text))
            if arg.resolved is not None:
                earlier_values.append((arg.start, arg.resolved))

    previous_start = -1
    types, roles = task_types(), ROLES + extension_roles()  # with the installed extension packs'
    for task in example.tasks:
        name = f"{task.id} ({task.lexical_unit.text})"
        if task.type not in types:
            problems.append(f"{name}: unknown task type {task.type!r}")
        if task.dependency not in DEPENDENCY_LABELS:
            problems.append(f"{name}: unknown dependency {task.dependency!r}")
        lu_problems = _span_problems(text, "lexical unit", task.lexical_unit)
        problems.extend(f"{name}: {p}" for p in lu_problems)
        if not lu_problems:
            if (task.lexical_unit.start, task.lexical_unit.end) not in token_spans:
                problems.append(f"{name}: lexical unit is not exactly one spaCy token")
            expected = next((i for i, (s, e) in enumerate(sent_ranges) if s <= task.lexical_unit.start < e), None)
            if expected is not None and task.sentence != expected:
                problems.append(f"{name}: sentence is {task.sentence} but the lexical unit is in sentence {expected}")
        if task.lexical_unit.start <= previous_start:
            problems.append(f"{name}: tasks are not in textual order")
        previous_start = task.lexical_unit.start

        for arg in task.arguments:
            what = f"{arg.role}={arg.text!r}"
            if arg.role not in roles:
                problems.append(f"{name}: unknown role {arg.role!r}")
            arg_problems = _span_problems(text, "argument", arg)
            problems.extend(f"{name}: {p}" for p in arg_problems)
            if arg_problems:
                continue
            if arg.start not in token_starts or arg.end not in token_ends:
                problems.append(f"{name}: argument {what} does not start and end on spaCy token boundaries")
            if arg.resolved is not None and not any(
                start < arg.start and value == arg.resolved for start, value in earlier_values
            ):
                problems.append(f"{name}: {what} resolves to {arg.resolved!r}, which no earlier argument reads")
        ordered = sorted(task.arguments, key=lambda a: (a.start, a.end))
        for a, b in zip(ordered, ordered[1:]):
            if b.start < a.end:
                problems.append(f"{name}: arguments {a.role}={a.text!r} and {b.role}={b.text!r} overlap")

    if check_graph:
        problems.extend(_graph_problems(example))
    return problems


def _graph_problems(example: Example) -> list[str]:
    problems = []
    expected = gold_graph(example.tasks, example.text).to_list()
    if example.graph.to_list() != expected:
        problems.append(f"stored graph {example.graph.to_list()} differs from build_graph(tasks) {expected}")
    seen = _graph_ids(example)
    for task in example.tasks:
        if seen[task.id] != 1:
            problems.append(f"task {task.id} appears {seen[task.id]} times in the graph (must be exactly once)")
    for ident in seen.keys() - {t.id for t in example.tasks}:
        problems.append(f"graph names task {ident}, which does not exist")
    return problems


def validate_corpus(examples: Iterable[Example], nlp: Language, check_graph: bool = True) -> list[str]:
    """Every problem of every example (as ``ID: message``) plus duplicate ids and wordings across the corpus."""
    examples = list(examples)
    problems = []
    for ident, n in Counter(e.id for e in examples).items():
        if n > 1:
            problems.append(f"{ident}: example id is used {n} times")
    first_with: dict[str, str] = {}
    for ex in examples:
        wording = same_wording(ex.text)
        if wording in first_with:
            problems.append(f"{ex.id}: says the same as {first_with[wording]} (case and punctuation aside)")
        first_with.setdefault(wording, ex.id)
    for ex, doc in zip(examples, parse_all(nlp, (e.text for e in examples))):
        if not ex.id:
            problems.append(f"example with text {ex.text!r} has no id")
        problems.extend(f"{ex.id}: {p}" for p in validate_example(ex, nlp, check_graph=check_graph, doc=doc))
    return problems
