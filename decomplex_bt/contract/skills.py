"""The robot's skills, each written once: the table every package reads, and the skill protocol's messages.

One :class:`Skill` row says everything the rest of decomplex_bt needs to know
about a skill: its parameters, which parameters of its PDDL operator are its
arguments, whether its reply carries an outcome (a condition: ``search``,
``check``), how a behaviour tree and a log word it, and what it does to the
planner's symbolic state. The PDDL domain (``planning/domain.pddl``) stays the
source of the operators' preconditions; a test checks that file against this
table. The world registers one simulation function per row and refuses to
start without one for every row.

Adding a skill is one row here, one operator in the PDDL domain and one
simulation function in :mod:`decomplex_bt.world.skills`. A test or a plug-in
adds rows for a while with :meth:`SkillTable.extend`.

The second half of the module is the wire: :class:`SkillRequest`,
:class:`SkillReply` and :class:`SkillCancel` (the JSON on
``PREFIX/world/skill/<skill>`` and ``PREFIX/world/cancel``, see
docs/skills.md and docs/zenoh.md), and the :class:`SkillClient` protocol
behaviours talk to instead of a transport.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator, Mapping, Set
from contextlib import contextmanager
from dataclasses import dataclass
from enum import StrEnum
from typing import Any, Protocol

from decomplex_bt.contract.errors import DecomplexError
from decomplex_bt.contract.keys import RobotKeys

# ---------------------------------------------------------------------------- the rows


@dataclass(frozen=True)
class Param:
    """One argument of a skill: its name (used in wording and messages) and its type.

    Types of PDDL arguments are the domain's types (``place``, ``item``,
    ``person``); a ``word`` is free text (check's relation and value, a
    direction); a ``number`` is a decimal in the unit the skill's summary
    names (drive's metres, turn's degrees).
    """

    name: str
    type: str


class EffectKind(StrEnum):
    """What a successful skill changes in the planner's symbolic state (planning/state.py interprets it)."""

    MOVE = "move"  # the robot is now at ``args[0]``
    TAKE = "take"  # the robot now holds ``args[0]``
    PUT = "put"  # the held ``args[0]`` is now on / in ``args[1]``, the gripper is empty
    GIVE = "give"  # the held ``args[0]`` is now held by the person ``args[1]``, the gripper is empty
    OPEN = "open"  # the place ``args[0]`` is now open (value True) or closed (False)
    POWER = "power"  # the appliance ``args[0]`` is now powered (value True) or not (False)
    LEAVE = "leave"  # the robot has moved off the place it was at: it is at no named place


@dataclass(frozen=True)
class Effect:
    """One symbolic effect: a kind, the skill parameters it applies to (by name) and a truth value."""

    kind: EffectKind
    args: tuple[str, ...]
    value: bool | None = None


@dataclass(frozen=True)
class Wording:
    """How a tree node or a log names a skill call, optionally only when an argument has given values.

    Templates use the parameter names (``"Place {object} on {surface}"``) and
    ``{at_<param>}``, the preposition before that place ("on" a surface, "in" a
    room or container, "at" when no world is known).
    """

    label: str
    question: str | None = None
    when: tuple[str, tuple[str, ...]] | None = None  # (parameter name, the values it applies to)


class _Words(dict[str, str]):
    """Template fields: the arguments by name, and ``at_<param>`` prepositions computed on demand."""

    def __init__(self, values: Mapping[str, str], preposition: Callable[[str], str] | None) -> None:
        super().__init__(values)
        self.preposition = preposition

    def __missing__(self, key: str) -> str:
        if key.startswith("at_") and key[3:] in self:
            return self.preposition(self[key[3:]]) if self.preposition else "at"
        raise KeyError(key)


