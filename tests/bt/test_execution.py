"""Behaviour trees executed against the real PyBullet world over real Zenoh (loopback, free ports).

Plans are built by hand here so each test pins one executor behaviour; the
same situations through the whole pipeline (interpreter and planner) are in
tests/app/test_pipeline.py.
"""

from __future__ import annotations

import math
import threading

import pytest

from decomplex_bt.bt import SkillContext, compile_plan, execute
from decomplex_bt.contract.plan import ExecutionPlan, PlanNode
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.transport.skill_client import ZenohSkillClient
from decomplex_bt.transport.world_client import fetch_world_state


def sent(result) -> list[tuple]:
    return [(a["action"], *a["args"]) for a in result.actions]


def bring_mug(task, task_id="t0"):
    return task(task_id, "bringing", "bring mug to user", ("navigate", "kitchen_table"),
                ("pick", "mug", "kitchen_table"), ("navigate", "user"), ("hand_over", "mug", "user"))


def test_a_sequence_runs_in_order_and_changes_the_world(task, apartment, robot_in, run_plan):
    robot = robot_in(apartment)
    fan = task("t1", "switching", "switch on fan", ("navigate", "bedroom"), ("switch_on", "fan"))
    result, sink = run_plan(robot, ExecutionPlan("bring mug, fan on", "apartment",
                                                 [PlanNode(bring_mug(task)), PlanNode(fan)]), world=apartment)
    assert result.status == "success", result.message
    assert sent(result) == [("navigate", "kitchen_table"), ("pick", "mug", "kitchen_table"), ("navigate", "user"),
                            ("hand_over", "mug", "user"), ("navigate", "bedroom"), ("switch_on", "fan")]
    assert all(a["result"] == "success" and a["sim_time"] > 0 for a in result.actions)
    state = fetch_world_state(robot.session, robot.keys).final_state()
    assert state["objects"]["mug"] == {"holder": "user"}
    assert state["objects"]["fan"]["powered"] is True
    # every request and reply is on the sink, and snapshots were recorded
    assert len(sink.on(robot.keys.skill_request("navigate"))) == 3
    assert [r["result"] for r in sink.on(robot.keys.skill_reply("pick"))] == ["success"]
    snapshots = sink.on(robot.keys.bt_snapshot)
    # the world is fast enough to finish several skills within one tick: snapshots follow ticks, not skills
    assert snapshots[0]["status"] == "running" and snapshots[-1]["status"] == "success"


def _mug_conditional(task):
    """'If the mug is on the table bring it to me, otherwise look for it in the kitchen.'"""
    check = task("t1", "check_state", "check mug on kitchen_table", ("check", "mug", "on", "kitchen_table"))
    look = task("t2", "searching", "search mug in kitchen", ("navigate", "kitchen"), ("search", "mug", "kitchen"))
    return ExecutionPlan("If the mug is on the table bring it to me, otherwise look for it in the kitchen",
                         "apartment", [PlanNode(check, then=[PlanNode(bring_mug(task))], else_=[PlanNode(look)])])


def test_conditional_takes_then_when_true_and_else_when_false(task, apartment, apartment_moved, robot_in, run_plan):
    outcomes = {}
    for world in (apartment, apartment_moved):
        robot = robot_in(world)
        result, _ = run_plan(robot, _mug_conditional(task), world=world)
        assert result.status == "success", result.message
        outcomes[world.name] = (sent(result), fetch_world_state(robot.session, robot.keys).final_state())
    then_actions, then_state = outcomes["apartment"]
    else_actions, else_state = outcomes["apartment_moved"]
    assert then_actions[0] == ("check", "mug", "on", "kitchen_table")
    assert ("hand_over", "mug", "user") in then_actions and ("search", "mug", "kitchen") not in then_actions
    assert else_actions == [("check", "mug", "on", "kitchen_table"), ("navigate", "kitchen"), ("search", "mug", "kitchen")]
    assert then_state["objects"]["mug"] == {"holder": "user"}
    assert else_state["objects"]["mug"] == {"in": "cupboard"} and else_state["robot"]["at"] == "kitchen"


