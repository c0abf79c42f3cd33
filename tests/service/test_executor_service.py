"""The instruction service over real Zenoh sessions on loopback, with the real PyBullet world.

Three sessions per test module, as three processes would have them: the
service (listening), the world (connected to it) and a client (connected).
"""

from __future__ import annotations

import json
import queue
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import zenoh

from decomplex_bt.nlu.interpreter import Interpreter
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.runner import free_port
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.service.executor_service import ExecutorService, ServiceOptions
from decomplex_bt.service.messages import MAX_PAYLOAD_BYTES
from decomplex_bt.transport.keys import RobotKeys
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.world.model import load_world
from decomplex_bt.world.server import WorldServer

REPO = Path(__file__).resolve().parents[2]
KEYS = RobotKeys("robot")


@pytest.fixture(scope="module")
def interpreter() -> Interpreter:
    return Interpreter.load()


@pytest.fixture(scope="module")
def stack(interpreter: Interpreter, tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict]:
    """A running service with its world, and a client session, for the whole module."""
    world = load_world(REPO / "worlds" / "apartment.yaml")
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    recordings = tmp_path_factory.mktemp("recordings")
    options = ServiceOptions(recordings_dir=recordings, question_timeout_s=3.0, world_wait_s=2.0)
    with open_session(SessionOptions(listen=[endpoint])) as service_session, \
            open_session(SessionOptions(connect=[endpoint])) as world_session, \
            open_session(SessionOptions(connect=[endpoint])) as client_session, \
            WorldServer(world_session, world), \
            ExecutorService(service_session, world, interpreter=interpreter, options=options) as service:
        client = InstructionClient(client_session)
        assert client.robot_present(10.0)
        yield {"service": service, "client": client, "session": client_session, "recordings": recordings}




class StatusLog:
    """Collects every status message on ``status/*`` from a client session."""

    def __init__(self, session: zenoh.Session) -> None:
        self.inbox: queue.Queue[dict] = queue.Queue()
        self.by_id: dict[str, list[dict]] = {}
        self.order: list[str] = []
        self._sub = session.declare_subscriber(KEYS.status("*"), lambda s: self.inbox.put(json.loads(s.payload.to_bytes())))
        time.sleep(0.2)  # let the subscription reach the service before anything is sent

    def wait_terminal(self, ids: list[str], timeout_s: float) -> None:
        end = time.monotonic() + timeout_s
        while time.monotonic() < end and not all(self.terminal(i) for i in ids):
            try:
                msg = self.inbox.get(timeout=0.1)
            except queue.Empty:
                continue
            self.by_id.setdefault(msg["id"], []).append(msg)
            if msg["state"] in ("success", "failure", "rejected"):
                self.order.append(msg["id"])

    def terminal(self, instruction_id: str) -> dict | None:
        ends = [m for m in self.by_id.get(instruction_id, []) if m["state"] in ("success", "failure", "rejected")]
        return ends[0] if ends else None

    def close(self) -> None:
        self._sub.undeclare()


def test_an_instruction_runs_to_success_with_its_statuses_and_recording(stack: dict) -> None:
    seen: list[dict] = []
    final = stack["client"].run("turn on the tv", on_status=seen.append, timeout_s=60)
    assert final["state"] == "success", final
    states = [m["state"] for m in seen]
    assert states[0] == "received"
    assert states.index("planned") < states.index("running") < states.index("success")
    assert final["final_state"]["objects"]["tv"]["powered"] is True
    recording = read_recording(final["recording"])
    assert recording.complete
    assert recording.on("instruction")[0].data["text"] == "turn on the tv"
    assert recording.on("world/skill/switch_on/reply")[0].data["result"] == "success"


def test_malformed_payloads_are_rejected_by_name_and_the_service_goes_on(stack: dict) -> None:
    session: zenoh.Session = stack["session"]
    log = StatusLog(session)
    try:
        bad = {
            "not-json": b'{"id": "not-json", "text": ',
            "wrong-type": json.dumps({"id": "wrong-type", "text": 42}).encode(),
            "no-text": json.dumps({"id": "no-text"}).encode(),
            "too-big": json.dumps({"id": "too-big", "text": "a" * (MAX_PAYLOAD_BYTES + 10)}).encode(),
        }
        for payload in bad.values():
            session.put(KEYS.instruction, payload)
        session.put(KEYS.instruction, json.dumps([1, 2, 3]))
        session.put(KEYS.instruction, b"\xff\xfe\x00 binary")
        # Addressed to another robot: nobody here answers it.
        session.put("decomplex/someone_else/instruction", json.dumps({"id": "elsewhere", "text": "open the fridge"}))
        session.put(KEYS.instruction, json.dumps({"id": "after-junk", "text": "turn off the lamp"}))
        log.wait_terminal(["wrong-type", "no-text", "after-junk"], timeout_s=120)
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


