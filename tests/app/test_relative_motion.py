"""Relative motion end to end: language -> plan -> tree -> the PyBullet world over Zenoh, the robot's pose checked.

These use the shipped models, trained on the corpus with its relative-motion examples.
"""

from __future__ import annotations

import math

import pytest

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.bt.snapshot import preorder
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.transport.world_client import fetch_world_state


@pytest.mark.parametrize(("text", "calls", "moved"), [
    ("back up a little", [("drive", "0.3", "back")], "the robot moved 0.3 m back"),
    ("turn right", [("turn", "90", "right")], "the robot turned 90 degrees right"),
    ("spin around", [("turn", "180", "left")], "the robot turned 180 degrees left"),
    ("go forward one meter", [("drive", "1", "forward")], "the robot moved 1 m forward"),
    ("move to your right", [("turn", "90", "right"), ("drive", "0.5", "forward"), ("turn", "90", "left")],
     "the robot moved 0.5 m to its right"),
])
def test_a_relative_motion_moves_the_robot_by_what_was_said(interpreter, apartment, text, calls, moved):
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    interpretation = pipeline.interpret(text)
    assert [t.type for t in interpretation.tasks] == ["motion"]
    tree = pipeline.compile(pipeline.plan(interpretation, apartment), apartment)
    names = [n.name for n in preorder(tree.root)]
    assert "Note where the robot stands" in names
    with EmbeddedRobot(apartment) as robot:
        report = pipeline.run(text, world=apartment, session=robot.session, sink=MemorySink())
    assert report.status == "success", report.error
    assert [(a["action"], *a["args"]) for a in report.actions] == calls
    (outcome,) = report.tasks
    assert outcome.achieved and outcome.reason == moved


def test_turn_around_and_come_here(interpreter, apartment_moved):
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    # first send the robot away, so that "come here" has somewhere to come from
    with EmbeddedRobot(apartment_moved) as robot:
        away = pipeline.run("go to the kitchen", world=apartment_moved, session=robot.session, sink=MemorySink())
        report = pipeline.run("turn around and come here", world=apartment_moved, session=robot.session,
                              sink=MemorySink())
    assert away.status == "success", away.error
    assert report.status == "success", report.error
    user_at = apartment_moved.people["user"].at
    assert [(a["action"], *a["args"]) for a in report.actions] == [("turn", "180", "left"), ("navigate", user_at)]
    assert report.final_state["robot"]["at"] == user_at


def test_a_condition_chooses_whether_the_robot_moves(interpreter, apartment):
    text = "if the door is open go forward two meters otherwise turn around"
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    with EmbeddedRobot(apartment) as robot:
        report = pipeline.run(text, world=apartment, session=robot.session, sink=MemorySink())
    assert report.status == "success", report.error
    # the front door is closed in the apartment: the else branch runs
    assert [(a["action"], *a["args"]) for a in report.actions][-1] == ("turn", "180", "left")


def test_a_motion_the_world_refuses_fails_with_its_reason(interpreter, apartment):
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    with EmbeddedRobot(apartment) as robot:
        report = pipeline.run("go forward twenty meters", world=apartment, session=robot.session, sink=MemorySink())
    assert report.status == "failure"
    assert "cannot drive 20 m forward: a wall is in the way" in report.error


def test_the_pose_in_the_world_state_is_what_changed(interpreter, apartment):
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    with EmbeddedRobot(apartment) as robot:
        before = fetch_world_state(robot.session, robot.keys).robot.pose
        report = pipeline.run("turn left and go forward one meter", world=apartment, session=robot.session,
                              sink=MemorySink())
        after = fetch_world_state(robot.session, robot.keys).robot.pose
    assert report.status == "success", report.error
    assert before is not None and after is not None
    heading = before[2] + math.pi / 2
    assert after[0] == pytest.approx(before[0] + math.cos(heading), abs=0.01)
    assert after[1] == pytest.approx(before[1] + math.sin(heading), abs=0.01)
