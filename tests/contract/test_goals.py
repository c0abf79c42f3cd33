"""check_goal: the one place a task's goal is decided against a world state, with its reasons."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.goals import Goal, GoalCondition, Search, TaskOutcome, check_goal
from decomplex_bt.contract.plan import TaskPlan
from decomplex_bt.contract.world_state import WorldState

STATE = WorldState.from_dict({
    "robot": {"at": "kitchen", "holding": "cup"},
    "objects": {"milk": {"in": "fridge"}, "keys": {"holder": "user"}, "book": {"on": "shelf"},
                "tv": {"in": "living_room", "powered": True}, "cup": {"holder": "robot"},
                "pills": {"holder": "grandma"}},
    "places": {"fridge": {"open": True}},
})


@pytest.mark.parametrize(("condition", "reason"), [
    (GoalCondition("robot_at", "kitchen"), None),
    (GoalCondition("robot_at", "bedroom"), "the robot is at the kitchen, not at the bedroom"),
    (GoalCondition("holder", "keys", "user"), None),
    (GoalCondition("holder", "book", "user"), "you do not have the book (it is on the shelf)"),
    (GoalCondition("holder", "book", "grandma"), "Grandma does not have the book (it is on the shelf)"),
    (GoalCondition("holder", "cup", "robot"), None),
    (GoalCondition("holder", "milk", "robot"), "the robot is not holding the milk (it is in the fridge)"),
    (GoalCondition("on", "book", "desk"), "the book is not on the desk (it is on the shelf)"),
    (GoalCondition("in", "milk", "fridge"), None),
    (GoalCondition("powered", "tv", False), "the tv is still on"),
    (GoalCondition("open", "fridge", False), "the fridge is still open"),
    (GoalCondition("open", "fridge", True), None),
    (GoalCondition("open", "drawer", True), "the world does not report whether the drawer is open"),
])
def test_each_kind_of_condition_holds_or_says_why_not(condition: GoalCondition, reason: str | None) -> None:
    achieved, why = check_goal(Goal((condition,)), STATE)
    assert achieved is (reason is None)
    if reason is not None:
        assert why == reason


def test_seen_is_what_the_robot_saw_not_where_the_world_has_it() -> None:
    goal = Goal((GoalCondition("seen", "milk", "kitchen", preposition="in"),))
    assert check_goal(goal, STATE) == (False, "the milk was not found in the kitchen")
    assert check_goal(goal, STATE, [Search("milk", "kitchen", False)]) == (False, "the milk was not found in the kitchen")
    looked = [Search("milk", "kitchen", False), Search("milk", "fridge", True)]
    assert check_goal(goal, STATE, looked) == (True, "the milk was found (it is in the fridge)")


def test_goals_and_outcomes_round_trip_through_json_and_the_plan() -> None:
    goal = Goal((GoalCondition("robot_at", "kitchen"), GoalCondition("holder", "mug", "robot")))
    assert Goal.from_list(goal.to_list()) == goal
    plan = TaskPlan("t0", "bringing", "bring the mug to the kitchen", goal=goal)
    assert plan.to_dict()["goal"] == [{"kind": "robot_at", "subject": "kitchen"},
                                      {"kind": "holder", "subject": "mug", "value": "robot"}]
    assert TaskPlan.from_dict(plan.to_dict()).goal == goal
    assert TaskPlan.from_dict({"task": "t0", "type": "motion"}).goal == Goal()  # plans from before goals
    outcome = TaskOutcome("t0", False, "the mug is not with you", "bring me the mug")
    assert TaskOutcome.from_dict(outcome.to_dict()) == outcome
    with pytest.raises(ValueError, match="not a goal condition"):
        GoalCondition("teleported", "mug")
