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

Searching looks where things can be: a room is searched spot by spot (its
surfaces and containers, the believed place first), one conditional per spot
whose positive branch carries on with what follows and whose negative branch
looks at the next spot (``_Planner._search_spots``); a closed container is
opened to look into. A ``check`` is preceded by going where the robot can see
what it asks. Containers the robot opened for its own needs are closed again
once it is done with them (``_Planner._leave_as_found``), unless the person
asked for them open.
"""

from __future__ import annotations

import dataclasses
import re
import time

from decomplex_bt.contract.errors import GroundingError, PlanningError
from decomplex_bt.contract.extensions import task_types
from decomplex_bt.contract.interpretation import Argument, GraphNode, Interpretation, Task
from decomplex_bt.contract.plan import Action, ExecutionPlan, PlanNode, TaskPlan
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.planning import state as st
from decomplex_bt.planning.confirmation import (
    SPELLING_CONFIRM_THRESHOLD,
    Parent,
    confirm,
    confirm_spelling,
    needs_confirmation,
)
from decomplex_bt.planning.domain import action_of_operator
from decomplex_bt.planning.goals import (
    check_action,
    effect_check,
    goal_facts,
    outcome_states,
    relative_goal,
    search_place,
    seeing_place,
    spots_of,
    task_goal,
)
from decomplex_bt.planning.grounding import GroundedTask, Grounder, entity_roles
from decomplex_bt.planning.problem import problem_text, scope_of
from decomplex_bt.planning.questions import Answerer, Question, RefuseAnswerer
from decomplex_bt.planning.search import SearchTimeout, solve
from decomplex_bt.planning.wording import entity, human, task_phrase

#: task types that move their theme, so its place must be known
MOVING_TYPES = ("bringing", "taking", "placing")

#: how many spot searches the room searches of one instruction may plan (each may have what
#: follows planned once per spot, so "look for it in the kitchen and bring it" brings it from where
#: it was found); past it a room search looks at the room as a whole and what follows is planned
#: once, which keeps instructions with many (or nested) room searches small and fast
SPOT_BUDGET = 40
#: how many negative-branch searches in one instruction may carry on with the positive branch
FOLLOW_BUDGET = 10
#: words that refer back to a thing ("bring it", "take them")
PRONOUN_WORDS = frozenset({"it", "them", "they", "that", "this", "those", "these", "one", "ones"})


def start_state(world: WorldModel, state: WorldState | dict | None) -> st.State:
    """The world file's state, overridden by a given (live) state: a WorldState, or a state dict."""
    start = world.initial_state()
    if state is None:
        return start
    live = (state if isinstance(state, WorldState) else WorldState.from_dict(state)).final_state()
    if live["robot"]["at"] is not None:
        start["robot"].update(at=live["robot"]["at"], holding=live["robot"]["holding"])
    for section in ("objects", "places"):
        start[section].update(live[section])
    return start