@dataclass(frozen=True)
class Skill:
    """One robot skill (a row of the table).

    ``pddl_args`` are the positions, among its PDDL operator's parameters,
    of the skill's arguments (the others only tie the robot's place in); None
    for a skill that is not a PDDL operator (``check``, ``drive``, ``turn``:
    the planner builds them from a task, never searches for them). ``condition`` skills reply with an
    outcome; ``outcomes`` name its positive and negative value in trees.
    ``effects`` are what success changes in the planner's state (a
    condition's change comes from its outcome, not from here).
    """

    name: str
    params: tuple[Param, ...]
    summary: str
    pddl_args: tuple[int, ...] | None
    label: str
    question: str | None = None
    condition: bool = False
    outcomes: tuple[str, str] = ("yes", "no")
    effects: tuple[Effect, ...] = ()
    variants: tuple[Wording, ...] = ()

    @property
    def param_names(self) -> tuple[str, ...]:
        """The names of the parameters, in argument order."""
        return tuple(p.name for p in self.params)

    def bind(self, args: tuple[str, ...] | list[str]) -> dict[str, str]:
        """The arguments by parameter name (extra arguments are dropped, missing ones absent)."""
        return dict(zip(self.param_names, args))

    def wording(self, args: tuple[str, ...] | list[str]) -> Wording:
        """The wording that applies to these arguments: the first matching variant, else the default."""
        bound = self.bind(args)
        for variant in self.variants:
            if variant.when is None or bound.get(variant.when[0]) in variant.when[1]:
                return variant
        return Wording(self.label, self.question)

    def label_of(self, args: tuple[str, ...] | list[str], preposition: Callable[[str], str] | None = None) -> str:
        """The node label of a call with ``args`` ("Pick mug", "Search desk for pen")."""
        return self.wording(args).label.format_map(_Words(self.bind(args), preposition))

    def question_of(self, args: tuple[str, ...] | list[str], preposition: Callable[[str], str] | None = None) -> str:
        """The question a call asks ("Find pen on desk?"); the label with a question mark when it has none."""
        wording = self.wording(args)
        words = _Words(self.bind(args), preposition)
        if wording.question is None:
            return wording.label.format_map(words) + "?"
        return wording.question.format_map(words)


def _move(place: str) -> Effect:
    return Effect(EffectKind.MOVE, (place,))


def _take(obj: str) -> Effect:
    return Effect(EffectKind.TAKE, (obj,))


def _put(obj: str, place: str) -> Effect:
    return Effect(EffectKind.PUT, (obj, place))


def _give(obj: str, person: str) -> Effect:
    return Effect(EffectKind.GIVE, (obj, person))


def _open(place: str, value: bool) -> Effect:
    return Effect(EffectKind.OPEN, (place,), value)


def _power(appliance: str, value: bool) -> Effect:
    return Effect(EffectKind.POWER, (appliance,), value)


_LEAVE = Effect(EffectKind.LEAVE, ())


_OBJECT = Param("object", "item")

BUILTIN_SKILLS: tuple[Skill, ...] = (
    Skill("navigate", (Param("place", "place"),), "drive to a room, a piece of furniture, an appliance or a person",
          pddl_args=(1,), label="Navigate to {place}", effects=(_move("place"),)),
    Skill("pick", (_OBJECT, Param("place", "place")), "take an object from a place into the gripper",
          pddl_args=(0, 1), label="Pick {object}", effects=(_take("object"),)),
    Skill("place_on", (_OBJECT, Param("surface", "place")), "put the held object on a surface",
          pddl_args=(0, 1), label="Place {object} on {surface}", effects=(_put("object", "surface"),)),
    Skill("place_in", (_OBJECT, Param("container", "place")), "put the held object into an open container",
          pddl_args=(0, 1), label="Place {object} in {container}", effects=(_put("object", "container"),)),
    Skill("open", (Param("container", "place"),), "open a door or pull out a drawer",
          pddl_args=(0,), label="Open {container}", effects=(_open("container", True),)),
    Skill("close", (Param("container", "place"),), "shut a door or push in a drawer",
          pddl_args=(0,), label="Close {container}", effects=(_open("container", False),)),
    Skill("switch_on", (Param("appliance", "item"),), "power an appliance on",
          pddl_args=(0,), label="Switch on {appliance}", effects=(_power("appliance", True),)),
    Skill("switch_off", (Param("appliance", "item"),), "power an appliance off",
          pddl_args=(0,), label="Switch off {appliance}", effects=(_power("appliance", False),)),
    Skill("hand_over", (_OBJECT, Param("person", "person")), "give the held object to a person",
          pddl_args=(0, 1), label="Hand {object} to {person}", effects=(_give("object", "person"),)),
    Skill("search", (_OBJECT, Param("place", "place")), "look for an object at a place; the outcome says if it is there",
          pddl_args=(0, 1), label="Search {place} for {object}", question="Find {object} {at_place} {place}?",
          condition=True, outcomes=("found", "not found")),
    Skill("check", (_OBJECT, Param("relation", "word"), Param("value", "word")),
          "answer a fact about an object or a place at once; the outcome says if it holds",
          pddl_args=None, label="Check {object} {value}", question="Is {object} {value}?", condition=True,
          variants=(Wording("Check {object} {relation} {value}", "Is {object} {relation} {value}?",
                            when=("relation", ("on", "in"))),
                    Wording("Check {object} {value}", "Does {value} hold {object}?", when=("relation", ("holder",))))),
    Skill("drive", (Param("distance", "number"), Param("direction", "word")),
          "drive straight from where the robot stands: distance in metres, direction forward or back",
          pddl_args=None, label="Drive {distance} m {direction}", effects=(_LEAVE,)),
    Skill("turn", (Param("angle", "number"), Param("direction", "word")),
          "turn on the spot: angle in degrees, direction left (counter-clockwise) or right",
          pddl_args=None, label="Turn {angle} degrees {direction}"),
)


