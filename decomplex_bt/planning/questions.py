"""Questions the robot asks when an instruction does not say enough, and who answers them.

Grounding turns a missing, unknown or ambiguous argument into a
:class:`~decomplex_bt.contract.messages.Question` (a wire type: it is published
to the person over Zenoh); a low-confidence reading becomes a yes/no ``confirm``
question. An :class:`Answerer` replies with text (a candidate's name, a word,
"yes"/"no") or None when nobody answers, which rejects the instruction.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Mapping
from typing import Protocol, TextIO, runtime_checkable

from decomplex_bt.contract.messages import Question

__all__ = ["NO", "YES", "Answerer", "FixedAnswerer", "Policy", "Question", "RefuseAnswerer", "TerminalAnswerer",
           "is_yes"]


@runtime_checkable
class Answerer(Protocol):
    """Anything that can answer a Question: text, or None for no answer (the instruction is rejected)."""

    def answer(self, question: Question) -> str | None: ...


class RefuseAnswerer:
    """The default when nobody can be asked: every question goes unanswered."""

    def answer(self, question: Question) -> str | None:
        return None


Policy = Callable[[Question], "str | None"]


class FixedAnswerer:
    """Answers from a mapping or a policy function; records every question it was asked.

    Mapping keys are tried from the most to the least specific:
    ``(task_id, role)``, ``"task_id:role"``, ``role``, ``kind``; a key missing
    everywhere means no answer.
    """

    def __init__(self, answers: Mapping[object, str | None] | Policy | None = None) -> None:
        self._answers = answers if answers is not None else {}
        self.asked: list[Question] = []

    def answer(self, question: Question) -> str | None:
        self.asked.append(question)
        if callable(self._answers):
            return self._answers(question)
        for key in ((question.task_id, question.role), f"{question.task_id}:{question.role}", question.role, question.kind):
            if key in self._answers:
                return self._answers[key]
        return None


class TerminalAnswerer:
    """Asks a person on a terminal; an empty line or end of input is no answer."""

    def __init__(self, stdin: TextIO | None = None, stdout: TextIO | None = None) -> None:
        self._in = stdin or sys.stdin
        self._out = stdout or sys.stderr  # keep stdout clean for --json

    def answer(self, question: Question) -> str | None:
        print(question.text, file=self._out)
        for i, candidate in enumerate(question.candidates, 1):
            print(f"  {i}. {candidate}", file=self._out)
        hint = "yes/no" if question.kind == "confirm" else ("number or name" if question.candidates else "answer")
        print(f"({hint}, empty to refuse) > ", end="", file=self._out, flush=True)
        line = self._in.readline()
        text = line.strip()
        if not text:
            return None
        if text.isdigit() and question.candidates and 1 <= int(text) <= len(question.candidates):
            return question.candidates[int(text) - 1]
        return text


YES = frozenset({"y", "yes", "yeah", "yep", "sure", "ok", "okay", "correct", "right", "please do", "do it"})
NO = frozenset({"n", "no", "nope", "don't", "do not", "cancel", "stop", "wrong"})


def is_yes(answer: str | None) -> bool | None:
    """True for a yes, False for a no, None when the answer is neither."""
    if answer is None:
        return None
    text = answer.strip().lower().rstrip(".!")
    if text in YES:
        return True
    if text in NO:
        return False
    return None
