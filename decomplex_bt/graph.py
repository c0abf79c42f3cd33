"""The control flow graph: tasks ordered by their dependency labels (docs/interpretation.md).

:func:`build_graph` is deterministic. It takes the tasks of one instruction with
their dependency labels (and, when given, the instruction's text) and returns
the nodes the robot executes in order:

1. ``sequential`` and ``conditional`` tasks become top-level nodes in textual
   order, except a conditional that restates an earlier conditional (same task
   type, no argument value that differs after co-reference, from it or from
   any conditional already merged into it), or that tests the opposite state
   of a conditional no dependent hangs under ("check whether the shed is
   locked. If it's unlocked, ..."): it is *merged* into the earlier node (its
   id goes in ``merged``) and appears nowhere else.
2. Each dependent task goes, in textual order, to ``then`` (positive) or
   ``else`` (negative) of one conditional: the conditional of the dependent it
   directly follows in its sentence, when that one has the same label, no
   condition word or branch-end cue stands between them and no condition
   closes the sentence right after it ("if X, do A and B; if Y, ...": B goes
   with A); otherwise the nearest one in the same sentence (the preceding one
   on a tie, except in "A if C, and B if D", where each condition follows its
   own dependent: B goes with D), else the nearest preceding one in the
   instruction, else the nearest following one. A merged conditional stands
   for the node it merged into. A condition said after its own dependent
   ("A if C") closes that clause: a dependent joined to it by "then" ("A if
   C, and then B") is top-level.
3. A dependent task with no conditional anywhere is treated as sequential, and
   so is one that a branch-end cue ("either way", "in any case", "afterwards",
   ...) or "and also" separates from the earlier conditional it would hang
   under, and one whose clause closes with a branch-end word ("..., and walk
   to the kitchen either way").
4. Order words reorder sibling nodes: "A after you B", "A once you have B",
   "A, but first B", "A. Before that, B", "A, and if C, B first" run B's node
   before A's, and "Before you B, A" runs A before B. The tasks keep their
   textual order; only the graph's order changes.

Rules 2-4 read the text between tasks; without the text (``text=None``) no
cue word is seen: dependents still go with the dependent they follow, and no
branch ends early and nothing is reordered.

The module also holds the words those rules read (:data:`CONDITION_MARKS` and
the rest, which the features of :mod:`decomplex_bt.nlu` and the phenomenon
tags of :mod:`decomplex_bt.nlu.phenomena` read too) and the two graph
metrics of the evaluation: :func:`graph_exact_match` and
:func:`ordering_error_rate`.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence

from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, GraphNode, Task

# -- the words the rules read ----------------------------------------------------

CONDITION_MARKS: frozenset[str] = frozenset(
    "if when unless whenever once provided providing assuming suppose supposing until "
    "whether incase case".split()
)
"""Subordinators that can open a condition."""

CONDITION_PHRASES: dict[tuple[str, ...], str] = {
    ("in", "case"): "in_case",
    ("in", "the", "event"): "in_case",
    ("as", "long", "as"): "as_long_as",
    ("as", "soon", "as"): "once",
    ("on", "condition"): "provided",
    ("only", "if"): "if",
    ("even", "if"): "if",
}
"""Several-word openers of a condition, and the cue each one counts as."""

CONDITION_OPENERS: frozenset[str] = CONDITION_MARKS - {"suppose", "until", "incase", "case"}
"""Single words that open a conditional clause wherever the parser attaches them
("case" counts only in "in case", a phrase of :data:`CONDITION_PHRASES`)."""

BRANCH_WORDS: frozenset[str] = frozenset({"otherwise", "else", "alternatively"})
"""Words that open the other branch of a condition said before ("otherwise search the drawer")."""

BRANCH_END_CUES: tuple[tuple[str, ...], ...] = tuple(
    tuple(cue.split())
    for cue in (
        "in any case", "in either case", "in both cases", "in any event", "either way", "whatever happens",
        "no matter what", "regardless", "anyway", "anyhow", "whichever way", "afterwards", "afterward", "after that",
    )
)
"""Words that end the branches of the conditions said before them: the tasks after them run whatever
the outcome ("either way, switch off the lamp")."""

TRAILING_BRANCH_ENDS: tuple[str, ...] = ("either way", "in any case", "anyway", "regardless", "no matter what", "whatever happens")
"""The same said after the task they free, closing its clause ("... and head to the lounge anyway")."""

NEW_REQUEST_CUES: tuple[tuple[str, ...], ...] = (("and", "also"),)
"""Words that start another request after a branch ("if there is, bring it to me and also turn on the kettle"):
what follows them is not in the branch before them."""

STATE_ANTONYMS: tuple[tuple[frozenset[str], frozenset[str]], ...] = tuple(
    (frozenset(a.split("/")), frozenset(b.split("/")))
    for a, b in (
        ("on", "off"), ("open", "closed/shut"), ("locked", "unlocked"), ("full", "empty"), ("hot/warm", "cold/cool"),
        ("clean", "dirty"), ("wet", "dry"), ("asleep", "awake"), ("plugged in/plugged", "unplugged"),
        ("lit", "unlit/out"), ("there/here/present/in", "missing/gone/out/away"), ("busy/occupied", "free"),
    )
)
"""States that are each other's opposite: "if it's unlocked" after "check whether the door is locked"
restates the check with the other outcome (one place; read by the merge rule and the dependency rules)."""

_SENTENCE_MARKS = frozenset(",;:.!?")
_INVERSION_SUBJECTS = frozenset({"you", "it", "i", "we", "they", "he", "she", "there", "that", "this", "the"})
_WORD = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|[,;:.!?]")
_CONDITION_SEQUENCES: tuple[tuple[str, ...], ...] = (*CONDITION_PHRASES, ("failing", "that"))


def _words(text: str) -> list[str]:
    """Lower-case words and punctuation marks of ``text`` (the cue scanners' view of it)."""
    return _WORD.findall(text.lower().replace("\u2019", "'"))


def _starts_with(words: Sequence[str], i: int, phrase: tuple[str, ...]) -> bool:
    return tuple(words[i : i + len(phrase)]) == phrase


def has_condition_word(text: str) -> bool:
    """Whether ``text`` holds a word that opens a condition or its other branch.

    The condition openers ("if", "when", "unless", "provided", ...), the phrases
    ("in case", "as long as", ...), "otherwise", "else", "failing that" and an
    inverted "should" ("should you find it").
    """
    words = _words(text)
    for i, w in enumerate(words):
        if w in CONDITION_OPENERS or w in BRANCH_WORDS:
            return True
        if any(_starts_with(words, i, p) for p in _CONDITION_SEQUENCES if p[0] == w):
            return True
        if w == "should" and (i == 0 or words[i - 1] in _SENTENCE_MARKS) and words[i + 1 : i + 2] and (
            words[i + 1] in _INVERSION_SUBJECTS
        ):
            return True
    return False


_CLAUSE_JOINS = frozenset({"and", "then", "but", "so"})


def ends_branch(text: str) -> bool:
    """Whether ``text`` holds a branch-end cue (or "and also") with no condition word after it.

    A branch-end cue counts where it opens a clause (after a mark or "and",
    "then", "but"): "if you're in the kitchen anyway, ..." says no branch end.
    """
    words = _words(text)
    last = None
    for i, w in enumerate(words):
        opens = i == 0 or words[i - 1] in _SENTENCE_MARKS or words[i - 1] in _CLAUSE_JOINS
        for cue in (*(BRANCH_END_CUES if opens else ()), *NEW_REQUEST_CUES):
            if cue[0] == w and _starts_with(words, i, cue):
                last = i + len(cue)
    return last is not None and not has_condition_word(" ".join(words[last:]))


_TRAILING_END = re.compile(
    r"^[^,;:.!?]*\b(?:" + "|".join(c.replace(" ", r"\s+") for c in TRAILING_BRANCH_ENDS) + r")\s*[,;:.!?]"
)


def freed_by_trailing_end(text: str | None, task: Task, following: Task | None) -> bool:
    """Whether ``task``'s clause closes with a branch-end word ("... and walk to the kitchen either way.").

    The word must close the clause (a mark or the end of the text after it):
    before the next task's words it opens that task's clause instead.
    """
    if text is None:
        return False
    rest = text[task.lexical_unit.end : following.lexical_unit.start if following is not None else len(text)]
    return _TRAILING_END.search(rest.lower() + ("." if following is None else "")) is not None


# Order cues, matched on the lower-cased text between two tasks. A cue that opens a task's
# clause ends that text: only fill words may stand between the cue and the task's word.
_FILL = r"(?:\s*,?\s*(?:please|could|can|would|will|you|just|also|go|uh|um|then|quickly)\b)*"
_SUBJECT = r"(?:(?:you|i|we)(?:'ve|'re|'ll|\s+have|\s+are|\s+will)?\s+)?(?:(?:already|just|finished|done|through)\s+)*"
AFTER_CLAUSE = re.compile(
    rf"\b(?:after|once|as\s+soon\s+as|when)\s+(?:having\s+)?{_SUBJECT}(?:with\s+)?$"
)
"""'A after you B', 'A once you have B', 'A when you are done with B': B runs first (no comma before B)."""
_BEFORE = re.compile(rf"\bbefore\s+{_SUBJECT}$")
"""'Before you B, A': A runs first."""
_FIRST = re.compile(
    rf"(?:\bbut|[;:])\s*(?:first(?:\s+of\s+all)?|before\s+(?:you\s+do\s+)?anything\s+else)"
    rf"\s*,?{_FILL}\s*,?\s*$"
)
"""'A, but first B', 'A; first, B': B runs before what its sentence asked until then (', first B, then C'
lists steps in order and is no cue)."""
_BEFORE_THAT = re.compile(rf"\bbefore\s+(?:that|this|doing\s+(?:that|so|this))\s*,?{_FILL}\s*,?\s*$")
"""'A. Before that, B': B runs before what was asked just before."""
_FIRST_AFTER = re.compile(r"^[^,;:.!?]*?\bfirst\b(?:\s*,?\s*please)?\s*(?:[.!?;]|$)")
"""'A, and if C, B first.': a 'first' closing B's sentence or clause ('grab it first, then ...' is no cue)."""
_JOINED = re.compile(r"[;:.!?]|\b(?:and|then|but|or|so)\b")
"""What joins two clauses as equals (a subordinate clause follows its main one without these)."""


# -- merging ---------------------------------------------------------------------

_DETERMINERS = frozenset(
    "the a an some any this that these those my your his her its our their one".split()
)
# Pronoun-like argument texts that co-reference could not resolve: they name
# *something* earlier, so they are no evidence that two conditionals differ.
_PRONOUNS = frozenset("it them one that this those there here him her he she they ones".split())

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


def opposite_states(first: str, second: str) -> bool:
    """Whether two (normalised) state values are each other's opposite (:data:`STATE_ANTONYMS`)."""
    return any((first in a and second in b) or (first in b and second in a) for a, b in STATE_ANTONYMS)


def same_condition(first: Task, second: Task) -> bool:
    """Whether ``second`` restates ``first``: same type and no role with differing values.

    A role present in only one of the two is not a difference; a role present
    in both is one when its (normalised) values differ.
    """
    if first.type != second.type:
        return False
    a, b = _role_values(first), _role_values(second)
    return all(a[role] == b[role] for role in a.keys() & b.keys())


def opposite_condition(first: Task, second: Task) -> bool:
    """Whether ``second`` tests what ``first`` tests with the opposite state ("is locked" ... "is unlocked").

    Same type, one state each and the two opposite (:data:`STATE_ANTONYMS`),
    and no other role with differing values.
    """
    if first.type != second.type:
        return False
    a, b = _role_values(first), _role_values(second)
    states = a.pop("state", set()), b.pop("state", set())
    if not (len(states[0]) == len(states[1]) == 1 and opposite_states(*(next(iter(s)) for s in states))):
        return False
    return all(a[role] == b[role] for role in a.keys() & b.keys())


def _textual(tasks: Iterable[Task]) -> list[Task]:
    return sorted(tasks, key=lambda t: (t.lexical_unit.start, t.lexical_unit.end))


# -- rule 2 and 3: where each dependent goes -----------------------------------------


def _between(text: str | None, first: Task, second: Task) -> str:
    """The text between the lexical units of two tasks ('' without the text)."""
    if text is None:
        return ""
    return text[first.lexical_unit.end : second.lexical_unit.start]


def _nearest_conditional(position: int, tasks: list[Task], conditionals: list[int]) -> int:
    """The conditional nearest to ``tasks[position]``: in its sentence, else before it, else after it."""
    sentence = tasks[position].sentence
    same = [c for c in conditionals if tasks[c].sentence == sentence]
    if same:
        # Nearest by task positions; on a tie the preceding one (smaller index) wins.
        return min(same, key=lambda c: (abs(c - position), c))
    preceding = [c for c in conditionals if c < position]
    if preceding:
        return max(preceding)
    return min(conditionals)


def _trailing_condition(position: int, tasks: list[Task]) -> bool:
    """Whether ``tasks[position]`` is a conditional that closes its sentence with no dependent after it.

    Such a condition ("..., and close the fridge if it is open.") governs the
    task right before it, not the tasks of a later clause.
    """
    if position >= len(tasks) or tasks[position].dependency != "conditional":
        return False
    sentence = tasks[position].sentence
    return not any(t.sentence == sentence and t.dependency in _DEPENDENT for t in tasks[position + 1 :])


def _opens_next_pair(position: int, tasks: list[Task], hosts: dict[int, int | None], text: str | None) -> bool:
    """Whether ``tasks[position]`` is the B of "A if C, and B if D" (each condition after its own dependent).

    The conditional before it (C) trails its own dependent (A, hosted there,
    with the condition word between them), the conditional after it (D) opens
    with a condition word in its sentence, and no condition word stands between
    C and B: B is D's dependent, not C's (the nearest-conditional tie would
    give it to C).
    """
    if text is None or position < 2 or position + 1 >= len(tasks):
        return False
    condition, task, later = tasks[position - 1], tasks[position], tasks[position + 1]
    return (
        later.dependency == "conditional"
        and condition.sentence == task.sentence == later.sentence
        and _trails_own_dependent(position - 1, tasks, hosts, text)
        and not has_condition_word(_between(text, condition, task))
        and has_condition_word(_between(text, task, later))
    )


def _trails_own_dependent(position: int, tasks: list[Task], hosts: dict[int, int | None], text: str | None) -> bool:
    """Whether the conditional at ``position`` closes the clause of the dependent right before it ("A if C")."""
    if text is None or position < 1:
        return False
    dependent, condition = tasks[position - 1], tasks[position]
    return (
        hosts.get(position - 1) == position
        and dependent.sentence == condition.sentence
        and has_condition_word(_between(text, dependent, condition))
    )


_THEN_JOINED = re.compile(r"^[^,;:.!?]*?[,;]?\s*(?:and\s+)?then\b")


def _after_trailing_condition(position: int, tasks: list[Task], hosts: dict[int, int | None], text: str | None) -> bool:
    """Whether ``tasks[position]`` follows "A if C" joined by "then" ("... if it's on, and then come back").

    A condition said after its task closes that task's clause; a step joined
    to it by "then" is the next step of the request, not part of the branch.
    """
    if text is None or position < 1 or not _trails_own_dependent(position - 1, tasks, hosts, text):
        return False
    between = _between(text, tasks[position - 1], tasks[position]).lower()
    return tasks[position - 1].sentence == tasks[position].sentence and bool(_THEN_JOINED.match(between)) and not (
        has_condition_word(between)
    )


def _hosts(tasks: list[Task], conditionals: list[int], text: str | None) -> dict[int, int | None]:
    """Each dependent's position -> the position of its conditional (None: a top-level node)."""
    hosts: dict[int, int | None] = {}
    for i, task in enumerate(tasks):
        if task.dependency not in _DEPENDENT:
            continue
        if not conditionals:
            hosts[i] = None  # rule 3
            continue
        if freed_by_trailing_end(text, task, tasks[i + 1] if i + 1 < len(tasks) else None):
            hosts[i] = None  # rule 3: "..., and walk to the kitchen either way"
            continue
        before = tasks[i - 1] if i else None
        if (
            before is not None
            and before.dependency == task.dependency
            and before.sentence == task.sentence
            and not has_condition_word(_between(text, before, task))
            and not ends_branch(_between(text, before, task))
            and not _trailing_condition(i + 1, tasks)
        ):
            hosts[i] = hosts[i - 1]  # coordinated with the dependent it follows, wherever that one went
            continue
        host = _nearest_conditional(i, tasks, conditionals)
        if host == i - 1 and _after_trailing_condition(i, tasks, hosts, text):
            hosts[i] = None  # "switch off the radio if it's on and then come back": the condition was A's
            continue
        if host == i - 1 and _opens_next_pair(i, tasks, hosts, text):
            host = i + 1  # "A if C, and B if D": B goes with D, as A went with C
        if host < i and ends_branch(_between(text, tasks[host], task)):
            hosts[i] = None  # a branch-end cue stands between: the branch was over
        else:
            hosts[i] = host
    return hosts


def build_graph(tasks: list[Task], merge: bool = True, text: str | None = None) -> ControlFlowGraph:
    """The control flow graph of ``tasks`` by the rules of docs/interpretation.md.

    ``text`` is the instruction the tasks' offsets point into: the rules read
    the words between tasks (condition words, branch ends, order words). With
    ``merge=False`` no conditional is merged (the paper's "without merging"
    variant: each conditional is a node of its own).
    """
    ordered = _textual(tasks)
    conditionals = [i for i, t in enumerate(ordered) if t.dependency == "conditional"]
    hosts = _hosts(ordered, conditionals, text)

    node_of: dict[int, GraphNode] = {}  # position -> the node that runs (or stands for) that task
    top: list[GraphNode] = []
    for i, task in enumerate(ordered):
        if task.dependency == "conditional":
            target = _merge_target(i, ordered, conditionals, node_of, hosts) if merge else None
            if target is not None:
                target.merged.append(task.id)
                node_of[i] = target
                continue
            node = GraphNode(task=task.id, then=[], else_=[])
        elif task.dependency in _DEPENDENT and hosts[i] is not None:
            continue  # placed below, once every conditional has a node
        else:
            node = GraphNode(task=task.id)
        node_of[i] = node
        top.append(node)

    for i, host in hosts.items():
        if host is None:
            continue  # already a top-level node
        conditional = node_of[host]
        branch = conditional.then if ordered[i].dependency == _POSITIVE else conditional.else_
        assert branch is not None  # conditional nodes always carry both lists
        node_of[i] = GraphNode(task=ordered[i].id)
        branch.append(node_of[i])

    graph = ControlFlowGraph(nodes=top)
    if text is not None:
        _obey_order_words(graph, ordered, node_of, text)
    return graph


def _merge_target(
    position: int,
    tasks: list[Task],
    conditionals: list[int],
    node_of: dict[int, GraphNode],
    hosts: dict[int, int | None],
) -> GraphNode | None:
    """The node of the nearest earlier conditional that ``tasks[position]`` restates, if any.

    It must restate every conditional already merged there, not only the
    first: "check if there's milk ... and switch off the radio if it's on"
    does not merge the radio's check into a milk check whose first word
    carried no argument. A restatement with the opposite state
    (:func:`opposite_condition`: "see if the bin is full. If it's empty, ...")
    merges only into a node that no dependent hangs under: "if the fridge is
    open close it, if it's closed open it" are two conditions, each with its
    own branch.
    """
    earlier = [c for c in conditionals if c < position]
    for c in reversed(earlier):
        node = node_of[c]
        if node.task != tasks[c].id:
            continue
        at = [j for j in earlier if node_of.get(j) is node]
        members = [tasks[j] for j in at]
        branchless = not any(host in at for host in hosts.values())
        if all(same_condition(m, tasks[position]) or (branchless and opposite_condition(m, tasks[position]))
               for m in members):
            return node
    return None


# -- rule 4: order words -------------------------------------------------------------------


class _Places:
    """Where each node sits: the list that holds it and the nodes above it."""

    def __init__(self, graph: ControlFlowGraph):
        self.holder: dict[int, list[GraphNode]] = {}
        self.chain: dict[int, list[GraphNode]] = {}
        self._visit(graph.nodes, [])

    def _visit(self, nodes: list[GraphNode], above: list[GraphNode]) -> None:
        for n in nodes:
            self.holder[id(n)] = nodes
            self.chain[id(n)] = [*above, n]
            self._visit(n.then or [], [*above, n])
            self._visit(n.else_ or [], [*above, n])

    def siblings(self, a: GraphNode, b: GraphNode) -> tuple[list[GraphNode], GraphNode, GraphNode] | None:
        """The list where the nodes of ``a`` and ``b`` part, with their two ancestors in it.

        None when one is above the other (a condition and its own branch) or
        when they part in the two branches of one condition.
        """
        chain_a, chain_b = self.chain[id(a)], self.chain[id(b)]
        k = 0
        while k < min(len(chain_a), len(chain_b)) and chain_a[k] is chain_b[k]:
            k += 1
        if k == len(chain_a) or k == len(chain_b):
            return None
        holder = self.holder[id(chain_a[k])]
        if holder is not self.holder[id(chain_b[k])]:
            return None
        return holder, chain_a[k], chain_b[k]


def _order_cues(tasks: list[Task], text: str) -> list[tuple[str, int]]:
    """Every order word of the instruction: (kind, position of the task it marks), in textual order."""
    cues: list[tuple[str, int]] = []
    for i, task in enumerate(tasks):
        before = text[tasks[i - 1].lexical_unit.end if i else 0 : task.lexical_unit.start].lower()
        after = text[task.lexical_unit.end : tasks[i + 1].lexical_unit.start if i + 1 < len(tasks) else len(text)]
        previous = tasks[i - 1] if i else None
        same_sentence = previous is not None and previous.sentence == task.sentence
        if (m := AFTER_CLAUSE.search(before)) and same_sentence and not _JOINED.search(before[: m.start()]):
            cues.append(("after", i))  # "A after you B": B's clause hangs on A's
        elif (m := _BEFORE.search(before)) and (not same_sentence or _JOINED.search(before[: m.start()])):
            cues.append(("before", i))  # "Before you B, A": the clause opens B's sentence or a new clause
        elif _FIRST.search(before):
            cues.append(("first", i))
        elif _BEFORE_THAT.search(before):
            cues.append(("before_that", i))
        elif _FIRST_AFTER.search(after.lower()):
            cues.append(("first_after", i))
    return cues


def _obey_order_words(graph: ControlFlowGraph, tasks: list[Task], node_of: dict[int, GraphNode], text: str) -> None:
    """Rule 4: reorder sibling nodes as the order words say (a conditional moves with its branches)."""
    for kind, b in _order_cues(tasks, text):
        places = _Places(graph)  # moves change nothing but orders, yet keep it simple and exact
        sentence = tasks[b].sentence
        if kind == "before":
            following = [j for j in range(b + 1, len(tasks)) if tasks[j].sentence == sentence]
            for j in reversed(following):  # B runs after the last task of its sentence it can follow
                parted = places.siblings(node_of[j], node_of[b])
                if parted is not None:
                    holder, last, moved = parted
                    if holder.index(moved) < holder.index(last):
                        holder.remove(moved)
                        holder.insert(holder.index(last) + 1, moved)
                    break
            continue
        if kind == "after":
            earlier = [b - 1]
        else:
            earlier = [j for j in range(b) if tasks[j].sentence == sentence]
            if not earlier and kind == "before_that" and b:
                earlier = [j for j in range(b) if tasks[j].sentence == tasks[b - 1].sentence]
        for j in earlier:  # B runs before the first of these it can precede
            parted = places.siblings(node_of[j], node_of[b])
            if parted is None:
                continue
            holder, first, moved = parted
            start, at = holder.index(first), holder.index(moved)
            if at < start:
                break
            block = [moved]
            if kind in ("first", "before_that"):  # what the rest of B's sentence asks goes along
                block += [n for n in holder[at + 1 :] if _sentence_of(n, tasks) == sentence]
            for n in block:
                holder.remove(n)
            holder[start:start] = block
            break


def _sentence_of(node: GraphNode, tasks: list[Task]) -> int | None:
    for t in tasks:
        if t.id == node.task:
            return t.sentence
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
