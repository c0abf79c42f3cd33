"""Pipeline.run through the whole pipeline: the shipped interpreter, the planner, the real world over Zenoh."""

from __future__ import annotations

import threading

import pytest

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.contract.world import WorldModel, load_world, resolve_world_path

MUG = "If the mug is on the table bring it to me, otherwise look for it in the kitchen"


@pytest.fixture(scope="module")
def interpreter():
    from decomplex_bt import Interpreter

    return Interpreter.load()


def world(name: str) -> WorldModel:
    return load_world(resolve_world_path(name))


def pipeline(interpreter, **config) -> Pipeline:
    """A pipeline on the shared models that does not write recordings (the tests give it a MemorySink)."""
    return Pipeline(PipelineConfig(record=False, **config), interpreter=interpreter)


def run_instruction(text: str, *, interpreter, on_status=None, config=None, **options):
    """``Pipeline.run`` with statuses handed to ``on_status(state, message)`` as (state, JSON payload)."""
    hook = (lambda status: on_status(status.state, status.to_dict())) if on_status else None
    return pipeline(interpreter, **(config or {})).run(text, on_status=hook, **options)


def run(text: str, world_name: str, interpreter, **options):
    """Run ``text`` on a fresh embedded robot; returns (report, statuses, sink)."""
    statuses: list[tuple[str, dict]] = []
    sink = MemorySink()
    model = world(world_name)
    with EmbeddedRobot(model, server_options=options.pop("server_options", {})) as robot:
        report = run_instruction(text, world=model, session=robot.session, interpreter=interpreter, sink=sink,
                                 on_status=lambda state, payload: statuses.append((state, payload)), **options)
    return report, statuses, sink


def calls(report) -> list[tuple]:
    return [(a["action"], *a["args"]) for a in report.actions]


def test_same_instruction_takes_then_in_apartment_and_else_in_apartment_moved(interpreter):
    # No question in either world: "the mug" is the name of one of the two mugs.
    then, _, _ = run(MUG, "apartment", interpreter)
    else_, _, _ = run(MUG, "apartment_moved", interpreter)
    assert then.status == else_.status == "success", (then.error, else_.error)
    # issue 12: the check is made at the table; the kitchen search opens the cupboard, finds the mug
    # there and, as the person meant, brings it (then closes the cupboard again)
    assert calls(then)[:2] == calls(else_)[:2] == [("navigate", "kitchen_table"), ("check", "mug", "on", "kitchen_table")]
    assert ("hand_over", "mug", "user") in calls(then)
    assert ("search", "mug", "cupboard") in calls(else_) and ("hand_over", "mug", "user") in calls(else_)
    assert ("open", "cupboard") in calls(else_) and ("close", "cupboard") in calls(else_)
    assert not any(c[0] in ("search", "open", "close") for c in calls(then))
    assert then.final_state["objects"]["mug"] == else_.final_state["objects"]["mug"] == {"holder": "user"}
    assert else_.final_state["places"]["cupboard"] == {"open": False}
    assert all(t.achieved for t in then.tasks) and all(t.achieved for t in else_.tasks), else_.tasks


def test_condition_stated_after_its_dependent(interpreter):
    not_there, _, _ = run("bring me the remote if it is on the sofa", "apartment", interpreter)
    there, _, _ = run("bring me the remote if it is on the sofa", "apartment_moved", interpreter)
    assert not_there.status == there.status == "success"
    # issue 12: the robot goes to the sofa to see whether the remote is on it
    assert calls(not_there) == [("navigate", "sofa"), ("check", "remote", "on", "sofa")]
    assert calls(there)[:2] == [("navigate", "sofa"), ("check", "remote", "on", "sofa")]
    assert calls(there)[-1] == ("hand_over", "remote", "user")
    assert there.final_state["objects"]["remote"] == {"holder": "user"}


def test_condition_in_one_sentence_governs_the_next(interpreter):
    report, _, _ = run("Look for the keys on the shoe rack. If you find them, bring them to me.", "apartment",
                       interpreter)
    assert report.status == "success", report.error
    assert calls(report)[:2] == [("navigate", "shoe_rack"), ("search", "keys", "shoe_rack")]
    assert report.actions[1]["outcome"] is True
    assert report.final_state["objects"]["keys"] == {"holder": "user"}


