"""Relative motion is planned as the turn and drive calls its words amount to, with a goal on the robot's pose."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.contract.goals import MOVED, GoalCondition
from decomplex_bt.contract.plan import Action, ExecutionPlan
from decomplex_bt.planning.planner import plan_interpretation
from decomplex_bt.planning.questions import FixedAnswerer
from decomplex_bt.planning.samples import make_interpretation


def motion(text: str, lu: str, **args: str):
    """The Interpretation of one motion task whose arguments are spans of ``text``."""
    return make_interpretation(text, [{"id": "t0", "type": "motion", "lu": lu, "args": args}])


def calls(plan: ExecutionPlan) -> list[str]:
    return [str(a) for n in plan.walk() for a in n.plan.actions]


@pytest.mark.parametrize(("text", "lu", "args", "expected"), [
    ("back up a little", "back", {"distance": "a little"}, ["drive(0.3, back)"]),
    ("turn right", "turn", {"direction": "right"}, ["turn(90, right)"]),
    ("spin around", "spin", {"direction": "around"}, ["turn(180, left)"]),
    ("go forward one meter", "go", {"direction": "forward", "distance": "one meter"}, ["drive(1, forward)"]),
    ("turn 45 degrees to your right", "turn", {"angle": "45 degrees", "direction": "to your right"}, ["turn(45, right)"]),
    ("turn all the way around", "turn", {"angle": "all the way around"}, ["turn(360, left)"]),
    ("move back 50 cm", "move", {"direction": "back", "distance": "50 cm"}, ["drive(0.5, back)"]),
    # sideways: turn, drive one step (no distance said), turn back: beside where it was, facing the same way
    ("move to your right", "move", {"direction": "to your right"}, ["turn(90, right)", "drive(0.5, forward)", "turn(90, left)"]),
])
def test_the_words_become_turn_and_drive_calls(apartment, check_plan, text, lu, args, expected):
    plan = plan_interpretation(motion(text, lu, **args), apartment)
    assert calls(plan) == expected
    check_plan(plan, apartment)
    (node,) = plan.nodes
    (condition,) = node.plan.goal.conditions
    assert condition.kind == MOVED and condition.subject == "robot"


def test_the_goal_is_where_the_motion_leaves_the_robot_in_its_own_frame(apartment):
    plan = plan_interpretation(motion("move a bit to the left", "move", distance="a bit", direction="to the left"), apartment)
    assert plan.nodes[0].plan.goal.conditions == (GoalCondition(MOVED, "robot", (0.0, 0.3, 0.0)),)
    assert plan.nodes[0].plan.description == "turn 90 degrees left, drive 0.3 m forward, turn 90 degrees right"
    # the goal travels in the plan's JSON and back
    again = ExecutionPlan.from_dict(plan.to_dict())
    assert again.nodes[0].plan.goal == plan.nodes[0].plan.goal
    assert plan.to_dict()["nodes"][0]["goal"] == [{"kind": "moved", "subject": "robot", "value": [0.0, 0.3, 0.0]}]


def test_after_a_drive_the_next_task_starts_by_driving_to_its_place(apartment, check_plan):
    text = "go to the kitchen table back up a bit and then bring me the mug"
    interp = make_interpretation(text, [
        {"id": "t0", "type": "motion", "lu": "go", "args": {"goal": "to the kitchen table"}},
        {"id": "t1", "type": "motion", "lu": "back", "args": {"distance": "a bit"}},
        {"id": "t2", "type": "bringing", "lu": "bring", "args": {"beneficiary": "me", "theme": "the mug"}},
    ])
    plan = plan_interpretation(interp, apartment)
    assert calls(plan)[:4] == ["navigate(kitchen_table)", "drive(0.3, back)", "navigate(kitchen_table)", "pick(mug, kitchen_table)"]
    check_plan(plan, apartment)


def test_a_turn_on_the_spot_leaves_the_robot_at_its_place(apartment):
    text = "go to the kitchen table turn around and pick up the mug"
    interp = make_interpretation(text, [
        {"id": "t0", "type": "motion", "lu": "go", "args": {"goal": "to the kitchen table"}},
        {"id": "t1", "type": "motion", "lu": "turn", "args": {"direction": "around"}},
        {"id": "t2", "type": "taking", "lu": "pick", "args": {"theme": "the mug"}},
    ])
    assert calls(plan_interpretation(interp, apartment)) == ["navigate(kitchen_table)", "turn(180, left)", "pick(mug, kitchen_table)"]


@pytest.mark.parametrize("text", ["come here", "come to me", "come over"])
def test_come_here_goes_to_the_person(apartment_moved, text):
    args = {"come here": {"goal": "here"}, "come to me": {"goal": "to me"}, "come over": {}}[text]
    text = "go to the kitchen and then " + text
    interp = make_interpretation(text, [
        {"id": "t0", "type": "motion", "lu": "go", "args": {"goal": "to the kitchen"}},
        {"id": "t1", "type": "motion", "lu": "come", "args": args},
    ])
    plan = plan_interpretation(interp, apartment_moved)
    user_at = apartment_moved.people["user"].at
    assert calls(plan) == ["navigate(kitchen)", f"navigate({user_at})"]
    assert plan.nodes[1].plan.goal.conditions == (GoalCondition("robot_at", user_at),)


def test_a_direction_with_a_place_only_describes_the_way(apartment):
    interp = motion("turn right into the kitchen", "turn", direction="right", goal="into the kitchen")
    assert calls(plan_interpretation(interp, apartment)) == ["navigate(kitchen)"]


def test_a_relative_motion_in_a_branch(apartment, check_plan):
    text = "if the tv is on turn around otherwise back up a little"
    interp = make_interpretation(text, [
        {"id": "t0", "type": "check_state", "lu": "is", "dep": "conditional", "args": {"theme": "the tv", "state": "on"}},
        {"id": "t1", "type": "motion", "lu": "turn", "dep": "dependent_positive", "args": {"direction": "around"}},
        {"id": "t2", "type": "motion", "lu": "back", "dep": "dependent_negative", "args": {"distance": "a little"}},
    ], graph=[{"task": "t0", "then": [{"task": "t1"}], "else": [{"task": "t2"}]}])
    plan = plan_interpretation(interp, apartment)
    (node,) = plan.nodes
    assert [str(a) for a in node.then[0].plan.actions] == ["turn(180, left)"]
    assert [str(a) for a in node.else_[0].plan.actions] == ["drive(0.3, back)"]
    assert len(check_plan(plan, apartment)) == 2


@pytest.mark.parametrize(("text", "lu", "args", "message"), [
    ("turn 45 degrees", "turn", {"angle": "45 degrees"}, "which way should I turn, left or right"),
    ("scoot over a bit", "scoot", {"distance": "a bit"}, "which way: to the left or to the right"),
    ("go upstairs", "go", {"direction": "upstairs"}, 'I do not know which way "upstairs" is'),
    ("go forward far", "go", {"direction": "forward", "distance": "far"}, 'I do not know how far "far" is'),
])
def test_words_that_say_no_amount_or_way_are_rejected_with_what_to_say(apartment, text, lu, args, message):
    with pytest.raises(GroundingError, match=message) as caught:
        plan_interpretation(motion(text, lu, **args), apartment)
    assert "(task t0" in str(caught.value)


@pytest.mark.parametrize(("text", "lu", "args", "expected"), [
    ("turn 45 degrees", "turn", {"angle": "45 degrees"}, ["turn(45, right)"]),
    ("scoot over a bit", "scoot", {"distance": "a bit"}, ["turn(90, right)", "drive(0.3, forward)", "turn(90, left)"]),
])
def test_which_way_is_asked_when_the_words_do_not_say(apartment, text, lu, args, expected):
    answerer = FixedAnswerer({"direction": "right"})
    plan = plan_interpretation(motion(text, lu, **args), apartment, answerer=answerer)
    assert calls(plan) == expected
    (question,) = answerer.asked
    assert (question.role, question.kind, question.candidates) == ("direction", "which", ["left", "right"])


def test_the_calls_are_the_skill_tables(apartment):
    plan = plan_interpretation(motion("back up a little", "back", distance="a little"), apartment)
    assert plan.nodes[0].plan.actions == [Action("drive", ("0.3", "back"))]