def plan_interpretation(
    interpretation: Interpretation,
    world: WorldModel,
    *,
    answerer: Answerer | None = None,
    state: WorldState | dict | None = None,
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
        #: the positive branch of each conditional, by its grounded task, for a search of the
        #: same thing in the negative branch to carry on with ("if you cannot, search the desk")
        self.positive_of: dict[int, list[GraphNode]] = {}
        self.confirmed: set[str] = set()  # ids of the tasks the person confirmed
        self.spot_budget = SPOT_BUDGET  # spot searches left that may plan what follows once per spot
        self.follow_budget = FOLLOW_BUDGET  # negative-branch searches left that may carry on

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
        if gt.type != "searching" or sent is None or "location" in gt.roles or theme is None:
            return
        if theme not in self.world.objects:  # a thing the world file does not list: look there
            gt.roles["location"] = sent
            return
        believed = st.place_of(state, theme) or self.world.location_of(theme)
        if self.world.room_of(believed) != self.world.room_of(sent):
            gt.roles["location"] = sent

    def _follow_through(self, node: GraphNode, gt: GroundedTask, parent: Parent | None) -> GraphNode:
        """"Bring me my glasses if you find them on the nightstand; if not, search the desk": a
        search for the same thing in a negative branch, when found, carries on with the positive
        branch's tasks (bring them from where they were found)."""
        if node.is_conditional or gt.type != "searching" or parent is None or parent[1] or self.follow_budget <= 0:
            return node
        then = self.positive_of.get(id(parent[0]))
        if not then or gt.roles.get("theme") != parent[0].roles.get("theme"):
            return node
        if any(n.is_conditional for n in then):  # only plain tasks: nested conditions would multiply
            return node
        self.follow_budget -= 1
        return GraphNode(task=node.task, then=list(then), else_=[], merged=list(node.merged))

    def walk(self, nodes: list[GraphNode], state: st.State, parent: Parent | None,
             tasks: dict[str, Task] | None = None, settle: bool = True) -> tuple[list[PlanNode], st.State]:
        """Plan a list of graph nodes in order from ``state``; return their PlanNodes and the end state.

        ``tasks`` supplies tasks that are not the interpretation's own (one
        conjunct of a coordinated theme). With ``settle`` the list ends by
        closing what the robot opened for its own needs and left open (a
        container it looked into); without, the caller plans what follows.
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
                                            tasks={part.id: part}, settle=False)
                    out += done
                continue
            gt = self.grounder.ground(task, state, self._implied_theme(task.type, parent))
            if gt.roles.get("theme") in self.world.objects:
                self.last_theme = gt.roles["theme"]
            self._look_where_sent(gt, state)
            node = self._follow_through(node, gt, parent)
            if needs_confirmation(task, self.threshold) and task.id not in self.confirmed:
                confirm(self.answerer, self.world, gt, parent, node.is_conditional)
                self.confirmed.add(task.id)  # once: a task planned again on another path is the same task
            spots = self._spots(gt, state)
            if len(spots) > self.spot_budget:  # too many room searches in one instruction: look at the room
                spots = []
            if len(spots) > 1:  # a room: look at each place in it, carrying on from where it is found
                rest = nodes[i + 1 :]
                if self._needs_where_found(rest, gt):
                    done, end = self._search_spots(node, gt, spots, state, parent, rest)
                    return out + done, end
                done, state = self._search_spots(node, gt, spots, state, parent, [])
                out += done  # what follows does not need the thing: planned once, after any spot
                continue
            if spots:
                gt.roles["location"] = spots[0]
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
            self.positive_of[id(gt)] = node.then or []
            rest = nodes[i + 1 :]
            # with tasks after it, a container a branch left open is for them to use or close
            then, then_end = self.walk(node.then or [], positive, (gt, True), settle=not rest)
            else_, else_end = self.walk(node.else_ or [], negative, (gt, False), settle=not rest)
            conditional = PlanNode(plan, then=then, else_=else_, merged=list(node.merged))
            out.append(conditional)
            if not rest:
                return out, st.after_either(then_end, else_end)
            shared, end = self._continue(rest, then_end, else_end, parent, conditional)
            out += shared
            return out, end
        if settle:
            state = self._settle(out, state, parent)
        return out, state

    # ------------------------------------------------------------------ searching where things can be

    def _spots(self, gt: GroundedTask, state: st.State) -> list[str]:
        """For a searching task whose place is a room, the places in it where things can be (the
        believed one first); empty for any other task (and a room with nowhere to look into)."""
        if gt.type != "searching":
            return []
        try:
            place = gt.roles.setdefault("location", search_place(gt, self.world, state))
        except PlanningError as exc:
            raise PlanningError(f"cannot plan '{self.describe(gt)}' (task {gt.id}): {exc}") from None
        if place not in self.world.places or not self.world.places[place].is_room:
            return []
        theme = gt.roles["theme"]
        ruled_out = state["objects"].get(theme, {}).get("not_at", [])  # just looked there: not again
        spots = spots_of(self.world, place, st.place_of(state, theme) if theme in self.world.objects else None)
        return [spot for spot in spots if spot not in ruled_out] or spots

    def _needs_where_found(self, rest: list[GraphNode], gt: GroundedTask) -> bool:
        """Whether the nodes after a room search must be planned once per spot: some task among them
        moves a thing ("bring it to me") that may be the one searched for (its theme is a pronoun,
        left out, or names it). Bounded by :data:`SPOT_BUDGET`."""
        if not rest or self.spot_budget <= 0:
            return False
        theme = gt.roles.get("theme", "")
        names = {theme, *(w.lower() for w in (theme.split("_")))}
        for graph_node in (n for top in rest for n in top.walk()):
            try:
                task = self.interp.task(graph_node.task)
            except KeyError:
                continue
            if task.type not in MOVING_TYPES:
                continue
            argument = task.argument("theme")
            if argument is None:
                return True
            words = set(re.findall(r"[a-z]+", argument.value.lower()))
            if words & PRONOUN_WORDS or words & names or theme in self.world.entities_matching(argument.value):
                return True
        return False

    def _search_spots(self, node: GraphNode, gt: GroundedTask, spots: list[str], state: st.State,
                      parent: Parent | None, rest: list[GraphNode]) -> tuple[list[PlanNode], st.State]:
        """A room search: one conditional per spot ("found at any spot = found"). Found at a spot,
        the task's positive branch and then ``rest`` (the nodes after it) are planned from there,
        so "bring it" picks it up where it was found; not found, the next spot is looked at; after
        the last, the negative branch and then ``rest`` where it can be planned (else that path
        ends: nothing was found to carry on with)."""
        room = gt.roles["location"]

        def look(k: int, state: st.State) -> tuple[list[PlanNode], st.State]:
            self.spot_budget -= 1
            at_spot = GroundedTask(gt.task, {**gt.roles, "location": spots[k]}, dict(gt.texts))
            plan, after = self.plan_task(at_spot, state, True)
            plan.searches_in = room
            assert plan.condition is not None
            positive, negative = outcome_states(at_spot, self.world, after, plan.condition)
            # every path of the chain ends settled (the paths diverge, so what follows them must not
            # find a container open on one and closed on another); only "found, then straight on
            # with the rest" keeps a container open for the rest to use
            then, then_end = self.walk(node.then or [], positive, (at_spot, True), settle=not rest or bool(node.then))
            if rest:
                more, then_end = self.walk(rest, then_end, parent)
                then += more
            if k + 1 < len(spots):
                else_, else_end = look(k + 1, negative)
            else:
                self.positive_of[id(at_spot)] = node.then or []
                else_, else_end = self.walk(node.else_ or [], negative, (at_spot, False),
                                            settle=not rest or bool(node.else_))
                if rest:
                    more_or_error, end = self._try_walk(rest, else_end, parent)
                    if not isinstance(more_or_error, Exception):
                        else_, else_end = else_ + more_or_error, end
                    else:
                        else_end = self._settle(else_, else_end, (at_spot, False))
            return [PlanNode(plan, then=then, else_=else_, merged=list(node.merged))], st.after_either(then_end, else_end)

        return look(0, state)

    # ------------------------------------------------------------------ leaving things as found

    def _leave_as_found(self, gt: GroundedTask, state: st.State, actions: list[Action],
                        looks_last: bool) -> tuple[list[Action], st.State]:
        """The task's actions with a ``close`` after the last one that needs each container the robot
        opened only for its own needs (to reach or look into something), and the state they leave.

        A container the person asked to open stays open. One the last action still looks into
        (a search or check that chooses a branch, or a plain search) stays open and marked: what
        comes next closes it, or the end of the list does (:meth:`_settle`). The robot is at such a
        container as long as it is marked, because a task that moves it away closes it first.
        """
        asked_open = gt.roles.get("theme") if gt.type == "opening" else None
        marked = set(st.opened_by_robot(state))
        marked |= {a.args[0] for a in actions if a.name == "open" and a.args[0] != asked_open}
        marked.discard(asked_open or "")
        plain_after = state
        for action in actions:
            plain_after = st.apply_action(plain_after, self.world, action)
        out = list(actions)
        kept: list[str] = []
        for container in sorted(marked):
            if not st.is_open(plain_after, self.world, container):
                continue  # the task closes it itself ("close the fridge")
            uses = [k for k, a in enumerate(out) if container in a.args]
            last = uses[-1] if uses else -1
            if not out or (looks_last and last == len(out) - 1):
                kept.append(container)
                continue
            out.insert(last + 1, Action("close", (container,)))
        after = state
        for action in out:
            after = st.apply_action(after, self.world, action)
        for container in kept:
            st.mark_opened(after, container, True)
        if asked_open:
            st.mark_opened(after, asked_open, False)
        return out, after

    def _settle(self, out: list[PlanNode], state: st.State, parent: Parent | None) -> st.State:
        """Close what the robot opened for itself and left open at the end of a list of nodes: in
        the last plain task's actions, else in a plan of its own marked ``restores``."""
        marked = st.opened_by_robot(state)
        if not marked:
            return state
        closes = [Action("close", (c,)) for c in marked]
        last = out[-1] if out else None
        if last is not None and not last.is_conditional and all(any(c in a.args for a in last.plan.actions) for c in marked):
            last.plan.actions += closes  # the task that looked into it closes it ("open, search, close")
        else:
            task_id = out[-1].plan.task_id if out else parent[0].id if parent else self.interp.tasks[0].id
            names = " and the ".join(human(c) for c in marked)
            out.append(PlanNode(TaskPlan(task_id=task_id, task_type="closing", description=f"close the {names} again",
                                         grounded={"theme": marked[0]}, actions=closes, restores=True)))
        after = state
        for action in closes:
            after = st.apply_action(after, self.world, action)
        return after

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
        if st.opened_by_robot(then_end) or st.opened_by_robot(else_end):
            return self._continue_each(rest, then_end, else_end, parent, conditional)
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

    def _continue_each(
        self, rest: list[GraphNode], then_end: st.State, else_end: st.State, parent: Parent | None, conditional: PlanNode
    ) -> tuple[list[PlanNode], st.State]:
        """The rest after a conditional whose branch left a container open (the robot looked into
        the cabinet for the pills): planned at the end of each branch, so "bring them" takes them
        out before the cabinet is closed. A branch where the rest cannot be planned (nothing was
        found) closes what it opened and carries on with the rest planned from the other branch's
        beliefs, robot anywhere: it either never reaches the impossible step or fails honestly."""
        then_rest, then_rest_end = self._try_walk(rest, then_end, parent)
        else_rest, else_rest_end = self._try_walk(rest, else_end, parent)
        if isinstance(then_rest, Exception) and isinstance(else_rest, Exception):
            raise then_rest
        branches = [(conditional.then, then_rest, then_end, else_end), (conditional.else_, else_rest, else_end, then_end)]
        ends = []
        for branch, planned, end, other_end in branches:
            assert branch is not None
            if isinstance(planned, Exception):
                end = self._settle(branch, end, parent)
                other = self._settle([], other_end, parent)
                fallback, fallback_end = self._try_walk(rest, st.after_either(other, end), parent)
                if not isinstance(fallback, Exception):
                    planned, end = fallback, fallback_end
                else:
                    planned = []
            else:
                end = then_rest_end if branch is conditional.then else else_rest_end
            branch += planned
            ends.append(end)
        return [], st.after_either(ends[0], ends[1])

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
        if gt.type not in task_types():
            raise PlanningError(f"task {gt.id} has type {gt.type!r}, which is none of {', '.join(task_types())} "
                                "(a task type of an extension pack needs the pack installed: docs/extensions.md)")
        plan = TaskPlan(task_id=gt.id, task_type=gt.type, description=description, grounded=dict(gt.roles))
        if gt.type == "check_state":
            check = check_action(gt, world)
            plan.actions, after = self._leave_as_found(gt, state, [*self._go_to_see(state, check), check], True)
            plan.condition = check if conditional else None
            return plan, after
        if gt.type == "searching":
            look = Action("search", (gt.roles["theme"], gt.roles["location"]))
            plan.actions, after = self._leave_as_found(gt, state, [*self._go_to_see(state, look), look], True)
            plan.condition = look if conditional else None
            return plan, after
        if gt.motion is not None:  # "back up a little": the turn and drive calls themselves
            steps = [Action(name, args) for name, args in gt.motion.steps()]
            plan.actions, after = self._leave_as_found(gt, state, steps, False)
            plan.goal = relative_goal(gt.motion)
            return plan, after
        state = self._believe_the_source(gt, state)
        self._require_known_place(gt, state, description)
        goal = goal_facts(gt, world, state)
        plan.goal = task_goal(world, goal)
        if not goal:  # a motion with no destination among other tasks: theirs move the robot
            return plan, state
        entities = {v for r, v in gt.roles.items() if r in entity_roles(gt.type)} | {a for f in goal for a in f[1:]}
        problem = problem_text(world, state, scope_of(world, state, entities), goal, name=gt.id)
        try:
            operators = solve(problem, self.deadline_s)
        except SearchTimeout:
            within = f"{self.deadline_s:.1f}" if self.deadline_s >= 0.1 else f"{self.deadline_s:.2g}"
            raise PlanningError(f"could not plan '{description}' within {within} s (task {gt.id})") from None
        if operators is None:
            raise PlanningError(f"no plan for '{description}' (task {gt.id}): {self._why_unsolvable(gt, state)}")
        plan.actions, after = self._leave_as_found(gt, state, [action_of_operator(op) for op in operators], False)
        if conditional:
            plan.condition = effect_check(world, goal)
            if plan.condition is not None:
                plan.actions.append(plan.condition)
        return plan, after

    def _go_to_see(self, state: st.State, look: Action) -> list[Action]:
        """What takes the robot where it can see what a ``search`` or ``check`` asks (perception
        needs presence): a navigate unless it is there already, and opening a closed container
        it has to look into."""
        world = self.world
        if look.name == "search":
            place: str | None = look.args[1]
        else:
            place = seeing_place(world, state, look)
        if place is None or place not in world.places:
            return []
        here = state["robot"]["at"]
        info = world.places[place]
        there = here == place or (info.is_room and here in world.places and world.room_of(here) == place)
        steps = [] if there else [Action("navigate", (place,))]
        looks_inside = look.name == "search" or look.args[1] in ("on", "in")
        if looks_inside and info.container and info.openable and not st.is_open(state, world, place):
            steps.append(Action("open", (place,)))
        return steps

    def describe(self, gt: GroundedTask) -> str:
        if gt.motion is not None:
            return gt.motion.describe()
        return task_phrase(self.world, gt.type, gt.roles, "user")

    def _believe_the_source(self, gt: GroundedTask, state: st.State) -> st.State:
        """"Take the mug from the cupboard": the robot goes to the cupboard even when the world
        model has the mug elsewhere (it does not know the model is right)."""
        theme, source = gt.roles.get("theme"), gt.roles.get("source")
        if gt.type not in MOVING_TYPES or theme not in self.world.objects or source not in self.world.places:
            return state
        where = st.location(state, theme)
        if where is not None and where[0] == "holder":
            return state  # it is in someone's hands, not at the source
        believed = st.place_of(state, theme)
        if believed == source or (believed and self.world.places[source].is_room and self.world.room_of(believed) == source):
            return state
        trusting = st.copy_state(state)
        st.put(trusting, self.world, theme, source)
        return trusting

    def _require_known_place(self, gt: GroundedTask, state: st.State, description: str) -> None:
        theme = gt.roles.get("theme")
        if gt.type in MOVING_TYPES and theme is not None and theme in self.world.objects and st.location(state, theme) is None:
            ruled_out = state["objects"].get(theme, {}).get("not_at", [])
            raise PlanningError(
                f"cannot plan '{description}' (task {gt.id}): on this branch the {human(theme)} was not found "
                f"({', '.join(map(human, ruled_out)) or 'unknown place'}), so I do not know where to get it"
            )

    def _why_unsolvable(self, gt: GroundedTask, state: st.State) -> str:
        theme = gt.roles.get("theme", "")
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
