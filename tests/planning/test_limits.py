"""Deadlines, scaling to large worlds, confirmation of unsure readings, and the checker itself."""

from __future__ import annotations

import time

import pytest

from decomplex_bt.bench.planning import interleaved_medians
from decomplex_bt.contract.errors import GroundingError, PlanningError
from decomplex_bt.contract.plan import Action
from decomplex_bt.contract.world import generate_world
from decomplex_bt.planning import samples
from decomplex_bt.planning.planner import plan_interpretation
from decomplex_bt.planning.problem import Scope, problem_text
from decomplex_bt.planning.questions import FixedAnswerer
from decomplex_bt.planning.search import SearchTimeout, solve


def test_search_stops_at_its_deadline_on_a_large_problem() -> None:
    world = generate_world(4, 40, seed=1)
    everything = Scope(items=set(world.objects), places=set(world.places), people=set(world.people))
    goal = [("has", "user", o) for o in sorted(world.objects)[:8]]  # eight deliveries: a huge search
    text = problem_text(world, world.initial_state(), everything, goal)
    t0 = time.perf_counter()
    with pytest.raises(SearchTimeout):
        solve(text, 0.2)
    # Stopped, not searched to the end: the whole search runs for well over 30 s, so this generous
    # bound fails a deadline that is ignored without failing a slow machine.
    assert time.perf_counter() - t0 < 20


def test_planner_deadline_is_a_planning_error_naming_the_task(apartment) -> None:
    big = generate_world(20, 200, seed=0, base=apartment)
    with pytest.raises(PlanningError, match=r"could not plan 'take the milk from the fridge' within 1e-05 s \(task t0\)"):
        plan_interpretation(samples.milk_out_of_fridge(), big, deadline_s=0.00001)


def test_a_200_object_world_plans_about_as_fast_as_the_apartment(apartment) -> None:
    big = generate_world(20, 200, seed=0, base=apartment)
    interps = [make() for make in samples.APARTMENT_SAMPLES]

    def plan_all(world) -> None:
        for interp in interps:
            plan_interpretation(interp, world)

    # the 200 distractors change nothing in the plans themselves
    assert [plan_interpretation(i, big).to_dict()["nodes"] for i in interps] == \
        [plan_interpretation(i, apartment).to_dict()["nodes"] for i in interps]
    # timed in turn, so load on the machine falls on both alike: the comparison holds on a busy machine
    small, large = (m * 1000 / len(interps) for m in interleaved_medians([lambda: plan_all(apartment), lambda: plan_all(big)], 7))
    assert large < 1.5 * small + 0.5, (small, large)


def _unsure_pen(confidence: float):
    interp = samples.pen_on_table()
    interp.task("t0").confidence = {"type": 0.97, "dependency": confidence}
    return interp


def test_unsure_dependency_is_confirmed_in_plain_words(apartment) -> None:
    answerer = FixedAnswerer({"confirm": "yes"})
    plan = plan_interpretation(_unsure_pen(0.3), apartment, answerer=answerer)
    (question,) = answerer.asked
    assert question.kind == "confirm" and question.task_id == "t0" and question.role == "dependency"
    assert question.text == "Should I bring the pen to you only if I find the pen on the desk?"
    assert plan.nodes[0].then[0].plan.task_id == "t0"


def test_no_to_a_confirmation_rejects(apartment) -> None:
    with pytest.raises(GroundingError, match=r'rejected: you answered no to "Should I bring the pen'):
        plan_interpretation(_unsure_pen(0.3), apartment, answerer=FixedAnswerer({"confirm": "no"}))
    with pytest.raises(GroundingError, match=r"not confirmed: .* no answer"):
        plan_interpretation(_unsure_pen(0.3), apartment)


def test_confident_readings_and_a_lower_threshold_ask_nothing(apartment) -> None:
    answerer = FixedAnswerer({})
    plan_interpretation(_unsure_pen(0.3), apartment, answerer=answerer, confirm_threshold=0.2)
    plan_interpretation(_unsure_pen(0.9), apartment, answerer=answerer)
    assert answerer.asked == []


def test_the_checker_catches_a_missing_unspoken_step(apartment, check_plan) -> None:
    plan = plan_interpretation(samples.milk_out_of_fridge(), apartment)
    plan.nodes[0].plan.actions.remove(Action("open", ("fridge",)))
    with pytest.raises(pytest.fail.Exception, match=r"pick\(milk, fridge\) fails: fridge closed"):
        check_plan(plan, apartment)
