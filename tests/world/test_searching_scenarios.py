"""Issue 12, items 3-5, end to end: the real CRFs, planner, behaviour tree, Zenoh and PyBullet world.

Each instruction runs in a shipped world and in a variant of it: one where
things sit in closed containers (``worlds/apartment_closed.yaml``) or where
the world file, the robot's belief, is wrong (``worlds/apartment_missing.yaml``,
``worlds/office_missing.yaml``: objects with ``actually:``, see docs/worlds.md).
What counts is what the robot finds when it gets there: the status, the final
state and the actions are checked.

``run`` is the whole pipeline (``Pipeline.run``). It plans from the state
the world reports, in which a thing that is not there at all is absent (so
the world file's belief stands) but a thing elsewhere is where it really is;
``run_on_belief`` plans from the world file alone and runs the same tree on
the same robot, for the scenarios where the belief puts a thing elsewhere.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import pytest

from decomplex_bt.contract.world import load_world


@pytest.fixture(scope="module")
def interpreter():
    from decomplex_bt import Interpreter

    return Interpreter.load()


@pytest.fixture
def run(interpreter):
    """``report = run(text, world_name[, sink])``: one instruction through the whole pipeline, on a fresh robot.

    The one place that names the pipeline's entry point (a one-line change when it moves)."""
    from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
    from decomplex_bt.app.robot import EmbeddedRobot

    pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter)

    def go(text: str, world_name: str, sink: Any = None) -> Any:
        world = load_world(world_name)
        with EmbeddedRobot(world) as robot:
            return pipeline.run(text, world=world, session=robot.session, sink=sink)

    return go


@dataclass
class Outcome:
    """What ``run_on_belief`` reports, in the run report's terms."""

    status: str
    actions: list[dict[str, Any]]
    final_state: dict[str, Any]
    error: str | None = None
    plan: dict[str, Any] = field(default_factory=dict)


@pytest.fixture
def run_on_belief(interpreter):
    """``outcome = run_on_belief(text, world_name)``: planned from the world file only, run on the robot."""
    from decomplex_bt.app.robot import EmbeddedRobot
    from decomplex_bt.bt import SkillContext, compile_plan, execute
    from decomplex_bt.contract.sink import NullSink
    from decomplex_bt.planning.planner import plan_interpretation
    from decomplex_bt.transport.skill_client import ZenohSkillClient
    from decomplex_bt.transport.world_client import fetch_world_state

    def go(text: str, world_name: str) -> Outcome:
        world = load_world(world_name)
        plan = plan_interpretation(interpreter.interpret(text), world)
        with EmbeddedRobot(world) as robot:
            context = SkillContext(ZenohSkillClient(robot.session, robot.keys), NullSink(), skill_timeout_s=30.0)
            result = execute(compile_plan(plan, world=world), context)
            state = fetch_world_state(robot.session, robot.keys).final_state()
        return Outcome(result.status, result.actions, state, result.message or None, plan.to_dict())

    return go


def calls(report) -> list[str]:
    """The skills the robot ran, as ``skill(arg, ...)`` with ``=found``/``=not found`` for searches."""
    out = []
    for a in report.actions:
        mark = "" if a.get("outcome") is None else ("=yes" if a["outcome"] else "=no")
        out.append(f"{a['action']}({', '.join(a['args'])}){mark}")
    return out


def closed_again(report, container: str) -> bool:
    """Every open of ``container`` is followed by a close of it, and it ends closed."""
    names = [c.split("=")[0] for c in calls(report)]
    opens = [i for i, c in enumerate(names) if c == f"open({container})"]
    closes = [i for i, c in enumerate(names) if c == f"close({container})"]
    return len(opens) == len(closes) and all(o < c for o, c in zip(opens, closes)) \
        and report.final_state["places"][container]["open"] is False


KITCHEN_SPOTS = ["kitchen_table", "counter", "fridge", "cupboard", "kitchen_drawer", "kitchen"]


def test_searching_a_room_opens_its_containers_to_look(run) -> None:
    found = run("Look for the milk in the kitchen.", "apartment")
    assert found.status == "success", found.error
    # the milk is believed in the fridge: it is looked for there first, inside, and the fridge closed again
    assert calls(found) == ["navigate(fridge)", "open(fridge)", "search(milk, fridge)=yes", "close(fridge)"]
    assert closed_again(found, "fridge")
    assert found.final_state["objects"]["milk"] == {"in": "fridge"}

    # the belief is wrong (the milk is gone): every place in the kitchen is looked at, nothing is found
    missing = run("Look for the milk in the kitchen.", "apartment_missing")
    searched = [c for c in calls(missing) if c.startswith("search(")]
    assert searched == [f"search(milk, {spot})=no" for spot in ["fridge", *[s for s in KITCHEN_SPOTS if s != "fridge"]]]
    assert all(closed_again(missing, c) for c in ("fridge", "cupboard", "kitchen_drawer"))
    assert "milk" not in missing.final_state["objects"]
    assert not any(c.startswith(("pick", "hand_over")) for c in calls(missing))


