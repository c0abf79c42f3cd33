"""The PDDL domain of the robot's skills: its text, its parsed form (cached) and operator → Action.

``domain.pddl`` ships as package data and is the source of every operator's
preconditions and effects; which operator parameters become the skill call's
arguments is the skill table's (:mod:`decomplex_bt.contract.skills`), and a
test checks the two agree. pyperplan parses the domain once per process;
every task's problem is parsed against that same domain object.
:func:`extra_operators` adds operators for a while (a skill added in a test
or a plug-in, next to its row in ``SKILLS.extend``).
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from contextlib import contextmanager
from functools import lru_cache
from importlib import resources

from pyperplan.pddl.parser import Parser

from decomplex_bt.contract.errors import PlanningError
from decomplex_bt.contract.plan import Action
from decomplex_bt.contract.skills import skill

DOMAIN_NAME = "home-robot"

_PREDICATES = "(:predicates"
_extra: list[tuple[str, str]] = []  # (predicates, operators) added by extra_operators, in order
_extra_lock = threading.Lock()


@lru_cache(maxsize=1)
def _file_text() -> str:
    return resources.files("decomplex_bt.planning").joinpath("domain.pddl").read_text(encoding="utf-8")


def domain_text() -> str:
    """The PDDL text of the domain (package data, with any operators added by :func:`extra_operators`)."""
    text = _file_text()
    with _extra_lock:
        extra = list(_extra)
    for predicates, operators in extra:
        if predicates:
            end = _closing_paren(text, text.index(_PREDICATES))
            text = f"{text[:end]}\n    {predicates}{text[end:]}"
        if operators:
            end = text.rindex(")")
            text = f"{text[:end]}\n\n  {operators.strip()}{text[end:]}"
    return text


def _closing_paren(text: str, start: int) -> int:
    """The index of the parenthesis closing the one at ``start`` (``;`` comments skipped)."""
    depth = 0
    i = start
    while i < len(text):
        c = text[i]
        if c == ";":
            i = text.find("\n", i)
            if i < 0:
                break
            continue
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                return i
        i += 1
    raise PlanningError("the PDDL domain's (:predicates ...) block is not closed")


@contextmanager
def extra_operators(operators: str, *, predicates: str = "") -> Iterator[None]:
    """Add PDDL ``operators`` (and the ``predicates`` they use) to the domain inside the ``with`` block."""
    entry = (predicates.strip(), operators)
    with _extra_lock:
        _extra.append(entry)
    try:
        yield
    finally:
        with _extra_lock:
            _extra.remove(entry)


@lru_cache(maxsize=4)
def _parse_domain(text: str):  # -> pyperplan.pddl.pddl.Domain
    parser = Parser(None)
    parser.domInput = text
    return parser.parse_domain(read_from_file=False)


def parsed_domain():  # -> pyperplan.pddl.pddl.Domain
    """The domain parsed by pyperplan, once per process and text (parsing costs ~5 ms, problems reuse it)."""
    return _parse_domain(domain_text())


def parse_problem(problem_text: str):  # -> pyperplan.pddl.pddl.Problem
    """A PDDL problem text parsed against the cached domain."""
    parser = Parser(None)
    parser.probInput = problem_text
    return parser.parse_problem(parsed_domain(), read_from_file=False)


def action_of_operator(operator_name: str) -> Action:
    """A grounded pyperplan operator name such as ``(pick mug kitchen_table)`` as a skill Action.

    The skill's row says which operator parameters are its arguments.
    """
    name, *params = operator_name.strip("()").split()
    positions = skill(name).pddl_args
    if positions is None:
        raise PlanningError(f"the skill {name!r} is not a PDDL operator, yet the planner returned {operator_name}")
    return Action(name, tuple(params[i] for i in positions))
