"""The simulated world's state as the world reports it on ``world/state``, typed.

A state message is ``{"sim_time", "real_time_factor", "robot": {"at",
"holding", "pose"}, "objects": {NAME: {"on"|"in"|"holder": PLACE, "powered",
"pose"}}, "places": {NAME: {"open"}}}`` (docs/zenoh.md). :meth:`WorldState.final_state`
is the pose-less, time-less form a run report gives as ``final_state`` and
the planner starts from (docs/run-report.md). Keys this module does not know
are kept, so a newer world's additions pass through unchanged.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

#: where an object can be: on a surface, in a container or room, held by someone
RELATIONS: tuple[str, ...] = ("on", "in", "holder")


def _pose(value: object) -> tuple[float, ...] | None:
    if isinstance(value, (list, tuple)) and all(isinstance(v, (int, float)) for v in value):
        return tuple(float(v) for v in value)
    return None


def _mapping(value: object, what: str) -> Mapping[str, Any]:
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise ValueError(f"the world state's {what} must be a JSON object, not {type(value).__name__}")
    return value


@dataclass(frozen=True)
class RobotState:
    """Where the robot is (a place or person), what it holds, and its pose ``[x, y, yaw]``."""

    at: str | None = None
    holding: str | None = None
    pose: tuple[float, ...] | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> RobotState:
        """The robot part of a state message."""
        extra = {k: v for k, v in d.items() if k not in ("at", "holding", "pose")}
        return cls(d.get("at"), d.get("holding"), _pose(d.get("pose")), extra)

    def to_dict(self, *, with_pose: bool = True) -> dict[str, Any]:
        """The robot part of a state message (``with_pose=False``: without its pose)."""
        d: dict[str, Any] = {"at": self.at, "holding": self.holding, **self.extra}
        if with_pose and self.pose is not None:
            d["pose"] = list(self.pose)
        return d


@dataclass(frozen=True)
class ObjectState:
    """Where one object is (``relation`` on/in/holder of ``place``), whether it is powered, its position."""

    relation: str | None = None
    place: str | None = None
    powered: bool | None = None
    pose: tuple[float, ...] | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> ObjectState:
        """One object's entry of a state message."""
        relation = next((r for r in RELATIONS if r in d), None)
        extra = {k: v for k, v in d.items() if k not in (*RELATIONS, "powered", "pose")}
        return cls(relation, d.get(relation) if relation else None, d.get("powered"), _pose(d.get("pose")), extra)

    def to_dict(self, *, with_pose: bool = True) -> dict[str, Any]:
        """The object's entry of a state message (``with_pose=False``: without its position)."""
        d: dict[str, Any] = {self.relation: self.place} if self.relation else {}
        if self.powered is not None:
            d["powered"] = self.powered
        d.update(self.extra)
        if with_pose and self.pose is not None:
            d["pose"] = list(self.pose)
        return d


@dataclass(frozen=True)
class PlaceState:
    """One openable place: whether it is open."""

    open: bool | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> PlaceState:
        """One place's entry of a state message."""
        return cls(d.get("open"), {k: v for k, v in d.items() if k != "open"})

    def to_dict(self) -> dict[str, Any]:
        """The place's entry of a state message."""
        d: dict[str, Any] = {} if self.open is None else {"open": self.open}
        d.update(self.extra)
        return d


@dataclass(frozen=True)
class WorldState:
    """The world's state at one moment: the robot, every object, every openable place, the simulated time."""

    robot: RobotState = field(default_factory=RobotState)
    objects: dict[str, ObjectState] = field(default_factory=dict)
    places: dict[str, PlaceState] = field(default_factory=dict)
    sim_time: float | None = None
    real_time_factor: float | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_dict(cls, d: object) -> WorldState:
        """A WorldState from a state message (or a ``final_state``); ValueError when it is not one."""
        return cls._parse(d, _object_state, _place_state)

    @classmethod
    def _parse(cls, d: object, read_object: Callable[[str, object], ObjectState],
               read_place: Callable[[str, object], PlaceState]) -> WorldState:
        if d is None:
            raise ValueError("a world state must be a JSON object, not null")
        state = _mapping(d, "message")
        objects = {str(name): read_object(name, entry) for name, entry in _mapping(state.get("objects"), "objects").items()}
        places = {str(name): read_place(name, entry) for name, entry in _mapping(state.get("places"), "places").items()}
        known = ("robot", "objects", "places", "sim_time", "real_time_factor")
        return cls(
            robot=RobotState.from_dict(_mapping(state.get("robot"), "robot")),
            objects=objects,
            places=places,
            sim_time=_number(state.get("sim_time")),
            real_time_factor=_number(state.get("real_time_factor")),
            extra={k: v for k, v in state.items() if k not in known},
        )

    def to_dict(self) -> dict[str, Any]:
        """The state message, poses and times included (what the world publishes)."""
        d: dict[str, Any] = {}
        if self.sim_time is not None:
            d["sim_time"] = self.sim_time
        if self.real_time_factor is not None:
            d["real_time_factor"] = self.real_time_factor
        d.update(self.extra)
        d.update({
            "robot": self.robot.to_dict(),
            "objects": {name: o.to_dict() for name, o in self.objects.items()},
            "places": {name: p.to_dict() for name, p in self.places.items()},
        })
        return d

    def final_state(self) -> dict[str, Any]:
        """The run report's ``final_state``: robot, objects and places, without poses or times."""
        return {
            "robot": self.robot.to_dict(with_pose=False),
            "objects": {name: o.to_dict(with_pose=False) for name, o in self.objects.items()},
            "places": {name: p.to_dict() for name, p in self.places.items()},
        }


def _object_state(name: str, entry: object) -> ObjectState:
    return ObjectState.from_dict(_mapping(entry, f"object {name!r}"))


def _place_state(name: str, entry: object) -> PlaceState:
    return PlaceState.from_dict(_mapping(entry, f"place {name!r}"))


class StateReader:
    """:meth:`WorldState.from_dict` for a stream of state messages, such as the world's samples during a run.

    An object's or place's entry equal to its entry in the message read
    before is not parsed again: its state is the one read then (a sample
    differs from the one before in a few poses). Messages must not be changed
    once read. Threads may share one (the 3D scene of a world's runs does):
    each entry is looked up and replaced whole.
    """

    def __init__(self) -> None:
        self._objects: dict[str, tuple[object, ObjectState]] = {}
        self._places: dict[str, tuple[object, PlaceState]] = {}

    def read(self, d: object) -> WorldState:
        """The WorldState of one state message; ValueError when it is not one."""
        return WorldState._parse(d, self._object, self._place)

    def _object(self, name: str, entry: object) -> ObjectState:
        last = self._objects.get(name)
        if last is None or last[0] != entry:
            last = self._objects[name] = (entry, _object_state(name, entry))
        return last[1]

    def _place(self, name: str, entry: object) -> PlaceState:
        last = self._places.get(name)
        if last is None or last[0] != entry:
            last = self._places[name] = (entry, _place_state(name, entry))
        return last[1]


def _number(value: object) -> float | None:
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) else None
