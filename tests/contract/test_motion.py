"""Relative motion: what the words of a direction, a distance and an angle amount to, and whether a pose moved so."""

from __future__ import annotations

import math

import pytest

from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.contract.goals import MOVED, Goal, GoalCondition, check_goal
from decomplex_bt.contract.motion import (
    A_BIT_M,
    STEP_M,
    RelativeMotion,
    angle_deg,
    direction_of,
    distance_m,
    moved_by,
    moved_failure,
    relative_motion,
)
from decomplex_bt.contract.world_state import WorldState


@pytest.mark.parametrize(("text", "metres"), [
    ("a bit", 0.3), ("a little", 0.3), ("a little bit", 0.3), ("abit", 0.3), ("a tiny bit", 0.1),
    ("two meters", 2.0), ("2 meters", 2.0), ("2m", 2.0), ("1.5 metres", 1.5), ("half a meter", 0.5),
    ("50 centimeters", 0.5), ("30 cm", 0.3), ("one step", 0.5), ("a few steps", 1.5), ("a couple of meters", 2.0),
    ("two feet", 0.6096), ("for two meters", 2.0),
])
def test_distances(text, metres):
    assert distance_m(text) == pytest.approx(metres)


@pytest.mark.parametrize(("text", "degrees"), [
    ("90 degrees", 90), ("45 degrees", 45), ("forty five degrees", 45), ("all the way around", 360),
    ("a full turn", 360), ("a quarter turn", 90), ("a 180", 180), ("a u turn", 180), ("a bit", 20),
])
def test_angles(text, degrees):
    assert angle_deg(text) == degrees


@pytest.mark.parametrize(("text", "way"), [
    ("left", "left"), ("to your right", "right"), ("to ur left", "left"), ("straight ahead", "forward"),
    ("forwards", "forward"), ("backwards", "back"), ("around", "around"), ("the other way", "around"),
])
def test_directions(text, way):
    assert direction_of(text) == way


@pytest.mark.parametrize(("words", "motion"), [
    (("back", None, "a little", None), RelativeMotion(drive_m=-A_BIT_M)),
    (("turn", "right", None, None), RelativeMotion(turn_deg=-90)),
    (("turn", "left", None, "a little"), RelativeMotion(turn_deg=20)),
    (("spin", "around", None, None), RelativeMotion(turn_deg=180)),
    (("turn", "back", None, None), RelativeMotion(turn_deg=180)),
    (("turn", None, None, "all the way around"), RelativeMotion(turn_deg=360)),
    (("go", "forward", None, None), RelativeMotion(drive_m=STEP_M)),
    (("go", "forward", "one meter", None), RelativeMotion(drive_m=1.0)),
    (("reverse", None, "one meter", None), RelativeMotion(drive_m=-1.0)),
    (("move", "to your right", None, None), RelativeMotion(turn_deg=-90, drive_m=STEP_M, turn_back_deg=90)),
])
def test_words_to_motion(words, motion):
    assert relative_motion(*words) == motion


def test_steps_and_expected_pose():
    sideways = relative_motion("move", "to the left", "a bit")
    assert sideways.steps() == [("turn", ("90", "left")), ("drive", ("0.3", "forward")), ("turn", ("90", "right"))]
    assert sideways.expected() == (0.0, 0.3, 0.0)
    assert sideways.describe() == "turn 90 degrees left, drive 0.3 m forward, turn 90 degrees right"
    assert relative_motion("back", None, "two meters").steps() == [("drive", ("2", "back"))]


@pytest.mark.parametrize(("words", "message"), [
    (("turn", None, None, "45 degrees"), "which way should I turn, left or right"),
    (("scoot", None, "a bit", None), "which way: to the left or to the right"),
    (("go", "upstairs", None, None), 'which way "upstairs" is'),
    (("go", "forward", "far", None), 'how far "far" is'),
    (("turn", "left", None, "a lot of"), 'how far "a lot of" turns'),
])
def test_words_without_an_amount_or_a_way(words, message):
    with pytest.raises(GroundingError, match=message):
        relative_motion(*words)


def test_moved_is_measured_in_the_frame_the_robot_started_in():
    facing_north = (1.0, 1.0, math.pi / 2)
    assert moved_by(facing_north, (1.0, 2.0, math.pi / 2)) == pytest.approx((1.0, 0.0, 0.0))
    assert moved_by(facing_north, (0.0, 1.0, math.pi)) == pytest.approx((0.0, 1.0, 90.0))
    assert moved_failure((1.0, 0.0, 0.0), facing_north, (1.0, 2.02, math.pi / 2)) is None
    assert moved_failure((1.0, 0.0, 0.0), facing_north, (1.0, 1.5, math.pi / 2)) == (
        "the robot moved 0.5 m forward, but was asked to move 1 m forward")
    assert moved_failure((0.0, 0.0, 360.0), facing_north, facing_north) is None  # a full turn looks like none
    assert "does not report the robot's pose" in moved_failure((1.0, 0.0, 0.0), None, facing_north)


def test_a_moved_goal_is_checked_against_the_state_the_task_began_in():
    goal = Goal((GoalCondition(MOVED, "robot", (-0.3, 0.0, 0.0)),))
    start = WorldState.from_dict({"robot": {"at": "kitchen_table", "pose": [1.5, 1.35, -math.pi / 2]}})
    end = WorldState.from_dict({"robot": {"at": "kitchen", "pose": [1.5, 1.65, -math.pi / 2]}})
    assert check_goal(goal, end, start=start) == (True, "the robot moved 0.3 m back")
    achieved, reason = check_goal(goal, start, start=start)
    assert not achieved and reason == "the robot stayed where it was, but was asked to move 0.3 m back"
    assert GoalCondition.from_dict(goal.conditions[0].to_dict()) == goal.conditions[0]
    assert goal.to_list() == [{"kind": "moved", "subject": "robot", "value": [-0.3, 0.0, 0.0]}]
