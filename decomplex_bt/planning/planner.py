"""Planning a whole Interpretation: ground, confirm and plan each task in control-flow order.

Each task is planned from the state the tasks before it leave (their
actions' effects applied symbolically). A conditional's two branches are
planned separately: ``then`` from the state of the positive outcome (the
object is where it was looked for), ``else`` from the negative one (it is
not: the belief is dropped, so a search elsewhere is what gets planned).

After a conditional, the tasks that follow must run after either branch.
When both branches leave the same beliefs (where the robot stands aside:
the next plan then starts with a navigate) they share one continuation.
When they do not (the pills were found in the cabinet on one branch, in the
drawer on the other) the rest is planned once per branch and appended to
each branch (see ``_Planner._continue``). Re-planning at run time is out of
scope.
"""

from __future__ import annotations

import dataclasses
import re
import time

from decomplex_bt.contract.errors import GroundingError, PlanningError
from decomplex_bt.contract.interpretation import TASK_TYPES, Argument, GraphNode, Interpretation, Task
from decomplex_bt.contract.plan import ExecutionPlan, PlanNode, TaskPlan
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.planning import state as st
from decomplex_bt.planning.confirmation import (
    SPELLING_CONFIRM_THRESHOLD,
    Parent,
    confirm,
    confirm_spelling,
    needs_confirmation,
)
from decomplex_bt.planning.domain import action_of_operator
from decomplex_bt.planning.goals import check_action, effect_check, goal_facts, outcome_states, search_place
from decomplex_bt.planning.grounding import ENTITY_ROLES, GroundedTask, Grounder
from decomplex_bt.planning.problem import problem_text, scope_of
from decomplex_bt.planning.questions import Answerer, Question, RefuseAnswerer
from decomplex_bt.planning.search import SearchTimeout, solve
from decomplex_bt.planning.wording import entity, human, task_phrase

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
    spelling_threshold: float = SPELLING_CONFIRM_THRESHOLD,
) -> ExecutionPlan:
    """The ExecutionPlan of an instruction in a world (GroundingError / PlanningError when there is none).

    Spelling corrections less confident than ``spelling_threshold`` are
    confirmed with the ``answerer`` first.
    """
    t0 = time.perf_counter()
    planner = _Planner(interpretation, world, answerer or RefuseAnswerer(), deadline_s, confirm_threshold)
    confirm_spelling(planner.answerer, interpretation, spelling_threshold)
    nodes, _ = planner.walk(interpretation.graph.nodes, start_state(world, state), None)
    return ExecutionPlan(
        instruction=interpretation.instruction,
        world=world.name,
        nodes=nodes,
        planning_ms=(time.perf_counter() - t0) * 1000.0,
    )


_CONJUNCTION = re.compile(r"\s*,\s*(?:and\s+|or\s+)?|\s+and\s+")


def conjuncts(task: Task) -> list[Task]:
    """The task once per thing of a coordinated theme ("the fan and the lamp"), else just the task.

    Each copy keeps the task's id and its other arguments; the theme becomes
    one conjunct with its own offsets.
    """
    theme = task.argument("theme")
    if theme is None or theme.resolved is not None:
        return [task]
    pieces: list[tuple[str, int]] = []
    pos = 0
    for sep in _CONJUNCTION.finditer(theme.text):
        pieces.append((theme.text[pos:sep.start()], pos))
        pos = sep.end()
    pieces.append((theme.text[pos:], pos))
    pieces = [(text, at) for text, at in pieces if text.strip()]
    if len(pieces) < 2:
        return [task]
    out = []
    for text, at in pieces:
        part = Argument("theme", text, theme.start + at, theme.start + at + len(text))
        arguments = [part if a is theme else a for a in task.arguments]
        out.append(dataclasses.replace(task, arguments=arguments))
    return out


class _Remembering:
    """An Answerer that asks each distinct question once and repeats the answer after that."""

    def __init__(self, inner: Answerer) -> None:
        self.inner = inner
        self.answers: dict[tuple[str, str, str, str], str | None] = {}

    def answer(self, question: Question) -> str | None:
        key = (question.task_id, question.role, question.kind, question.text)
        if key not in self.answers:
            self.answers[key] = self.inner.answer(question)
        return self.answers[key]


def _same_plans(a: list[PlanNode], b: list[PlanNode]) -> bool:
    return [n.to_dict() for n in a] == [n.to_dict() for n in b]


