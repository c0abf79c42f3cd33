"""The robot's skills as the world simulates them: preconditions checked against the scene, and each one's motion.

A simulation function is ``(workspace, args) -> Activity``, registered for
one skill of the table (:mod:`decomplex_bt.contract.skills`) with
:func:`simulates`; the world refuses to start unless every row has one
(:func:`check_simulations`). The :class:`Workspace` is what a skill acts on:
the world file, the PyBullet scene, where the robot is and which appliances
are powered. A function checks its preconditions against what the simulation
perceives (body positions, joint positions, the gripper), raising
:class:`SkillFailure` with a sentence a person understands when one does not
hold. The :class:`Activity` it returns moves bodies over the skill's
simulated duration (``advance``) and decides the outcome at the end
(``finish``), which may fail too (an object that did not stay on a surface).
Names and argument orders are the table's, so a planned Action is sent to the
world as it is.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from decomplex_bt.contract.errors import WorldError
from decomplex_bt.contract.skills import SKILLS, Skill
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.world.layout import Pose2D
from decomplex_bt.world.scene import ROBOT_RADIUS, Location, Scene

ROBOT_SPEED = 0.8  # m/s
TURN_SPEED = 90.0  # degrees/s, turning on the spot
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


@dataclass
class Workspace:
    """What a skill acts on: the world file, the PyBullet scene, where the robot is, the appliances' power.

    ``speed`` scales how fast the robot works (driving and manipulation);
    ``states`` are the objects' states (the world file's, changed by skills
    such as an extension's ``pour``).
    """

    world: WorldModel
    scene: Scene
    robot_at: str
    powered: dict[str, bool]
    speed: float = 1.0
    states: dict[str, set[str]] = field(default_factory=dict)  # each object's states ("hot"; "full" once poured)

    @property
    def holding(self) -> str | None:
        """The object in the robot's gripper, if any."""
        return next((o for o, who in self.scene.holders.items() if who == "robot"), None)


SkillFunction = Callable[[Workspace, Sequence[str]], Activity]

#: the simulation function of every skill, by name (filled by @simulates below)
SIMULATIONS: dict[str, SkillFunction] = {}


def simulates(name: str) -> Callable[[SkillFunction], SkillFunction]:
    """Register the decorated function as the world's simulation of skill ``name``."""
    def register(function: SkillFunction) -> SkillFunction:
        if name in SIMULATIONS:
            raise WorldError(f"the skill {name!r} already has a simulation function")
        SIMULATIONS[name] = function
        return function

    return register


def spoken(name: str) -> str:
    """An entity name as words ("kitchen_table" -> "kitchen table")."""
    return name.replace("_", " ")


# ---------------------------------------------------------------------------- checks shared by the skills


def _object(ws: Workspace, name: str) -> str:
    if name not in ws.world.objects:
        raise SkillFailure(f"there is no object called {name!r} in the {spoken(ws.world.name)}")
    return name


def _place(ws: Workspace, name: str) -> str:
    if name not in ws.world.places:
        raise SkillFailure(f"there is no place called {name!r} in the {spoken(ws.world.name)}")
    return name


def _person(ws: Workspace, name: str) -> str:
    if name not in ws.world.people:
        raise SkillFailure(f"there is nobody called {name!r} in the {spoken(ws.world.name)}")
    return name


def reaches(ws: Workspace, place: str) -> bool:
    """The robot can act on ``place``: it is at it, or ``place`` is the room the robot is in."""
    if ws.robot_at == place:
        return True
    return ws.world.places[place].is_room and ws.world.room_of(ws.robot_at) == place


def _must_reach(ws: Workspace, place: str, doing: str) -> None:
    if not reaches(ws, place):
        raise SkillFailure(f"cannot {doing}: the robot is not at the {spoken(place)} (it is at the {spoken(ws.robot_at)})")


def _must_be_open(ws: Workspace, place: str, doing: str) -> None:
    info = ws.world.places[place]
    if info.openable and not ws.scene.is_open(place):
        raise SkillFailure(f"cannot {doing}: the {spoken(place)} is closed")