def test_unspoken_open_before_picking_the_milk(interpreter):
    report, _, _ = run("Bring me the milk", "apartment", interpreter)
    assert report.status == "success", report.error
    order = calls(report)
    assert order.index(("open", "fridge")) < order.index(("pick", "milk", "fridge")) < order.index(("close", "fridge"))
    assert report.final_state["places"]["fridge"] == {"open": False}  # issue 12, item 5: closed again


def test_statuses_records_and_the_contract_json(interpreter):
    report, statuses, sink = run("Go to the kitchen. Then switch on the radio.", "apartment", interpreter)
    assert report.status == "success", report.error
    states = [s for s, _ in statuses]
    assert states[:3] == ["received", "planned", "running"] and states[-1] == "success"
    assert "plan" in statuses[1][1] and statuses[-1][1]["final_state"] == report.final_state
    started = [p for s, p in statuses if s == "running" and p.get("node")]
    assert [p["action"] for p in started] == [{"action": a["action"], "args": a["args"]} for a in report.actions]
    assert started[0]["node"] == "Navigate to kitchen"
    d = report.to_dict()
    assert {"status", "actions", "final_state", "recording"} <= set(d) and "error" not in d
    assert all({"action", "args", "result"} <= set(a) for a in d["actions"])
    assert set(d["final_state"]) == {"robot", "objects", "places"}
    assert "pose" not in d["final_state"]["robot"]
    assert all("pose" not in o for o in d["final_state"]["objects"].values())
    assert d["final_state"]["objects"]["radio"]["powered"] is True
    keys = RobotKeys()
    for topic in (keys.instruction, keys.interpretation, keys.graph, keys.plan, keys.bt_tree, keys.bt_snapshot,
                  keys.skill_request("navigate"), keys.skill_reply("switch_on"), keys.world_state, keys.log,
                  keys.status(report.id)):
        assert sink.on(topic), topic
    assert all(snap["id"] == report.id for snap in sink.on(keys.bt_snapshot))
    log = sink.on(keys.log)[0]
    assert set(log) == {"timestamp", "level", "message", "name", "file", "line"}
    assert set(log["timestamp"]) == {"sec", "nsec"} and log["level"] == 2
    assert 'BTCPP_format="4"' in sink.on(keys.bt_tree)[0]["xml"]


@pytest.mark.parametrize("text, why", [("Bring me the unicorn", "unicorn"), ("   ", "empty"),
                                       ("thanks, that is all for today", "nothing to do")])
def test_rejections_are_reports_not_exceptions(interpreter, text, why):
    report, statuses, _ = run(text, "apartment", interpreter)
    assert report.status == "rejected" and report.exit_code == 2
    assert why in report.error
    assert [s for s, _ in statuses][-1] == "rejected"
    assert report.to_dict()["error"] == report.error and report.actions == []


def test_cancel_while_running_ends_in_failure(interpreter):
    cancel = threading.Event()

    def cancel_once_moving(state: str, payload: dict) -> None:
        if state == "running" and payload.get("node"):
            cancel.set()

    model = world("apartment")
    with EmbeddedRobot(model, server_options={"pace": 2.0}) as robot:
        report = run_instruction("Go to the bathroom", world=model, session=robot.session, interpreter=interpreter,
                                 cancel=cancel, on_status=cancel_once_moving)
    assert report.status == "failure" and report.exit_code == 1
    assert "cancelled" in report.error
    assert report.final_state["robot"]["at"] != "bathroom"


def test_world_killed_mid_run_ends_in_failure_not_a_hang(interpreter):
    model = world("apartment")
    with EmbeddedRobot(model, world_process=True, server_options={"pace": 2.0}) as robot:
        def kill_once_moving(state: str, payload: dict) -> None:
            if state == "running" and payload.get("node"):
                robot.kill_world()

        report = run_instruction("Go to the bathroom", world=model, session=robot.session, interpreter=interpreter,
                                 config={"skill_timeout_s": 3.0, "state_timeout_s": 1.0}, on_status=kill_once_moving)
    assert report.status == "failure" and report.exit_code == 1
    assert "navigate(bathroom)" in report.error and report.failed_node == "Navigate to bathroom"
    assert report.final_state is None  # nobody left to ask


def test_the_report_holds_the_typed_interpretation_and_plan(interpreter):
    from decomplex_bt.contract.interpretation import Interpretation
    from decomplex_bt.contract.plan import ExecutionPlan

    report, _, sink = run("Switch on the fan", "apartment", interpreter)
    assert isinstance(report.interpretation, Interpretation) and isinstance(report.plan, ExecutionPlan)
    keys = RobotKeys()
    assert sink.on(keys.interpretation) == [report.interpretation.to_dict()]
    assert sink.on(keys.plan) == [report.plan.to_dict()]
    assert {"interpretation", "plan"}.isdisjoint(report.to_dict())  # the run JSON stays as it was


