"""A relative motion's goal in a tree: the state is noted when the task begins and its pose compared at the end."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from decomplex_bt.bt import SkillContext, compile_plan, execute
from decomplex_bt.bt.snapshot import preorder
from decomplex_bt.bt.xml import tree_to_xml
from decomplex_bt.contract.goals import MOVED, Goal, GoalCondition
from decomplex_bt.contract.plan import Action, ExecutionPlan, PlanNode, TaskPlan
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.transport.skill_client import ZenohSkillClient
from decomplex_bt.transport.world_client import fetch_world_state


def back_up(expected: tuple[float, float, float]) -> ExecutionPlan:
    """ "back up a little": one drive, with the goal ``expected`` (forward m, left m, degrees)."""
    task = TaskPlan("t0", "motion", "drive 0.3 m back", actions=[Action("drive", ("0.3", "back"))],
                    goal=Goal((GoalCondition(MOVED, "robot", expected),)))
    return ExecutionPlan("back up a little", "apartment", [PlanNode(task)])


def run(robot, plan):
    context = SkillContext(ZenohSkillClient(robot.session, robot.keys), MemorySink(),
                           read_state=lambda: fetch_world_state(robot.session, robot.keys, timeout_s=30.0))
    return execute(compile_plan(plan), context), context


def test_the_task_notes_where_the_robot_stands_before_it_moves():
    tree = compile_plan(back_up((-0.3, 0.0, 0.0)))
    (task,) = tree.root.children
    assert [n.name for n in task.children] == ["Note where the robot stands", "Drive 0.3 m back", "Goal of t0 reached?"]
    # a goal that is not relative needs no note
    plain = TaskPlan("t1", "motion", "go to kitchen", actions=[Action("navigate", ("kitchen",))],
                     goal=Goal((GoalCondition("robot_at", "kitchen"),)))
    (go,) = compile_plan(ExecutionPlan("go to the kitchen", "apartment", [PlanNode(plain)])).root.children
    assert "Note where the robot stands" not in [n.name for n in preorder(go)]


def test_the_goal_holds_when_the_pose_moved_by_the_amount(robot_in, apartment):
    result, context = run(robot_in(apartment), back_up((-0.3, 0.0, 0.0)))
    assert result.status == "success", result.message
    (outcome,) = context.outcomes
    assert outcome.achieved and outcome.reason == "the robot moved 0.3 m back"


def test_the_goal_fails_when_the_pose_moved_otherwise(robot_in, apartment):
    result, context = run(robot_in(apartment), back_up((-1.0, 0.0, 0.0)))
    assert result.status == "failure"
    (outcome,) = context.outcomes
    assert not outcome.achieved
    assert outcome.reason == "the robot moved 0.3 m back, but was asked to move 1 m back"


def test_the_tree_exports_with_the_tables_ports():
    document = ET.fromstring(tree_to_xml(compile_plan(back_up((-0.3, 0.0, 0.0))).root))
    drive = document.find(".//Drive")
    assert drive is not None and drive.attrib["distance"] == "0.3" and drive.attrib["direction"] == "back"
    assert document.find(".//NoteStartState").attrib["task"] == "t0"
    ports = [p.attrib["name"] for p in document.find(".//TreeNodesModel/Action[@ID='Drive']")]
    assert ports == ["distance", "direction"]