def _must_hold(ws: Workspace, obj: str, doing: str) -> None:
    held = ws.holding
    if held != obj:
        now = f"it holds the {spoken(held)}" if held else "its gripper is empty"
        raise SkillFailure(f"cannot {doing}: the robot is not holding the {spoken(obj)} ({now})")


def _describe(loc: Location) -> str:
    if loc.relation == "nowhere":
        return "nowhere to be seen"
    if loc.relation == "holder":
        return "held by the robot" if loc.place == "robot" else f"held by {loc.place}"
    return f"{loc.relation} the {spoken(loc.place)}"


def is_there(ws: Workspace, obj: str, place: str) -> bool:
    """Perception: the object lies at ``place`` (on it, in it, or anywhere visible in that room)."""
    loc = ws.scene.locate(obj)
    if loc.relation in ("holder", "nowhere"):
        return False
    if loc.place == place:
        return True
    if not ws.world.places[place].is_room:
        return False
    inside = ws.world.places[loc.place]
    if inside.openable and not ws.scene.is_open(loc.place):
        return False  # in a closed container: not visible from the room
    return ws.world.room_of(loc.place) == place


def _glide(ws: Workspace, obj: str, start: tuple[float, float, float], end: Callable[[], tuple[float, float, float]]) -> Callable[[float], None]:
    """An advance function that carries an object in a straight line from ``start`` to ``end()``."""

    def advance(fraction: float) -> None:
        e = end()
        ws.scene.set_object_position(obj, tuple(a + (b - a) * fraction for a, b in zip(start, e)))  # type: ignore[arg-type]

    return advance


# ---------------------------------------------------------------------------- the skills


@simulates("navigate")
def navigate(ws: Workspace, args: Sequence[str]) -> Activity:
    """Drive along the floor plan's route (through doorways) to a room, a piece of furniture or a person."""
    (target,) = args
    if target in ws.world.people:
        arrive_at = ws.world.people[target].at
        stand = target if ws.world.places[arrive_at].is_room else arrive_at
    elif target in ws.world.objects and ws.scene.is_fixture(target):  # an appliance standing in a room
        stand, arrive_at = target, ws.world.room_of(target)
    else:
        arrive_at = stand = _place(ws, target)
    start = ws.scene.robot_pose()
    goal = ws.scene.plan.approach(stand)
    route = ws.scene.plan.route((start.x, start.y), ws.world.room_of(ws.robot_at), stand)
    legs = [math.dist(a, b) for a, b in zip(route, route[1:])]
    length = sum(legs)

    def advance(fraction: float) -> None:
        to_go = fraction * length
        for (a, b), leg in zip(zip(route, route[1:]), legs):
            if to_go <= leg and leg > 0:
                f = to_go / leg
                heading = math.atan2(b[1] - a[1], b[0] - a[0])
                ws.scene.set_robot_pose(Pose2D(a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, heading))
                return
            to_go -= leg
        ws.scene.set_robot_pose(goal)

    def finish() -> None:
        ws.scene.set_robot_pose(goal)
        ws.robot_at = arrive_at

    def stopped() -> None:
        pose = ws.scene.robot_pose()
        ws.robot_at = ws.scene.plan.room_at(pose.x, pose.y)

    return Activity(length / (ROBOT_SPEED * ws.speed), advance, finish, on_cancel=stopped)


def _amount(text: str, what: str, unit: str) -> float:
    """A skill's number argument (drive's metres, turn's degrees): a decimal of at least zero."""
    try:
        value = float(text)
    except ValueError:
        raise SkillFailure(f"the {what} must be a number of {unit}, not {text!r}") from None
    if not math.isfinite(value) or value < 0:
        raise SkillFailure(f"the {what} must be a number of {unit} of at least 0, not {text!r}")
    return value


def _way(text: str, ways: tuple[str, str], skill_name: str) -> float:
    """+1 for the first of two directions, -1 for the second (SkillFailure naming both for anything else)."""
    if text not in ways:
        raise SkillFailure(f"{skill_name} goes {' or '.join(ways)}, not {text!r}")
    return 1.0 if text == ways[0] else -1.0


