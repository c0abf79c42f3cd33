"""compile_plan: an ExecutionPlan becomes a py_trees behaviour tree.

The root is a Sequence (with memory) of the plan's nodes in order. A plain
task is a Sequence of its actions. A conditional task follows docs/architecture.md
"Conditionals in the behaviour tree"::

    Sequence "Find pen on table?"
        ...the task's actions, ending in its search/check (writes the outcome)
        Selector "then or else"
            Sequence "then": OutcomeIs(found), then-branch...
            Sequence "else": OutcomeIs(not found), else-branch...

so the outcome picks a branch, and a failing action inside the chosen branch
fails the selector (the other branch's OutcomeIs fails) instead of starting
the other branch. An empty branch succeeds.

Every plain task with a goal ends in a GoalCheck (its goal against the
world's reported state; a goal not reached fails the task, see
:func:`goal_steps`), and one whose goal is a relative motion begins by noting
where the robot stands; a conditional's deciding search or check notes its
answer, which is never a failure.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import py_trees

from decomplex_bt.bt.behaviours import GoalCheck, SkillAction, StartState
from decomplex_bt.bt.blackboard import new_namespace, outcome_key
from decomplex_bt.bt.conditions import OutcomeIs
from decomplex_bt.bt.names import Preposition, condition_question, outcome_labels, task_label
from decomplex_bt.contract.errors import ExecutionError
from decomplex_bt.contract.goals import MOVED
from decomplex_bt.contract.plan import CONDITION_SKILLS, ExecutionPlan, PlanNode, TaskPlan

if TYPE_CHECKING:
    from decomplex_bt.contract.world import WorldModel

Behaviour = py_trees.behaviour.Behaviour


def compile_plan(plan: ExecutionPlan, *, world: WorldModel | None = None,
                 namespace: str | None = None) -> py_trees.trees.BehaviourTree:
    """The behaviour tree that carries out ``plan`` (an empty plan gives a tree that succeeds at once).

    ``world`` only improves names ("on table" / "in drawer"); ``namespace`` is
    the blackboard namespace for the outcomes (a fresh one by default).
    """
    compiler = _Compiler(namespace or new_namespace(), _preposition(world))
    root = py_trees.composites.Sequence(name=_root_name(plan.instruction), memory=True,
                                        children=[compiler.node(n) for n in plan.nodes])
    return py_trees.trees.BehaviourTree(root)


class _Compiler:
    def __init__(self, namespace: str, preposition: Preposition | None) -> None:
        self.namespace = namespace
        self.preposition = preposition

    def node(self, node: PlanNode) -> Behaviour:
        if node.is_conditional:
            return self.conditional(node)
        start, check = goal_steps(node.plan)
        return py_trees.composites.Sequence(name=task_label(node.plan), memory=True,
                                            children=[*start, *(SkillAction(a) for a in node.plan.actions), *check])

    def conditional(self, node: PlanNode) -> Behaviour:
        plan = node.plan
        condition = plan.condition or (plan.actions[-1] if plan.actions else None)
        if condition is None or condition.name not in CONDITION_SKILLS or not plan.actions \
                or plan.actions[-1] != condition:
            raise ExecutionError(f"conditional task {plan.task_id} ({plan.description or plan.task_type}) "
                                 "does not end in the search or check that chooses its branch")
        key = outcome_key(self.namespace, plan.task_id)
        steps: list[Behaviour] = [SkillAction(a) for a in plan.actions[:-1]]
        steps.append(SkillAction(condition, outcome_key=key, decides=plan))
        positive, negative = outcome_labels(condition)
        branches = py_trees.composites.Selector(name="then or else", memory=True, children=[
            self.branch("then", OutcomeIs(plan.task_id, True, key=key, name=positive), node.then or []),
            self.branch("else", OutcomeIs(plan.task_id, False, key=key, name=negative), node.else_ or []),
        ])
        return py_trees.composites.Sequence(name=condition_question(condition, self.preposition),
                                            memory=True, children=[*steps, branches])

    def branch(self, name: str, test: OutcomeIs, nodes: list[PlanNode]) -> Behaviour:
        return py_trees.composites.Sequence(name=name, memory=True,
                                            children=[test, *(self.node(n) for n in nodes)])


def goal_steps(plan: TaskPlan) -> tuple[list[Behaviour], list[Behaviour]]:
    """What begins and what ends a plain task: noting the world's state when its goal compares with where the
    robot stood (a relative motion), and the check of its goal against the world (nothing without a goal)."""
    if not plan.goal:
        return [], []
    if any(c.kind == MOVED for c in plan.goal.conditions):
        start = StartState(plan)
        return [start], [GoalCheck(plan, start=start)]
    return [], [GoalCheck(plan)]


def _root_name(instruction: str) -> str:
    text = " ".join(instruction.split()) or "Instruction"
    return text if len(text) <= 60 else text[:57] + "..."


def _preposition(world: WorldModel | None) -> Preposition | None:
    if world is None:
        return None

    def preposition(place: str) -> str:
        entry = world.places.get(place)
        return "on" if entry is not None and entry.surface else "in"

    return preposition
