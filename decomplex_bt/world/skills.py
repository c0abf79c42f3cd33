"""The robot's skills: preconditions checked against the simulated world, and the motion each one makes.

A skill is a function ``(sim, args) -> Activity``. It checks its
preconditions against what the simulation perceives (body positions, joint
positions, the gripper), raising :class:`SkillFailure` with a sentence a
person understands when one does not hold. The :class:`Activity` it returns
moves bodies over the skill's simulated duration (``advance``) and decides
the outcome at the end (``finish``), which may fail too (an object that did
not stay on a surface). Names and argument orders are those of the PDDL
operators, so a planned Action is sent to the world as it is.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from decomplex_bt.world.layout import Pose2D
from decomplex_bt.world.scene import Location

if TYPE_CHECKING:
    from decomplex_bt.world.simulation import WorldSimulation

ROBOT_SPEED = 0.8  # m/s
MANIPULATION_S = 1.5
SWITCH_S = 0.5
SEARCH_S = 1.0
SETTLE_MIN_STEPS = 6
SETTLED_SPEED = 0.005  # m/s: a released object slower than this has come to rest


class SkillFailure(Exception):
    """A skill cannot start or did not work; the message is for a person."""


def _nothing(fraction: float) -> None:
    return None


def _no_outcome() -> bool | None:
    return None


@dataclass
class Activity:
    """A skill in progress: ``advance(fraction)`` moves bodies, ``finish()`` gives the outcome.

    ``physics`` asks for PyBullet stepping while the activity runs (settling
    a released object); kinematic motions need none, so the simulation skips
    the physics step for them.
    """

    duration: float
    advance: Callable[[float], None] = _nothing
    finish: Callable[[], bool | None] = _no_outcome
    physics: bool = False
    on_cancel: Callable[[], None] = field(default=lambda: None)


def spoken(name: str) -> str:
    """An entity name as words ("kitchen_table" -> "kitchen table")."""
    return name.replace("_", " ")


# ---------------------------------------------------------------------------- checks shared by the skills


def _object(sim: WorldSimulation, name: str) -> str:
    if name not in sim.world.objects:
        raise SkillFailure(f"there is no object called {name!r} in the {spoken(sim.world.name)}")
    return name


def _place(sim: WorldSimulation, name: str) -> str:
    if name not in sim.world.places:
        raise SkillFailure(f"there is no place called {name!r} in the {spoken(sim.world.name)}")
    return name


def _person(sim: WorldSimulation, name: str) -> str:
    if name not in sim.world.people:
        raise SkillFailure(f"there is nobody called {name!r} in the {spoken(sim.world.name)}")
    return name


def reaches(sim: WorldSimulation, place: str) -> bool:
    """The robot can act on ``place``: it is at it, or ``place`` is the room the robot is in."""
    if sim.robot_at == place:
        return True
    return sim.world.places[place].is_room and sim.world.room_of(sim.robot_at) == place


def _must_reach(sim: WorldSimulation, place: str, doing: str) -> None:
    if not reaches(sim, place):
        raise SkillFailure(f"cannot {doing}: the robot is not at the {spoken(place)} (it is at the {spoken(sim.robot_at)})")


def _must_be_open(sim: WorldSimulation, place: str, doing: str) -> None:
    info = sim.world.places[place]
    if info.openable and not sim.scene.is_open(place):
        raise SkillFailure(f"cannot {doing}: the {spoken(place)} is closed")


def _must_hold(sim: WorldSimulation, obj: str, doing: str) -> None:
    held = sim.holding
    if held != obj:
        now = f"it holds the {spoken(held)}" if held else "its gripper is empty"
        raise SkillFailure(f"cannot {doing}: the robot is not holding the {spoken(obj)} ({now})")


def _describe(loc: Location) -> str:
    if loc.relation == "holder":
        return "held by the robot" if loc.place == "robot" else f"held by {loc.place}"
    return f"{loc.relation} the {spoken(loc.place)}"


def is_there(sim: WorldSimulation, obj: str, place: str) -> bool:
    """Perception: the object lies at ``place`` (on it, in it, or anywhere visible in that room)."""
    loc = sim.scene.locate(obj)
    if loc.relation == "holder":
        return False
    if loc.place == place:
        return True
    if not sim.world.places[place].is_room:
        return False
    inside = sim.world.places[loc.place]
    if inside.openable and not sim.scene.is_open(loc.place):
        return False  # in a closed container: not visible from the room
    return sim.world.room_of(loc.place) == place


def _glide(sim: WorldSimulation, obj: str, start: tuple[float, float, float], end: Callable[[], tuple[float, float, float]]) -> Callable[[float], None]:
    """An advance function that carries an object in a straight line from ``start`` to ``end()``."""

    def advance(fraction: float) -> None:
        e = end()
        sim.scene.set_object_position(obj, tuple(a + (b - a) * fraction for a, b in zip(start, e)))  # type: ignore[arg-type]

    return advance


# ---------------------------------------------------------------------------- the skills


def navigate(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Drive along the floor plan's route (through doorways) to a room, a piece of furniture or a person."""
    (target,) = args
    if target in sim.world.people:
        arrive_at = sim.world.people[target].at
        stand = target if sim.world.places[arrive_at].is_room else arrive_at
    elif target in sim.world.objects and sim.scene.is_fixture(target):  # an appliance standing in a room
        stand, arrive_at = target, sim.world.room_of(target)
    else:
        arrive_at = stand = _place(sim, target)
    start = sim.scene.robot_pose()
    goal = sim.scene.plan.approach(stand)
    route = sim.scene.plan.route((start.x, start.y), sim.world.room_of(sim.robot_at), stand)
    legs = [math.dist(a, b) for a, b in zip(route, route[1:])]
    length = sum(legs)

    def advance(fraction: float) -> None:
        to_go = fraction * length
        for (a, b), leg in zip(zip(route, route[1:]), legs):
            if to_go <= leg and leg > 0:
                f = to_go / leg
                heading = math.atan2(b[1] - a[1], b[0] - a[0])
                sim.scene.set_robot_pose(Pose2D(a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, heading))
                return
            to_go -= leg
        sim.scene.set_robot_pose(goal)

    def finish() -> None:
        sim.scene.set_robot_pose(goal)
        sim.robot_at = arrive_at

    def stopped() -> None:
        pose = sim.scene.robot_pose()
        sim.robot_at = sim.scene.plan.room_at(pose.x, pose.y)

    return Activity(length / (ROBOT_SPEED * sim.speed), advance, finish, on_cancel=stopped)