@simulates("drive")
def drive(ws: Workspace, args: Sequence[str]) -> Activity:
    """Drive straight forward or back by a distance in metres, keeping the heading; a wall or furniture
    in the way stops it before it starts (the robot does not bump into things)."""
    distance = _amount(args[0], "distance", "metres")
    sign = _way(args[1], ("forward", "back"), "drive")
    start = ws.scene.robot_pose()
    heading = start.yaw if sign > 0 else start.yaw + math.pi
    clear, obstacle = ws.scene.plan.free_run((start.x, start.y), heading, distance, ROBOT_RADIUS)
    if obstacle is not None:
        what = "a wall" if obstacle == "wall" else f"the {spoken(obstacle)}"
        raise SkillFailure(f"cannot drive {args[0]} m {args[1]}: {what} is in the way after {clear:.2f} m")
    dx, dy = math.cos(heading) * distance, math.sin(heading) * distance

    def advance(fraction: float) -> None:
        ws.scene.set_robot_pose(Pose2D(start.x + dx * fraction, start.y + dy * fraction, start.yaw))

    def stopped() -> None:
        pose = ws.scene.robot_pose()
        ws.robot_at = ws.scene.plan.room_at(pose.x, pose.y)  # off the place it was at, in whatever room

    def finish() -> None:
        advance(1.0)
        stopped()

    return Activity(distance / (ROBOT_SPEED * ws.speed), advance, finish, on_cancel=stopped)


@simulates("turn")
def turn(ws: Workspace, args: Sequence[str]) -> Activity:
    """Turn on the spot by an angle in degrees, left (counter-clockwise) or right; the robot stays where it is."""
    angle = math.radians(_amount(args[0], "angle", "degrees")) * _way(args[1], ("left", "right"), "turn")
    start = ws.scene.robot_pose()

    def advance(fraction: float) -> None:
        ws.scene.set_robot_pose(Pose2D(start.x, start.y, start.yaw + angle * fraction))

    return Activity(abs(math.degrees(angle)) / (TURN_SPEED * ws.speed), advance, lambda: advance(1.0))


@simulates("pick")
def pick(ws: Workspace, args: Sequence[str]) -> Activity:
    """Take an object from a place into the gripper (a fixed constraint)."""
    obj, place = _object(ws, args[0]), _place(ws, args[1])
    doing = f"pick the {spoken(obj)}"
    if ws.holding is not None:
        raise SkillFailure(f"cannot {doing}: the gripper already holds the {spoken(ws.holding)}")
    if ws.scene.is_fixture(obj):
        raise SkillFailure(f"cannot {doing}: it is fixed in the {spoken(ws.world.room_of(obj))}")
    _must_reach(ws, place, doing)
    loc = ws.scene.locate(obj)
    if not is_there(ws, obj, place):
        raise SkillFailure(f"cannot {doing}: the {spoken(obj)} is not at the {spoken(place)} (it is {_describe(loc)})")
    if loc.relation != "holder" and loc.place in ws.world.places and ws.world.places[loc.place].container:
        _must_be_open(ws, loc.place, doing)
    start = ws.scene.object_position(obj)

    def finish() -> None:
        ws.scene.grip(obj, "robot")

    def put_back() -> None:
        ws.scene.set_object_position(obj, start)

    return Activity(MANIPULATION_S / ws.speed, _glide(ws, obj, start, ws.scene.gripper_point), finish, on_cancel=put_back)


def _put(ws: Workspace, obj: str, place: str, relation: str) -> Activity:
    """Release the held object over a free spot of ``place`` and let physics settle it there."""
    spot = ws.scene.free_spot(place, exclude=obj)
    ws.scene.release(obj)
    ws.scene.set_object_position(obj, (spot[0], spot[1], spot[2] + 0.01))
    steps = 0

    def settle(fraction: float) -> None:
        nonlocal steps
        steps += 1
        if steps > SETTLE_MIN_STEPS and ws.scene.object_speed(obj) < SETTLED_SPEED:
            activity.physics = False  # at rest: the rest of the skill needs no physics steps

    def finish() -> None:
        loc = ws.scene.locate(obj)
        if loc != Location(relation, place):
            raise SkillFailure(f"the {spoken(obj)} did not stay {relation} the {spoken(place)}: it is {_describe(loc)}")

    activity = Activity(MANIPULATION_S / ws.speed, settle, finish, physics=True)
    return activity


