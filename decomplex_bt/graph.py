"""The control flow graph: tasks ordered by their dependency labels (docs/interpretation.md).

:func:`build_graph` is deterministic. It takes the tasks of one instruction with
their dependency labels and returns the nodes the robot executes in order:

1. ``sequential`` and ``conditional`` tasks become top-level nodes in textual
   order, except a conditional that restates an earlier conditional (same task
   type, no argument value that differs after co-reference): it is *merged*
   into the earlier node (its id goes in ``merged``) and appears nowhere else.
2. Each dependent task goes, in textual order, to ``then`` (positive) or
   ``else`` (negative) of one conditional: the nearest one in the same
   sentence (the preceding one on a tie), else the nearest preceding one in
   the instruction, else the nearest following one. A merged conditional
   stands for the node it merged into.
3. A dependent task with no conditional anywhere is treated as sequential.

The module also holds the two graph metrics of the evaluation:
:func:`graph_exact_match` and :func:`ordering_error_rate`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, GraphNode, Task

_DETERMINERS = frozenset(
    "the a an some any this that these those my your his her its our their one".split()
)
# Pronoun-like argument texts that co-reference could not resolve: they name
# *something* earlier, so they are no evidence that two conditionals differ.
_PRONOUNS = frozenset("it them one that this those there here him her they ones".split())

_POSITIVE = "dependent_positive"
_NEGATIVE = "dependent_negative"
_DEPENDENT = (_POSITIVE, _NEGATIVE)


def normalise_value(text: str) -> str:
    """An argument value reduced for comparison: lower case, no determiners or possessives.

    "the pen", "a pen" and "My Pen" all become "pen"; "on the table" becomes
    "on table".
    """
    words = re.findall(r"[a-z0-9]+(?:'[a-z]+)?", text.lower())
    kept = [w for w in words if w not in _DETERMINERS and not w.endswith("'s")]
    return " ".join(kept) if kept else " ".join(words)


def _role_values(task: Task) -> dict[str, set[str]]:
    """Normalised values per role, leaving out pronouns that co-reference left unresolved."""
    values: dict[str, set[str]] = {}
    for arg in task.arguments:
        if _is_unresolved_pronoun(arg):
            continue
        values.setdefault(arg.role, set()).add(normalise_value(arg.value))
    return values


def _is_unresolved_pronoun(arg: Argument) -> bool:
    return arg.resolved is None and arg.text.strip().lower() in _PRONOUNS


def same_condition(first: Task, second: Task) -> bool:
    """Whether ``second`` restates ``first``: same type and no role with differing values.

    A role present in only one of the two is not a difference; a role present
    in both is one when its (normalised) values differ.
    """
    if first.type != second.type:
        return False
    a, b = _role_values(first), _role_values(second)
    return all(a[role] == b[role] for role in a.keys() & b.keys())


def _textual(tasks: Iterable[Task]) -> list[Task]:
    return sorted(tasks, key=lambda t: (t.lexical_unit.start, t.lexical_unit.end))


def _host_conditional(position: int, tasks: list[Task], conditionals: list[int]) -> int | None:
    """Index of the conditional a dependent task at ``position`` attaches to (rule 2)."""
    if not conditionals:
        return None
    sentence = tasks[position].sentence
    same = [c for c in conditionals if tasks[c].sentence == sentence]
    if same:
        # Nearest by task positions; on a tie the preceding one (smaller index) wins.
        return min(same, key=lambda c: (abs(c - position), c))
    preceding = [c for c in conditionals if c < position]
    if preceding:
        return max(preceding)
    return min(conditionals)


def build_graph(tasks: list[Task], merge: bool = True) -> ControlFlowGraph:
    """The control flow graph of ``tasks`` by the rules of docs/interpretation.md.

    With ``merge=False`` no conditional is merged (the paper's "without
    merging" variant: each conditional is a node of its own).
    """
    ordered = _textual(tasks)
    conditionals = [i for i, t in enumerate(ordered) if t.dependency == "conditional"]

    node_of: dict[int, GraphNode] = {}  # conditional position -> the node standing for it
    top: list[GraphNode] = []
    for i, task in enumerate(ordered):
        if task.dependency == "conditional":
            target = _merge_target(i, ordered, conditionals, node_of) if merge else None
            if target is not None:
                target.merged.append(task.id)
                node_of[i] = target
                continue
            node = GraphNode(task=task.id, then=[], else_=[])
            node_of[i] = node
            top.append(node)
        elif task.dependency in _DEPENDENT and conditionals:
            continue  # placed in the second pass, once every conditional has a node
        else:
            top.append(GraphNode(task=task.id))

    for i, task in enumerate(ordered):
        if task.dependency not in _DEPENDENT:
            continue
        host = _host_conditional(i, ordered, conditionals)
        if host is None:
            continue  # rule 3: already a top-level node
        node = node_of[host]
        branch = node.then if task.dependency == _POSITIVE else node.else_
        assert branch is not None  # conditional nodes always carry both lists
        branch.append(GraphNode(task=task.id))
    return ControlFlowGraph(nodes=top)


def _merge_target(
    position: int, tasks: list[Task], conditionals: list[int], node_of: dict[int, GraphNode]
) -> GraphNode | None:
    """The node of the nearest earlier conditional that ``tasks[position]`` restates, if any."""
    for c in reversed([c for c in conditionals if c < position]):
        node = node_of[c]
        if node.task == tasks[c].id and same_condition(tasks[c], tasks[position]):
            return node
    return None


def ordering(graph: ControlFlowGraph) -> list[str]:
    """Task ids in execution-tree order: each node, then its ``then``, then its ``else``.

    Merged duplicates are not executed on their own and are left out.
    """
    return [node.task for node in graph.walk()]


def _relabel(graph: ControlFlowGraph, names: dict[str, str]) -> list[dict]:
    """``graph.to_list()`` with task ids replaced through ``names`` (unknown ids kept)."""

    def node(n: GraphNode) -> GraphNode:
        return GraphNode(
            task=names.get(n.task, n.task),
            then=[node(c) for c in n.then] if n.then is not None else None,
            else_=[node(c) for c in n.else_] if n.else_ is not None else None,
            merged=[names.get(m, m) for m in n.merged],
        )

    return ControlFlowGraph(nodes=[node(n) for n in graph.nodes]).to_list()


def _offset_names(tasks: Iterable[Task]) -> dict[str, str]:
    return {t.id: f"{t.lexical_unit.start}:{t.lexical_unit.end}" for t in tasks}


def graph_exact_match(
    gold: ControlFlowGraph,
    pred: ControlFlowGraph,
    gold_tasks: list[Task] | None = None,
    pred_tasks: list[Task] | None = None,
) -> bool:
    """Whether two graphs have the same structure (their ``to_list`` forms are equal).

    Given both task lists, tasks are compared by lexical-unit offsets instead
    of ids, so differently numbered but identical interpretations match.
    """
    if gold_tasks is None or pred_tasks is None:
        return gold.to_list() == pred.to_list()
    return _relabel(gold, _offset_names(gold_tasks)) == _relabel(pred, _offset_names(pred_tasks))


Slot = tuple[str, tuple[int, int] | None]  # (branch, key of the conditional it hangs under)


def _slots(tasks: list[Task], graph: ControlFlowGraph) -> tuple[list[tuple[int, int]], dict]:
    """Execution order (as offset keys) and each task's branch, from one graph."""
    key = {t.id: (t.lexical_unit.start, t.lexical_unit.end) for t in tasks}
    order: list[tuple[int, int]] = []
    branch: dict[tuple[int, int], Slot] = {}

    def visit(nodes: list[GraphNode], slot: Slot) -> None:
        for n in nodes:
            if n.task not in key:
                continue
            k = key[n.task]
            order.append(k)
            branch[k] = slot
            for m in n.merged:
                if m in key:
                    branch[key[m]] = ("merged", k)
            visit(n.then or [], ("then", k))
            visit(n.else_ or [], ("else", k))

    visit(graph.nodes, ("top", None))
    return order, branch


def ordering_error_rate(
    gold_tasks: list[Task],
    pred_tasks: list[Task],
    gold_graph: ControlFlowGraph,
    pred_graph: ControlFlowGraph,
) -> float:
    """The ordering error rate (OER) of a predicted graph against the gold one.

    Tasks are matched across gold and prediction by their lexical units'
    character offsets. Each task of either side is one item; an item is an
    error when

    - it is only in gold (missed) or only in the prediction (spurious), or
    - its branch differs: top level / ``then`` of X / ``else`` of X / merged
      into X, with X the matched conditional, or
    - its position differs in the execution order (:func:`ordering`)
      restricted to the tasks both sides share, so one missed task does not
      shift every later one.

    OER = errors / (matched + missed + spurious); 0.0 when both are empty. A
    task that is in a task list but in neither graph has branch "absent".
    """
    gold_order, gold_branch = _slots(gold_tasks, gold_graph)
    pred_order, pred_branch = _slots(pred_tasks, pred_graph)
    gold_keys = {(t.lexical_unit.start, t.lexical_unit.end) for t in gold_tasks}
    pred_keys = {(t.lexical_unit.start, t.lexical_unit.end) for t in pred_tasks}
    shared = gold_keys & pred_keys
    total = len(gold_keys | pred_keys)
    if total == 0:
        return 0.0
    gold_rank = {k: i for i, k in enumerate(k for k in gold_order if k in shared)}
    pred_rank = {k: i for i, k in enumerate(k for k in pred_order if k in shared)}
    absent: Slot = ("absent", None)
    errors = total - len(shared)
    for k in shared:
        if gold_branch.get(k, absent) != pred_branch.get(k, absent) or gold_rank.get(k) != pred_rank.get(k):
            errors += 1
    return errors / total
