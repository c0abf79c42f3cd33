"""Yes/no confirmation of readings the interpreter is unsure of, asked before planning.

A task whose type or dependency label has a marginal probability below the
threshold is read back in plain words ("Should I bring the pen to you only
if I find the pen on the desk?"). A "no" rejects the instruction, and so
does silence: the robot does not act on a guess.

A spelling correction (:class:`~decomplex_bt.contract.interpretation.Correction`)
whose confidence is below :data:`SPELLING_CONFIRM_THRESHOLD` is asked about the
same way ("Did you mean 'bring' (you wrote 'brng')?"): yes keeps it, no or
silence rejects the instruction, naming the word.
"""

from __future__ import annotations

from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.contract.interpretation import Correction, Interpretation, Task
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.planning.grounding import GroundedTask
from decomplex_bt.planning.questions import Answerer, Question, is_yes
from decomplex_bt.planning.wording import outcome_phrase, task_phrase

SPELLING_CONFIRM_THRESHOLD = 0.5
"""Spelling corrections less confident than this are confirmed with the user before planning."""

SPELLING_ROLE = "spelling"
"""The ``role`` of a spelling question (an Answerer can answer them all by this key)."""

#: the conditional a task depends on, and the outcome (True = positive) its branch needs
Parent = tuple[GroundedTask, bool]


def needs_confirmation(task: Task, threshold: float) -> bool:
    """True when the task's type or dependency confidence is below ``threshold``."""
    confidence = task.confidence or {}
    return min(float(confidence.get("type", 1.0)), float(confidence.get("dependency", 1.0))) < threshold


def confirmation_text(world: WorldModel, gt: GroundedTask, parent: Parent | None, conditional: bool) -> str:
    """The question that reads the task and its dependency back to the user."""
    what = task_phrase(world, gt.type, gt.roles, "robot")
    if parent is not None:
        cond, positive = parent
        return f"Should I {what} only if {outcome_phrase(world, cond.type, cond.roles, positive)}?"
    if conditional:
        return f"Should I {what} first and let the result decide what I do next?"
    return f"Should I {what}?"


def confirm(answerer: Answerer, world: WorldModel, gt: GroundedTask, parent: Parent | None, conditional: bool) -> None:
    """Ask; return on yes, raise GroundingError on no or no answer."""
    text = confirmation_text(world, gt, parent, conditional)
    role = "type" if float(gt.task.confidence.get("type", 1.0)) <= float(gt.task.confidence.get("dependency", 1.0)) else "dependency"
    answer = answerer.answer(Question(gt.id, role, "confirm", text, ["yes", "no"]))
    verdict = is_yes(answer)
    if verdict is True:
        return
    if verdict is False:
        raise GroundingError(f'rejected: you answered no to "{text}" (task {gt.id}); please rephrase the instruction')
    heard = "no answer" if answer is None else f'"{answer}" is neither yes nor no'
    raise GroundingError(f'not confirmed: "{text}" — {heard} (task {gt.id}); the instruction was not carried out')


def spelling_text(correction: Correction) -> str:
    """The question that checks one correction with the user."""
    return f"Did you mean '{correction.corrected}' (you wrote '{correction.original}')?"


def _task_at(interpretation: Interpretation, correction: Correction) -> str:
    """The id of the task whose word or argument holds the correction ("" when none does)."""
    at = correction.corrected_start
    for task in interpretation.tasks:
        spans = [(task.lexical_unit.start, task.lexical_unit.end)] + [(a.start, a.end) for a in task.arguments]
        if any(start <= at < end for start, end in spans):
            return task.id
    return ""


def confirm_spelling(answerer: Answerer, interpretation: Interpretation, threshold: float = SPELLING_CONFIRM_THRESHOLD) -> None:
    """Ask about every correction below ``threshold``; return when all are confirmed, else GroundingError."""
    for correction in interpretation.corrections:
        if correction.confidence >= threshold:
            continue
        text = spelling_text(correction)
        answer = answerer.answer(Question(_task_at(interpretation, correction), SPELLING_ROLE, "confirm", text, ["yes", "no"]))
        verdict = is_yes(answer)
        if verdict is True:
            continue
        wrote = f"'{correction.original}' (at character {correction.start})"
        if verdict is False:
            raise GroundingError(f"rejected: I do not know the word {wrote} and it is not '{correction.corrected}'; "
                                 "please check its spelling and say the instruction again")
        heard = "no answer" if answer is None else f'"{answer}" is neither yes nor no'
        raise GroundingError(f'not confirmed: "{text}" — {heard}; I do not know the word {wrote}, '
                             "so the instruction was not carried out")
