"""Dependency rules: deterministic repairs of the dependency tagger's labels where a word settles them.

The CRF labels each task from features of its own neighbourhood; a few
connectives decide a label whatever the rest of the sentence says, and the
tagger still misses them now and then. :func:`repair_dependencies` runs after
the dependency tagger (the Interpreter and the evaluation of the -TF and full
models call it; the rule baseline does not) and applies, in this order:

1. **The other branch** ("otherwise", "else", "or else", "alternatively",
   "failing that" opening the task's clause) and **a bare failure clause**
   ("if that fails", "if it won't start,", "if you can't,", "should that
   fail", "if not", "if nothing happens", "no luck?", "no joy?", "if that's no
   good") with no task of its own
   before the task: after a plain command the command becomes the
   ``conditional`` and the task ``dependent_negative`` ("Open the shed. If
   that fails, ..."; "try to X, otherwise Y"); after a conditional the task is
   ``dependent_negative``; after a dependent, "otherwise" / "else" / "if not"
   give the task the other polarity ("if it's off, switch it on, otherwise
   unplug it"), while "failing that" and the failure clauses (a failure of the
   dependent itself) leave it as it is. Not across a branch-end cue ("if not,
   never mind, and after that ..."). After dependents with no conditional
   before them, the search or check before them (else the request before the
   connective) becomes the ``conditional``.
2. **A conditional with nothing to govern** (2a): a conditional right
   before another one that opens a clause of its own, which neither it nor a
   later one restates, with no dependent before it in its sentence, is
   ``sequential`` unless it is a search or check (a search without a place
   before a check that names one is sequential too: "Find the tape. If it is
   not in the toolbox, ...").
   **Order clauses** (2b): a non-check conditional right after "once you've",
   "after you", "when you have" is ``sequential``, with the dependents after
   it in its sentence.
   **"X if you can find Y"** (2c): a search right after "if you (can)"
   closing a plain request's clause is its condition, the request
   ``dependent_positive``.
   **Retroactive "instead"**: in "A; if C, B instead" ("instead" or "rather"
   in B's clause, or "just" before B when the condition does not open with
   "and") the request A said just before the condition, in its sentence or the
   one before, is the other branch of C: A gets the polarity opposite to B's.
   A plain command A before a condition that opens a new clause ("A. If C, B";
   "A, and in case C, B") with no conditional before it and the same polarity
   as B is no dependent of C: it becomes ``sequential``.
3. **Coordinated dependents**: a task joined to the dependent before it by
   "and" alone (no mark, no "then", "also", "or", "but", "so", no condition
   word or branch end, not "oh and"), in a sentence with a condition, takes that
   dependent's label: "if the cabinet isn't closed close it and bring the
   medicine" runs both in the same branch. A task so joined that was labelled
   ``conditional``, no search or check, followed only by "otherwise" after a
   condition said before, joins the branch too (its "otherwise" task takes
   the other polarity).
   **"A and B, if C"** (3b): a plain request joined by "and" to a dependent
   whose clause a comma and a condition close takes the dependent's label.

4. **Too early for the first condition**: a dependent said before any
   conditional is sequential unless it stands in the first conditional's
   sentence or, when that conditional opens its sentence, in the run of
   same-label dependents closing the sentence before ("Feed the cat. Refill
   the bowl. If the tray is full, empty it instead": the feeding is
   sequential).
5. **A negated condition**: the dependent right after a condition that
   opens its clause ("if", "when", "in case", "as long as", ..., not
   "unless") and is said negated ("If the gate isn't shut, shut it and lock
   it") is ``dependent_negative``, with the dependents coordinated after it.
6. **The polarity of a restated condition**: a conditional that restates an
   earlier one (:func:`decomplex_bt.graph.same_condition`) without naming
   anything of its own ("if it isn't", "if you can't find one there") gives
   its dependent (the one whose clause it closes, "..., or put it on the rack
   if it isn't", or the one after it) ``dependent_negative`` when it is said
   negated ("not", "n't", "never", "no", "neither", "cannot", "unless", ...),
   ``dependent_positive`` otherwise (the merged node tests the positive fact). A conditional
   saying the opposite state of the conditional before it, when that one has
   no dependent yet ("check whether the shed is locked. If it's unlocked,
   ..."), restates it too, the opposite state counting as one more negation;
   the dependents coordinated after the first one take the same label. A
   plain (sequential) search or check that a fronted elliptical condition
   restates ("See if there are pears. If there are, ...") becomes the
   ``conditional``.
7. **"and then" after a branch**: a dependent after ", and then", "; then",
   ". Then" following a dependent is ``sequential`` (with the dependents
   joined after it), unless a condition closes its own sentence; so is one
   after a branch-end cue or "and also".

A label a rule changes keeps the confidence the tagger gave its own label.
The rules are measured on the train, dev and test splits and the blind sets
(the README's accuracy section): they change no gold label of the corpus.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from decomplex_bt.contract.interpretation import CONDITIONAL_TYPES, Task
from decomplex_bt.graph import (
    AFTER_CLAUSE,
    BRANCH_WORDS,
    CONDITION_OPENERS,
    ends_branch,
    freed_by_trailing_end,
    has_condition_word,
    opposite_condition,
    same_condition,
)
from decomplex_bt.nlu.coreference import ADDITIVE

_C, _DP, _DN, _S = "conditional", "dependent_positive", "dependent_negative", "sequential"
_DEPENDENT = (_DP, _DN)
_OTHER = {_DP: _DN, _DN: _DP}

_OPENS = r"(?:^|[,;:.!?]|\band\b|\bbut\b|\bor\b)\s*"
_BRANCH = re.compile(
    _OPENS + r"(?:or\s+)?(?P<word>" + "|".join(sorted(BRANCH_WORDS)) + r"|failing\s+that)\b(?P<rest>.*)$", re.S
)
"""A connective that opens the other branch, and what follows it up to the task."""

_FAILURE = re.compile(
    _OPENS
    + r"(?P<phrase>if\s+(?:that|this|it|they|he|she)\s+(?:fails|failed|doesn't|does\s+not|didn't|did\s+not|won't|"
    r"will\s+not|can't|cannot|isn't|is\s+not|'s\s+not|wasn't|aren't)\b|if\s+not\b|"
    r"if\s+(?:you|u)\s+(?:can't|cannot|can\s+not|couldn't|could\s+not|are\s+unable|aren't\s+able|don't\s+manage|fail)\b|"
    r"should\s+(?:that|it|this)\s+fail\b|if\s+nothing\s+happens\b|"
    r"if\s+(?:that's|that\s+is|it's|it\s+is)\s+(?:not\s+possible|impossible|no\s+good|no\s+use)\b|"
    r"no\s+(?:luck|joy|dice)\b|if\s+unable\b)"
    r"(?P<clause>[^,;:.!?]*[,;:.!?]?)(?P<rest>.*)$",
    re.S,
)
"""A bare failure clause ("if that fails", "if it won't start,"), the rest of its clause, and what follows."""

_COMPLETE_FAILURE = re.compile(
    r"(?:\bif\s+not|\bfails?|\bfailed|\bhappens|\bluck|\bjoy|\bdice|\bgood|\buse|\bpossible|\bimpossible)$"
)
"""Failure phrases that are whole without a mark after them ("should that fail go to the study")."""

_INSTEAD = re.compile(r"\b(?:instead|rather|just)\b")
_AND_CONDITION = re.compile(r"\band\s+(?:\w+\s+){0,3}?(?:if|when|in\s+case)\b")
_CONDITION_OPENER = (
    r"(?:" + "|".join(sorted(CONDITION_OPENERS - {"unless", "whether"})) + r"|in\s+case|should|as\s+long\s+as)\b"
)
"""Words that open a condition clause of its own ("unless" keeps its task; "whether" follows a check verb)."""
_NEW_CLAUSE_CONDITION = re.compile(r"(?:[,;:.!?]|\band\b|\bthen\b|\bbut\b|\bso\b)\s*(?:\w+\s+){0,3}?" + _CONDITION_OPENER)
"""A condition that opens a clause of its own ("..., but if", "; in case", ". If")."""
_NEW_SENTENCE_CONDITION = re.compile(r"(?:[;:.!?]|\band\b|\bthen\b|\bbut\b|\bso\b)\s*(?:\w+\s+){0,3}?" + _CONDITION_OPENER)
"""The same, not after a bare comma ("A, if C, ..." may be A's own trailing condition)."""

_MARK = re.compile(r"[,;:.!?]")
_THEN_AFTER_MARK = re.compile(r"[,;:]\s*(?:and\s+)?then\b")
_JOINED = re.compile(r"\b(?:and|but|or|then|so)\b")
_JOINING_WORDS = re.compile(r"\b(?:then|also|or|but|so)\b|\boh\s+and\b")


def repair_dependencies(tasks: Sequence[Task], text: str) -> list[Task]:
    """``tasks`` (in textual order, labelled by the tagger) with the labels the rules of the module settle."""
    ordered = sorted(tasks, key=lambda t: (t.lexical_unit.start, t.lexical_unit.end))
    labels = [t.dependency for t in ordered]
    _other_branch(ordered, labels, text)
    _branchless(ordered, labels, text)
    _order_clause(ordered, labels, text)
    _opened_search(ordered, labels, text)
    _retroactive(ordered, labels, text)
    _coordinated(ordered, labels, text)
    _covered_pair(ordered, labels, text)
    _too_early(ordered, labels)
    _negated_condition(ordered, labels, text)
    _restated_polarity(ordered, labels, text)
    _then_after_branch(ordered, labels, text)
    changed = {t.id: label for t, label in zip(ordered, labels) if label != t.dependency}
    return [replace(t, dependency=changed[t.id]) if t.id in changed else t for t in tasks]


def _between(text: str, first: Task, second: Task) -> str:
    return text[first.lexical_unit.end : second.lexical_unit.start].lower().replace("\u2019", "'")


def _bare(rest: str) -> bool:
    """Whether only fill words stand between a connective's clause and the task (no mark after them)."""
    return not _MARK.search(rest.strip(" ,"))


def _connective(between: str) -> str | None:
    """The kind of connective that opens the task's clause: "other", "failing", "failure" or None."""
    if (m := _BRANCH.search(between)) and _bare(m["rest"]) and not has_condition_word(m["rest"]):
        return "failing" if m["word"].startswith("failing") else "other"
    m = _FAILURE.search(between)
    if m is None or not _bare(m["rest"]) or has_condition_word(m["rest"]):
        return None
    closed = _MARK.search(m["clause"][-1:]) is not None
    whole = not m["clause"].strip() and _COMPLETE_FAILURE.search(m["phrase"]) is not None
    if not (closed or whole):
        return None  # "if you can't find it": the task is the failure clause's own verb
    return "other" if re.fullmatch(r"if\s+not", m["phrase"]) else "failure"


def _other_branch(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 1: the task after "otherwise" / a bare failure clause."""
    for i in range(1, len(tasks)):
        if labels[i] == _C:
            continue  # "otherwise they might be in the bathroom": a condition of its own
        between = _between(text, tasks[i - 1], tasks[i])
        kind = _connective(between)
        if kind is None or ends_branch(between):
            continue  # "if not, never mind, and after that lock the door": the branch is over
        before = labels[i - 1]
        if before in _DEPENDENT and _C not in labels[:i]:
            _condition_for_orphans(tasks, labels, i)
        elif before in _DEPENDENT:
            if kind == "other":
                labels[i] = _OTHER[before]
        elif before == _C:
            labels[i] = _DN
        else:
            labels[i - 1], labels[i] = _C, _DN


def _condition_for_orphans(tasks: list[Task], labels: list[str], i: int) -> None:
    """The other branch after dependents that have no condition at all (the tagger missed it).

    "Look for a torch and then take it. Otherwise, ...": the nearest earlier
    search or check before the run of dependents is the condition; with none,
    the request just before the connective is ("Then grab the laptop; if
    not, ...") and the dependents before it are plain steps.
    """
    start = i - 1
    while start > 0 and labels[start - 1] in _DEPENDENT:
        start -= 1
    if start > 0 and tasks[start - 1].type in CONDITIONAL_TYPES:
        labels[start - 1], labels[i] = _C, _DN
        return
    for k in range(start, i - 1):
        labels[k] = _S
    labels[i - 1], labels[i] = _C, _DN


def _branchless(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 2a: a conditional right before a condition of its own, with nothing to govern, is a plain request.

    "Find the remote. If it is not on the sofa, look in the car": the search
    is no condition (the check after it is, and tests something else); its
    sentence holds no dependent before it, and the next task is a conditional
    it does not restate.
    """
    for i in range(len(tasks) - 1):
        if labels[i] != _C or labels[i + 1] != _C:
            continue
        task, later = tasks[i], tasks[i + 1]
        if any(labels[j] == _C and same_condition(task, tasks[j]) for j in range(i + 2, len(tasks))):
            continue  # "look for the charger, it could be under the bed. If you find it, ...": restated later
        if same_condition(task, later) or opposite_condition(task, later):
            continue
        if any(labels[k] in _DEPENDENT and tasks[k].sentence == task.sentence for k in range(i)):
            continue  # "bring it if you find it": the condition of the request before it
        between = _between(text, task, later)
        if not (_NEW_SENTENCE_CONDITION.search(between) or _MARK.search(between)):
            continue  # "check if the lamp is on", a check said before its own test
        if task.type in CONDITIONAL_TYPES and not _names_a_place_of_its_own(task, later):
            continue  # "Look for it on the sofa, and if it isn't there, ...": an empty search node, as the corpus has it
        labels[i] = _S


def _order_clause(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 2b: a request in an order clause ("once you've closed the windows, ...") is no condition.

    Order words only say in which order tasks run (the graph's rule 4): a
    task that is no search or check, said right after "once you've",
    "after you", "when you have", is ``sequential``, and so are the
    dependents the tagger hung under it in its sentence, up to the next
    conditional. "Once you find it, ..." stays a condition.
    """
    for i, task in enumerate(tasks):
        if labels[i] != _C or task.type in CONDITIONAL_TYPES:
            continue
        lead = text[tasks[i - 1].lexical_unit.end if i else 0 : task.lexical_unit.start].lower().replace("\u2019", "'")
        if not AFTER_CLAUSE.search(lead):
            continue
        if i + 1 < len(tasks) and _connective(_between(text, task, tasks[i + 1])) is not None:
            continue  # "once you've tried the key, if that fails ...": a condition after all
        labels[i] = _S
        for k in range(i + 1, len(tasks)):
            if labels[k] not in _DEPENDENT or tasks[k].sentence != task.sentence:
                break
            labels[k] = _S


_OPENED_SEARCH = re.compile(
    r"\b(?:if|when|whenever|in\s+case|provided|assuming|as\s+long\s+as)\s+(?:you|u|we)\s+"
    r"(?:(?:can|could|manage\s+to|happen\s+to|do|are\s+able\s+to)\s+)?$"
)
"""A condition word and its subject right before a search ("if you can find", "in case you see")."""


def _opened_search(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 2c: a search said right after "if you (can)" closing a request's clause is that request's condition.

    "Bring me a spoon if you can find the tray": the tagger may leave both
    plain. When the request right before the search, in its sentence with no
    mark before the condition word, is plain, it becomes
    ``dependent_positive`` and the search ``conditional``.
    """
    for i, task in enumerate(tasks):
        if labels[i] != _S or task.type != "searching":
            continue
        lead = text[tasks[i - 1].lexical_unit.end if i else 0 : task.lexical_unit.start].lower().replace("\u2019", "'")
        if not (m := _OPENED_SEARCH.search(lead)) or not i or re.search(r"\b(?:see|try)\s*$", lead[: m.start()]):
            continue  # "see if you can find the tape" is an attempt, no condition
        if labels[i - 1] == _S and tasks[i - 1].sentence == task.sentence and not _MARK.search(lead[: m.start()]):
            labels[i - 1], labels[i] = _DP, _C


def _names_a_place_of_its_own(search: Task, check: Task) -> bool:
    """Whether a search said without a place is followed by a check that names one ("if it is not in the hall")."""
    if search.type != "searching" or check.type != "check_state" or any(a.role in _PLACES for a in search.arguments):
        return False
    return any(a.role in _PLACES and not _elliptical_text(a.text) for a in check.arguments)


def _retroactive(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 2: the request before a condition that opens a clause of its own."""
    for i in range(1, len(tasks) - 1):
        if labels[i] != _C:
            continue
        request, condition, branch = tasks[i - 1], tasks[i], tasks[i + 1]
        if labels[i - 1] == _C or labels[i + 1] not in _DEPENDENT or branch.sentence - condition.sentence > 1:
            continue
        lead = _between(text, request, condition)
        if condition.sentence - request.sentence > 1 or not _NEW_CLAUSE_CONDITION.search(lead) or "unless" in lead:
            continue
        if any(labels[j] == _C and tasks[j].sentence == request.sentence for j in range(i - 1)):
            continue  # the request is in the branch of a condition of its own sentence
        if branch.sentence == condition.sentence and _instead(text, tasks, i) and not (
                _coordinated_with_previous(tasks, labels, i - 1, text)):
            labels[i - 1] = _OTHER[labels[i + 1]]
        elif labels[i - 1] == labels[i + 1] and _C not in labels[: i - 1] and _NEW_SENTENCE_CONDITION.search(lead):
            labels[i - 1] = _S
        elif (labels[i - 1], labels[i + 1]) == (_DP, _DN) and _C not in labels[: i - 1] and _negated(text, tasks, i) and (
                request.sentence == branch.sentence == condition.sentence
                and not _INSTEAD.search(_clause_of(text, tasks, i))):
            labels[i - 1] = _S  # "fetch my scarf from the hook, and if it's not there, try the car": the fetch is asked anyway


def _clause_of(text: str, tasks: list[Task], condition: int) -> str:
    """The words from the condition to the end of its branch's first clause (where "instead" / "just" would stand)."""
    end = tasks[condition + 2].lexical_unit.start if condition + 2 < len(tasks) else len(text)
    return text[tasks[condition].lexical_unit.end : end].lower()


def _instead(text: str, tasks: list[Task], condition: int) -> bool:
    """Whether the first task after the condition says "instead" / "rather" (or "just" before it)."""
    branch = tasks[condition + 1]
    end = tasks[condition + 2].lexical_unit.start if condition + 2 < len(tasks) else len(text)
    after = re.split(r"[.;!?]", text[branch.lexical_unit.start : end].lower())[0]
    before = _MARK.split(_between(text, tasks[condition], branch))[-1]
    cue = _INSTEAD.search(before + " " + after)
    if cue is None:
        return False
    # "take it to grandpa, and if he is asleep just lay it over his legs": "just" is "simply" there
    return cue.group(0) != "just" or not _AND_CONDITION.search(_between(text, tasks[condition - 1], tasks[condition]))


def _coordinated_with_previous(tasks: list[Task], labels: list[str], i: int, text: str) -> bool:
    """Whether ``tasks[i]`` is the second of two requests joined without a mark ("get the milk and put it ...")."""
    return (
        i >= 1
        and tasks[i - 1].sentence == tasks[i].sentence
        and labels[i - 1] == labels[i]
        and not _MARK.search(_between(text, tasks[i - 1], tasks[i]))
    )


def _coordinated(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 3: a task joined to the dependent before it by a bare "and"."""
    for i in range(1, len(tasks)):
        first, task = tasks[i - 1], tasks[i]
        if labels[i - 1] not in _DEPENDENT or labels[i] == labels[i - 1] or first.sentence != task.sentence:
            continue
        if labels[i] == _C and not _no_condition(tasks, labels, i, text):
            continue
        between = _between(text, first, task)
        if _MARK.search(between) or not re.search(r"\band\b", between) or _JOINING_WORDS.search(between):
            continue
        if has_condition_word(between) or ends_branch(between) or not between.replace("and", "").strip():
            continue  # "come and find me" is one request
        if freed_by_trailing_end(text, task, tasks[i + 1] if i + 1 < len(tasks) else None):
            continue
        lead = _between(text, tasks[i - 2], first) if i >= 2 else ""
        if ends_branch(lead) or _THEN_AFTER_MARK.search(lead):
            continue  # the first one's clause already ended the branch ("..., then get the mugs and put them ...")
        conditioned = any(labels[j] == _C and tasks[j].sentence == task.sentence for j in range(len(tasks)))
        start = max(text.rfind(mark, 0, first.lexical_unit.start) for mark in ".!?") + 1
        if conditioned or has_condition_word(text[start : first.lexical_unit.start]):
            if labels[i] == _C:  # its "otherwise" is now the other branch of the dependents' condition
                labels[i + 1] = _OTHER[labels[i - 1]]
            labels[i] = labels[i - 1]


_COMMA_CONDITION = re.compile(
    r"^[^,;:.!?]*,\s*(?:\w+\s+){0,2}?(?:if|when|provided|providing|assuming|in\s+case|as\s+long\s+as)\b[^,;:.!?]*$"
)
"""A condition set off by a comma after a clause ("..., if you find the pillow")."""


def _covered_pair(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 3b: "A and B, if C": a condition set off by a comma covers both requests.

    A plain request A joined to the dependent B by a bare "and", B's clause
    closed by a comma and the condition C, no other condition in the
    sentence before: A takes B's label ("hang up the coats and put the boots
    by the door, if they're wet"). Without the comma the corpus lets C cover
    only B as often as both, and the tagger's label stands.
    """
    for i in range(1, len(tasks) - 1):
        first, task, condition = tasks[i - 1], tasks[i], tasks[i + 1]
        if labels[i - 1] != _S or labels[i] not in _DEPENDENT or labels[i + 1] != _C:
            continue
        if not first.sentence == task.sentence == condition.sentence:
            continue
        between = _between(text, first, task)
        if _MARK.search(between) or not re.search(r"\band\b", between) or _JOINING_WORDS.search(between):
            continue
        if has_condition_word(between) or not _COMMA_CONDITION.search(_between(text, task, condition)):
            continue
        if any(labels[j] == _C and tasks[j].sentence == task.sentence for j in range(i - 1)):
            continue
        if i + 2 < len(tasks) and tasks[i + 2].sentence == task.sentence and labels[i + 2] in _DEPENDENT:
            continue  # "A and B, if C, D": C opens D's clause
        labels[i - 1] = labels[i]


def _no_condition(tasks: list[Task], labels: list[str], i: int, text: str) -> bool:
    """Whether a conditional that is no search or check has nothing a condition needs after it.

    "hand it to Anna and shut the cabinet, otherwise ...": the "otherwise"
    is the other branch of the condition before, not a failure of the
    closing; a failure clause after it ("and start the car; if that fails")
    keeps it a condition.
    """
    if tasks[i].type in CONDITIONAL_TYPES:
        return False
    if i + 1 == len(tasks):
        return True
    kind = _connective(_between(text, tasks[i], tasks[i + 1]))
    return kind == "other" and labels[i + 1] != _C and _C in labels[:i]


def _too_early(tasks: list[Task], labels: list[str]) -> None:
    """Rule 4: a dependent said before any condition, too far before the first one to be its branch.

    The dependents the first condition may take from before it are those of
    its own sentence, or, when it opens its sentence, the run of same-label
    dependents that closes the sentence before ("Get my jumper and bring it
    to me. If it is not in the wardrobe, ..."). Any earlier one is sequential.
    """
    first = next((j for j, label in enumerate(labels) if label == _C), None)
    if first is None:
        return
    sentence = tasks[first].sentence
    reach = first
    while reach > 0 and labels[reach - 1] in _DEPENDENT and tasks[reach - 1].sentence == sentence:
        reach -= 1
    if reach == first:
        while (
            reach > 0
            and labels[reach - 1] in _DEPENDENT
            and tasks[reach - 1].sentence == sentence - 1
            and (reach == first or labels[reach - 1] == labels[reach])
        ):
            reach -= 1
    for i in range(reach):
        if labels[i] in _DEPENDENT:
            labels[i] = _S


_MARKED_THEN = re.compile(r"(?:,\s*and|[;:.!?]\s*(?:and\s+)?)\s*then\b(?P<rest>.*)$", re.S)
"""", and then", "; then", ". Then", ". And then" opening a task's clause (a bare ", then" may go on with the branch)."""
_SENTENCE_END = re.compile(r"[.!?]")


def _then_after_branch(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 7: ", and then" / "; then" / ". Then" after a dependent ends its branch.

    "If the bin is full, take it out; then put a new bag in": the new bag is
    the next step of the request whatever the bin was. Not when a condition
    closes the task's own sentence ("..., and then fetch the pen if it is on
    the desk"). The dependents joined to it after it ("then get the mugs and
    put them out") go with it.
    """
    for i in range(1, len(tasks)):
        if labels[i] not in _DEPENDENT or labels[i - 1] not in _DEPENDENT:
            continue
        between = _between(text, tasks[i - 1], tasks[i])
        m = _MARKED_THEN.search(between)
        ended = ends_branch(between)  # "and also", "after that", "either way", ...
        if not ended and (m is None or not _bare(m["rest"]) or has_condition_word(between)):
            continue
        rest = text[tasks[i].lexical_unit.end :].lower()
        end = _SENTENCE_END.search(rest)
        if has_condition_word(rest[: end.start() if end else len(rest)]):
            continue
        _relabel_run(tasks, labels, i, _S, text)


_NEGATION = re.compile(
    r"\b(?:not|never|no|neither|nor|none|nothing|cannot|unable|unless|cant|dont|doesnt|didnt|isnt|arent|wasnt|wont|couldnt|havent|hasnt)\b|n't\b"
)
_CONDITION_WORD = re.compile(r"\b(?:" + "|".join(sorted(CONDITION_OPENERS)) + r"|should|case)\b")


def _negated(text: str, tasks: list[Task], i: int) -> bool:
    """Whether the condition of ``tasks[i]`` is said negated ("if it isn't", "if you can't find it")."""
    start = tasks[i - 1].lexical_unit.end if i else 0
    lead = text[start : tasks[i].lexical_unit.start].lower().replace("\u2019", "'")
    openers = list(_CONDITION_WORD.finditer(lead))
    head = lead[openers[-1].start() :] if openers else _MARK.split(lead)[-1]  # from the condition word on
    end = tasks[i + 1].lexical_unit.start if i + 1 < len(tasks) else len(text)
    tail = _MARK.split(text[tasks[i].lexical_unit.end : end].lower().replace("\u2019", "'"))[0]
    cut = min((m.start() for m in (_CONDITION_WORD.search(tail), _JOINED.search(tail)) if m is not None), default=len(tail))
    said = text[tasks[i].lexical_unit.start : tasks[i].lexical_unit.end].lower() + tail[:cut]  # "isnt": "is" + "nt"
    return bool(_NEGATION.search(head + " " + said))


_FRONTED_CONDITION = re.compile(
    r"(?:^|[,;:.!?]|\band\b|\bbut\b|\bso\b|\bthen\b)\s*(?:\w+\s+){0,2}?"
    r"(?:if|when|whenever|in\s+case|as\s+long\s+as|provided|assuming)\b[^,;:.!?]*$"
)
"""A condition word opening the clause a conditional stands in ("If the fridge isn't ..."), not "unless"."""


def _negated_condition(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 5: the dependent right after a negated condition is its negative branch.

    "If the gate isn't shut, shut it and lock it": the check tests that the
    gate is shut, and what follows runs when it is not (the dependent after
    the condition in its sentence, with no condition word between, and those
    coordinated after it). Restatements are rule 6's.
    """
    for i in range(len(tasks) - 1):
        follower = tasks[i + 1]
        if labels[i] != _C or labels[i + 1] != _DP or follower.sentence != tasks[i].sentence:
            continue
        lead = text[tasks[i - 1].lexical_unit.end if i else 0 : tasks[i].lexical_unit.start].lower()
        if not _FRONTED_CONDITION.search(lead.replace("\u2019", "'")) or not _negated(text, tasks, i):
            continue
        if has_condition_word(_between(text, tasks[i], follower)):
            continue
        _relabel_run(tasks, labels, i + 1, _DN, text)


def _restated_polarity(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 6: the dependents of a restated condition take their polarity from the restatement.

    "Carry the plants out if the sun is out, or leave them inside if it isn't":
    the restatement is negated, so its dependent is ``dependent_negative``;
    said plainly ("if it is") it is positive, whatever the first saying said
    (the node tests the positive fact). A restatement with the opposite state
    counts as one more negation.
    """
    root: dict[int, int] = {}  # each restatement -> the first saying of its condition
    for i, task in enumerate(tasks):
        if labels[i] != _C:
            continue
        said = next((j for j in range(i - 1, -1, -1) if labels[j] == _C and same_condition(tasks[j], task)), None)
        if said is None and _elliptical(text, task) and (said := _unmarked_check(tasks, labels, i)) is not None:
            labels[said] = _C  # "See if there are pears in the bowl. If there are, ...": the check is the condition
        opposite = said is None and (said := _opposed(tasks, labels, i)) is not None
        if said is None:
            continue
        first = root[i] = root.get(said, said)
        if not _elliptical(text, task, opposite) or any(ADDITIVE.match(text, a.end) for a in task.arguments):
            continue  # "if it's not there either" is a new condition, on the place just named
        polarity = _DN if _negated(text, tasks, i) != opposite else _DP
        if i and labels[i - 1] in _DEPENDENT and tasks[i - 1].sentence == task.sentence and (
                i - 1 > first and _trails(text, tasks[i - 1], task) and _opens_clause(text, tasks, i - 1)):
            labels[i - 1] = polarity  # "..., or leave them inside if it isn't"
        elif i + 1 < len(tasks) and labels[i + 1] in _DEPENDENT and tasks[i + 1].sentence == task.sentence:
            _relabel_run(tasks, labels, i + 1, polarity, text)  # "...; if it isn't, leave them inside"


def _relabel_run(tasks: list[Task], labels: list[str], i: int, label: str, text: str) -> None:
    """Give ``tasks[i]`` and the dependents coordinated after it (same label, same sentence) ``label``.

    The run is what the graph would hang with ``tasks[i]``: no condition word
    or branch-end cue between two of them ("take the sheets out and fold them").
    """
    was, k = labels[i], i
    labels[i] = label
    while k + 1 < len(tasks) and labels[k + 1] == was and tasks[k + 1].sentence == tasks[k].sentence:
        between = _between(text, tasks[k], tasks[k + 1])
        if has_condition_word(between) or ends_branch(between):
            break
        k += 1
        labels[k] = label


def _unmarked_check(tasks: list[Task], labels: list[str], i: int) -> int | None:
    """The sequential search or check that the elliptical condition ``tasks[i]`` restates, with no condition between.

    Only a condition that opens its clause ahead of its own dependents ("If
    there are, ..."): one said after a request ("get the notebook if you
    find it") may be about that request's thing.
    """
    if i and labels[i - 1] in _DEPENDENT and tasks[i - 1].sentence == tasks[i].sentence:
        return None
    for j in range(i - 1, -1, -1):
        if labels[j] == _C:
            return None
        if labels[j] == _S and tasks[j].type in CONDITIONAL_TYPES and same_condition(tasks[j], tasks[i]):
            return j
    return None


def _opposed(tasks: list[Task], labels: list[str], i: int) -> int | None:
    """The earlier conditional that ``tasks[i]`` restates with the opposite state, when it has no branch yet.

    "Check whether the hatch is locked. If it's unlocked, ...": the check has
    no dependent of its own (none in its sentence, none between the two), so
    the graph merges the restatement into it (:func:`decomplex_bt.graph.opposite_condition`).
    """
    j = next((j for j in range(i - 1, -1, -1) if labels[j] == _C), None)
    if j is None or not opposite_condition(tasks[j], tasks[i]):
        return None
    own = [k for k in range(i) if labels[k] in _DEPENDENT and (k > j or tasks[k].sentence == tasks[j].sentence)]
    return None if own else j


def _trails(text: str, dependent: Task, condition: Task) -> bool:
    """Whether ``condition`` is said right after ``dependent``'s clause, with no mark before its condition word."""
    between = _between(text, dependent, condition)
    opener = _CONDITION_WORD.search(between)
    return opener is not None and not _MARK.search(between[: opener.start()]) and not _JOINED.search(
        between[: opener.start()])


def _opens_clause(text: str, tasks: list[Task], i: int) -> bool:
    """Whether ``tasks[i]`` opens a clause of its own (a mark or "or" before it, after the task before)."""
    between = _between(text, tasks[i - 1], tasks[i]) if i else ""
    return bool(_MARK.search(between) or re.search(r"\bor\b", between))


_PRO_FORMS = frozenset("it they them she he her him one ones some any there that this those".split())


_PLACES = ("location", "goal", "source")


def _elliptical_text(words: str) -> bool:
    """Whether an argument's words are a pro-form ("it", "in there", "one")."""
    return re.sub(r"^(?:in|on|at|from)\s+", "", words.lower()) in _PRO_FORMS


def _elliptical(text: str, task: Task, opposite: bool = False) -> bool:
    """Whether a condition names nothing of its own ("if it isn't", "if you can't find one there").

    With ``opposite`` its state (the opposite of the first saying's: "if it's
    unlocked") is no word of its own either.
    """
    return all(_elliptical_text(a.text) or (opposite and a.role == "state") for a in task.arguments)
