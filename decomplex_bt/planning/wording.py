"""Plain-English phrases for entities and grounded tasks (questions, descriptions, errors).

``speaker`` is who talks: ``"robot"`` addresses the user as "you" (questions),
``"user"`` quotes the instruction back as the user would say it, "me"
(descriptions, error messages).
"""

from __future__ import annotations

from decomplex_bt.contract.extensions import TASK_TYPE_SPECS
from decomplex_bt.contract.world import WorldModel


def human(name: str) -> str:
    """An entity name as words: ``kitchen_table`` → "kitchen table"."""
    return name.replace("_", " ")


def entity(world: WorldModel, name: str, speaker: str = "user") -> str:
    """"the red mug", "Anna", "me"/"you" for the user."""
    if name == "user":
        return "me" if speaker == "user" else "you"
    if name in world.people:
        return name.capitalize()
    return f"the {human(name)}"


def preposition(world: WorldModel, place: str) -> str:
    """"on" for a surface, "in" for a container or room, "to" for a person."""
    if place in world.people:
        return "to"
    p = world.places.get(place)
    return "on" if p is not None and p.surface else "in"


def described(world: WorldModel, name: str, state: dict | None = None) -> str:
    """An entity with where it is, to tell candidates apart: "the mug on the kitchen table"."""
    if name in world.objects:
        where = None
        if state is not None:
            entry = state["objects"].get(name, {})
            where = entry.get("on") or entry.get("in")
            holder = entry.get("holder")
            if holder == "robot":
                return f"the {human(name)} I am holding"
            if holder:
                return f"the {human(name)} {entity(world, holder, 'robot')} {'have' if holder == 'user' else 'has'}"
        where = where or world.location_of(name)
        return f"the {human(name)} {preposition(world, where)} the {human(where)}"
    room = world.places[name].room if name in world.places else None
    if room and room not in name:
        return f"the {human(name)} in the {human(room)}"
    return entity(world, name)


def task_phrase(world: WorldModel, task_type: str, roles: dict[str, str], speaker: str = "user") -> str:
    """What a grounded task does, as a verb phrase: "bring the mug to me"."""
    def e(role: str) -> str:
        return entity(world, roles[role], speaker) if role in roles else "something"

    def at(role: str) -> str:
        if role not in roles:
            return ""
        return f" {preposition(world, roles[role])} {entity(world, roles[role], speaker)}"

    spec = TASK_TYPE_SPECS.get(task_type)
    if spec is not None:  # an extension's type: its phrase, "pour water into the glass for me"
        return spec.describe({r: (e(r) if kind != "word" else roles[r]) for r, kind in spec.roles.items() if r in roles})
    theme = e("theme")
    if task_type == "motion":
        return f"go to {e('goal')}" if "goal" in roles else "move on (the next task says where)"
    if task_type == "bringing":
        to = roles.get("beneficiary") or roles.get("goal")
        return f"bring {theme}" + (f" to {entity(world, to, speaker)}" if to else "")
    if task_type == "taking":
        return f"take {theme}" + (f" from {e('source')}" if "source" in roles else "")
    if task_type == "placing":
        return f"put {theme}{at('goal')}"
    if task_type == "searching":
        return f"look for {theme}{at('location')}"
    if task_type == "check_state":
        return f"check whether {condition_phrase(world, roles, True, speaker)}"
    if task_type == "switching":
        return f"switch {theme} {roles.get('state', 'on')}"
    if task_type == "opening":
        return f"open {theme}"
    if task_type == "closing":
        return f"close {theme}"
    return f"{task_type} {theme}"


def condition_phrase(world: WorldModel, roles: dict[str, str], positive: bool, speaker: str = "robot") -> str:
    """The fact a check_state task tests: "the coffee is hot" / "the coffee is not hot"."""
    theme = entity(world, roles["theme"], speaker) if "theme" in roles else "it"
    verb = "is" if positive else "is not"
    if "location" in roles and "state" not in roles:
        return f"{theme} {verb} {preposition(world, roles['location'])} {entity(world, roles['location'], speaker)}"
    return f"{theme} {verb} {roles.get('state', 'as expected')}"


def outcome_phrase(world: WorldModel, task_type: str, roles: dict[str, str], positive: bool) -> str:
    """The outcome of a conditional task, as a clause after "if": "I find the pen on the desk"."""
    if task_type == "searching":
        found = "find" if positive else "do not find"
        theme = entity(world, roles["theme"], "robot") if "theme" in roles else "it"
        where = ""
        if "location" in roles:
            where = f" {preposition(world, roles['location'])} {entity(world, roles['location'], 'robot')}"
        return f"I {found} {theme}{where}"
    if task_type == "check_state":
        return condition_phrase(world, roles, positive, "robot")
    done = "manage to" if positive else "cannot"
    return f"I {done} {task_phrase(world, task_type, roles, 'robot')}"
