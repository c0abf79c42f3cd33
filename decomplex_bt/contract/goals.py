"""What a task is meant to achieve in the world, and whether the world says it did.

A task's :class:`Goal` is a list of :class:`GoalCondition` that must all
hold after the task ran (bringing: the beneficiary holds the object, or the
object is on/in the goal; placing: on/in the goal; taking: the robot holds
it; searching: the object was seen where the robot looked; switching,
opening and closing: the appliance's or the container's state; motion: the
robot is there). The planner derives it from the task's type and grounded
arguments (:mod:`decomplex_bt.planning.goals`); it travels in the
ExecutionPlan JSON as each task's ``goal`` (docs/run-report.md).

:func:`check_goal` is the one place that decides whether a goal holds in the
world's reported state (:class:`~decomplex_bt.contract.world_state.WorldState`),
and says why not ("the milk was not found in the kitchen", "the fridge is
still open"). :class:`TaskOutcome` is its verdict for one task, as the run
report, the terminal status and the recording carry it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from decomplex_bt.contract.motion import moved_failure, moved_words
from decomplex_bt.contract.world_state import WorldState

ROBOT_AT, HOLDER, ON, IN, POWERED, OPEN, SEEN = "robot_at", "holder", "on", "in", "powered", "open", "seen"
MOVED, STATE = "moved", "state"

GOAL_KINDS: tuple[str, ...] = (ROBOT_AT, HOLDER, ON, IN, POWERED, OPEN, SEEN, MOVED, STATE)
"""What a goal condition can ask: the robot at a place; an object held by someone (``robot`` for the robot),
on or in a place; an appliance powered (``value`` true/false); a place open (true/false); an object seen at a place;
the robot moved from where the task began by ``value`` = [forward m, left m, turned degrees] (a relative motion);
an object is in the state ``value`` ("full": an extension's state change, from the world's ``states`` of the object)."""


@dataclass(frozen=True)
class GoalCondition:
    """One fact a task's goal asks of the world: ``kind`` of ``subject`` is ``value``.

    ``robot_at``: subject is the place (value None); ``holder``/``on``/``in``/``seen``:
    subject is the object, value the person or place; ``powered``/``open``: value is a bool;
    ``moved``: subject is ``robot``, value (forward m, left m, turned degrees) in the frame the task began in.
    """

    kind: str
    subject: str
    value: str | bool | tuple[float, ...] | None = None
    preposition: str | None = None  # "on" / "in" a place, for the words only ("not found in the kitchen")

    def __post_init__(self) -> None:
        if self.kind not in GOAL_KINDS:
            raise ValueError(f"{self.kind!r} is not a goal condition (one of {', '.join(GOAL_KINDS)})")

    def to_dict(self) -> dict[str, Any]:
        """``{"kind", "subject", "value"}`` (value left out when None)."""
        d: dict[str, Any] = {"kind": self.kind, "subject": self.subject}
        if self.value is not None:
            d["value"] = list(self.value) if isinstance(self.value, tuple) else self.value
        if self.preposition is not None:
            d["preposition"] = self.preposition
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> GoalCondition:
        """A condition from its JSON (ValueError for an unknown kind)."""
        value = d.get("value")
        return cls(str(d["kind"]), str(d["subject"]), tuple(float(v) for v in value) if isinstance(value, list) else value,
                   d.get("preposition"))


@dataclass(frozen=True)
class Goal:
    """What one task must leave true in the world: every condition (none: nothing to check)."""

    conditions: tuple[GoalCondition, ...] = ()

    def __bool__(self) -> bool:
        return bool(self.conditions)

    def to_list(self) -> list[dict[str, Any]]:
        """The goal's JSON: a list of conditions."""
        return [c.to_dict() for c in self.conditions]

    @classmethod
    def from_list(cls, items: Sequence[Mapping[str, Any]] | None) -> Goal:
        """A goal from its JSON list (None or empty: no conditions)."""
        return cls(tuple(GoalCondition.from_dict(d) for d in items or ()))


@dataclass(frozen=True)
class Search:
    """What one search saw: the object, the place looked at, and whether it was found there."""

    object: str
    place: str
    found: bool


@dataclass(frozen=True)
class TaskOutcome:
    """Whether one task that ran reached its goal, and why (not); ``task`` is its id."""

    task: str
    achieved: bool
    reason: str
    description: str = ""

    def to_dict(self) -> dict[str, Any]:
        """``{"task", "description", "achieved", "reason"}``: one entry of the run's ``tasks``."""
        return {"task": self.task, "description": self.description, "achieved": self.achieved, "reason": self.reason}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> TaskOutcome:
        """A task outcome from its JSON."""
        return cls(str(d["task"]), bool(d["achieved"]), str(d.get("reason", "")), str(d.get("description", "")))


