"""Property: any instruction built from the apartment's unambiguous words plans validly on every path."""

from __future__ import annotations

import re

from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as hs

from decomplex_bt.contract.errors import PlanningError
from decomplex_bt.contract.world import load_world
from decomplex_bt.planning.planner import plan_interpretation
from decomplex_bt.planning.samples import make_interpretation
from decomplex_bt.planning.wording import human

WORLD = load_world("apartment")


def _unique(names) -> list[str]:
    return sorted(n for n in names if WORLD.entities_matching(human(n)) == [n])


PORTABLE = _unique(o.name for o in WORLD.objects.values() if not o.switchable)
SWITCHABLE = _unique(o.name for o in WORLD.objects.values() if o.switchable)
SPOTS = _unique(p.name for p in WORLD.places.values() if p.surface or p.container)
OPENABLE = _unique(p.name for p in WORLD.places.values() if p.openable)
PLACES = _unique(WORLD.places)
PEOPLE = sorted(WORLD.people)


def _task(draw, i: int, dep: str) -> tuple[str, dict]:
    kind = draw(hs.sampled_from(["bringing", "taking", "placing", "switching", "opening", "closing", "motion", "searching"]))
    pick = lambda xs: human(draw(hs.sampled_from(xs)))  # noqa: E731
    if kind == "bringing":
        words = ["bring", pick(PORTABLE), "to", pick(PEOPLE)]
        args = {"theme": words[1], "beneficiary": words[3]}
    elif kind == "taking":
        words = ["take", pick(PORTABLE)]
        args = {"theme": words[1]}
    elif kind == "placing":
        words = ["put", pick(PORTABLE), "on", pick(SPOTS)]
        args = {"theme": words[1], "goal": words[3]}
    elif kind == "switching":
        state = draw(hs.sampled_from(["on", "off"]))
        words = ["switch", state, pick(SWITCHABLE)]
        args = {"state": state, "theme": words[2]}
    elif kind in ("opening", "closing"):
        words = ["open" if kind == "opening" else "close", pick(OPENABLE)]
        args = {"theme": words[1]}
    elif kind == "motion":
        words = ["go to", pick(PLACES)]
        args = {"goal": words[1]}
    else:
        words = ["search", pick(PORTABLE), "in", pick(SPOTS)]
        args = {"theme": words[1], "location": words[3]}
    text = " ".join(words)
    return text, {"id": f"t{i}", "type": kind, "lu": words[0].split()[0], "dep": dep, "args": args}


@hs.composite
def instructions(draw):
    """1-4 tasks; maybe a conditional search whose then/else take some of them, the rest around it."""
    n = draw(hs.integers(1, 4))
    clauses, tasks, given_away = [], [], set()
    for i in range(n):
        text, task = _task(draw, i, "sequential")
        theme = task["args"].get("theme")
        # nobody asks for what was just handed to someone else: such a plan fails at run time
        # on the branch where it was handed over, by design (planner._continue)
        assume(theme not in given_away)
        if task["type"] == "bringing":
            given_away.add(theme)
        clauses.append(text)
        tasks.append(task)
    nodes = [{"task": t["id"]} for t in tasks]
    if draw(hs.booleans()):
        theme, place = human(draw(hs.sampled_from(PORTABLE))), human(draw(hs.sampled_from(SPOTS)))
        assume(theme not in given_away)
        clauses.append(f"search {theme} in {place}")
        tasks.append({"id": "c", "type": "searching", "lu": "search", "dep": "conditional", "args": {"theme": theme, "location": place}})
        k = draw(hs.integers(0, n))
        j = draw(hs.integers(k, n))
        then, else_, rest = nodes[:k], nodes[k:j], nodes[j:]
        before = draw(hs.integers(0, len(rest)))
        nodes = rest[:before] + [{"task": "c", "then": then, "else": else_}] + rest[before:]
    # arguments are looked up from each lexical unit on, so every clause carries its own words
    return make_interpretation("; ".join(clauses), tasks, nodes)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(interp=instructions())
def test_random_instructions_plan_validly_on_every_path(interp, check_plan) -> None:
    try:
        plan = plan_interpretation(interp, WORLD)
    except PlanningError as exc:
        # the honest refusals: reaching for a thing on the branch where it was not found, or
        # that someone else now has
        assert re.search(r"was not found|(has|have) the ", str(exc)), exc
        return
    check_plan(plan, WORLD)
