"""Node names a person can read: "Navigate to kitchen_table", "Pick mug", "Is mug on kitchen_table?"."""

from __future__ import annotations

from collections.abc import Callable

from decomplex_bt.contract.plan import Action, TaskPlan

#: how a place relates to what is found there: "on" a surface, "in" a room or container
Preposition = Callable[[str], str]

_ACTION_TEMPLATES: dict[str, str] = {
    "navigate": "Navigate to {0}",
    "pick": "Pick {0}",
    "place_on": "Place {0} on {1}",
    "place_in": "Place {0} in {1}",
    "open": "Open {0}",
    "close": "Close {0}",
    "switch_on": "Switch on {0}",
    "switch_off": "Switch off {0}",
    "hand_over": "Hand {0} to {1}",
    "search": "Search {1} for {0}",
}


def action_label(action: Action) -> str:
    """A short imperative name for one action."""
    template = _ACTION_TEMPLATES.get(action.name)
    if template is not None and len(action.args) >= template.count("{"):
        return template.format(*action.args)
    if action.name == "check" and len(action.args) == 3:
        return "Check " + _fact(action.args)
    return " ".join([action.name.replace("_", " ").capitalize(), *action.args])


def condition_question(action: Action, preposition: Preposition | None = None) -> str:
    """The question a conditional task asks: "Find pen on table?", "Is coffee hot?"."""
    if action.name == "search" and len(action.args) == 2:
        obj, place = action.args
        return f"Find {obj} {preposition(place) if preposition else 'at'} {place}?"
    if action.name == "check" and len(action.args) == 3:
        obj, relation, value = action.args
        if relation == "holder":
            return f"Does {value} hold {obj}?"
        return f"Is {_fact(action.args)}?"
    return action_label(action) + "?"


def outcome_labels(action: Action) -> tuple[str, str]:
    """Names of the positive and negative outcome tests of a condition action."""
    return ("found", "not found") if action.name == "search" else ("yes", "no")


def task_label(plan: TaskPlan) -> str:
    """The name of a task's sequence: the planner's description, capitalised."""
    text = plan.description.strip() or f"{plan.task_type} {plan.task_id}"
    return text[0].upper() + text[1:]


def _fact(args: tuple[str, ...]) -> str:
    obj, relation, value = args
    if relation in ("on", "in"):
        return f"{obj} {relation} {value}"
    return f"{obj} {value}"  # state / powered / open: "coffee hot", "tv on", "door open"
