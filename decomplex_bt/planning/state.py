"""The symbolic state planning reasons over, and what each skill does to it.

The state is the ``final_state`` form of the run report (docs/run-report.md): ``robot`` (``at``,
``holding``), ``objects`` (``on`` / ``in`` / ``holder``, ``powered``) and
``places`` (``open``). Two keys are added for planning only: an object whose
place is unknown (it was not found where it was believed to be) has no
``on``/``in``/``holder`` and lists the places ruled out under ``not_at``; a
container the robot opened only to reach or look into something has
``opened_by_robot`` until it is closed again (leave things as found).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from decomplex_bt.contract.plan import Action
from decomplex_bt.contract.skills import SKILLS, EffectKind
from decomplex_bt.contract.world import WorldModel

State = dict[str, Any]

_WHERE = ("on", "in", "holder")

#: where the robot is when it depends on the branch taken: no world name can be this (world
#: names have no hyphens), and the next task's plan starts with a navigate
SOMEWHERE = "robot-somewhere"


def copy_state(state: State) -> State:
    """A copy that can be changed independently (branches of a conditional evolve apart).

    Entries are shared until changed: every change below replaces the entry it
    touches, so copying stays cheap in a world with hundreds of objects.
    """
    return {
        "robot": dict(state["robot"]),
        "objects": dict(state["objects"]),
        "places": dict(state["places"]),
    }


def after_either(then_end: State, else_end: State) -> State:
    """The state the tasks after a conditional are planned from.

    The then-branch's end state (the outcome the speaker expects), except
    that the robot's place is :data:`SOMEWHERE` when the branches end in
    different places, so the next plan begins by moving and runs after either.
    """
    merged = copy_state(then_end)
    if then_end["robot"]["at"] != else_end["robot"]["at"]:
        merged["robot"]["at"] = SOMEWHERE
    return merged


def same_beliefs(a: State, b: State) -> bool:
    """Whether two states agree on everything planning uses (ruled-out places aside)."""
    def core(s: State) -> tuple:
        objects = {k: {f: v for f, v in e.items() if f != "not_at"} for k, e in s["objects"].items()}
        return s["robot"], objects, s["places"]

    return core(a) == core(b)


def _entry(state: State, section: str, name: str) -> dict[str, Any]:
    """A fresh copy of one entry, installed in the state, to change."""
    entry = dict(state[section].get(name, {}))
    state[section][name] = entry
    return entry


def location(state: State, obj: str) -> tuple[str, str] | None:
    """``("on"|"in"|"holder", where)`` for an object in the state, None if unknown."""
    entry = state["objects"].get(obj, {})
    for key in _WHERE:
        if entry.get(key):
            return key, entry[key]
    return None


def place_of(state: State, obj: str) -> str | None:
    """The place an object is on or in (None when held or unknown)."""
    where = location(state, obj)
    return where[1] if where and where[0] != "holder" else None


def is_open(state: State, world: WorldModel, place: str) -> bool:
    """Whether an openable place is open in the state (non-openable places count as open)."""
    p = world.places[place]
    if not p.openable:
        return True
    return bool(state["places"].get(place, {}).get("open", p.open))


def put(state: State, world: WorldModel, obj: str, place: str) -> None:
    """Set an object's place: ``on`` a surface, ``in`` a container or a room."""
    entry = _entry(state, "objects", obj)
    for key in _WHERE:
        entry.pop(key, None)
    entry.pop("not_at", None)
    p = world.places[place]
    entry["on" if p.surface else "in"] = place


def give(state: State, obj: str, holder: str) -> None:
    """An object is now held by ``holder`` (``robot`` or a person)."""
    entry = _entry(state, "objects", obj)
    for key in _WHERE:
        entry.pop(key, None)
    entry.pop("not_at", None)
    entry["holder"] = holder


def rule_out(state: State, obj: str, place: str) -> None:
    """The object is believed not to be at ``place``: if that was its place, it is now unknown."""
    entry = _entry(state, "objects", obj)
    if entry.get("on") == place or entry.get("in") == place:
        entry.pop("on", None)
        entry.pop("in", None)
    entry["not_at"] = [*[p for p in entry.get("not_at", []) if p != place], place]


def set_open(state: State, place: str, value: bool) -> None:
    """An openable place is now open (True) or closed (which also ends :func:`opened_by_robot`)."""
    entry = _entry(state, "places", place)
    entry["open"] = value
    if not value:
        entry.pop(OPENED_BY_ROBOT, None)


#: the planning-only mark of a container the robot opened to reach or look into something
OPENED_BY_ROBOT = "opened_by_robot"


def opened_by_robot(state: State) -> list[str]:
    """The containers the robot opened only to reach or look into something, still open."""
    return sorted(name for name, entry in state["places"].items() if entry.get(OPENED_BY_ROBOT))


def mark_opened(state: State, place: str, value: bool) -> None:
    """Mark (True) or unmark an open container as opened by the robot for its own needs."""
    entry = _entry(state, "places", place)
    if value:
        entry[OPENED_BY_ROBOT] = True
    else:
        entry.pop(OPENED_BY_ROBOT, None)


def set_powered(state: State, obj: str, value: bool) -> None:
    """A switchable object is now powered (True) or not."""
    _entry(state, "objects", obj)["powered"] = value


def _move(state: State, world: WorldModel, args: tuple[str, ...], value: bool | None) -> None:
    state["robot"]["at"] = args[0]


def _leave(state: State, world: WorldModel, args: tuple[str, ...], value: bool | None) -> None:
    state["robot"]["at"] = SOMEWHERE


def _take(state: State, world: WorldModel, args: tuple[str, ...], value: bool | None) -> None:
    give(state, args[0], "robot")
    state["robot"]["holding"] = args[0]


def _put_down(state: State, world: WorldModel, args: tuple[str, ...], value: bool | None) -> None:
    put(state, world, args[0], args[1])
    state["robot"]["holding"] = None


def _hand(state: State, world: WorldModel, args: tuple[str, ...], value: bool | None) -> None:
    give(state, args[0], args[1])
    state["robot"]["holding"] = None


def _open(state: State, world: WorldModel, args: tuple[str, ...], value: bool | None) -> None:
    set_open(state, args[0], bool(value))


def _power(state: State, world: WorldModel, args: tuple[str, ...], value: bool | None) -> None:
    set_powered(state, args[0], bool(value))


#: how each kind of symbolic effect of the skill table changes the state
EFFECTS: dict[EffectKind, Callable[[State, WorldModel, tuple[str, ...], bool | None], None]] = {
    EffectKind.MOVE: _move,
    EffectKind.TAKE: _take,
    EffectKind.PUT: _put_down,
    EffectKind.GIVE: _hand,
    EffectKind.OPEN: _open,
    EffectKind.POWER: _power,
    EffectKind.LEAVE: _leave,
}


def apply_action(state: State, world: WorldModel, action: Action) -> State:
    """The state after a skill succeeds: its row's effects (search and check have none: their outcome does).

    An action that is not in the skill table changes nothing.
    """
    new = copy_state(state)
    row = SKILLS.get(action.name)
    if row is None:
        return new
    bound = row.bind(action.args)
    for effect in row.effects:
        EFFECTS[effect.kind](new, world, tuple(bound[name] for name in effect.args), effect.value)
    return new