@dataclass
class _Words:
    """Entity names as a person reads them, from what the state knows about each name."""

    state: WorldState
    people: frozenset[str] = field(default_factory=frozenset)

    def name(self, entity: str | None) -> str:
        if entity is None:
            return "nowhere"
        if entity == "user":
            return "you"
        if entity == "robot":
            return "the robot"
        if entity in self.people:
            return entity.replace("_", " ").capitalize()
        return f"the {entity.replace('_', ' ')}"

    def where(self, obj: str) -> str:
        """Where the state says ``obj`` is: "on the shelf", "with you", "held by the robot"."""
        entry = self.state.objects.get(obj)
        if entry is None or entry.relation is None:
            return "the world does not report where it is"
        if entry.relation == HOLDER:
            return "the robot holds it" if entry.place == "robot" else f"it is with {self.name(entry.place)}"
        return f"it is {entry.relation} {self.name(entry.place)}"


def _people(state: WorldState) -> frozenset[str]:
    """Holders that are neither the robot nor a place: people."""
    holders = {o.place for o in state.objects.values() if o.relation == HOLDER and o.place}
    return frozenset(h for h in holders if h not in ("robot", "user") and h not in state.places)


def condition_failure(condition: GoalCondition, state: WorldState, searches: Sequence[Search] = (),
                      start: WorldState | None = None) -> str | None:
    """None when ``condition`` holds in ``state``, else why not, in words.

    ``seen`` is decided by what the robot saw (``searches``, in the order
    they ran: the last one of the object counts), not by where the world
    has the object: a thing the robot did not see was not found. ``moved``
    compares the robot's pose in ``state`` with its pose in ``start``, the
    state when the task began.
    """
    words = _Words(state, _people(state))
    kind, subject, value = condition.kind, condition.subject, condition.value
    thing = words.name(subject)
    if kind == MOVED:
        return moved_failure(value if isinstance(value, tuple) else (0.0, 0.0, 0.0),
                             start.robot.pose if start is not None else None, state.robot.pose)
    if kind == STATE:
        entry = state.objects.get(subject)
        if entry is None:
            return f"the world does not report {thing}"
        states = entry.extra.get("states")
        states = [str(v) for v in states] if isinstance(states, list) else []
        if value in states:
            return None
        return f"{thing} is not {value} ({'it is ' + ', '.join(states) if states else 'the world reports no state of it'})"
    if kind == ROBOT_AT:
        at = state.robot.at
        return None if at == subject else f"the robot is at {words.name(at)}, not at {thing}"
    if kind == SEEN:
        looked = [s for s in searches if s.object == subject]
        if looked and looked[-1].found:
            return None
        places = list(dict.fromkeys(s.place for s in looked)) or [str(value)]
        spots = [f"{condition.preposition if p == value and condition.preposition else 'at'} {words.name(p)}"
                 for p in places]
        return f"{thing} was not found {' or '.join(spots)}"
    if kind in (POWERED, OPEN):
        now = (state.objects[subject].powered if kind == POWERED and subject in state.objects
               else state.places[subject].open if kind == OPEN and subject in state.places else None)
        if now is None:
            return f"the world does not report whether {thing} is {_state_word(kind, bool(value))}"
        return None if now == bool(value) else f"{thing} is still {_state_word(kind, now)}"
    entry = state.objects.get(subject)
    if kind == HOLDER:
        held = entry is not None and entry.relation == HOLDER and entry.place == value
        if held or (value == "robot" and state.robot.holding == subject):
            return None
        if value == "robot":
            return f"the robot is not holding {thing} ({words.where(subject)})"
        who = words.name(str(value))
        return f"{who} {'do' if value == 'user' else 'does'} not have {thing} ({words.where(subject)})"
    # on / in: the place is what counts (the world says "in" a container, "on" a surface)
    if entry is not None and entry.relation in (ON, IN) and entry.place == value:
        return None
    return f"{thing} is not {kind} {words.name(str(value))} ({words.where(subject)})"


def check_goal(goal: Goal, state: WorldState, searches: Sequence[Search] = (),
               start: WorldState | None = None) -> tuple[bool, str]:
    """Whether every condition of ``goal`` holds in ``state``, and the reason (what is not so, or what is).

    ``start`` is the state when the task began (what a ``moved`` condition compares with).
    """
    failures = [why for c in goal.conditions if (why := condition_failure(c, state, searches, start)) is not None]
    if failures:
        return False, "; ".join(failures)
    return True, "; ".join(_achieved(c, _Words(state, _people(state))) for c in goal.conditions) or "nothing to check"


def _state_word(kind: str, value: bool) -> str:
    if kind == POWERED:
        return "on" if value else "off"
    return "open" if value else "closed"


def _achieved(c: GoalCondition, words: _Words) -> str:
    thing = words.name(c.subject)
    if c.kind == MOVED and isinstance(c.value, tuple):
        return f"the robot {moved_words(c.value)}"
    if c.kind == STATE:
        return f"{thing} is {c.value}"
    if c.kind == ROBOT_AT:
        return f"the robot is at {thing}"
    if c.kind == SEEN:
        return f"{thing} was found ({words.where(c.subject)})"
    if c.kind in (POWERED, OPEN):
        return f"{thing} is {_state_word(c.kind, bool(c.value))}"
    if c.kind == HOLDER:
        return "the robot holds " + thing if c.value == "robot" else f"{words.name(str(c.value))} {'have' if c.value == 'user' else 'has'} {thing}"
    return f"{thing} is {c.kind} {words.name(str(c.value))}"
