"""Goal templates: what each grounded task type asks of the world, as PDDL goal facts.

motion → the robot is at the goal (a person's place for a person), or, for a relative
motion ("back up a little"), has moved so from where it stood (:func:`relative_goal`);
bringing → the beneficiary has the object, or it is on/in the goal place
(brought to a room: the robot stands there holding it); taking → the robot
holds it (taken *to* someone or somewhere, as bringing); placing → it is on/in the goal; searching → the robot has searched
the place (the outcome comes at run time); switching → powered/unpowered;
opening/closing → open/closed. check_state has no goal: it is one ``check``.
:func:`task_goal` states the same facts as the typed goal the run checks
against the world afterwards (:mod:`decomplex_bt.contract.goals`).
"""

from __future__ import annotations

from decomplex_bt.contract.errors import PlanningError
from decomplex_bt.contract.extensions import TASK_TYPE_SPECS
from decomplex_bt.contract.goals import MOVED, STATE, Goal, GoalCondition
from decomplex_bt.contract.motion import RelativeMotion
from decomplex_bt.contract.plan import Action
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.planning import state as st
from decomplex_bt.planning.grounding import GroundedTask
from decomplex_bt.planning.wording import human, preposition

Fact = tuple[str, ...]


def place_of_target(world: WorldModel, name: str) -> str:
    """Where the robot goes for a target: a person's place, else the place itself."""
    return world.people[name].at if name in world.people else name


def search_place(gt: GroundedTask, world: WorldModel, state: st.State) -> str:
    """Where a searching task looks: the place it names, else where the object is believed to be.

    A named place is searched even when the world model says the object is
    elsewhere: the robot does not know that the model is right.
    """
    if "location" in gt.roles:
        return place_of_target(world, gt.roles["location"])
    theme = gt.roles["theme"]
    if theme not in world.objects:  # a thing the world file does not list: look around where the robot is
        here = state["robot"]["at"]
        if here in world.places:
            return world.room_of(here)
        raise PlanningError(f"I do not know where to look for the {human(theme)}; say where to search")
    believed = st.place_of(state, theme)
    if believed:
        return believed
    ruled_out = state["objects"].get(theme, {}).get("not_at", [])
    expected = world.location_of(theme)
    if expected not in ruled_out:
        return expected
    raise PlanningError(
        f"I do not know where else to look for the {human(theme)} (not at: {', '.join(map(human, ruled_out))}); "
        "say where to search"
    )


def spots_of(world: WorldModel, room: str, first: str | None = None) -> list[str]:
    """Where things can be in a room: its surfaces and containers, in world-file order, then the
    room at large (what stands or lies in it), with ``first`` (where the thing is believed to
    be) first when it is one of them."""
    spots = [p.name for p in world.places.values() if p.room == room and (p.surface or p.container)] + [room]
    if first in spots:
        spots.remove(first)
        spots.insert(0, first)
    return spots


def seeing_place(world: WorldModel, state: st.State, check: Action) -> str | None:
    """Where the robot must be to see what a ``check`` asks (perception needs presence); None
    when it needs to go nowhere (it holds the thing, or nobody knows where the thing is).

    On / in a place: that place (a person: where they are). A door's or drawer's state: the
    place itself. An appliance's power or an object's state: where the object is believed to be.
    """
    subject, relation, value = check.args
    if relation in ("on", "in"):
        return value if value in world.places else None
    if relation == "holder":
        return world.people[value].at if value in world.people else None
    if subject in world.places:
        return subject
    if subject not in world.objects:
        return None
    return st.place_of(state, subject)


def _on_or_in(world: WorldModel, obj: str, place: str) -> list[Fact]:
    """The object on/in a place; a room means its first surface (the robot does not drop things on the floor)."""
    if world.places[place].is_room:
        surfaces = [p.name for p in world.places.values() if p.room == place and p.surface]
        if not surfaces:
            raise PlanningError(f"the {human(place)} has no surface to put the {human(obj)} on")
        place = surfaces[0]
    return [("obj-at", obj, place)]


def goal_facts(gt: GroundedTask, world: WorldModel, state: st.State) -> list[Fact]:
    """The PDDL goal of a grounded task (empty for check_state, which is not planned)."""
    r, t = gt.roles, gt.type
    spec = TASK_TYPE_SPECS.get(t)
    if spec is not None:  # an extension's task type: its goal templates over the grounded roles
        return spec.goal_facts(r)
    if t == "motion":
        return [("robot-at", place_of_target(world, r["goal"]))] if "goal" in r else []
    if t == "bringing" or (t == "taking" and ("beneficiary" in r or "goal" in r)):
        # "take the apple to Anna" carries it somewhere: a bringing in all but the verb
        to = r.get("beneficiary") or r["goal"]
        if to in world.people:
            return [("has", to, r["theme"])]
        if world.places[to].is_room:
            return [("robot-at", to), ("holding", r["theme"])]
        return [("obj-at", r["theme"], to)]
    if t == "taking":
        return [("holding", r["theme"])]
    if t == "placing":
        if r["goal"] in world.people:
            return [("has", r["goal"], r["theme"])]
        return _on_or_in(world, r["theme"], r["goal"])
    if t == "searching":
        return [("searched", r["theme"], search_place(gt, world, state))]
    if t == "switching":
        return [("powered" if r["state"] == "on" else "unpowered", r["theme"])]
    if t == "opening":
        return [("is-open", r["theme"])]
    if t == "closing":
        return [("closed", r["theme"])]
    return []


