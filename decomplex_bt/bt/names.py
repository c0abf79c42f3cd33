"""Node names a person can read: "Navigate to kitchen_table", "Pick mug", "Is mug on kitchen_table?".

The wording of every skill is its row's in :mod:`decomplex_bt.contract.skills`;
this module only adds the fallbacks (an unknown skill, too few arguments) and
the names of tasks.
"""

from __future__ import annotations

from collections.abc import Callable

from decomplex_bt.contract.plan import Action, TaskPlan
from decomplex_bt.contract.skills import SKILLS, Skill

#: how a place relates to what is found there: "on" a surface, "in" a room or container
Preposition = Callable[[str], str]


def _row(action: Action) -> Skill | None:
    """The action's skill row when it has the arguments its wording needs."""
    row = SKILLS.get(action.name)
    return row if row is not None and len(action.args) >= len(row.params) else None


def action_label(action: Action) -> str:
    """A short imperative name for one action."""
    row = _row(action)
    if row is not None:
        return row.label_of(action.args)
    return " ".join([action.name.replace("_", " ").capitalize(), *action.args])


def condition_question(action: Action, preposition: Preposition | None = None) -> str:
    """The question a conditional task asks: "Find pen on table?", "Is coffee hot?"."""
    row = _row(action)
    if row is not None:
        return row.question_of(action.args, preposition)
    return action_label(action) + "?"


def outcome_labels(action: Action) -> tuple[str, str]:
    """Names of the positive and negative outcome tests of a condition action ("found" / "not found")."""
    row = SKILLS.get(action.name)
    return row.outcomes if row is not None else ("yes", "no")


def task_label(plan: TaskPlan) -> str:
    """The name of a task's sequence: the planner's description, capitalised."""
    text = plan.description.strip() or f"{plan.task_type} {plan.task_id}"
    return text[0].upper() + text[1:]