# ---------------------------------------------------------------------------- the table


class UnknownSkill(DecomplexError, KeyError):
    """A skill name that is not in the table."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0]) if self.args else ""


class _ConditionNames(Set[str]):
    """The names of the condition skills, read from the table at every use (so extensions count)."""

    def __init__(self, table: SkillTable) -> None:
        self._table = table

    def __contains__(self, name: object) -> bool:
        row = self._table.get(name) if isinstance(name, str) else None
        return row is not None and row.condition

    def __iter__(self) -> Iterator[str]:
        return iter([s.name for s in self._table.values() if s.condition])

    def __len__(self) -> int:
        return sum(1 for s in self._table.values() if s.condition)

    def __repr__(self) -> str:
        return f"{{{', '.join(map(repr, self))}}}"


class SkillTable(Mapping[str, Skill]):
    """The skills by name, in table order; :meth:`extend` adds rows for the duration of a ``with``."""

    def __init__(self, rows: tuple[Skill, ...]) -> None:
        self._rows: dict[str, Skill] = {}
        self._lock = threading.Lock()
        self._add(rows)
        self.conditions: Set[str] = _ConditionNames(self)

    def _add(self, rows: tuple[Skill, ...]) -> None:
        for row in rows:
            if row.name in self._rows:
                raise DecomplexError(f"the skill {row.name!r} is already in the table")
            self._rows[row.name] = row

    def __getitem__(self, name: str) -> Skill:
        try:
            return self._rows[name]
        except KeyError:
            raise UnknownSkill(f"unknown skill {name!r} (known: {', '.join(sorted(self._rows))})") from None

    def __iter__(self) -> Iterator[str]:
        return iter(list(self._rows))

    def __len__(self) -> int:
        return len(self._rows)

    @contextmanager
    def extend(self, *rows: Skill) -> Iterator[SkillTable]:
        """Add ``rows`` to the table inside the ``with`` block (for tests and plug-ins); removed after."""
        with self._lock:
            self._add(rows)
        try:
            yield self
        finally:
            with self._lock:
                for row in rows:
                    self._rows.pop(row.name, None)


#: every skill of the robot; read it, never copy it
SKILLS = SkillTable(BUILTIN_SKILLS)


def skill(name: str) -> Skill:
    """The row of one skill (:class:`UnknownSkill` naming the known ones when there is none)."""
    return SKILLS[name]


# ---------------------------------------------------------------------------- the wire


@dataclass(frozen=True)
class SkillRequest:
    """A request to run one skill: the JSON put on ``world/skill/<skill>`` (a Zenoh get's payload).

    ``timeout_s`` is the world's own guard: it stops the skill when it runs
    longer (omitted: no guard).
    """

    request_id: str
    args: tuple[str, ...] = ()
    timeout_s: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """The request JSON: ``{"request_id", "args"[, "timeout_s"]}``."""
        d: dict[str, Any] = {"request_id": self.request_id, "args": list(self.args)}
        if self.timeout_s is not None:
            d["timeout_s"] = self.timeout_s
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SkillRequest:
        """A request from its JSON (no validation: the world checks what it runs)."""
        timeout = d.get("timeout_s")
        return cls(str(d["request_id"]), tuple(d.get("args", ())), float(timeout) if timeout is not None else None)


@dataclass
class SkillReply:
    """The one reply to a skill request: the JSON the world answers on ``world/skill/<skill>``.

    ``result`` is ``success`` or ``failure``; ``outcome`` is a condition
    skill's answer (None for the others and for failures); ``message`` says
    why a skill failed; ``sim_time`` is the world's simulated clock when the
    skill ended and ``duration_sim`` the simulated seconds it took.
    """

    request_id: str
    skill: str
    args: list[Any]
    result: str  # "success" | "failure"
    outcome: bool | None
    message: str
    sim_time: float
    duration_sim: float

    @property
    def ok(self) -> bool:
        """True when the skill ran to its end."""
        return self.result == "success"

    def to_dict(self) -> dict[str, Any]:
        """The reply JSON (times rounded to the microsecond)."""
        return {
            "request_id": self.request_id,
            "skill": self.skill,
            "args": self.args,
            "result": self.result,
            "outcome": self.outcome,
            "message": self.message,
            "sim_time": round(self.sim_time, 6),
            "duration_sim": round(self.duration_sim, 6),
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SkillReply:
        """A reply from its JSON; missing keys take neutral values (an old or partial world)."""
        outcome = d.get("outcome")
        return cls(
            request_id=str(d.get("request_id") or ""),
            skill=str(d.get("skill") or ""),
            args=list(d.get("args") or []),
            result=str(d.get("result") or "failure"),
            outcome=bool(outcome) if outcome is not None else None,
            message=str(d.get("message") or ""),
            sim_time=float(d.get("sim_time") or 0.0),
            duration_sim=float(d.get("duration_sim") or 0.0),
        )


@dataclass(frozen=True)
class SkillCancel:
    """Stop the running skill of ``request_id`` where it is: the JSON put on ``world/cancel``."""

    request_id: str

    def to_dict(self) -> dict[str, Any]:
        """The cancel JSON: ``{"request_id"}``."""
        return {"request_id": self.request_id}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SkillCancel:
        """A cancel from its JSON."""
        return cls(str(d["request_id"]))


# ---------------------------------------------------------------------------- the client side


@dataclass(frozen=True)
class SkillProgress:
    """Where one skill call stands: its reply, why no reply will come, or that the request ended unanswered."""

    reply: SkillReply | None = None
    error: str | None = None
    ended: bool = False


class SkillCall(Protocol):
    """One skill request in flight; :meth:`poll` never waits."""

    @property
    def request_id(self) -> str:
        """The id the request was sent with."""
        ...

    def poll(self) -> SkillProgress:
        """The call's progress so far (the first reply or error is kept, later ones are ignored)."""
        ...


class SkillClient(Protocol):
    """How behaviours ask the robot for skills, whatever carries the requests (Zenoh, a test double)."""

    @property
    def keys(self) -> RobotKeys:
        """The key space the calls travel on (recordings name their topics after it)."""
        ...

    def call(self, skill: str, request: SkillRequest) -> SkillCall:
        """Send ``request`` for ``skill`` and return at once (raises TransportError when it cannot be sent)."""
        ...

    def cancel(self, cancel: SkillCancel) -> None:
        """Ask the robot to stop a running skill; never raises (a robot that is gone has nothing to stop)."""
        ...


__all__ = [
    "BUILTIN_SKILLS",
    "SKILLS",
    "Effect",
    "EffectKind",
    "Param",
    "Skill",
    "SkillCall",
    "SkillCancel",
    "SkillClient",
    "SkillProgress",
    "SkillReply",
    "SkillRequest",
    "SkillTable",
    "UnknownSkill",
    "Wording",
    "skill",
]