def test_a_failing_action_in_the_chosen_branch_fails_the_tree_and_never_starts_the_other(
        task, apartment, robot_in, run_plan):
    robot = robot_in(apartment)
    # The world changes after planning: someone already moved the mug to the counter.
    move = task("t9", "placing", "put mug on counter", ("navigate", "kitchen_table"),
                ("pick", "mug", "kitchen_table"), ("navigate", "counter"), ("place_on", "mug", "counter"))
    moved, _ = run_plan(robot, ExecutionPlan("put the mug on the counter", "apartment", [PlanNode(move)]))
    assert moved.status == "success", moved.message
    tv_off = task("t1", "check_state", "check tv off", ("check", "tv", "powered", "off"))
    fan = task("t2", "switching", "switch on fan", ("navigate", "bedroom"), ("switch_on", "fan"))
    plan = ExecutionPlan("If the tv is off bring me the mug, otherwise switch on the fan", "apartment",
                         [PlanNode(tv_off, then=[PlanNode(bring_mug(task))], else_=[PlanNode(fan)])])
    result, sink = run_plan(robot, plan, world=apartment)
    assert result.status == "failure"
    assert result.failed_node == "Pick mug"
    assert "mug" in result.message  # the world's own reason, for a person
    assert sent(result)[-1] == ("pick", "mug", "kitchen_table")
    assert result.actions[0]["outcome"] is True  # the check said yes: the then-branch was chosen
    assert ("switch_on", "fan") not in sent(result) and ("navigate", "bedroom") not in sent(result)
    assert sink.on(robot.keys.skill_request("switch_on")) == []
    state = fetch_world_state(robot.session, robot.keys).final_state()
    assert state["objects"]["fan"]["powered"] is False


def test_unspoken_open_runs_before_the_pick(task, apartment, robot_in, run_plan):
    robot = robot_in(apartment)
    milk = task("t0", "bringing", "bring milk to user", ("navigate", "fridge"), ("open", "fridge"),
                ("pick", "milk", "fridge"), ("navigate", "user"), ("hand_over", "milk", "user"))
    result, _ = run_plan(robot, ExecutionPlan("bring me the milk", "apartment", [PlanNode(milk)]))
    assert result.status == "success", result.message
    state = fetch_world_state(robot.session, robot.keys).final_state()
    assert state["places"]["fridge"] == {"open": True} and state["objects"]["milk"] == {"holder": "user"}
    # and without the open the world refuses the pick honestly
    closed = task("t0", "taking", "take juice", ("navigate", "fridge"), ("close", "fridge"),
                  ("pick", "juice", "fridge"))
    refused, _ = run_plan(robot, ExecutionPlan("take the juice", "apartment", [PlanNode(closed)]))
    assert refused.status == "failure" and refused.failed_node == "Pick juice"


def test_cancel_preempts_the_running_navigate_and_the_robot_stops_short(task, apartment, robot_in, wait_until,
                                                                       robot_at_rest):
    robot = robot_in(apartment, server_options={"pace": 1.0})
    far = task("t0", "motion", "go to bathroom", ("navigate", "bathroom"))
    sink = MemorySink()
    context = SkillContext(ZenohSkillClient(robot.session, robot.keys), sink)
    tree = compile_plan(ExecutionPlan("go to the bathroom", "apartment", [PlanNode(far)]))
    cancel = threading.Event()
    box = {}
    worker = threading.Thread(target=lambda: box.update(result=execute(tree, context, cancel=cancel)))
    start_pose = fetch_world_state(robot.session, robot.keys).to_dict()["robot"]["pose"]
    worker.start()
    wait_until(context.log.records, what="the navigate to be sent")
    wait_until(lambda: math.dist(fetch_world_state(robot.session, robot.keys).to_dict()["robot"]["pose"][:2], start_pose[:2]) > 0.1,
               what="the robot to start moving")
    cancel.set()
    worker.join(timeout=60)
    assert not worker.is_alive()
    result = box["result"]
    assert result.status == "failure" and result.cancelled and result.message == "cancelled"
    assert result.actions[0]["message"] == "cancelled"
    (cancel_msg,) = sink.on(robot.keys.skill_cancel)
    assert cancel_msg["request_id"] == context.log.records()[0].request_id
    stopped = robot_at_rest(robot.session, robot=robot.keys.robot)  # fails if the world keeps driving
    assert stopped["at"] != "bathroom"
    assert math.dist(stopped["pose"][:2], start_pose[:2]) > 0.1  # it had started moving