def pick(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Take an object from a place into the gripper (a fixed constraint)."""
    obj, place = _object(sim, args[0]), _place(sim, args[1])
    doing = f"pick the {spoken(obj)}"
    if sim.holding is not None:
        raise SkillFailure(f"cannot {doing}: the gripper already holds the {spoken(sim.holding)}")
    if sim.scene.is_fixture(obj):
        raise SkillFailure(f"cannot {doing}: it is fixed in the {spoken(sim.world.room_of(obj))}")
    _must_reach(sim, place, doing)
    loc = sim.scene.locate(obj)
    if loc.relation != "holder" and loc.place in sim.world.places and sim.world.places[loc.place].container:
        _must_be_open(sim, loc.place, doing)
    if not is_there(sim, obj, place):
        raise SkillFailure(f"cannot {doing}: the {spoken(obj)} is not at the {spoken(place)} (it is {_describe(loc)})")
    start = sim.scene.object_position(obj)

    def finish() -> None:
        sim.scene.grip(obj, "robot")

    def put_back() -> None:
        sim.scene.set_object_position(obj, start)

    return Activity(MANIPULATION_S / sim.speed, _glide(sim, obj, start, sim.scene.gripper_point), finish, on_cancel=put_back)


def _put(sim: WorldSimulation, obj: str, place: str, relation: str) -> Activity:
    """Release the held object over a free spot of ``place`` and let physics settle it there."""
    spot = sim.scene.free_spot(place, exclude=obj)
    sim.scene.release(obj)
    sim.scene.set_object_position(obj, (spot[0], spot[1], spot[2] + 0.01))
    steps = 0

    def settle(fraction: float) -> None:
        nonlocal steps
        steps += 1
        if steps > SETTLE_MIN_STEPS and sim.scene.object_speed(obj) < SETTLED_SPEED:
            activity.physics = False  # at rest: the rest of the skill needs no physics steps

    def finish() -> None:
        loc = sim.scene.locate(obj)
        if loc != Location(relation, place):
            raise SkillFailure(f"the {spoken(obj)} did not stay {relation} the {spoken(place)}: it is {_describe(loc)}")

    activity = Activity(MANIPULATION_S / sim.speed, settle, finish, physics=True)
    return activity


def place_on(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Put the held object on a surface."""
    obj, surface = _object(sim, args[0]), _place(sim, args[1])
    doing = f"put the {spoken(obj)} on the {spoken(surface)}"
    if not sim.world.places[surface].surface:
        raise SkillFailure(f"cannot {doing}: the {spoken(surface)} has no surface to put things on")
    _must_hold(sim, obj, doing)
    _must_reach(sim, surface, doing)
    return _put(sim, obj, surface, "on")


def place_in(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Put the held object into an open container."""
    obj, container = _object(sim, args[0]), _place(sim, args[1])
    doing = f"put the {spoken(obj)} in the {spoken(container)}"
    if not sim.world.places[container].container:
        raise SkillFailure(f"cannot {doing}: the {spoken(container)} is not a container")
    _must_hold(sim, obj, doing)
    _must_reach(sim, container, doing)
    _must_be_open(sim, container, doing)
    return _put(sim, obj, container, "in")


def _swing(sim: WorldSimulation, args: Sequence[str], opening: bool) -> Activity:
    place = _place(sim, args[0])
    verb = "open" if opening else "close"
    doing = f"{verb} the {spoken(place)}"
    if place not in sim.scene.openings:
        raise SkillFailure(f"cannot {doing}: it has no door or drawer")
    _must_reach(sim, place, doing)
    if sim.scene.is_open(place) == opening:
        raise SkillFailure(f"cannot {doing}: it is already {'open' if opening else 'closed'}")
    travel = sim.scene.openings[place].open_position
    start = sim.scene.opening_position(place) / travel
    end = 1.0 if opening else 0.0

    def advance(fraction: float) -> None:
        sim.scene.set_opening(place, start + (end - start) * fraction)

    def stopped() -> None:
        sim.scene.set_opening(place, sim.scene.opening_position(place) / travel)

    return Activity(MANIPULATION_S / sim.speed, advance, lambda: advance(1.0), on_cancel=stopped)


def open_(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Swing a door open or pull a drawer out."""
    return _swing(sim, args, True)


def close(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Swing a door shut or push a drawer in."""
    return _swing(sim, args, False)


def _switch(sim: WorldSimulation, args: Sequence[str], on: bool) -> Activity:
    obj = _object(sim, args[0])
    doing = f"switch {'on' if on else 'off'} the {spoken(obj)}"
    if not sim.world.objects[obj].switchable:
        raise SkillFailure(f"cannot {doing}: it has no switch")
    loc = sim.scene.locate(obj)
    if not (loc.relation == "holder" and loc.place == "robot"):
        _must_reach(sim, loc.place, doing)

    def finish() -> None:
        sim.powered[obj] = on

    return Activity(SWITCH_S / sim.speed, finish=finish)


def switch_on(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Power an appliance on."""
    return _switch(sim, args, True)


def switch_off(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Power an appliance off."""
    return _switch(sim, args, False)


def hand_over(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Give the held object to a person standing where the robot is."""
    obj, person = _object(sim, args[0]), _person(sim, args[1])
    doing = f"hand the {spoken(obj)} to {person}"
    _must_hold(sim, obj, doing)
    _must_reach(sim, sim.world.people[person].at, doing)
    start = sim.scene.gripper_point()
    px, py = sim.scene.plan.people[person]

    def finish() -> None:
        sim.scene.grip(obj, person)

    def back_to_gripper() -> None:
        sim.scene.set_object_position(obj, sim.scene.gripper_point())

    advance = _glide(sim, obj, start, lambda: (px, py, start[2]))
    return Activity(MANIPULATION_S / sim.speed, advance, finish, on_cancel=back_to_gripper)


def search(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Look for an object at the place the robot is at; the outcome says whether it is really there."""
    obj, place = _object(sim, args[0]), _place(sim, args[1])
    doing = f"search the {spoken(place)} for the {spoken(obj)}"
    _must_reach(sim, place, doing)
    _must_be_open(sim, place, doing)
    return Activity(SEARCH_S / sim.speed, finish=lambda: sim.holding == obj or is_there(sim, obj, place))


_WORD_TRUTH = {"on": True, "true": True, "yes": True, "off": False, "false": False, "no": False}


def check(sim: WorldSimulation, args: Sequence[str]) -> Activity:
    """Answer a fact at once: ``[object, relation, value]`` with relation on / in / state / powered / open / holder."""
    subject, relation, value = args
    return Activity(0.0, finish=lambda: _fact(sim, subject, relation, value))


def _fact(sim: WorldSimulation, subject: str, relation: str, value: str) -> bool:
    if relation == "open" or (relation == "state" and value in ("open", "closed") and subject in sim.world.places):
        place = _place(sim, subject)
        if place not in sim.scene.openings:
            raise SkillFailure(f"cannot check whether the {spoken(place)} is {value}: it has no door or drawer")
        if value not in ("open", "closed"):
            raise SkillFailure(f"cannot check 'open' against {value!r}: say open or closed")
        return sim.scene.is_open(place) == (value == "open")
    obj = _object(sim, subject)
    info = sim.world.objects[obj]
    if relation == "powered" or (relation == "state" and value in _WORD_TRUTH and info.switchable):
        if not info.switchable:
            raise SkillFailure(f"cannot check whether the {spoken(obj)} is {value}: it has no switch")
        if value.lower() not in _WORD_TRUTH:
            raise SkillFailure(f"cannot check 'powered' against {value!r}: say on or off")
        return sim.powered[obj] == _WORD_TRUTH[value.lower()]
    loc = sim.scene.locate(obj)
    if relation in ("on", "in"):
        _place(sim, value)
        if loc.relation == relation and loc.place == value:
            return True
        # an object on or in anything within a room is also in that room
        return relation == "in" and sim.world.places[value].is_room and loc.relation != "holder" and sim.world.room_of(loc.place) == value
    if relation == "holder":
        return loc.relation == "holder" and loc.place == value
    if relation == "state":
        return value in info.states
    raise SkillFailure(f"cannot check {relation!r}: known relations are on, in, state, powered, open, holder")


@dataclass(frozen=True)
class SkillSpec:
    """A skill's name, the names of its arguments and the function that starts it."""

    name: str
    params: tuple[str, ...]
    start: Callable[[WorldSimulation, Sequence[str]], Activity]

    def begin(self, sim: WorldSimulation, args: Any) -> Activity:
        """Validate the argument list, then start the skill (SkillFailure on bad args or preconditions)."""
        if not isinstance(args, list) or not all(isinstance(a, str) for a in args):
            raise SkillFailure(f"{self.name} needs a list of {len(self.params)} names ({', '.join(self.params)}), got {args!r}")
        if len(args) != len(self.params):
            raise SkillFailure(f"{self.name} needs {len(self.params)} argument(s) ({', '.join(self.params)}), got {len(args)}: {args}")
        return self.start(sim, args)


SKILLS: dict[str, SkillSpec] = {
    spec.name: spec
    for spec in (
        SkillSpec("navigate", ("place",), navigate),
        SkillSpec("pick", ("object", "place"), pick),
        SkillSpec("place_on", ("object", "surface"), place_on),
        SkillSpec("place_in", ("object", "container"), place_in),
        SkillSpec("open", ("container",), open_),
        SkillSpec("close", ("container",), close),
        SkillSpec("switch_on", ("appliance",), switch_on),
        SkillSpec("switch_off", ("appliance",), switch_off),
        SkillSpec("hand_over", ("object", "person"), hand_over),
        SkillSpec("search", ("object", "place"), search),
        SkillSpec("check", ("object", "relation", "value"), check),
    )
}
