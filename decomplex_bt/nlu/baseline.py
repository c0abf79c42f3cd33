"""The rule-based baseline for dependency labels that the paper compares the CRF with.

Lexicon-and-syntax rules in the style of lexicon-induction baselines, applied to
each task of an instruction in textual order. The *window* of a task is the text
of its sentence between the previous task's lexical unit (or the sentence start)
and its own lexical unit; its *clause window* is the part of the window after
the last clause break ("," ";" "and" "then").

1. A check_state task is ``conditional``.
2. A task whose window holds a bare failure cue — "otherwise", "else",
   "if not", or "if you can't / cannot / don't" closed by "," ";" or "then" — is
   ``dependent_negative``.
3. A task is ``conditional`` when a condition cue (if, when, whenever, whether,
   once, unless, in case, as long as, provided) introduces its clause: a
   ``mark``/``advmod`` child of its verb or of the verb it modifies (through
   xcomp / acomp / aux links), or the cue in its clause window.
4. A conditional is *negative* when its clause is negated (a ``neg`` child,
   "cannot", "n't") or introduced by "unless"; otherwise *positive*.
5. The task a conditional's clause modifies (its ``advcl`` head) is dependent on
   it: ``dependent_positive`` or ``dependent_negative`` by the conditional's
   polarity.
6. Any other task after a conditional in the same sentence is dependent, with
   the polarity of the nearest preceding conditional.
7. Everything else is ``sequential``.

The rules were written from the annotation conventions of docs/interpretation.md and a
handful of made-up sentences, never from the evaluation splits.
"""

from __future__ import annotations

import re

from spacy.tokens import Doc, Token

from decomplex_bt.contract.interpretation import Task

CONDITION_CUES: frozenset[str] = frozenset({"if", "when", "whenever", "whether", "once", "unless"})
"""Single-word cues that make a clause a condition (as a mark/advmod child)."""

_CUE_PHRASE = re.compile(r"\b(if|when|whenever|whether|once|unless|in case|as long as|provided)\b", re.I)
_FAILURE_CUE = re.compile(
    r"\b(otherwise|else|if not)\b"
    r"|\bif (you )?(can ?not|can't|can’t|couldn't|could not|do not|don't|are unable)\b\s*(,|;|\bthen\b)",
    re.I,
)
_CLAUSE_BREAK = re.compile(r"[,;]|\band\b|\bthen\b", re.I)
_NEGATION = frozenset({"not", "n't", "never", "cannot", "unable"})
_CHAIN_DEPS = frozenset({"xcomp", "acomp", "aux", "auxpass"})


def _token(doc: Doc, task: Task) -> Token | None:
    span = doc.char_span(task.lexical_unit.start, task.lexical_unit.end, alignment_mode="expand")
    return span.root if span is not None else None


def _chain(token: Token) -> list[Token]:
    """The token and the verbs it hangs from through xcomp/acomp/aux links ("are able to find")."""
    chain = [token]
    while chain[-1].dep_ in _CHAIN_DEPS and chain[-1].head is not chain[-1]:
        chain.append(chain[-1].head)
    return chain


def _window(doc: Doc, tasks: list[Task], index: int) -> str:
    task = tasks[index]
    token = _token(doc, task)
    start = token.sent.start_char if token is not None else 0
    if index > 0:
        start = max(start, tasks[index - 1].lexical_unit.end)
    return doc.text[start:task.lexical_unit.start] if start <= task.lexical_unit.start else ""


def _condition_cue(chain: list[Token], window: str) -> str | None:
    """The cue that makes the task's clause a condition, lower-cased, or None."""
    for verb in chain:
        for child in verb.children:
            if child.dep_ in ("mark", "advmod") and child.lower_ in CONDITION_CUES:
                return child.lower_
    clause = _CLAUSE_BREAK.split(window)[-1]
    found = _CUE_PHRASE.search(clause)
    return found.group(1).lower() if found else None


def _negated(chain: list[Token], window: str) -> bool:
    if any(child.dep_ == "neg" or child.lower_ in _NEGATION for verb in chain for child in verb.children):
        return True
    clause = _CLAUSE_BREAK.split(window)[-1].lower()
    return bool(re.search(r"\b(not|never|cannot|unable)\b|n't\b", clause))


def baseline_dependencies(doc: Doc, tasks: list[Task]) -> list[str]:
    """One dependency label per task (in the order given) by the rules of the module doc.

    ``tasks`` must be in textual order, with offsets into ``doc.text``.
    """
    labels = ["sequential"] * len(tasks)
    negative: dict[int, bool] = {}  # conditional index -> is its outcome the negative one
    tokens = [_token(doc, t) for t in tasks]
    for i, task in enumerate(tasks):
        window = _window(doc, tasks, i)
        token = tokens[i]
        chain = _chain(token) if token is not None else []
        cue = _condition_cue(chain, window)
        if task.type == "check_state" or (cue is not None and not _FAILURE_CUE.search(window)):
            labels[i] = "conditional"
            negative[i] = cue == "unless" or _negated(chain, window)
        elif _FAILURE_CUE.search(window):
            labels[i] = "dependent_negative"

    def dependent(polarity_negative: bool) -> str:
        return "dependent_negative" if polarity_negative else "dependent_positive"

    # Rule 5: the clause a conditional modifies.
    index_of = {tok.i: i for i, tok in enumerate(tokens) if tok is not None}
    for c, is_negative in negative.items():
        conditional = tokens[c]
        top = _chain(conditional)[-1] if conditional is not None else None
        if top is None or top.dep_ != "advcl":
            continue
        head = index_of.get(top.head.i)
        if head is not None and labels[head] == "sequential":
            labels[head] = dependent(is_negative)

    # Rule 6: later tasks of the same sentence follow the nearest preceding conditional.
    for i, token in enumerate(tokens):
        if labels[i] != "sequential" or token is None:
            continue
        earlier = [c for c in negative if c < i and (other := tokens[c]) is not None and other.sent == token.sent]
        if earlier:
            labels[i] = dependent(negative[max(earlier)])
    return labels
