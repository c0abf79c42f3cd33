"""Yes/no confirmation of readings the interpreter is unsure of, asked before planning.

A task whose type or dependency label has a marginal probability below the
threshold is read back in plain words ("Should I bring the pen to you only
if I find the pen on the desk?"). A "no" rejects the instruction, and so
does silence: the robot does not act on a guess.
"""

from __future__ import annotations

from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.contract.interpretation import Task
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.planning.grounding import GroundedTask
from decomplex_bt.planning.questions import Answerer, Question, is_yes
from decomplex_bt.planning.wording import outcome_phrase, task_phrase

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
