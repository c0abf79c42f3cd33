"""Issue 12, items 1 and 2, through the real Pipeline in the shipped worlds: every task's goal is checked
against the world's reported state, and nothing the person said is silently dropped."""

from __future__ import annotations

import pytest

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, GraphNode, Interpretation, Span, Task
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.contract.world import WorldModel, load_world, resolve_world_path
from decomplex_bt.planning.questions import FixedAnswerer


@pytest.fixture(scope="module")
def interpreter():
    from decomplex_bt import Interpreter

    return Interpreter.load()


def world(name: str) -> WorldModel:
    return load_world(resolve_world_path(name))


def run(text: str, world_name: str, interpreter):
    """Run ``text`` on a fresh embedded robot; returns (report, terminal status payload)."""
    statuses: list[dict] = []
    model = world(world_name)
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    with EmbeddedRobot(model) as robot:
        report = pipeline.run(text, world=model, session=robot.session, sink=MemorySink(),
                              on_status=lambda s: statuses.append(s.to_dict()))
    return report, statuses[-1]


def calls(report) -> list[tuple]:
    return [(a["action"], *a["args"]) for a in report.actions]


def achieved(report) -> list[tuple[str, bool]]:
    return [(t.task, t.achieved) for t in report.tasks]


# -- 1. every task has a goal that is checked ----------------------------------------------------------------


def test_a_search_that_finds_nothing_is_a_failure_naming_the_task(interpreter):
    report, terminal = run("Look for the milk in the bedroom", "apartment", interpreter)
    searched = {c[2] for c in calls(report) if c[0] == "search"}
    assert {"desk", "bedside_table", "wardrobe", "bedroom_drawer", "bedroom"} <= searched  # every place in the room
    assert all(a["outcome"] is False for a in report.actions if a["action"] == "search")
    assert report.status == "failure" and report.exit_code == 1
    assert achieved(report) == [("t0", False)]
    assert report.tasks[0].reason == "the milk was not found in the bedroom"
    assert "t0" in report.error and "the milk was not found in the bedroom" in report.error
    assert report.final_state["objects"]["milk"] == {"in": "fridge"}
    # the run JSON and the terminal status carry the same per-task verdicts
    assert report.to_dict()["tasks"] == terminal["tasks"] == [t.to_dict() for t in report.tasks]
    assert terminal["state"] == "failure"


def test_a_task_whose_step_fails_is_reported_as_not_achieved_with_the_steps_reason(interpreter):
    # The milk is not in the fridge the robot believes it is in: the pick fails and the tree stops.
    report, terminal = run("Bring me the milk and switch on the tv", "apartment_missing", interpreter)
    assert report.status == "failure"
    assert calls(report)[-1] == ("pick", "milk", "fridge")
    assert achieved(report) == [("t0", False)]  # the tv was never tried, so it has no verdict
    assert report.tasks[0].description == "bring the milk to me"
    assert report.tasks[0].reason.startswith("pick failed: ") and "milk" in report.tasks[0].reason
    assert report.failed_node == "Pick milk"
    assert terminal["tasks"] == [t.to_dict() for t in report.tasks]


def test_looking_in_the_kitchen_for_the_milk_in_the_fridge_succeeds_only_when_it_is_seen(interpreter):
    report, _ = run("Look for the milk in the kitchen", "apartment", interpreter)
    searches = [a for a in report.actions if a["action"] == "search" and a["args"][0] == "milk"]
    assert searches, calls(report)
    if searches[-1]["outcome"]:
        assert report.status == "success" and achieved(report) == [("t0", True)]
    else:  # the world has it in the closed fridge; not seeing it is not a success
        assert report.status == "failure"
        assert report.tasks[0].reason == "the milk was not found in the kitchen"
    assert report.final_state["objects"]["milk"] == {"in": "fridge"}


def test_a_conditional_negative_outcome_is_not_a_failure(interpreter):
    report, _ = run("bring me the remote if it is on the sofa", "apartment", interpreter)
    assert calls(report) == [("navigate", "sofa"), ("check", "remote", "on", "sofa")]  # it goes to look first
    assert report.status == "success", report.error
    assert [(t.task, t.achieved) for t in report.tasks] == [(report.plan.nodes[0].plan.task_id, True)]
    assert "else" in report.tasks[0].reason
    assert report.final_state["objects"]["remote"] == {"on": "coffee_table"}


