"""An ExecutionPlan as an indented tree of tasks and their actions, for people to read."""

from __future__ import annotations

from decomplex_bt.contract.plan import ExecutionPlan, PlanNode


def format_plan(plan: ExecutionPlan) -> str:
    """The plan as text: each task with its actions; a conditional's branches indented under it."""
    lines = [f"{plan.instruction}", f"  world {plan.world}, planned in {plan.planning_ms:.1f} ms"]
    _nodes(plan.nodes, 1, lines)
    return "\n".join(lines)


def _nodes(nodes: list[PlanNode], depth: int, lines: list[str]) -> None:
    pad = "  " * depth
    for node in nodes:
        p = node.plan
        merged = f" (also {', '.join(node.merged)})" if node.merged else ""
        lines.append(f"{pad}- {p.task_id} {p.task_type}: {p.description}{merged}")
        if not p.actions:
            lines.append(f"{pad}    (nothing to do: already so)")
        for action in p.actions:
            mark = "   <- outcome chooses the branch" if node.is_conditional and action == p.condition else ""
            lines.append(f"{pad}    {action}{mark}")
        if node.is_conditional:
            lines.append(f"{pad}  then:" + ("" if node.then else " (nothing)"))
            _nodes(node.then or [], depth + 2, lines)
            lines.append(f"{pad}  else:" + ("" if node.else_ else " (nothing)"))
            _nodes(node.else_ or [], depth + 2, lines)