class _Planner:
    """One planning run: the grounder's memory and the options, shared by every task."""

    def __init__(self, interp: Interpretation, world: WorldModel, answerer: Answerer, deadline_s: float, threshold: float) -> None:
        self.interp = interp
        self.world = world
        self.deadline_s = deadline_s
        self.threshold = threshold
        self.answerer = _Remembering(answerer)  # the rest after a conditional may be planned twice
        self.grounder = Grounder(world, self.answerer, interp.instruction, among_others=len(interp.tasks) > 1)
        self.last_theme: str | None = None
        self.sent_to: str | None = None  # the place the previous task sent the robot to

    def _implied_theme(self, task_type: str, parent: Parent | None) -> str | None:
        """What a task without a theme is about: for a branch task its conditional's theme ("if
        you cannot, search the drawer"), or for opening/closing its place ("I reckon the pen is in
        the drawer. Open it"); a bare "search the drawer" keeps looking for the last thing."""
        if parent is not None:
            key = "location" if task_type in ("opening", "closing") else "theme"
            return parent[0].roles.get(key)
        return self.last_theme if task_type == "searching" else None

    def _look_where_sent(self, gt: GroundedTask, state: st.State) -> None:
        """"Go to the bedroom and look for my phone": a search with no place of its own, right
        after the robot was sent somewhere, looks there, unless where the thing is believed to
        be lies in that room anyway (then the more precise place: "go to the kitchen and find
        the milk" still looks in the fridge)."""
        sent, self.sent_to = self.sent_to, None
        if gt.type == "motion" and gt.roles.get("goal") in self.world.places:
            self.sent_to = gt.roles["goal"]
        theme = gt.roles.get("theme")
        if gt.type != "searching" or sent is None or "location" in gt.roles or theme not in self.world.objects:
            return
        believed = st.place_of(state, theme) or self.world.location_of(theme)
        if self.world.room_of(believed) != self.world.room_of(sent):
            gt.roles["location"] = sent

    def walk(self, nodes: list[GraphNode], state: st.State, parent: Parent | None,
             tasks: dict[str, Task] | None = None) -> tuple[list[PlanNode], st.State]:
        """Plan a list of graph nodes in order from ``state``; return their PlanNodes and the end state.

        ``tasks`` supplies tasks that are not the interpretation's own (one
        conjunct of a coordinated theme).
        """
        out: list[PlanNode] = []
        for i, node in enumerate(nodes):
            try:
                task = tasks[node.task] if tasks and node.task in tasks else self.interp.task(node.task)
            except KeyError:
                raise GroundingError(f"the control flow graph names task {node.task!r}, which is not among the tasks") from None
            if not node.is_conditional and len(parts := conjuncts(task)) > 1:
                # "switch off the fan and the lamp": the same task for each thing, in order
                for part in parts:
                    done, state = self.walk([GraphNode(task=part.id, merged=list(node.merged))], state, parent,
                                            tasks={part.id: part})
                    out += done
                continue
            gt = self.grounder.ground(task, state, self._implied_theme(task.type, parent))
            if gt.roles.get("theme") in self.world.objects:
                self.last_theme = gt.roles["theme"]
            self._look_where_sent(gt, state)
            if needs_confirmation(task, self.threshold):
                confirm(self.answerer, self.world, gt, parent, node.is_conditional)
            plan, after = self.plan_task(gt, state, node.is_conditional)
            if not node.is_conditional:
                if plan.actions and plan.actions[-1].name == "search":
                    after, _ = outcome_states(gt, self.world, after, plan.actions[-1])  # assume found
                out.append(PlanNode(plan, merged=list(node.merged)))
                state = after
                continue
            if plan.condition is not None:
                positive, negative = outcome_states(gt, self.world, after, plan.condition)
            else:  # a conditional without an outcome skill: success or failure of the task
                positive, negative = after, st.copy_state(state)
            then, then_end = self.walk(node.then or [], positive, (gt, True))
            else_, else_end = self.walk(node.else_ or [], negative, (gt, False))
            conditional = PlanNode(plan, then=then, else_=else_, merged=list(node.merged))
            out.append(conditional)
            rest = nodes[i + 1 :]
            if not rest:
                return out, st.after_either(then_end, else_end)
            shared, end = self._continue(rest, then_end, else_end, parent, conditional)
            out += shared
            return out, end
        return out, state

    def _continue(
        self, rest: list[GraphNode], then_end: st.State, else_end: st.State, parent: Parent | None, conditional: PlanNode
    ) -> tuple[list[PlanNode], st.State]:
        """Plan the nodes after a conditional so that they run after either branch.

        When the branches leave the world alike (the robot's place aside: the
        next plan then starts with a navigate) one continuation serves both.
        When they do not ("look in the cabinet, else in the drawer; bring them
        to grandma": the pills are in one place or the other) the rest is
        planned for each branch and appended to it, so ``then``/``else`` then
        hold task ids that also follow in the other branch. When the rest
        cannot be planned after one branch (the object was never found; or
        "bring me the juice if it is cold; if it is warm, put it in the
        fridge", where after the first branch the juice is with you), that
        branch shares the other's continuation: it either never reaches the
        impossible step (the juice is not warm) or fails honestly at run time.
        """
        from_then, from_else = st.after_either(then_end, else_end), st.after_either(else_end, then_end)
        if st.same_beliefs(from_then, from_else):
            return self.walk(rest, from_then, parent)
        # first as if the robot could stand anywhere: often the plans agree then
        shared, shared_end = self._try_walk(rest, from_then, parent)
        other, other_end = self._try_walk(rest, from_else, parent)
        if isinstance(shared, Exception):
            if isinstance(other, Exception):
                raise shared
            return other, other_end
        if isinstance(other, Exception) or _same_plans(shared, other):
            return shared, shared_end
        # they differ: plan the rest at the end of each branch, from exactly where it leaves the robot
        then_rest, then_rest_end = self._try_walk(rest, then_end, parent)
        if isinstance(then_rest, Exception):
            then_rest, then_rest_end = shared, shared_end
        else_rest, else_rest_end = self._try_walk(rest, else_end, parent)
        if isinstance(else_rest, Exception):
            else_rest, else_rest_end = other, other_end
        conditional.then = (conditional.then or []) + then_rest
        conditional.else_ = (conditional.else_ or []) + else_rest
        return [], st.after_either(then_rest_end, else_rest_end)

    def _try_walk(self, nodes: list[GraphNode], state: st.State, parent: Parent | None):
        try:
            return self.walk(nodes, state, parent)
        except (GroundingError, PlanningError) as exc:
            return exc, state

    def plan_task(self, gt: GroundedTask, state: st.State, conditional: bool) -> tuple[TaskPlan, st.State]:
        """The actions of one grounded task from ``state``, and the state they leave."""
        world = self.world
        if gt.type == "searching":
            try:
                gt.roles.setdefault("location", search_place(gt, world, state))
            except PlanningError as exc:
                raise PlanningError(f"cannot plan '{self.describe(gt)}' (task {gt.id}): {exc}") from None
        description = self.describe(gt)
        if gt.type not in TASK_TYPES:
            raise PlanningError(f"task {gt.id} has type {gt.type!r}, which is none of {', '.join(TASK_TYPES)}")
        plan = TaskPlan(task_id=gt.id, task_type=gt.type, description=description, grounded=dict(gt.roles))
        if gt.type == "check_state":
            check = check_action(gt, world)
            plan.actions = [check]
            plan.condition = check if conditional else None
            return plan, state
        state = self._believe_the_source(gt, state)
        self._require_known_place(gt, state, description)
        goal = goal_facts(gt, world, state)
        if not goal:  # a motion with no destination among other tasks: theirs move the robot
            return plan, state
        entities = {v for r, v in gt.roles.items() if r in ENTITY_ROLES} | {a for f in goal for a in f[1:]}
        problem = problem_text(world, state, scope_of(world, state, entities), goal, name=gt.id)
        try:
            operators = solve(problem, self.deadline_s)
        except SearchTimeout:
            within = f"{self.deadline_s:.1f}" if self.deadline_s >= 0.1 else f"{self.deadline_s:.2g}"
            raise PlanningError(f"could not plan '{description}' within {within} s (task {gt.id})") from None
        if operators is None:
            raise PlanningError(f"no plan for '{description}' (task {gt.id}): {self._why_unsolvable(gt, state)}")
        plan.actions = [action_of_operator(op) for op in operators]
        after = state
        for action in plan.actions:
            after = st.apply_action(after, world, action)
        if conditional and plan.actions and plan.actions[-1].name == "search":
            plan.condition = plan.actions[-1]
        elif conditional and gt.type != "searching":
            plan.condition = effect_check(world, goal)
            if plan.condition is not None:
                plan.actions.append(plan.condition)
        return plan, after

    def describe(self, gt: GroundedTask) -> str:
        return task_phrase(self.world, gt.type, gt.roles, "user")

    def _believe_the_source(self, gt: GroundedTask, state: st.State) -> st.State:
        """"Take the mug from the cupboard": the robot goes to the cupboard even when the world
        model has the mug elsewhere (it does not know the model is right)."""
        theme, source = gt.roles.get("theme"), gt.roles.get("source")
        if gt.type not in MOVING_TYPES or theme not in self.world.objects or source not in self.world.places:
            return state
        if st.location(state, theme) is not None and st.location(state, theme)[0] == "holder":
            return state  # it is in someone's hands, not at the source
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

    def _why_unsolvable(self, gt: GroundedTask, state: st.State) -> str:
        theme = gt.roles.get("theme")
        where = st.location(state, theme) if theme in self.world.objects else None
        if gt.type in MOVING_TYPES and where and where[0] == "holder" and where[1] != "robot":
            verb = "have" if where[1] == "user" else "has"
            return f"{entity(self.world, where[1], 'robot')} now {verb} the {human(theme)}"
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