def test_a_thing_the_world_file_does_not_list_is_searched_for_all_the_same(run) -> None:
    report = run("Look for the umbrella in the hallway.", "apartment")
    assert report.status != "rejected", report.error  # not "I do not know the umbrella"
    assert calls(report) == ["navigate(shoe_rack)", "search(umbrella, shoe_rack)=no", "search(umbrella, hallway)=no"]
    assert report.final_state["robot"]["at"] == "shoe_rack"


def test_a_condition_is_checked_where_the_robot_can_see_it(run) -> None:
    report = run("If the coffee is hot, bring it to me.", "apartment")
    assert report.status == "success", report.error
    assert calls(report)[:2] == ["navigate(counter)", "check(coffee, state, hot)=yes"]
    check = report.actions[1]
    assert check["sim_time"] > report.actions[0]["sim_time"] - 1e-9 > 0  # the drive took simulated time
    assert report.final_state["objects"]["coffee"] == {"holder": "user", "states": ["hot"]}


GLASSES = "Bring me my glasses if you can find them on the nightstand; if you cannot, search the desk. Then switch off the lamp."


def test_a_search_in_the_other_branch_carries_on_with_what_was_asked(run) -> None:
    moved = run(GLASSES, "apartment_moved")  # the glasses are on the desk
    assert moved.status == "success", moved.error
    assert calls(moved)[:3] == ["navigate(bedside_table)", "search(glasses, bedside_table)=no", "navigate(desk)"]
    assert "search(glasses, desk)=yes" in calls(moved) and "pick(glasses, desk)" in calls(moved)
    assert moved.final_state["objects"]["glasses"] == {"holder": "user"}
    assert moved.final_state["objects"]["lamp"]["powered"] is False

    # believed on the nightstand, really in the bedroom drawer: not found at either place, not brought
    missing = run(GLASSES, "apartment_missing")
    assert missing.status == "success", missing.error  # both searches ran; not found is an outcome
    assert [c for c in calls(missing) if c.startswith("search(")] == [
        "search(glasses, bedside_table)=no", "search(glasses, desk)=no"]
    assert missing.final_state["objects"]["glasses"] == {"in": "bedroom_drawer"}
    assert missing.final_state["objects"]["lamp"]["powered"] is False


def test_a_container_opened_to_take_something_is_closed_again(run, tmp_path) -> None:
    from decomplex_bt.recording.reader import read_recording
    from decomplex_bt.recording.recorder import McapRecorder

    with McapRecorder(tmp_path / "run.mcap") as recorder:
        report = run("Take the milk from the fridge.", "apartment", recorder)
    assert report.status == "success", report.error
    assert calls(report) == ["navigate(fridge)", "open(fridge)", "pick(milk, fridge)", "close(fridge)"]
    assert report.final_state["robot"]["holding"] == "milk"
    assert closed_again(report, "fridge")
    topics = read_recording(tmp_path / "run.mcap").counts()  # the recording shows the extra close too
    assert topics["decomplex/robot/world/skill/close/request"] == 1
    assert topics["decomplex/robot/world/skill/close/reply"] == 1

    missing = run("Take the milk from the fridge.", "apartment_missing")
    assert missing.status == "failure"
    assert "nowhere to be seen" in (missing.error or "")
    assert missing.final_state["robot"]["holding"] is None


def test_things_in_closed_containers_are_brought_and_the_container_closed(run) -> None:
    closed = run("Bring me my glasses.", "apartment_closed")  # in the bedroom drawer
    assert closed.status == "success", closed.error
    assert calls(closed) == ["navigate(bedroom_drawer)", "open(bedroom_drawer)", "pick(glasses, bedroom_drawer)",
                             "close(bedroom_drawer)", "navigate(living_room)", "hand_over(glasses, user)"]
    assert closed.final_state["objects"]["glasses"] == {"holder": "user"}
    assert closed_again(closed, "bedroom_drawer")

    # the same instruction in the apartment, glasses on the nightstand: nothing to open or close
    plain = run("Bring me my glasses.", "apartment")
    assert plain.status == "success", plain.error
    assert not any(c.startswith(("open(", "close(")) for c in calls(plain))
    assert plain.final_state["objects"]["glasses"] == {"holder": "user"}