@simulates("place_on")
def place_on(ws: Workspace, args: Sequence[str]) -> Activity:
    """Put the held object on a surface."""
    obj, surface = _object(ws, args[0]), _place(ws, args[1])
    doing = f"put the {spoken(obj)} on the {spoken(surface)}"
    if not ws.world.places[surface].surface:
        raise SkillFailure(f"cannot {doing}: the {spoken(surface)} has no surface to put things on")
    _must_hold(ws, obj, doing)
    _must_reach(ws, surface, doing)
    return _put(ws, obj, surface, "on")


@simulates("place_in")
def place_in(ws: Workspace, args: Sequence[str]) -> Activity:
    """Put the held object into an open container."""
    obj, container = _object(ws, args[0]), _place(ws, args[1])
    doing = f"put the {spoken(obj)} in the {spoken(container)}"
    if not ws.world.places[container].container:
        raise SkillFailure(f"cannot {doing}: the {spoken(container)} is not a container")
    _must_hold(ws, obj, doing)
    _must_reach(ws, container, doing)
    _must_be_open(ws, container, doing)
    return _put(ws, obj, container, "in")


def _swing(ws: Workspace, args: Sequence[str], opening: bool) -> Activity:
    place = _place(ws, args[0])
    verb = "open" if opening else "close"
    doing = f"{verb} the {spoken(place)}"
    if place not in ws.scene.openings:
        raise SkillFailure(f"cannot {doing}: it has no door or drawer")
    _must_reach(ws, place, doing)
    if ws.scene.is_open(place) == opening:
        raise SkillFailure(f"cannot {doing}: it is already {'open' if opening else 'closed'}")
    travel = ws.scene.openings[place].open_position
    start = ws.scene.opening_position(place) / travel
    end = 1.0 if opening else 0.0

    def advance(fraction: float) -> None:
        ws.scene.set_opening(place, start + (end - start) * fraction)

    def stopped() -> None:
        ws.scene.set_opening(place, ws.scene.opening_position(place) / travel)

    return Activity(MANIPULATION_S / ws.speed, advance, lambda: advance(1.0), on_cancel=stopped)


@simulates("open")
def open_(ws: Workspace, args: Sequence[str]) -> Activity:
    """Swing a door open or pull a drawer out."""
    return _swing(ws, args, True)


@simulates("close")
def close(ws: Workspace, args: Sequence[str]) -> Activity:
    """Swing a door shut or push a drawer in."""
    return _swing(ws, args, False)


def _switch(ws: Workspace, args: Sequence[str], on: bool) -> Activity:
    obj = _object(ws, args[0])
    doing = f"switch {'on' if on else 'off'} the {spoken(obj)}"
    if not ws.world.objects[obj].switchable:
        raise SkillFailure(f"cannot {doing}: it has no switch")
    loc = ws.scene.locate(obj)
    if loc.relation == "nowhere":
        raise SkillFailure(f"cannot {doing}: it is {_describe(loc)}")
    if not (loc.relation == "holder" and loc.place == "robot"):
        _must_reach(ws, loc.place, doing)

    def finish() -> None:
        ws.powered[obj] = on

    return Activity(SWITCH_S / ws.speed, finish=finish)


@simulates("switch_on")
def switch_on(ws: Workspace, args: Sequence[str]) -> Activity:
    """Power an appliance on."""
    return _switch(ws, args, True)


@simulates("switch_off")
def switch_off(ws: Workspace, args: Sequence[str]) -> Activity:
    """Power an appliance off."""
    return _switch(ws, args, False)


@simulates("hand_over")
def hand_over(ws: Workspace, args: Sequence[str]) -> Activity:
    """Give the held object to a person standing where the robot is."""
    obj, person = _object(ws, args[0]), _person(ws, args[1])
    doing = f"hand the {spoken(obj)} to {person}"
    _must_hold(ws, obj, doing)
    _must_reach(ws, ws.world.people[person].at, doing)
    start = ws.scene.gripper_point()
    px, py = ws.scene.plan.people[person]

    def finish() -> None:
        ws.scene.grip(obj, person)

    def back_to_gripper() -> None:
        ws.scene.set_object_position(obj, ws.scene.gripper_point())

    advance = _glide(ws, obj, start, lambda: (px, py, start[2]))
    return Activity(MANIPULATION_S / ws.speed, advance, finish, on_cancel=back_to_gripper)


