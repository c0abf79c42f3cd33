"""The ExecutionPlan: the control flow graph with every task's grounded action sequence.

This is the hand-off from planning to the behaviour-tree compiler
(:mod:`decomplex_bt.bt`). Action names are the robot's skill names (the rows of
:mod:`decomplex_bt.contract.skills`), their ``args`` are
world entity names, so an action can be sent to the robot as it is.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from decomplex_bt.contract.interpretation import Branching
from decomplex_bt.contract.skills import SKILLS

#: skills whose reply carries an outcome (found / true) instead of only success: the table's
#: condition rows, read live (``"search" in CONDITION_SKILLS``)
CONDITION_SKILLS = SKILLS.conditions


@dataclass(frozen=True)
class Action:
    """One grounded robot action, e.g. ``Action("pick", ("pen", "desk"))``."""

    name: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.args)})"

    def to_dict(self) -> dict[str, Any]:
        return {"action": self.name, "args": list(self.args)}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Action:
        return cls(name=d["action"], args=tuple(d.get("args", ())))


@dataclass
class TaskPlan:
    """The plan of one task: what it means in the world and the actions that achieve it.

    ``grounded`` maps each role to the world entity it was resolved to.
    ``condition`` is the action whose outcome decides a conditional task's
    branch (the last ``search`` or the ``check``); it is also the last entry of
    ``actions``. ``negated`` is True when the instruction tests the opposite
    (kept for display; branch choice uses ``then``/``else`` of the node).
    """

    task_id: str
    task_type: str
    description: str
    grounded: dict[str, str] = field(default_factory=dict)
    actions: list[Action] = field(default_factory=list)
    condition: Action | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "task": self.task_id,
            "type": self.task_type,
            "description": self.description,
            "grounded": dict(self.grounded),
            "actions": [a.to_dict() for a in self.actions],
            "condition": self.condition.to_dict() if self.condition else None,
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TaskPlan:
        return cls(
            task_id=d["task"],
            task_type=d["type"],
            description=d.get("description", ""),
            grounded=dict(d.get("grounded", {})),
            actions=[Action.from_dict(a) for a in d.get("actions", [])],
            condition=Action.from_dict(d["condition"]) if d.get("condition") else None,
        )


@dataclass
class PlanNode(Branching):
    """A node of the ExecutionPlan: a task's plan, and for a conditional its two branches.

    Branches are planned separately: ``then`` from the state that assumes the
    positive outcome, ``else_`` from the negative one. ``merged`` lists the ids
    of restated conditionals folded into this node.
    """

    plan: TaskPlan
    then: list[PlanNode] | None = None
    else_: list[PlanNode] | None = None
    merged: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return self.branches_to_dict(self.plan.to_dict())

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> PlanNode:
        return cls(plan=TaskPlan.from_dict(d), **cls.branches_from_dict(d))


@dataclass
class ExecutionPlan:
    """What the robot will do for one instruction: ordered PlanNodes over one world."""

    instruction: str
    world: str
    nodes: list[PlanNode] = field(default_factory=list)
    planning_ms: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {
            "instruction": self.instruction,
            "world": self.world,
            "nodes": [n.to_dict() for n in self.nodes],
            "planning_ms": round(self.planning_ms, 3),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ExecutionPlan:
        return cls(
            instruction=d["instruction"],
            world=d.get("world", ""),
            nodes=[PlanNode.from_dict(n) for n in d.get("nodes", [])],
            planning_ms=float(d.get("planning_ms", 0.0)),
        )

    def walk(self) -> list[PlanNode]:
        out: list[PlanNode] = []
        for n in self.nodes:
            out.extend(n.walk())
        return out
