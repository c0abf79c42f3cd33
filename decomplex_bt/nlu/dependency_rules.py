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
   dependent itself) leave it as it is.
2. **Retroactive "instead"**: in "A; if C, B instead" ("instead" or "rather"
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
   medicine" runs both in the same branch.

4. **Too early for the first condition**: a dependent said before any
   conditional is sequential unless it stands in the first conditional's
   sentence or, when that conditional opens its sentence, in the run of
   same-label dependents closing the sentence before ("Feed the cat. Refill
   the bowl. If the tray is full, empty it instead": the feeding is
   sequential).
5. **The polarity of a restated condition**: a conditional that restates an
   earlier one (:func:`decomplex_bt.graph.same_condition`) without naming
   anything of its own ("if it isn't", "if you can't find one there") gives
   its dependent (the one whose clause it closes, "..., or put it on the rack
   if it isn't", or the one after it) ``dependent_negative`` when exactly one
   of the two sayings is negated ("not", "n't", "never", "no", "neither",
   "cannot", "unless", ...), ``dependent_positive`` otherwise.

A label a rule changes keeps the confidence the tagger gave its own label.
The rules are measured on the train, dev and test splits and the blind sets
(the README's accuracy section): they change no gold label of the corpus.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace

from decomplex_bt.contract.interpretation import Task
from decomplex_bt.graph import (
    BRANCH_WORDS,
    CONDITION_OPENERS,
    ends_branch,
    freed_by_trailing_end,
    has_condition_word,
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
    _retroactive(ordered, labels, text)
    _coordinated(ordered, labels, text)
    _too_early(ordered, labels)
    _restated_polarity(ordered, labels, text)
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
        kind = _connective(_between(text, tasks[i - 1], tasks[i]))
        if kind is None:
            continue
        before = labels[i - 1]
        if before in _DEPENDENT:
            if kind == "other":
                labels[i] = _OTHER[before]
        elif before == _C:
            labels[i] = _DN
        else:
            labels[i - 1], labels[i] = _C, _DN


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
        if labels[i - 1] not in _DEPENDENT or labels[i] in (labels[i - 1], _C) or first.sentence != task.sentence:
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
            labels[i] = labels[i - 1]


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


def _restated_polarity(tasks: list[Task], labels: list[str], text: str) -> None:
    """Rule 5: the dependents of a restated condition take their polarity from the two sayings.

    "Carry the plants out if the sun is out, or leave them inside if it isn't":
    the restatement is negated and the first saying is not, so its dependent
    is ``dependent_negative``; with both or neither negated it is positive.
    """
    root: dict[int, int] = {}  # each restatement -> the first saying of its condition
    for i, task in enumerate(tasks):
        if labels[i] != _C:
            continue
        said = next((j for j in range(i - 1, -1, -1) if labels[j] == _C and same_condition(tasks[j], task)), None)
        if said is None:
            continue
        first = root[i] = root.get(said, said)
        if not _elliptical(text, task) or any(ADDITIVE.match(text, a.end) for a in task.arguments):
            continue  # "if it's not there either" is a new condition, on the place just named
        polarity = _DN if _negated(text, tasks, i) != _negated(text, tasks, first) else _DP
        if i and labels[i - 1] in _DEPENDENT and tasks[i - 1].sentence == task.sentence and (
                i - 1 > first and _trails(text, tasks[i - 1], task) and _opens_clause(text, tasks, i - 1)):
            labels[i - 1] = polarity  # "..., or leave them inside if it isn't"
        elif i + 1 < len(tasks) and labels[i + 1] in _DEPENDENT and tasks[i + 1].sentence == task.sentence:
            labels[i + 1] = polarity  # "...; if it isn't, leave them inside"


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


_PRO_FORMS = frozenset("it they them she he one ones some any there that this those".split())


def _elliptical(text: str, task: Task) -> bool:
    """Whether a condition names nothing of its own ("if it isn't", "if you can't find one there")."""
    return all(re.sub(r"^(?:in|on|at|from)\s+", "", a.text.lower()) in _PRO_FORMS for a in task.arguments)