def test_instructions_queue_in_arrival_order_and_a_queued_one_can_be_cancelled(stack: dict) -> None:
    session: zenoh.Session = stack["session"]
    client: InstructionClient = stack["client"]
    log = StatusLog(session)
    try:
        ids = [f"q{i}" for i in range(6)]
        texts = ["go to the kitchen", "go to the bedroom", "go to the bathroom",
                 "go to the hallway", "go to the kitchen", "go to the living room"]
        for i, text in zip(ids, texts):
            client.submit(text, i)
        # On the instruction key itself, so it is ordered after q4's arrival:
        # the world finishes each of these in milliseconds.
        session.put(KEYS.instruction, json.dumps({"cancel": "q4"}))
        log.wait_terminal(ids, timeout_s=120)
        assert all(log.terminal(i) for i in ids)
        assert log.terminal("q4")["state"] == "failure" and log.terminal("q4")["cancelled"] is True
        finished = [i for i in log.order if i in ids and i != "q4"]
        assert finished == ["q0", "q1", "q2", "q3", "q5"]
        assert all(log.terminal(i)["state"] == "success" for i in finished)
        assert all(len([m for m in log.by_id[i] if m["state"] in ("success", "failure", "rejected")]) == 1 for i in ids)
    finally:
        log.close()


def test_a_running_instruction_can_be_cancelled(stack: dict, interpreter: Interpreter) -> None:
    """A second robot on the same network, its world paced at 20x real time so the run lasts."""
    world = load_world(REPO / "worlds" / "apartment.yaml")
    service_session: zenoh.Session = stack["service"].session
    options = ServiceOptions(robot="paced", record=False, world_wait_s=5.0)
    with WorldServer(service_session, world, robot="paced", pace=20.0), \
            ExecutorService(service_session, world, interpreter=interpreter, options=options):
        client = InstructionClient(stack["session"], robot="paced")
        assert client.robot_present(10.0)
        seen: list[dict] = []

        def cancel_when_running(msg: dict) -> None:
            seen.append(msg)
            if msg["state"] == "running" and len([m for m in seen if m["state"] == "running"]) == 1:
                client.cancel("long-run")

        t0 = time.monotonic()
        final = client.run("go to the bathroom and then go to the kitchen and then go to the bedroom",
                           instruction_id="long-run", on_status=cancel_when_running, timeout_s=60)
        assert final["state"] == "failure"
        assert "cancel" in final["error"]
        # The walk takes well over 30 simulated seconds, i.e. over 1.5 s at this pace.
        assert time.monotonic() - t0 < 1.5
        assert final["final_state"]["robot"]["at"] != "bedroom"


def test_questions_go_out_over_zenoh_and_the_answer_is_used(stack: dict) -> None:
    asked: list[dict] = []

    def answer(question: dict) -> str:
        asked.append(question)
        return "the one in the bedroom"

    final = stack["client"].run("open the drawer", on_question=answer, timeout_s=60)
    assert asked and asked[0]["text"] == "Which drawer do you mean: the kitchen drawer or the bedroom drawer?"
    assert set(asked[0]["candidates"]) == {"kitchen_drawer", "bedroom_drawer"}
    assert final["state"] == "success", final
    assert final["final_state"]["places"]["bedroom_drawer"] == {"open": True}
    recording = read_recording(final["recording"])
    assert recording.on(f"question/{final['id']}")[0].data["text"] == asked[0]["text"]
    assert recording.on(f"answer/{final['id']}")[0].data["answer"] == "the one in the bedroom"
    # Leave the apartment as the other tests expect it.
    assert stack["client"].run("close the bedroom drawer", timeout_s=60)["state"] == "success"


def test_an_unanswered_question_rejects_the_instruction_after_the_timeout(stack: dict) -> None:
    t0 = time.monotonic()
    final = stack["client"].run("open the drawer", on_question=lambda q: None, timeout_s=60)
    assert final["state"] == "rejected"
    assert "Which drawer do you mean" in final["error"]
    assert time.monotonic() - t0 < 30


def test_the_interpret_queryable_answers_with_the_interpretation(stack: dict) -> None:
    session: zenoh.Session = stack["session"]
    replies = list(session.get(KEYS.interpret, payload="Bring me some coffee if it is hot", timeout=10))
    assert replies and replies[0].ok is not None
    body = json.loads(replies[0].ok.payload.to_bytes())
    assert body["instruction"] == "Bring me some coffee if it is hot"
    assert {t["type"] for t in body["tasks"]} == {"bringing", "check_state"}


def test_a_burst_of_100_instructions_each_ends_once_in_order_with_a_recording(stack: dict) -> None:
    session: zenoh.Session = stack["session"]
    log = StatusLog(session)
    try:
        before = set(Path(stack["recordings"]).glob("*.mcap"))
        ids = [f"burst{i:03d}" for i in range(100)]
        for n, i in enumerate(ids):
            text = "turn on the tv" if n % 2 == 0 else "turn off the tv"
            session.put(KEYS.instruction, json.dumps({"id": i, "text": text}))
        log.wait_terminal(ids, timeout_s=300)
        assert [i for i in log.order if i in ids] == ids
        for i in ids:
            ends = [m for m in log.by_id[i] if m["state"] in ("success", "failure", "rejected")]
            assert len(ends) == 1 and ends[0]["state"] == "success", ends
        new = set(Path(stack["recordings"]).glob("*.mcap")) - before
        assert len(new) == 100
        assert {log.terminal(i)["recording"] for i in ids} == {str(p) for p in new}
    finally:
        log.close()
