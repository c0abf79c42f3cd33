"""The instruction service over real Zenoh sessions on loopback, with the real PyBullet world.

Three sessions per test module, as three processes would have them: the
service (listening), the world (connected to it) and a client (connected).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import zenoh

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.limits import MAX_INSTRUCTION_CHARS, MAX_PAYLOAD_BYTES
from decomplex_bt.contract.world import WorldModel
from decomplex_bt.nlu.interpreter import Interpreter
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.service.client import InstructionClient, latest_status
from decomplex_bt.service.executor_service import ExecutorService, ServiceOptions
from decomplex_bt.skillserver.world import WorldServer

KEYS = RobotKeys("robot")


@pytest.fixture(scope="module")
def stack(open_stack, interpreter: Interpreter, apartment: WorldModel, tmp_path_factory: pytest.TempPathFactory):
    """A running service with its world, and a client session, for the whole module (shared conftest)."""
    recordings = tmp_path_factory.mktemp("recordings")
    options = ServiceOptions(question_timeout_s=3.0, world_wait_s=2.0)
    with open_stack(apartment, interpreter, recordings, options=options) as running:
        yield running


def test_an_instruction_runs_to_success_with_its_statuses_and_recording(stack) -> None:
    seen: list[dict] = []
    final = stack.client.run("turn on the tv", on_status=seen.append, timeout_s=60)
    assert final["state"] == "success", final
    states = [m["state"] for m in seen]
    assert states[0] == "received"
    assert states.index("planned") < states.index("running") < states.index("success")
    assert final["final_state"]["objects"]["tv"]["powered"] is True
    recording = read_recording(final["recording"])
    assert recording.complete
    assert recording.on("instruction")[0].data["text"] == "turn on the tv"
    assert recording.on("world/skill/switch_on/reply")[0].data["result"] == "success"
    # The recording holds the very status messages the service published.
    recorded = [m.data for m in recording.on(f"status/{final['id']}")]
    assert recorded[-1] == final and all(m in recorded for m in seen)
    assert [m["state"] for m in recorded][:2] == ["received", "planned"] and "queue_position" in recorded[0]


def test_malformed_payloads_are_rejected_by_name_and_the_service_goes_on(stack, status_log, put_reliably) -> None:
    session: zenoh.Session = stack.session
    log = status_log(session)
    try:
        bad = {
            "not-json": b'{"id": "not-json", "text": ',
            "wrong-type": json.dumps({"id": "wrong-type", "text": 42}).encode(),
            "no-text": json.dumps({"id": "no-text"}).encode(),
            "too-big": json.dumps({"id": "too-big", "text": "a" * (MAX_PAYLOAD_BYTES + 10)}).encode(),
        }
        # Put as a client does (never dropped): a plain put may be dropped when the link is busy.
        for payload in bad.values():
            put_reliably(session, KEYS.instruction, payload)
        put_reliably(session, KEYS.instruction, json.dumps([1, 2, 3]))
        put_reliably(session, KEYS.instruction, b"\xff\xfe\x00 binary")
        # Addressed to another robot: nobody here answers it.
        put_reliably(session, "decomplex/someone_else/instruction", json.dumps({"id": "elsewhere", "text": "open the fridge"}))
        put_reliably(session, KEYS.instruction, json.dumps({"id": "after-junk", "text": "turn off the lamp"}))
        log.expect_terminal(["wrong-type", "no-text", "after-junk"], timeout_s=120)
        # after-junk was sent last on the same key: every rejection before it has gone out too
        log.wait_for(lambda: sum(m["state"] == "rejected" for msgs in log.by_id.values() for m in msgs) >= 6,
                     what="the six rejections")
        assert "'text' must be a string" in log.terminal("wrong-type")["error"]
        assert "no 'text'" in log.terminal("no-text")["error"]
        assert log.terminal("after-junk")["state"] == "success"
        errors = [m["error"] for msgs in log.by_id.values() for m in msgs if m["state"] == "rejected"]
        assert any("not valid JSON" in e for e in errors)
        assert any("exceeds the limit" in e for e in errors)
        assert any("JSON list" in e for e in errors)
        assert any("not UTF-8" in e for e in errors)
        assert "elsewhere" not in log.by_id
    finally:
        log.close()


def test_instructions_queue_in_arrival_order_and_a_queued_one_can_be_cancelled(stack, status_log, put_reliably) -> None:
    session: zenoh.Session = stack.session
    client: InstructionClient = stack.client
    log = status_log(session)
    try:
        ids = [f"q{i}" for i in range(6)]
        texts = ["go to the kitchen", "go to the bedroom", "go to the bathroom",
                 "go to the hallway", "go to the kitchen", "go to the living room"]
        for i, text in zip(ids, texts):
            client.submit(text, i)
        # On the instruction key itself, so it is ordered after q4's arrival:
        # the world finishes each of these in milliseconds.
        put_reliably(session, KEYS.instruction, json.dumps({"cancel": "q4"}))
        log.expect_terminal(ids, timeout_s=120)
        assert log.terminal("q4")["state"] == "failure" and log.terminal("q4")["cancelled"] is True
        finished = [i for i in log.terminal_order if i in ids and i != "q4"]
        assert finished == ["q0", "q1", "q2", "q3", "q5"]
        assert all(log.terminal(i)["state"] == "success" for i in finished)
        assert all(len([m for m in log.by_id[i] if m["state"] in ("success", "failure", "rejected")]) == 1 for i in ids)
    finally:
        log.close()


def test_a_running_instruction_can_be_cancelled(stack, interpreter: Interpreter, apartment: WorldModel) -> None:
    """A second robot on the same network, its world paced at 20x real time so the run lasts."""
    world = apartment
    service_session: zenoh.Session = stack.service_session
    pipeline = Pipeline(PipelineConfig(robot="paced", record=False), interpreter=interpreter)
    with WorldServer(service_session, world, robot="paced", pace=20.0), \
            ExecutorService(service_session, world, pipeline, options=ServiceOptions(world_wait_s=5.0)):
        client = InstructionClient(stack.session, robot="paced")
        assert client.robot_present(10.0)
        seen: list[dict] = []

        def cancel_when_running(msg: dict) -> None:
            seen.append(msg)
            if msg["state"] == "running" and len([m for m in seen if m["state"] == "running"]) == 1:
                client.cancel("long-run")

        final = client.run("go to the bathroom and then go to the kitchen and then go to the bedroom",
                           instruction_id="long-run", on_status=cancel_when_running, timeout_s=60)
        assert final["state"] == "failure" and final.get("cancelled") is True
        assert "cancel" in final["error"]
        # stopped during the walk, not after it: the last leg was never finished
        assert final["final_state"]["robot"]["at"] != "bedroom"


def test_questions_go_out_over_zenoh_and_the_answer_is_used(stack) -> None:
    asked: list[dict] = []

    def answer(question: dict) -> str:
        asked.append(question)
        return "the one in the bedroom"

    final = stack.client.run("open the drawer", on_question=answer, timeout_s=60)
    assert asked and asked[0]["text"] == "Which drawer do you mean: the kitchen drawer or the bedroom drawer?"
    assert set(asked[0]["candidates"]) == {"kitchen_drawer", "bedroom_drawer"}
    assert final["state"] == "success", final
    assert final["final_state"]["places"]["bedroom_drawer"] == {"open": True}
    recording = read_recording(final["recording"])
    assert recording.on(f"question/{final['id']}")[0].data["text"] == asked[0]["text"]
    assert recording.on(f"answer/{final['id']}")[0].data["answer"] == "the one in the bedroom"
    # Leave the apartment as the other tests expect it.
    assert stack.client.run("close the bedroom drawer", timeout_s=60)["state"] == "success"


def test_an_unanswered_question_rejects_the_instruction_after_the_timeout(stack) -> None:
    # the service gives up after its question timeout (3 s); run's own 60 s deadline only stops a hang
    final = stack.client.run("open the drawer", on_question=lambda q: None, timeout_s=60)
    assert final["state"] == "rejected"
    assert "Which drawer do you mean" in final["error"]


def test_the_interpret_queryable_answers_with_the_interpretation(stack) -> None:
    session: zenoh.Session = stack.session
    replies = list(session.get(KEYS.interpret, payload="Bring me some coffee if it is hot", timeout=10))
    assert replies and replies[0].ok is not None
    body = json.loads(replies[0].ok.payload.to_bytes())
    assert body["instruction"] == "Bring me some coffee if it is hot"
    assert {t["type"] for t in body["tasks"]} == {"bringing", "check_state"}


def test_the_interpret_queryable_has_the_limits_of_every_other_entry_point(stack) -> None:
    session: zenoh.Session = stack.session
    replies = list(session.get(KEYS.interpret, payload="x" * (MAX_INSTRUCTION_CHARS + 1), timeout=10))
    body = json.loads(replies[0].ok.payload.to_bytes())
    assert f"the limit is {MAX_INSTRUCTION_CHARS}" in body["error"]


def test_a_burst_of_100_instructions_each_ends_once_in_order_with_a_recording(stack, status_log, put_reliably) -> None:
    session: zenoh.Session = stack.session
    log = status_log(session)
    try:
        before = set(Path(stack.recordings).glob("*.mcap"))
        ids = [f"burst{i:03d}" for i in range(100)]
        for n, i in enumerate(ids):
            text = "turn on the tv" if n % 2 == 0 else "turn off the tv"
            put_reliably(session, KEYS.instruction, json.dumps({"id": i, "text": text}))
        log.expect_terminal(ids, timeout_s=300)
        assert [i for i in log.terminal_order if i in ids] == ids
        for i in ids:
            ends = [m for m in log.by_id[i] if m["state"] in ("success", "failure", "rejected")]
            assert len(ends) == 1 and ends[0]["state"] == "success", ends
        new = set(Path(stack.recordings).glob("*.mcap")) - before
        assert len(new) == 100
        assert {log.terminal(i)["recording"] for i in ids} == {str(p) for p in new}
    finally:
        log.close()


def test_a_client_that_was_not_listening_can_ask_for_the_latest_status(stack, wait_until, put_reliably) -> None:
    session: zenoh.Session = stack.session
    # Nobody subscribed to this one's statuses: the rejection goes out unheard.
    put_reliably(session, KEYS.instruction, json.dumps({"id": "unheard", "text": 7}))
    asked = wait_until(lambda: latest_status(session, KEYS, "unheard", timeout_s=1.0), what="a status for 'unheard'")
    assert asked["state"] == "rejected" and "'text' must be a string" in asked["error"]
    assert latest_status(session, KEYS, "never-sent", timeout_s=1.0) is None
