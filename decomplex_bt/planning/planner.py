"""Planning a whole Interpretation: ground, confirm and plan each task in control-flow order.

Each task is planned from the state the tasks before it leave (their
actions' effects applied symbolically). A conditional's two branches are
planned separately: ``then`` from the state of the positive outcome (the
object is where it was looked for), ``else`` from the negative one (it is
not: the belief is dropped, so a search elsewhere is what gets planned).

After a conditional, planning continues from the end state of the ``then``
branch (the outcome the speaker expects: people ask the robot to look where
they believe things are), except that when the branches leave the robot in
different places the next plan starts with a navigate, so it runs after
either branch. What else differs (an object handed over on one branch and
not found on the other) is taken from the then-branch; on the other path the
robot fails honestly at run time. Re-planning at run time is out of scope.
"""

from __future__ import annotations

import time

from decomplex_bt.errors import GroundingError, PlanningError
from decomplex_bt.interpretation import GraphNode, Interpretation
from decomplex_bt.planning import state as st
from decomplex_bt.planning.confirmation import Parent, confirm, needs_confirmation
from decomplex_bt.planning.domain import action_of_operator
from decomplex_bt.planning.goals import check_action, goal_facts, outcome_states, search_place
from decomplex_bt.planning.grounding import ENTITY_ROLES, Grounder, GroundedTask
from decomplex_bt.planning.plan import ExecutionPlan, PlanNode, TaskPlan
from decomplex_bt.planning.problem import problem_text, scope_of
from decomplex_bt.planning.questions import Answerer, RefuseAnswerer
from decomplex_bt.planning.search import SearchTimeout, solve
from decomplex_bt.planning.wording import human, task_phrase
from decomplex_bt.world.model import WorldModel

#: task types that move their theme, so its place must be known
MOVING_TYPES = ("bringing", "taking", "placing")


def start_state(world: WorldModel, state: dict | None) -> st.State:
    """The world file's state, overridden by a given (live) state in CONTRACT §4 form."""
    start = world.initial_state()
    if state is None:
        return start
    robot = state.get("robot") or {}
    start["robot"].update({k: robot[k] for k in ("at", "holding") if k in robot})
    for section in ("objects", "places"):
        for name, entry in (state.get(section) or {}).items():
            start[section][name] = {k: v for k, v in entry.items() if k != "pose"}
    return start


def plan_interpretation(
    interpretation: Interpretation,
    world: WorldModel,
    *,
    answerer: Answerer | None = None,
    state: dict | None = None,
    deadline_s: float = 5.0,
    confirm_threshold: float = 0.5,
) -> ExecutionPlan:
    """The ExecutionPlan of an instruction in a world (GroundingError / PlanningError when there is none)."""
    t0 = time.perf_counter()
    planner = _Planner(interpretation, world, answerer or RefuseAnswerer(), deadline_s, confirm_threshold)
    nodes, _ = planner.walk(interpretation.graph.nodes, start_state(world, state), None)
    return ExecutionPlan(
        instruction=interpretation.instruction,
        world=world.name,
        nodes=nodes,
        planning_ms=(time.perf_counter() - t0) * 1000.0,
    )