def test_a_recorded_run_holds_its_statuses_and_names_its_file(interpreter, tmp_path):
    from decomplex_bt.recording.reader import read_recording

    model = world("apartment")
    recorder = Pipeline(PipelineConfig(recordings_dir=tmp_path / "recordings"), interpreter=interpreter)
    statuses = []
    with EmbeddedRobot(model) as robot:
        with recorder.recording(model.name, "run-1") as recording:
            report = recorder.run("Switch on the fan", world=model, session=robot.session, sink=recording.sink,
                                  recording=recording.name, instruction_id="run-1",
                                  on_status=lambda status: statuses.append(status.to_dict()))
    assert report.status == "success" and report.recording == recording.name
    assert recording.path.parent == tmp_path / "recordings" and recording.path.name.endswith("_apartment_run-1.mcap")
    saved = read_recording(recording.path)
    assert saved.complete and saved.metadata["decomplex_bt"] == {"instruction_id": "run-1", "world": "apartment",
                                                                 "robot": "robot"}
    assert [m.data for m in saved.on("status/run-1")] == statuses
    assert statuses[-1]["recording"] == recording.name and statuses[-1] == report.terminal_status().to_dict() | {
        "time": statuses[-1]["time"]}


def test_a_closed_recording_holds_every_message_the_run_recorded_in_order(interpreter, tmp_path):
    """The recorder writes on its own thread: once the recording is closed (before the terminal status goes
    out), the file holds what a live viewer was handed, message for message, in the same order, 3D scene too."""
    import orjson

    from decomplex_bt.recording.reader import read_recording

    model = world("apartment")
    viewer = MemorySink()
    pipeline = Pipeline(PipelineConfig(recordings_dir=tmp_path / "recordings"), interpreter=interpreter,
                        observers=[viewer])
    with EmbeddedRobot(model, server_options={"pace": 40.0}) as robot:
        with pipeline.recording(model.name, "in-order") as recording:
            report = pipeline.run("Bring me the glasses and switch off the lamp", world=model, session=robot.session,
                                  sink=recording.sink, recording=recording.name, instruction_id="in-order")
    assert report.status == "success", report.error
    saved = read_recording(recording.path)
    assert saved.complete
    assert [m.topic for m in saved.messages] == [topic for _, topic, _ in viewer.events]
    assert [m.log_time_ns for m in saved.messages] == [at for at, _, _ in viewer.events]
    assert [m.data for m in saved.messages] == [orjson.loads(orjson.dumps(m)) for _, _, m in viewer.events]
    topics, keys = {m.topic for m in saved.messages}, RobotKeys()
    assert {keys.scene_world, keys.scene_objects, keys.tf, keys.world_state, keys.bt_snapshot} <= topics
    assert saved.on("status/in-order")[-1].data["state"] == "success"


def test_a_recording_path_outside_the_folder_is_refused_before_anything_runs(tmp_path):
    from decomplex_bt.contract.errors import RecordingError

    pipeline = Pipeline(PipelineConfig(recordings_dir=tmp_path / "recordings"))
    with pytest.raises(RecordingError, match="outside the recordings folder"):
        with pipeline.recording("apartment", "x", path=tmp_path / "elsewhere.mcap"):
            pass
    with Pipeline(PipelineConfig(record=False)).recording("apartment", "x") as off:
        assert off.path is None and off.name is None


def test_the_worlds_names_are_words_the_spelling_repair_knows(interpreter):
    # "keycard" and "kitchenette" are in the office world, not in the shipped word list:
    # without the world the misspellings stand; with it they are corrected, and reported.
    p = pipeline(interpreter)
    text = "bring the keycrd to the kitchenete"
    assert p.interpret(text).corrections == []
    interpretation = p.interpret(text, world("office"))
    assert interpretation.instruction == "bring the keycard to the kitchenette"
    assert [(c.original, c.corrected) for c in interpretation.corrections] == [
        ("keycrd", "keycard"), ("kitchenete", "kitchenette")]
    bringing = interpretation.tasks[0]
    assert bringing.type == "bringing"
    assert {a.role: a.text for a in bringing.arguments}["theme"] == "the keycard"
