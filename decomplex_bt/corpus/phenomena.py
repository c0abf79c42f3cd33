"""Phenomenon tags: which of the hard kinds of dependency an annotated instruction shows.

Overall accuracy hides where structure still breaks, so every example is
tagged from its gold annotation alone (no model is involved) and the
evaluation reports its figures per tag. The tags:

- ``negative``: some task runs only when a condition fails (``dependent_negative``);
- ``implicit``: a dependent hangs under a conditional stated in another sentence;
- ``out_of_order``: a dependent is said before the conditional it depends on;
- ``retroactive_else``: a later condition turns an earlier task into its else-branch
  (a ``dependent_negative`` said before its conditional: "put it on the table, but
  if the vase is broken, leave it in the sink instead");
- ``unmarked``: a conditional with no condition word in its clause: a plain action
  whose outcome decides ("find the keys; if you can't, ...");
- ``merge``: a restated condition folds into an earlier one;
- ``statement``: a sentence that gives context or a hedged fact ("the iron might be
  on"): a sentence with no task, or a conditional check_state with no condition word;
- ``branch_end``: a top-level task follows the branch of an earlier conditional
  ("..., otherwise search the drawer. Either way, switch off the lamp.");
- ``coref``: an argument is a pronoun resolved to an earlier argument;
- ``long``: at least :data:`LONG_WORDS` words or :data:`LONG_TASKS` tasks.
"""

from __future__ import annotations

import re

from decomplex_bt.contract.interpretation import GraphNode, Interpretation, Task

TAGS: tuple[str, ...] = (
    "negative", "implicit", "out_of_order", "retroactive_else", "unmarked", "merge",
    "statement", "branch_end", "coref", "long",
)
"""Every phenomenon tag, in the order tables show them."""

LONG_WORDS = 30
LONG_TASKS = 5

#: words that mark a clause as a condition ("if", "when", "whether", "in case", "unless", ...)
CONDITION_WORDS = frozenset(
    "if when whenever whether unless once provided providing assuming suppose supposing case should".split()
)
#: condition phrases whose words are not condition words alone
CONDITION_PHRASES = ("as long as", "on condition", "so long as")
_WORD = re.compile(r"[A-Za-z']+")
_CLAUSE_END = re.compile(r"[,;:.!?]|\b(?:and|then|but|or|otherwise)\b", re.IGNORECASE)


def _anchors(interp: Interpretation) -> dict[str, str]:
    """Each dependent task's id -> the id of the conditional node it hangs under."""
    out: dict[str, str] = {}

    def visit(node: GraphNode) -> None:
        for child in (node.then or []) + (node.else_ or []):
            out[child.task] = node.task
            visit(child)

    for node in interp.graph.nodes:
        visit(node)
    return out


def _clause_before(text: str, task: Task) -> list[str]:
    """The lower-cased words of the task's clause before its lexical unit."""
    head = text[: task.lexical_unit.start]
    cut = max((m.end() for m in _CLAUSE_END.finditer(head)), default=0)
    # "if you can't find it": the condition word may open the clause before "you can't"
    return [w.lower() for w in _WORD.findall(head[cut:])]


def _marked(text: str, task: Task) -> bool:
    words = _clause_before(text, task)
    joined = " ".join(words)
    return any(w in CONDITION_WORDS for w in words) or any(p in joined for p in CONDITION_PHRASES)


def _sentences(text: str) -> int:
    return max(1, len([s for s in re.split(r"(?<=[.!?])\s+", text.strip()) if _WORD.search(s)]))


def phenomena(interp: Interpretation) -> frozenset[str]:
    """The tags of one gold-annotated instruction."""
    text, tasks = interp.instruction, interp.tasks
    order = {t.id: i for i, t in enumerate(tasks)}
    by_id = {t.id: t for t in tasks}
    anchors = {d: c for d, c in _anchors(interp).items() if d in by_id and c in by_id}
    tags: set[str] = set()
    if any(t.dependency == "dependent_negative" for t in tasks):
        tags.add("negative")
    for dependent, conditional in anchors.items():
        if by_id[dependent].sentence != by_id[conditional].sentence:
            tags.add("implicit")
        if order[dependent] < order[conditional]:
            tags.add("out_of_order")
            if by_id[dependent].dependency == "dependent_negative" and "unless" not in _clause_before(
                    text, by_id[conditional]):
                tags.add("retroactive_else")
    conditionals = [t for t in tasks if t.dependency == "conditional"]
    if any(t.type != "check_state" and not _marked(text, t) for t in conditionals):
        tags.add("unmarked")
    if any(n.merged for n in interp.graph.walk()):
        tags.add("merge")
    with_tasks = {t.sentence for t in tasks}
    if (tasks and len(with_tasks) < _sentences(text)) or any(
            t.type == "check_state" and not _marked(text, t) and t.lexical_unit.text.lower() not in ("check", "see", "verify")
            for t in conditionals):
        tags.add("statement")
    top = [n.task for n in interp.graph.nodes if n.task in order]
    if any(order[t] > order[d] and anchors[d] != t for t in top for d in anchors):
        tags.add("branch_end")
    if any(a.resolved is not None for t in tasks for a in t.arguments):
        tags.add("coref")
    if len(_WORD.findall(text)) >= LONG_WORDS or len(tasks) >= LONG_TASKS:
        tags.add("long")
    return frozenset(tags)