class _Planner:
    """One planning run: the grounder's memory and the options, shared by every task."""

    def __init__(self, interp: Interpretation, world: WorldModel, answerer: Answerer, deadline_s: float, threshold: float) -> None:
        self.interp = interp
        self.world = world
        self.answerer = answerer
        self.deadline_s = deadline_s
        self.threshold = threshold
        self.grounder = Grounder(world, answerer)
        self.last_theme: str | None = None

    def _implied_theme(self, task_type: str, parent: Parent | None) -> str | None:
        """What a task without a theme is about: its conditional's theme; a bare "search the
        drawer" keeps looking for the last thing the instruction was about."""
        implied = parent[0].roles.get("theme") if parent else None
        if implied is None and task_type == "searching":
            implied = self.last_theme
        return implied if implied in self.world.objects else None

    def walk(self, nodes: list[GraphNode], state: st.State, parent: Parent | None) -> tuple[list[PlanNode], st.State]:
        """Plan a list of graph nodes in order from ``state``; return their PlanNodes and the end state."""
        out: list[PlanNode] = []
        for node in nodes:
            try:
                task = self.interp.task(node.task)
            except KeyError:
                raise GroundingError(f"the control flow graph names task {node.task!r}, which is not among the tasks") from None
            gt = self.grounder.ground(task, state, self._implied_theme(task.type, parent))
            if gt.roles.get("theme") in self.world.objects:
                self.last_theme = gt.roles["theme"]
            if needs_confirmation(task, self.threshold):
                confirm(self.answerer, self.world, gt, parent, node.is_conditional)
            plan, after = self.plan_task(gt, state, node.is_conditional)
            if node.is_conditional:
                if plan.condition is not None:
                    positive, negative = outcome_states(gt, self.world, after, plan.condition)
                else:  # a conditional without an outcome skill: success or failure of the task
                    positive, negative = after, st.copy_state(state)
                then, then_end = self.walk(node.then or [], positive, (gt, True))
                else_, else_end = self.walk(node.else_ or [], negative, (gt, False))
                state = st.after_either(then_end, else_end)
                out.append(PlanNode(plan, then=then, else_=else_, merged=list(node.merged)))
            else:
                if plan.actions and plan.actions[-1].name == "search":
                    after, _ = outcome_states(gt, self.world, after, plan.actions[-1])  # assume found
                out.append(PlanNode(plan, merged=list(node.merged)))
                state = after
        return out, state

    def plan_task(self, gt: GroundedTask, state: st.State, conditional: bool) -> tuple[TaskPlan, st.State]:
        """The actions of one grounded task from ``state``, and the state they leave."""
        world = self.world
        if gt.type == "searching":
            try:
                gt.roles.setdefault("location", search_place(gt, world, state))
            except PlanningError as exc:
                raise PlanningError(f"cannot plan '{self.describe(gt)}' (task {gt.id}): {exc}") from None
        description = self.describe(gt)
        plan = TaskPlan(task_id=gt.id, task_type=gt.type, description=description, grounded=dict(gt.roles))
        if gt.type == "check_state":
            check = check_action(gt, world)
            plan.actions = [check]
            plan.condition = check if conditional else None
            return plan, state
        state = self._believe_the_source(gt, state)
        self._require_known_place(gt, state, description)
        goal = goal_facts(gt, world, state)
        entities = {v for r, v in gt.roles.items() if r in ENTITY_ROLES} | {a for f in goal for a in f[1:]}
        problem = problem_text(world, state, scope_of(world, state, entities), goal, name=gt.id)
        try:
            operators = solve(problem, self.deadline_s)
        except SearchTimeout:
            within = f"{self.deadline_s:.1f}" if self.deadline_s >= 0.1 else f"{self.deadline_s:.2g}"
            raise PlanningError(f"could not plan '{description}' within {within} s (task {gt.id})") from None
        if operators is None:
            raise PlanningError(f"no plan for '{description}' (task {gt.id}): {self._why_unsolvable(gt)}")
        plan.actions = [action_of_operator(op) for op in operators]
        after = state
        for action in plan.actions:
            after = st.apply_action(after, world, action)
        if conditional and plan.actions and plan.actions[-1].name == "search":
            plan.condition = plan.actions[-1]
        return plan, after

    def describe(self, gt: GroundedTask) -> str:
        return task_phrase(self.world, gt.type, gt.roles, "user")

    def _believe_the_source(self, gt: GroundedTask, state: st.State) -> st.State:
        """"Take the mug from the cupboard": the robot goes to the cupboard even when the world
        model has the mug elsewhere (it does not know the model is right)."""
        theme, source = gt.roles.get("theme"), gt.roles.get("source")
        if gt.type not in MOVING_TYPES or theme not in self.world.objects or source not in self.world.places:
            return state
        if st.location(state, theme) == ("holder", "robot"):
            return state
        believed = st.place_of(state, theme)
        if believed == source or (believed and self.world.places[source].is_room and self.world.room_of(believed) == source):
            return state
        trusting = st.copy_state(state)
        st.put(trusting, self.world, theme, source)
        return trusting

    def _require_known_place(self, gt: GroundedTask, state: st.State, description: str) -> None:
        theme = gt.roles.get("theme")
        if gt.type in MOVING_TYPES and theme in self.world.objects and st.location(state, theme) is None:
            ruled_out = state["objects"].get(theme, {}).get("not_at", [])
            raise PlanningError(
                f"cannot plan '{description}' (task {gt.id}): on this branch the {human(theme)} was not found "
                f"({', '.join(map(human, ruled_out)) or 'unknown place'}), so I do not know where to get it"
            )

    def _why_unsolvable(self, gt: GroundedTask) -> str:
        theme = gt.roles.get("theme")
        if gt.type in MOVING_TYPES and theme in self.world.objects:
            o = self.world.objects[theme]
            if o.switchable and not o.on and not o.inside:
                return f"the {human(theme)} stands in the {human(o.room or '')} and cannot be carried"
        goal = gt.roles.get("goal")
        if gt.type == "placing" and goal in self.world.places:
            p = self.world.places[goal]
            if not (p.surface or p.container or p.is_room):
                return f"the {human(goal)} is not something to put things on or in"
        return "its goal cannot be reached from the current state with the robot's skills"
