"""The PDDL domain of the robot's skills: its text, its parsed form (cached) and operator → Action.

``domain.pddl`` ships as package data. pyperplan parses it once per process;
every task's problem is parsed against that same domain object.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

from pyperplan.pddl.parser import Parser

from decomplex_bt.contract.plan import Action

#: for each operator, the positions of its PDDL parameters that are the skill's arguments
SKILL_ARGS: dict[str, tuple[int, ...]] = {
    "navigate": (1,),
    "pick": (0, 1),
    "place_on": (0, 1),
    "place_in": (0, 1),
    "open": (0,),
    "close": (0,),
    "switch_on": (0,),
    "switch_off": (0,),
    "hand_over": (0, 1),
    "search": (0, 1),
}

DOMAIN_NAME = "home-robot"


def domain_text() -> str:
    """The PDDL text of the domain (package data)."""
    return resources.files("decomplex_bt.planning").joinpath("domain.pddl").read_text(encoding="utf-8")


@lru_cache(maxsize=1)
def parsed_domain():  # -> pyperplan.pddl.pddl.Domain
    """The domain parsed by pyperplan, once per process (parsing costs ~5 ms, problems reuse it)."""
    parser = Parser(None)
    parser.domInput = domain_text()
    return parser.parse_domain(read_from_file=False)


def parse_problem(problem_text: str):  # -> pyperplan.pddl.pddl.Problem
    """A PDDL problem text parsed against the cached domain."""
    parser = Parser(None)
    parser.probInput = problem_text
    return parser.parse_problem(parsed_domain(), read_from_file=False)


def action_of_operator(operator_name: str) -> Action:
    """A grounded pyperplan operator name such as ``(pick mug kitchen_table)`` as a skill Action."""
    name, *params = operator_name.strip("()").split()
    return Action(name, tuple(params[i] for i in SKILL_ARGS[name]))
