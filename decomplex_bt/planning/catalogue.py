"""The skill catalogue: every skill of the table with its arguments, preconditions and effects, for people and programs.

``decomplex-bt skills`` prints it. The arguments, the summary, whether a skill
is a condition and its symbolic effects come from the skill table
(:mod:`decomplex_bt.contract.skills`); the preconditions and the PDDL
add/delete effects from the operator of the same name in the planner's domain
(``planning/domain.pddl``), with the operator's variables renamed after the
skill's parameters (``?o`` of ``pick`` is ``?object``). A skill added to the
table (and its operator to the domain) shows up without a change here.
"""

from __future__ import annotations

from typing import Any

from decomplex_bt.contract.skills import SKILLS, Skill
from decomplex_bt.planning.domain import parsed_domain


def _literal(predicate: Any, names: dict[str, str]) -> str:
    """A pyperplan predicate as PDDL text with the skill's parameter names: ``(obj-at ?object ?place)``."""
    args = " ".join(names.get(var, var) for var, _ in predicate.signature)
    return f"({predicate.name}{' ' + args if args else ''})"


def _operator(row: Skill, operator: Any) -> dict[str, Any]:
    """What the PDDL operator of ``row`` says: its parameters, preconditions and add / delete effects."""
    variables = [var for var, _ in operator.signature]
    names = {variables[pos]: f"?{param}" for pos, param in zip(row.pddl_args or (), row.param_names)}
    return {
        "operator": operator.name,
        "parameters": [{"name": names.get(var, var), "type": "|".join(t.name for t in types)}
                       for var, types in operator.signature],
        "preconditions": [_literal(p, names) for p in operator.precondition],
        "adds": sorted(_literal(p, names) for p in operator.effect.addlist),
        "deletes": sorted(_literal(p, names) for p in operator.effect.dellist),
    }


def describe_skill(row: Skill, operators: dict[str, Any] | None = None) -> dict[str, Any]:
    """One skill's entry of the catalogue (the ``skills --json`` shape, docs/skills.md)."""
    operators = parsed_domain().actions if operators is None else operators
    operator = operators.get(row.name) if row.pddl_args is not None else None
    return {
        "name": row.name,
        "summary": row.summary,
        "arguments": [{"name": p.name, "type": p.type} for p in row.params],
        "condition": row.condition,
        "outcomes": list(row.outcomes) if row.condition else None,
        "effects": [{"kind": str(e.kind), "args": list(e.args), "value": e.value} for e in row.effects],
        "label": row.label,
        "pddl": _operator(row, operator) if operator is not None else None,
    }


def skill_catalogue() -> list[dict[str, Any]]:
    """Every skill of the table, in table order."""
    operators = parsed_domain().actions
    return [describe_skill(row, operators) for row in SKILLS.values()]