def test_a_wrong_belief_fails_honestly_where_the_robot_finds_out(run, run_on_belief) -> None:
    keys = run("Bring me my keys.", "apartment_missing")  # believed on the shoe rack, not in the flat
    assert keys.status == "failure"
    assert calls(keys)[:1] == ["navigate(shoe_rack)"] and "nowhere to be seen" in (keys.error or "")
    assert "keys" not in keys.final_state["objects"] and keys.final_state["robot"]["holding"] is None

    glasses = run_on_belief("Bring me my glasses.", "apartment_missing")  # believed on the nightstand, in the drawer
    assert glasses.status == "failure"
    assert [a["action"] for a in glasses.actions] == ["navigate", "pick"]
    assert "not at the bedside table" in (glasses.error or "") and "bedroom drawer" in (glasses.error or "")
    assert glasses.final_state["objects"]["glasses"] == {"in": "bedroom_drawer"}


def test_a_room_search_brings_the_thing_from_where_it_was_found(run, run_on_belief) -> None:
    text = "Look for the mug in the kitchen and bring it to me."
    believed = run(text, "apartment")
    assert believed.status == "success", believed.error
    assert calls(believed)[:3] == ["navigate(kitchen_table)", "search(mug, kitchen_table)=yes", "pick(mug, kitchen_table)"]
    assert believed.final_state["objects"]["mug"] == {"holder": "user"}

    moved = run_on_belief(text, "apartment_missing")  # believed on the kitchen table, really in the cupboard
    assert moved.status == "success", moved.error
    assert [c for c in calls(moved) if c.startswith("search(")] == [
        "search(mug, kitchen_table)=no", "search(mug, counter)=no", "search(mug, fridge)=no", "search(mug, cupboard)=yes"]
    assert "pick(mug, cupboard)" in calls(moved)
    assert moved.final_state["objects"]["mug"] == {"holder": "user"}
    assert closed_again(moved, "fridge") and closed_again(moved, "cupboard")


def test_the_office_search_finds_the_report_where_it_really_is(run, run_on_belief) -> None:
    text = "Look for the report in the print room and bring it to me."
    office = run(text, "office")
    assert office.status == "success", office.error
    assert calls(office)[1] == "search(report, printer_tray)=yes"
    assert office.final_state["objects"]["report"] == {"holder": "user"}

    missing = run_on_belief(text, "office_missing")  # in the supply cupboard instead of on the tray
    assert missing.status == "success", missing.error
    assert "search(report, printer_tray)=no" in calls(missing) and "search(report, supply_cupboard)=yes" in calls(missing)
    assert missing.final_state["objects"]["report"] == {"holder": "user"}
    assert closed_again(missing, "supply_cupboard")


def test_the_readme_else_branch_finds_the_mug_in_the_cupboard_and_brings_it(run) -> None:
    text = "If the mug is on the table bring it to me, otherwise look for it in the kitchen."
    report = run(text, "apartment_moved")  # the mug is in the cupboard
    assert report.status == "success", report.error
    assert calls(report)[:5] == ["navigate(kitchen_table)", "check(mug, on, kitchen_table)=no",
                                 "navigate(cupboard)", "open(cupboard)", "search(mug, cupboard)=yes"]
    assert calls(report)[5:7] == ["pick(mug, cupboard)", "close(cupboard)"]
    assert report.final_state["objects"]["mug"] == {"holder": "user"}
    assert closed_again(report, "cupboard")


def test_the_stapler_goes_to_my_desk_or_is_honestly_not_found(run) -> None:
    text = "If the stapler is on the hot desk, take it to my desk; if not, search the supply cupboard."
    office = run(text, "office")
    assert office.status == "success", office.error
    assert calls(office)[:2] == ["navigate(shared_desk)", "check(stapler, on, shared_desk)=yes"]
    assert office.final_state["objects"]["stapler"] == {"on": "user_desk"}

    missing = run(text, "office_missing")  # the stapler has gone
    assert calls(missing) == ["navigate(shared_desk)", "check(stapler, on, shared_desk)=no",
                              "navigate(supply_cupboard)", "open(supply_cupboard)",
                              "search(stapler, supply_cupboard)=no", "close(supply_cupboard)"]
    assert "stapler" not in missing.final_state["objects"]
    assert closed_again(missing, "supply_cupboard")
