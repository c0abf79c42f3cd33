"""Counts over the corpus: sources, splits, sizes, labels and the phenomena it is meant to cover.

``python -m decomplex_bt.corpus.stats [FILE]`` prints them; :func:`corpus_stats`
returns the same numbers for tests and the README. The phenomena are read
from the annotations (the graph, the dependency labels, co-reference), with a
few word cues from the text where the annotation cannot tell (politeness,
"unless", hedges).
"""

from __future__ import annotations

import re
import sys
from collections import Counter
from collections.abc import Callable, Iterable

from decomplex_bt.contract.errors import DecomplexError
from decomplex_bt.contract.interpretation import CORE_ROLES, DEPENDENCY_LABELS, TASK_TYPES, GraphNode, Task
from decomplex_bt.corpus import SPLITS, Example, load_examples
from decomplex_bt.corpus.vocabulary import PEOPLE

_SUBORDINATORS = frozenset("if when whether unless case provided long once that".split())
_COPULAS = frozenset("is are be 's 're am was were".split())
_POLITE = re.compile(
    r"\b(please|could you|can you|would you|i'd like you|i would like you|i need you|i want you|kindly|"
    r"if you could|do me a favou?r|would you mind|be a dear|i.d be grateful|pls|can u|thanks|thank you|could i ask you)\b",
    re.IGNORECASE,
)
_NAMES = frozenset(p.lower() for p in PEOPLE) | {"anna", "tom", "grandma"}


def size_class(example: Example) -> str:
    """'no_task', 'single', 'complex' (2-7 tasks) or 'longer' (more than 7)."""
    n = len(example.tasks)
    return "no_task" if n == 0 else "single" if n == 1 else "complex" if n <= 7 else "longer"


def _hosted(example: Example) -> list[tuple[Task, Task]]:
    """(conditional, dependent) pairs from the graph."""
    by_id = {t.id: t for t in example.tasks}
    pairs = []

    def visit(node: GraphNode) -> None:
        for child in (node.then or []) + (node.else_ or []):
            if node.task in by_id and child.task in by_id:
                pairs.append((by_id[node.task], by_id[child.task]))
            visit(child)

    for node in example.graph.nodes:
        visit(node)
    return pairs


def _is_hedge(example: Example, task: Task) -> bool:
    """A conditional copula with no 'if'/'when'/'whether'/... opening its clause: a hedged statement."""
    if task.type != "check_state" or task.dependency != "conditional" or task.lexical_unit.text.lower() not in _COPULAS:
        return False
    first = min([task.lexical_unit.start] + [a.start for a in task.arguments])
    clause_start = max(example.text.rfind(p, 0, first) for p in ".,;?!") + 1
    words = re.findall(r"[a-z']+", example.text[clause_start:first].lower())
    return not _SUBORDINATORS.intersection(words)


def _names_person(example: Example) -> bool:
    for task in example.tasks:
        for arg in task.arguments:
            words = {w.removesuffix("'s") for w in re.findall(r"[a-z']+", arg.text.lower())}
            if words & _NAMES:
                return True
    return False


PHENOMENA: dict[str, Callable[[Example], bool]] = {
    "out_of_order": lambda e: any(d.lexical_unit.start < c.lexical_unit.start for c, d in _hosted(e)),
    "cross_sentence": lambda e: any(d.sentence != c.sentence for c, d in _hosted(e)),
    "merged_restatement": lambda e: any(n.merged for n in e.graph.walk()),
    "negative_branch": lambda e: any(t.dependency == "dependent_negative" for t in e.tasks),
    "unless": lambda e: bool(re.search(r"\bunless\b", e.text, re.IGNORECASE))
    and any(t.dependency == "dependent_negative" for t in e.tasks),
    "hedged_statement": lambda e: any(_is_hedge(e, t) for t in e.tasks),
    "no_task_context": lambda e: not e.tasks,
    "coreference": lambda e: any(a.resolved is not None for t in e.tasks for a in t.arguments),
    "polite_indirect": lambda e: bool(_POLITE.search(e.text)),
    "person_name": _names_person,
}
"""Each phenomenon the corpus must show, as a test on one example."""


def corpus_stats(examples: Iterable[Example]) -> dict[str, Counter[str]]:
    """Counts per source, split, source/split, size class, task type, role, dependency label and phenomenon.

    ``phenomenon_source`` counts each phenomenon per source ("unless/hand").
    """
    stats: dict[str, Counter[str]] = {
        k: Counter()
        for k in ("source", "split", "source_split", "size", "task_type", "role", "dependency", "phenomenon", "phenomenon_source")
    }
    for ex in examples:
        stats["source"][ex.source] += 1
        stats["split"][ex.split] += 1
        stats["source_split"][f"{ex.source}/{ex.split}"] += 1
        stats["size"][size_class(ex)] += 1
        for task in ex.tasks:
            stats["task_type"][task.type] += 1
            stats["dependency"][task.dependency] += 1
            for arg in task.arguments:
                stats["role"][arg.role] += 1
        for name, present in PHENOMENA.items():
            if present(ex):
                stats["phenomenon"][name] += 1
                stats["phenomenon_source"][f"{name}/{ex.source}"] += 1
    return stats


def format_stats(stats: dict[str, Counter[str]]) -> str:
    """The counts as a plain-text report (one section per kind, fixed key order where there is one)."""
    order = {
        "split": SPLITS,
        "size": ("no_task", "single", "complex", "longer"),
        "task_type": TASK_TYPES,
        "role": CORE_ROLES,
        "dependency": DEPENDENCY_LABELS,
        "phenomenon": tuple(PHENOMENA),
        "phenomenon_source": tuple(f"{p}/{s}" for p in PHENOMENA for s in ("hand", "generated")),
    }
    lines = [f"examples: {sum(stats['source'].values())}"]
    for section, counts in stats.items():
        keys = list(order.get(section, ())) + sorted(k for k in counts if k not in order.get(section, ()))
        lines.append(f"{section}:")
        lines.extend(f"  {k:<30} {counts[k]:>6}" for k in keys)
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Print the statistics of the compiled corpus (or of the JSONL file given)."""
    args = list(sys.argv[1:] if argv is None else argv)
    try:
        examples = load_examples(path=args[0] if args else None)
    except DecomplexError as exc:
        print(exc, file=sys.stderr)
        return 1
    print(format_stats(corpus_stats(examples)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