def test_overall_deadline_stops_the_tree(task, apartment, robot_in):
    robot = robot_in(apartment, server_options={"pace": 2.0})
    far = task("t0", "motion", "go to bathroom", ("navigate", "bathroom"))
    context = SkillContext(ZenohSkillClient(robot.session, robot.keys))
    # at this pace the navigate lasts seconds: a tree that ignored its deadline would end in success
    result = execute(compile_plan(ExecutionPlan("go", "apartment", [PlanNode(far)])), context, deadline_s=0.4)
    assert result.status == "failure" and result.timed_out and "0.4 s" in result.message
    assert result.failed_node == "Navigate to bathroom"


def test_world_killed_mid_run_fails_within_the_bound_naming_the_skill(task, apartment, robot_in, wait_until):
    robot = robot_in(apartment, world_process=True, server_options={"pace": 2.0})
    far = task("t0", "motion", "go to bathroom", ("navigate", "bathroom"), ("navigate", "kitchen"))
    context = SkillContext(ZenohSkillClient(robot.session, robot.keys), skill_timeout_s=3.0)
    tree = compile_plan(ExecutionPlan("go", "apartment", [PlanNode(far)]))
    box = {}
    worker = threading.Thread(target=lambda: box.update(result=execute(tree, context)))
    worker.start()
    wait_until(context.log.records, what="the navigate to be sent")
    robot.kill_world()
    worker.join(timeout=60)  # the skill timeout (3 s) ends it; the join's deadline only stops a hang
    assert not worker.is_alive(), "the executor hung after the world died"
    result = box["result"]
    assert result.status == "failure"
    assert "no reply from the world to navigate(bathroom)" in result.message, result.message


def test_a_skill_that_outlasts_its_timeout_fails_naming_it_and_is_cancelled(task, apartment, robot_in, robot_at_rest):
    robot = robot_in(apartment, server_options={"pace": 1.0})
    far = task("t0", "motion", "go to bathroom", ("navigate", "bathroom"))
    sink = MemorySink()
    context = SkillContext(ZenohSkillClient(robot.session, robot.keys), sink, skill_timeout_s=0.5)
    result = execute(compile_plan(ExecutionPlan("go", "apartment", [PlanNode(far)])), context)
    assert result.status == "failure" and result.failed_node == "Navigate to bathroom"
    assert result.message == "no reply from the world to navigate(bathroom) within 0.5 s"
    assert [c["request_id"] for c in sink.on(robot.keys.skill_cancel)] == [context.log.records()[0].request_id]
    stopped = robot_at_rest(robot.session, robot=robot.keys.robot)  # fails if the world keeps driving
    assert stopped["at"] != "bathroom"


def test_an_error_in_a_tick_hook_still_cancels_the_running_skill(task, apartment, robot_in):
    robot = robot_in(apartment, server_options={"pace": 1.0})
    far = task("t0", "motion", "go to bathroom", ("navigate", "bathroom"))
    sink = MemorySink()
    context = SkillContext(ZenohSkillClient(robot.session, robot.keys), sink)

    def broken_viewer(tree, ticks):
        if ticks == 3:
            raise ValueError("viewer crashed")

    with pytest.raises(ValueError, match="viewer crashed"):
        execute(compile_plan(ExecutionPlan("go", "apartment", [PlanNode(far)])), context, on_tick=broken_viewer)
    assert len(sink.on(robot.keys.skill_cancel)) == 1
    assert context.log.records()[0].message == "cancelled"