def test_the_goal_of_each_task_is_in_the_plan_and_checked_against_the_world(interpreter):
    report, _ = run("Bring me the mug", "apartment", interpreter)
    assert report.status == "success", report.error
    goal = report.plan.nodes[0].plan.goal
    assert [c.to_dict() for c in goal.conditions] == [{"kind": "holder", "subject": "mug", "value": "user"}]
    assert report.plan.to_dict()["nodes"][0]["goal"] == [{"kind": "holder", "subject": "mug", "value": "user"}]
    assert achieved(report) == [("t0", True)] and report.tasks[0].reason == "you have the mug"
    assert report.final_state["objects"]["mug"] == {"holder": "user"}


# -- 2. nothing the person said is silently dropped -------------------------------------------------------------


def test_bring_me_my_keys_my_phone_and_the_remote_brings_all_three(interpreter):
    report, _ = run("Bring me my keys, my phone and the remote.", "apartment", interpreter)
    assert report.status == "success", report.error
    handed = [c[1] for c in calls(report) if c[0] == "hand_over"]
    assert handed == ["keys", "phone", "remote"]
    for thing in ("keys", "phone", "remote"):
        assert report.final_state["objects"][thing] == {"holder": "user"}
    assert achieved(report) == [("t0", True), ("t1", True), ("t2", True)]
    copies = [t.copy_of for t in report.interpretation.tasks]
    assert copies == [None, "t0", "t0"]


def test_turn_on_the_tv_and_the_radio_switches_both(interpreter):
    report, _ = run("Turn on the tv and the radio.", "apartment", interpreter)
    assert report.status == "success", report.error
    assert [c for c in calls(report) if c[0] == "switch_on"] == [("switch_on", "tv"), ("switch_on", "radio")]
    assert report.final_state["objects"]["tv"]["powered"] is True
    assert report.final_state["objects"]["radio"]["powered"] is True
    assert achieved(report) == [("t0", True), ("t1", True)]
    assert [t.reason for t in report.tasks] == ["the tv is on", "the radio is on"]


def test_put_the_book_and_the_remote_on_the_desk_places_both(interpreter):
    report, _ = run("Put the book and the remote on the desk.", "apartment", interpreter)
    assert report.status == "success", report.error
    assert [c for c in calls(report) if c[0] == "place_on"] == [("place_on", "book", "desk"),
                                                                ("place_on", "remote", "desk")]
    assert report.final_state["objects"]["book"] == {"on": "desk"}
    assert report.final_state["objects"]["remote"] == {"on": "desk"}
    assert achieved(report) == [("t0", True), ("t1", True)]


def test_an_argument_the_task_has_no_place_for_is_a_rejection_not_ignored(interpreter):
    report, terminal = run("Open the fridge for grandma", "apartment", interpreter)
    assert report.status == "rejected" and report.exit_code == 2
    assert '"for grandma"' in report.error and "opening" in report.error
    assert report.actions == [] and terminal["state"] == "rejected"


def _two_themes() -> Interpretation:
    """A task with two different themes that were not split (as a hand-written Interpretation may have)."""
    text = "switch off the tv the radio"
    task = Task("t0", "switching", Span("switch", 0, 6),
                [Argument("state", "off", 7, 10), Argument("theme", "the tv", 11, 17),
                 Argument("theme", "the radio", 18, 27)])
    return Interpretation(text, [task], ControlFlowGraph([GraphNode("t0")]))


def test_a_second_argument_of_one_role_is_a_question(interpreter):
    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)
    with pytest.raises(GroundingError, match='"the tv" or "the radio"'):
        pipeline.plan(_two_themes(), world("apartment"))
    answerer = FixedAnswerer({"theme": "the radio"})
    plan = pipeline.plan(_two_themes(), world("apartment"), answerer=answerer)
    assert [q.role for q in answerer.asked] == ["theme"]
    assert plan.nodes[0].plan.grounded["theme"] == "radio"
