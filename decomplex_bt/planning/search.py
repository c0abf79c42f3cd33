"""Running pyperplan on one problem, with the deadline pyperplan itself does not have.

The search is A* (f = g + h) with the FF heuristic. Measured on the
apartment's per-task problems: g keeps plans short, so an unspoken put-down
happens where the robot stands (greedy best-first with hFF was as fast but
carried the held thing to the goal table first: 6 steps where 5 do); hFF is
not admissible, but here it gave the optimal lengths hmax gave, expanding
about 5x fewer nodes on the put-down problems (2.4 ms vs 12.8 ms). The
heuristic is called for every generated node, so wrapping it is where the
deadline is checked: once it passes, the wrapper raises and the search
unwinds (pyperplan has no timeout of its own).
"""

from __future__ import annotations

import time

from pyperplan import grounding
from pyperplan.heuristics.relaxation import hFFHeuristic
from pyperplan.search.a_star import astar_search

from decomplex_bt.planning.domain import parse_problem


class SearchTimeout(Exception):
    """The deadline passed during grounding or search."""


class _DeadlineHeuristic:
    """hFF that raises SearchTimeout once the wall-clock deadline has passed."""

    def __init__(self, inner: hFFHeuristic, deadline: float) -> None:
        self.inner = inner
        self.deadline = deadline

    def __call__(self, node) -> float:
        if time.perf_counter() > self.deadline:
            raise SearchTimeout
        return self.inner(node)


def solve(problem: str, deadline_s: float) -> list[str] | None:
    """The operator names of a plan for a PDDL problem text, None if it has none.

    Raises SearchTimeout when ``deadline_s`` wall seconds pass first.
    """
    deadline = time.perf_counter() + deadline_s
    task = grounding.ground(parse_problem(problem))
    if time.perf_counter() > deadline:
        raise SearchTimeout
    solution = astar_search(task, _DeadlineHeuristic(hFFHeuristic(task), deadline))
    if solution is None:
        return None
    return [op.name for op in solution]