@simulates("search")
def search(ws: Workspace, args: Sequence[str]) -> Activity:
    """Look for an object at the place the robot is at; the outcome says whether it is really there.

    The object need not be one the world file lists (the robot's belief may be incomplete): what
    the world has no object of is looked for all the same, and not found.
    """
    obj, place = args[0], _place(ws, args[1])
    doing = f"search the {spoken(place)} for the {spoken(obj)}"
    _must_reach(ws, place, doing)
    _must_be_open(ws, place, doing)
    if obj not in ws.world.objects:
        return Activity(SEARCH_S / ws.speed, finish=lambda: False)
    return Activity(SEARCH_S / ws.speed, finish=lambda: ws.holding == obj or is_there(ws, obj, place))


_WORD_TRUTH = {"on": True, "true": True, "yes": True, "off": False, "false": False, "no": False}


@simulates("check")
def check(ws: Workspace, args: Sequence[str]) -> Activity:
    """Answer a fact at once: ``[object, relation, value]`` with relation on / in / state / powered / open / holder."""
    subject, relation, value = args
    return Activity(0.0, finish=lambda: _fact(ws, subject, relation, value))


def _fact(ws: Workspace, subject: str, relation: str, value: str) -> bool:
    if relation == "open" or (relation == "state" and value in ("open", "closed") and subject in ws.world.places):
        place = _place(ws, subject)
        if place not in ws.scene.openings:
            raise SkillFailure(f"cannot check whether the {spoken(place)} is {value}: it has no door or drawer")
        if value not in ("open", "closed"):
            raise SkillFailure(f"cannot check 'open' against {value!r}: say open or closed")
        return ws.scene.is_open(place) == (value == "open")
    obj = _object(ws, subject)
    info = ws.world.objects[obj]
    if relation == "powered" or (relation == "state" and value in _WORD_TRUTH and info.switchable):
        if not info.switchable:
            raise SkillFailure(f"cannot check whether the {spoken(obj)} is {value}: it has no switch")
        if value.lower() not in _WORD_TRUTH:
            raise SkillFailure(f"cannot check 'powered' against {value!r}: say on or off")
        return ws.powered[obj] == _WORD_TRUTH[value.lower()]
    loc = ws.scene.locate(obj)
    if relation in ("on", "in"):
        _place(ws, value)
        if loc.relation == relation and loc.place == value:
            return True
        # an object on or in anything within a room is also in that room
        return relation == "in" and ws.world.places[value].is_room and loc.relation != "holder" and ws.world.room_of(loc.place) == value
    if relation == "holder":
        return loc.relation == "holder" and loc.place == value
    if relation == "state":
        return loc.relation != "nowhere" and value in ws.states.get(obj, set())
    raise SkillFailure(f"cannot check {relation!r}: known relations are on, in, state, powered, open, holder")


# ---------------------------------------------------------------------------- dispatch


def check_simulations(simulations: Mapping[str, SkillFunction]) -> None:
    """WorldError unless ``simulations`` has exactly one function for every skill of the table."""
    missing = [name for name in SKILLS if name not in simulations]
    unknown = sorted(name for name in simulations if name not in SKILLS)
    if missing:
        raise WorldError(f"the world cannot simulate the skill(s) {', '.join(missing)}: register a simulation "
                         "function for each with @simulates in decomplex_bt.world.skills")
    if unknown:
        raise WorldError(f"simulation functions for {', '.join(unknown)}, which the skill table does not have: "
                         "add their rows to decomplex_bt.contract.skills")


def begin(ws: Workspace, row: Skill, simulate: SkillFunction, args: Any) -> Activity:
    """Validate the argument list against the skill's row, then start it (SkillFailure on bad args or preconditions)."""
    names = row.param_names
    if not isinstance(args, list) or not all(isinstance(a, str) for a in args):
        raise SkillFailure(f"{row.name} needs a list of {len(names)} names ({', '.join(names)}), got {args!r}")
    if len(args) != len(names):
        raise SkillFailure(f"{row.name} needs {len(names)} argument(s) ({', '.join(names)}), got {len(args)}: {args}")
    return simulate(ws, args)