def relative_goal(motion: RelativeMotion) -> Goal:
    """The goal of a relative motion: the robot has moved so from where the task began (checked on its pose)."""
    return Goal((GoalCondition(MOVED, "robot", motion.expected()),))


def check_action(gt: GroundedTask, world: WorldModel) -> Action:
    """The single ``check`` of a check_state task: [object, relation, value]."""
    r = gt.roles
    theme = r["theme"]
    # with a state the location only says which one ("if the fan in the bedroom is running")
    if "location" in r and "state" not in r:
        place = r["location"]
        if place in world.people:
            return Action("check", (theme, "holder", place))
        return Action("check", (theme, "on" if world.places[place].surface else "in", place))
    word = r.get("state", "")
    if word in ("on", "off"):
        return Action("check", (theme, "powered", word))
    if word in ("open", "closed"):
        return Action("check", (theme, "open", word))
    return Action("check", (theme, "state", word))


def effect_check(world: WorldModel, goal: list[Fact]) -> Action | None:
    """A ``check`` that tells whether a task's goal was reached, for a conditional task with no
    outcome skill of its own ("turn on the lamp, and if it does not work, ..."): done = positive."""
    for fact in goal:
        name, args = fact[0], fact[1:]
        if name == "has":
            return Action("check", (args[1], "holder", args[0]))
        if name == "holding":
            return Action("check", (args[0], "holder", "robot"))
        if name == "obj-at":
            return Action("check", (args[0], "on" if world.places[args[1]].surface else "in", args[1]))
        if name in ("powered", "unpowered"):
            return Action("check", (args[0], "powered", "on" if name == "powered" else "off"))
        if name in ("is-open", "closed"):
            return Action("check", (args[0], "open", "open" if name == "is-open" else "closed"))
    return None


def outcome_states(gt: GroundedTask, world: WorldModel, state: st.State, condition: Action) -> tuple[st.State, st.State]:
    """The states a conditional task leaves when its outcome is positive and when it is negative.

    Found / true: the object is where it was looked for (a later "bring it"
    picks it up there). Not found / false: it is not there, so the belief that
    it is there is dropped and the other branch plans from that.
    """
    positive, negative = st.copy_state(state), st.copy_state(state)
    if condition.name == "search" or condition.args[1] in ("on", "in"):
        obj, place = condition.args[0], condition.args[-1]
        if st.location(state, obj) != ("holder", "robot"):
            st.put(positive, world, obj, place)
            st.rule_out(negative, obj, place)
    elif condition.args[1] == "holder":
        if st.location(state, condition.args[0]) != ("holder", condition.args[2]):
            st.give(positive, condition.args[0], condition.args[2])
    elif condition.args[1] == "powered":
        on = condition.args[2] == "on"
        st.set_powered(positive, condition.args[0], on)
        st.set_powered(negative, condition.args[0], not on)
    elif condition.args[1] == "open" and condition.args[0] in world.places:
        is_open = condition.args[2] == "open"
        st.set_open(positive, condition.args[0], is_open)
        st.set_open(negative, condition.args[0], not is_open)
    return positive, negative


def task_goal(world: WorldModel, facts: list[Fact]) -> Goal:
    """The typed goal of a task from its PDDL goal facts: what is checked in the world after it ran."""
    conditions: list[GoalCondition] = []
    for fact in facts:
        name, args = fact[0], fact[1:]
        if name == "robot-at":
            conditions.append(GoalCondition("robot_at", args[0]))
        elif name == "has":
            conditions.append(GoalCondition("holder", args[1], args[0]))
        elif name == "holding":
            conditions.append(GoalCondition("holder", args[0], "robot"))
        elif name == "obj-at":
            conditions.append(GoalCondition(preposition(world, args[1]), args[0], args[1]))
        elif name in ("powered", "unpowered"):
            conditions.append(GoalCondition("powered", args[0], name == "powered"))
        elif name in ("is-open", "closed"):
            conditions.append(GoalCondition("open", args[0], name == "is-open"))
        elif name == "searched":
            conditions.append(GoalCondition("seen", args[0], args[1], preposition=preposition(world, args[1])))
        elif (word := _state_of(name)) is not None:  # an extension's predicate the world reports as a state
            conditions.append(GoalCondition(STATE, args[0], word))
    return Goal(tuple(conditions))


def _state_of(predicate: str) -> str | None:
    """The state word an installed extension says a goal predicate is ("filled" -> "full"), or None."""
    return next((s.states[predicate] for s in TASK_TYPE_SPECS.values() if predicate in s.states), None)
