"""The PDDL problem of one task: only the entities the task can involve, in the current state.

A problem holds the task's grounded entities, where they are and their rooms,
the robot's place, what the robot holds and where it could put that down
(the surfaces of the robot's room, else of the rooms involved), and the
container an object is in. So a
world of 200 objects gives the same small problem as one of 20 and plans as
fast (pyperplan's search grows quickly with every extra object: a 20-room, 60-object problem took seconds).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from decomplex_bt.contract.errors import PlanningError
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.planning import state as st
from decomplex_bt.planning.domain import DOMAIN_NAME
from decomplex_bt.planning.goals import Fact


@dataclass
class Scope:
    """The entities a task's problem contains."""

    items: set[str] = field(default_factory=set)
    places: set[str] = field(default_factory=set)
    people: set[str] = field(default_factory=set)


def scope_of(world: WorldModel, state: st.State, entities: set[str]) -> Scope:
    """The entities named plus what planning with them needs (places, rooms, put-down surfaces)."""
    scope = Scope()
    robot_at = state["robot"]["at"]
    if robot_at not in world.places and robot_at != st.SOMEWHERE:
        raise PlanningError(f"the robot is at {robot_at!r}, which is not a place of world {world.name!r}")
    if robot_at in world.places:
        scope.places.add(robot_at)
    held = state["robot"].get("holding")
    if held:
        scope.items.add(held)
    for name in entities:
        kind = world.kind_of(name)
        if kind == "object":
            scope.items.add(name)
        elif kind == "person":
            scope.people.add(name)
            scope.places.add(world.people[name].at)
        else:
            scope.places.add(name)
    for item in scope.items:
        where = st.location(state, item)
        if where and where[0] == "holder" and where[1] in world.people:
            scope.people.add(where[1])
            scope.places.add(world.people[where[1]].at)
        elif where and where[0] != "holder":
            scope.places.add(where[1])
    scope.places |= {world.room_of(p) for p in list(scope.places)}
    if held and held not in entities:
        # the gripper may have to be emptied first: offer the surfaces where the robot is
        # (its room), else those of the other rooms involved
        here = world.room_of(robot_at) if robot_at in world.places else None
        near = [p.name for p in world.places.values() if p.surface and here and p.room == here]
        rooms = {world.room_of(p) for p in scope.places}
        farther = [p.name for p in world.places.values() if p.surface and p.room in rooms]
        scope.places |= set(near or farther or [next(p.name for p in world.places.values() if p.surface)])
    return scope


def _fact(f: Fact) -> str:
    return "(" + " ".join(f) + ")"


def _reaches(world: WorldModel, state: st.State, appliance: str, places: set[str]) -> list[str]:
    """The places from which an appliance can be operated: its surface, or anywhere in its room."""
    where = st.location(state, appliance)
    if where is None or where[0] == "holder":
        return []
    place = where[1]
    if world.places[place].is_room:
        return sorted(p for p in places if world.room_of(p) == place)
    return [place] if place in places else []


def problem_text(world: WorldModel, state: st.State, scope: Scope, goal: list[Fact], name: str = "task") -> str:
    """The PDDL problem over ``scope`` in ``state`` with ``goal``."""
    init: list[Fact] = [("robot-at", state["robot"]["at"])]
    held = state["robot"].get("holding")
    init.append(("holding", held) if held else ("handempty",))
    for p in sorted(scope.places):
        place = world.places[p]
        if place.is_room or place.surface:
            init.append(("accessible", p))
        if place.surface:
            init.append(("surface", p))
        if place.container:
            init.append(("container", p))
        if place.openable:
            opened = st.is_open(state, world, p)
            init.append(("is-open", p) if opened else ("closed", p))
            if opened and place.container:
                init.append(("accessible", p))
    for h in sorted(scope.people):
        init.append(("person-at", h, world.people[h].at))
    for o in sorted(scope.items):
        obj = world.objects[o]
        where = st.location(state, o)
        if where and where[0] != "holder" and where[1] in scope.places:
            init.append(("obj-at", o, where[1]))
        elif where and where[0] == "holder" and where[1] in scope.people:
            init.append(("has", where[1], o))
        stands_in_room = obj.switchable and where is not None and where[0] == "in" and world.places[where[1]].is_room
        if not stands_in_room:
            init.append(("portable", o))
        if obj.switchable:
            powered = state["objects"].get(o, {}).get("powered", obj.powered)
            init.append(("powered", o) if powered else ("unpowered", o))
            init += [("reach", p, o) for p in _reaches(world, state, o, scope.places)]
    rooms = sorted(p for p in scope.places if world.places[p].is_room)
    if state["robot"]["at"] == st.SOMEWHERE:
        rooms.append(st.SOMEWHERE)
    furniture = sorted(p for p in scope.places if not world.places[p].is_room)
    objects = []
    for names, typ in ((rooms, "room"), (furniture, "furniture"), (sorted(scope.items), "item"), (sorted(scope.people), "person")):
        if names:
            objects.append(f"    {' '.join(names)} - {typ}")
    goal_text = " ".join(_fact(f) for f in goal)
    return (
        f"(define (problem {name}) (:domain {DOMAIN_NAME})\n"
        f"  (:objects\n" + "\n".join(objects) + ")\n"
        "  (:init\n    " + "\n    ".join(_fact(f) for f in init) + ")\n"
        f"  (:goal (and {goal_text})))\n"
    )
