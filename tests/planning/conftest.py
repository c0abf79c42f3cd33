"""An independent checker for plans: the skill table's preconditions over a tiny symbolic world.

It does not use the planner's PDDL or its state bookkeeping: it re-implements
what each skill needs (the skill table, docs/skills.md) and what it changes, walks every
path through the conditionals (then: the object is where it was looked for;
else: it is not) and reports the first action whose precondition fails.

One failure is expected, not an error: on a path where a search or check
said an object is not where it was looked for, a later task may still reach
for it (a continuation that could only be planned for the other branch); the
robot fails there honestly at run time and that path ends.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import pytest

from decomplex_bt.contract.plan import Action, ExecutionPlan, PlanNode
from decomplex_bt.contract.world import WorldModel


class ObjectLost(Exception):
    """An action needs an object this path has established is not where anyone knows."""


@dataclass
class Sim:
    world: WorldModel
    at: str
    holding: str | None = None
    where: dict[str, tuple[str, str] | None] = field(default_factory=dict)  # obj -> (on|in|holder, x)
    opened: dict[str, bool] = field(default_factory=dict)
    powered: dict[str, bool] = field(default_factory=dict)
    trace: list[str] = field(default_factory=list)
    lost: set[str] = field(default_factory=set)

    @classmethod
    def of(cls, world: WorldModel) -> Sim:
        where = {}
        for o in world.objects.values():
            where[o.name] = ("on", o.on) if o.on else ("in", o.inside or o.room)
        return cls(
            world=world,
            at=world.robot_at,
            where=where,
            opened={p.name: bool(p.open) for p in world.places.values() if p.openable},
            powered={o.name: bool(o.powered) for o in world.objects.values() if o.switchable},
        )

    def copy(self) -> Sim:
        return Sim(
            self.world, self.at, self.holding, dict(self.where), dict(self.opened), dict(self.powered),
            list(self.trace), set(self.lost),
        )

    def room(self, place: str) -> str:
        return self.world.room_of(place)

    def accessible(self, place: str) -> bool:
        p = self.world.places[place]
        return not (p.container and p.openable) or self.opened[place]

    def do(self, a: Action) -> None:
        """Apply one action; raise AssertionError naming it when a precondition fails."""
        w, args = self.world, a.args
        self.trace.append(str(a))
        need = lambda ok, why: None if ok else pytest.fail(f"{a} fails: {why}; trace {self.trace}")  # noqa: E731
        if a.name == "navigate":
            need(args[0] in w.places or args[0] in w.people, "unknown place")
            self.at = w.people[args[0]].at if args[0] in w.people else args[0]
        elif a.name == "pick":
            o, p = args
            need(self.at == p, f"robot at {self.at}")
            if o in self.lost and self.where.get(o) not in (("on", p), ("in", p)):
                raise ObjectLost(o)
            need(self.where.get(o) in (("on", p), ("in", p)), f"{o} is {self.where.get(o)}")
            need(self.holding is None, f"holding {self.holding}")
            need(self.accessible(p), f"{p} closed")
            self.holding, self.where[o] = o, ("holder", "robot")
        elif a.name in ("place_on", "place_in"):
            o, p = args
            need(self.at == p, f"robot at {self.at}")
            need(self.holding == o, f"holding {self.holding}")
            if a.name == "place_on":
                need(w.places[p].surface, "not a surface")
            else:
                need(w.places[p].container and self.accessible(p), "not an open container")
            self.holding, self.where[o] = None, ("on" if a.name == "place_on" else "in", p)
        elif a.name in ("open", "close"):
            (c,) = args
            need(self.at == c, f"robot at {self.at}")
            need(w.places[c].openable, "not openable")
            need(self.opened[c] == (a.name == "close"), "already so")
            self.opened[c] = a.name == "open"
        elif a.name in ("switch_on", "switch_off"):
            (o,) = args
            need(w.objects[o].switchable, "not switchable")
            _kind, x = self.where[o]
            if w.places[x].is_room:
                need(self.room(self.at) == x, f"robot at {self.at}, {o} in {x}")
            else:
                need(self.at == x, f"robot at {self.at}, {o} at {x}")
            self.powered[o] = a.name == "switch_on"
        elif a.name == "hand_over":
            o, h = args
            need(self.at == w.people[h].at, f"robot at {self.at}, {h} at {w.people[h].at}")
            need(self.holding == o, f"holding {self.holding}")
            self.holding, self.where[o] = None, ("holder", h)
        elif a.name == "search":
            o, p = args
            # at the place, or (a room) anywhere in it: the skill table's "robot at X"
            need(self.at == p or (w.places[p].is_room and self.room(self.at) == p), f"robot at {self.at}")
            need(self.accessible(p), f"{p} closed")
        elif a.name == "check":
            need(len(args) == 3 and args[1] in ("on", "in", "state", "powered", "open", "holder"), "bad check")
        elif a.name in ("drive", "turn"):
            amount, way = args
            need(float(amount) > 0, "no amount")
            need(way in (("forward", "back") if a.name == "drive" else ("left", "right")), f"bad way {way}")
            if a.name == "drive":
                self.at = "nowhere in particular"  # off the place it was at: the next task must navigate
        else:
            pytest.fail(f"unknown skill {a}")

    def take_the_speakers_word(self, node: PlanNode) -> None:
        """"Take the mug from the cupboard": in the checked world the mug is in the cupboard."""
        g = node.plan.grounded
        source, theme = g.get("source"), g.get("theme")
        if node.plan.task_type in ("taking", "bringing", "placing") and source in self.world.places and theme in self.where:
            here = self.where[theme]
            if here and here[0] != "holder" and (here[1] == source or self.room(here[1]) == source):
                return
            if here is None or here[0] != "holder":
                self.where[theme] = ("on" if self.world.places[source].surface else "in", source)

    def outcome(self, condition: Action, positive: bool) -> None:
        """Make the world agree with the branch: found / true, or not found / false."""
        o = condition.args[0]
        if condition.name == "search" or condition.args[1] in ("on", "in"):
            place = condition.args[-1]
            kind = "on" if self.world.places[place].surface else "in"
            if positive:
                self.where[o] = (kind, place)
            else:
                if self.where.get(o) in (("on", place), ("in", place)):
                    self.where[o] = None  # it is not there, and nobody knows where it is
                self.lost.add(o)  # on this path, reaching for it later may fail honestly
        elif condition.args[1] == "powered":
            self.powered[o] = (condition.args[2] == "on") == positive
        elif condition.args[1] == "open":
            self.opened[o] = (condition.args[2] == "open") == positive


def run_paths(nodes: list[PlanNode], sims: list[Sim]) -> list[Sim]:
    """Run nodes on every simulated world; conditionals fork each world in two."""
    for node in nodes:
        after: list[Sim] = []
        for sim in sims:
            sim.take_the_speakers_word(node)
            try:
                for action in node.plan.actions:
                    sim.do(action)
            except ObjectLost:
                continue  # an honest run-time failure on this path: it ends here
            if node.is_conditional:
                assert node.plan.condition is not None and node.plan.condition == node.plan.actions[-1]
                yes, no = sim.copy(), sim.copy()
                yes.outcome(node.plan.condition, True)
                no.outcome(node.plan.condition, False)
                after += run_paths(node.then or [], [yes]) + run_paths(node.else_ or [], [no])
            else:
                if node.plan.actions and node.plan.actions[-1].name == "search":
                    sim.outcome(node.plan.actions[-1], True)
                after.append(sim)
        sims = after
    return sims


@pytest.fixture
def check_plan() -> Callable[[ExecutionPlan, WorldModel], list[Sim]]:
    """Check every action's preconditions on every path of a plan; return the end worlds."""

    def check(plan: ExecutionPlan, world: WorldModel) -> list[Sim]:
        ends = run_paths(plan.nodes, [Sim.of(world)])
        assert ends, "no path through the plan runs to its end"
        return ends

    return check
