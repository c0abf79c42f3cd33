"""Issue 15, findings 1-3: every payload ends in exactly one status, and a status only from the job that owns its id.

Deeply nested JSON under the size cap is bad input on every key the service
reads; a malformed or duplicate payload naming an id that is taken never gives
that id a second (or false) status, nor changes what ``get status/<id>``
answers: it is rejected under a fresh id ``<id>.rejected-<hex>`` that names it.
"""

from __future__ import annotations

import json
import time

import pytest
import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.limits import MAX_PAYLOAD_BYTES, load_json
from decomplex_bt.contract.messages import REJECTION_SUFFIX
from decomplex_bt.service.client import latest_status
from decomplex_bt.service.executor_service import ServiceOptions
from decomplex_bt.transport.session import put_reliably

KEYS = RobotKeys("robot")
DEEP_OBJECT = '{"id":"deep","text":' + '{"a":' * 10000 + "1" + "}" * 10000 + "}"  # 60 KB
DEEP_LIST = "[" * 10000 + "]" * 10000


@pytest.fixture(scope="module")
def stack(open_stack, interpreter, apartment, tmp_path_factory: pytest.TempPathFactory):
    recordings = tmp_path_factory.mktemp("recordings")
    with open_stack(apartment, interpreter, recordings,
                    options=ServiceOptions(question_timeout_s=20.0, world_wait_s=2.0)) as running:
        yield running


def wait_for(log, condition, timeout_s: float = 60.0) -> None:
    """Pump the status log until ``condition()`` holds; fails the test after ``timeout_s``."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if condition():
            return
        log.pump()
    raise AssertionError(f"not within {timeout_s} s; seen: {sorted(log.by_id)[:20]}")


def rejections_for(log, instruction_id: str) -> list[dict]:
    """The rejections that went out under a fresh id for ``instruction_id``."""
    return [m for i, msgs in log.by_id.items() if i.startswith(instruction_id + REJECTION_SUFFIX) for m in msgs]


def test_deep_nesting_and_size_are_bad_input_for_the_one_json_reader() -> None:
    assert len(DEEP_OBJECT) < MAX_PAYLOAD_BYTES
    for text in (DEEP_OBJECT, DEEP_LIST, DEEP_LIST.encode()):
        with pytest.raises(Exception) as caught:
            load_json(text)
        assert "nests" in str(caught.value) and type(caught.value).__name__ == "InputError"
    brackets = json.dumps({"a": "[" * 100 + '\\"{'})
    assert load_json(brackets) == {"a": "[" * 100 + '\\"{'}  # brackets inside strings are text, not nesting


def test_deeply_nested_json_on_the_instruction_key_ends_in_exactly_one_rejection(stack, status_log) -> None:
    session: zenoh.Session = stack.session
    log = status_log(session)
    try:
        put_reliably(session, KEYS.instruction, DEEP_OBJECT)
        put_reliably(session, KEYS.instruction, DEEP_LIST)
        put_reliably(session, KEYS.instruction, json.dumps({"id": "after-deep", "text": "turn on the tv"}))
        assert log.wait_terminal(["after-deep"], timeout_s=60)
        wait_for(log, lambda: rejections_for(log, "deep")
                 and any("claimed_id" not in m and "nests" in m.get("error", "")
                         for msgs in log.by_id.values() for m in msgs))
        (rejected,) = rejections_for(log, "deep")
        assert rejected["state"] == "rejected" and "nests" in rejected["error"], rejected
        assert rejected["claimed_id"] == "deep"
        assert "deep" not in log.by_id  # the id it names got nothing: it never was an instruction
        anonymous = [m for msgs in log.by_id.values() for m in msgs
                     if "nests" in m.get("error", "") and "claimed_id" not in m]
        assert len(anonymous) == 1 and anonymous[0]["state"] == "rejected"
        assert log.terminal("after-deep")["state"] == "success"
    finally:
        log.close()


def test_deeply_nested_json_on_cancel_and_interpret_is_bad_input_and_the_service_goes_on(stack) -> None:
    session: zenoh.Session = stack.session
    put_reliably(session, KEYS.cancel, "{" * 1000)
    put_reliably(session, KEYS.cancel, '{"id":' + "[" * 600 + "]" * 600 + "}")
    replies = list(session.get(KEYS.interpret, payload="[" * 1000 + "]" * 1000, timeout=30))
    assert len(replies) == 1 and replies[0].ok is not None
    assert isinstance(json.loads(replies[0].ok.payload.to_bytes()), dict)
    final = stack.client.run("turn off the tv", instruction_id="after-deep-cancel", timeout_s=60)
    assert final["state"] == "success", final


def test_deeply_nested_json_as_an_answer_is_ignored_and_the_real_answer_is_used(stack) -> None:
    session: zenoh.Session = stack.session
    deep_answer = b'{"question": 1, "answer": ' + b"[" * 3000 + b"]" * 3000 + b"}"

    def answer(question: dict) -> str:  # called on the client's thread: sending is fine there
        put_reliably(session, KEYS.answer(question["id"]), deep_answer)
        return "the one in the bedroom"

    final = stack.client.run("open the drawer", instruction_id="deep-answer", on_question=answer, timeout_s=60)
    assert final["state"] == "success", final
    assert "internal error" not in str(final.get("error"))
    assert stack.client.run("close the bedroom drawer", timeout_s=60)["state"] == "success"


def test_a_malformed_payload_naming_a_queued_id_gets_no_status_of_that_id(stack, status_log) -> None:
    session: zenoh.Session = stack.session
    log = status_log(session)
    try:
        put_reliably(session, KEYS.instruction, json.dumps({"id": "long-1", "text": "go to the bedroom and then go to the kitchen"}))
        put_reliably(session, KEYS.instruction, json.dumps({"id": "victim-2", "text": "turn on the tv"}))
        put_reliably(session, KEYS.instruction, json.dumps({"id": "victim-2"}))  # queued behind long-1: no second status
        assert log.wait_terminal(["long-1", "victim-2"], timeout_s=60)
        wait_for(log, lambda: rejections_for(log, "victim-2"))
        assert [m["state"] for m in log.terminals("victim-2")] == ["success"]
        assert all(m["state"] != "rejected" for m in log.by_id["victim-2"])
        (rejected,) = rejections_for(log, "victim-2")
        assert rejected["state"] == "rejected" and "no 'text'" in rejected["error"]
        assert rejected["claimed_id"] == "victim-2" and rejected["duplicate_of"] == "victim-2"
        assert "victim-2" in rejected["error"]  # the status names the id it tried to use

        # Once it is done, a malformed payload naming it does not overwrite what `get` answers.
        put_reliably(session, KEYS.instruction, json.dumps({"id": "victim-2", "text": []}))
        wait_for(log, lambda: len(rejections_for(log, "victim-2")) == 2)
        time.sleep(0.5)  # anything that would still reach status/victim-2 has had its chance
        while log.pump():
            pass
        assert [m["state"] for m in log.terminals("victim-2")] == ["success"]
        asked = latest_status(session, KEYS, "victim-2", timeout_s=5.0)
        assert asked is not None and asked["state"] == "success", asked
    finally:
        log.close()


def test_a_duplicate_id_is_rejected_under_a_fresh_id_that_says_it_is_taken(stack, status_log) -> None:
    session: zenoh.Session = stack.session
    log = status_log(session)
    try:
        first = {"id": "dup-1", "text": "go to the bedroom and then go to the kitchen"}
        put_reliably(session, KEYS.instruction, json.dumps(first))
        put_reliably(session, KEYS.instruction, json.dumps({"id": "dup-1", "text": "turn off the tv"}))
        assert log.wait_terminal(["dup-1"], timeout_s=60)
        wait_for(log, lambda: rejections_for(log, "dup-1"))
        (rejected,) = rejections_for(log, "dup-1")
        assert rejected["state"] == "rejected" and rejected["duplicate_of"] == "dup-1"
        assert "is taken" in rejected["error"]
        assert [m["state"] for m in log.terminals("dup-1")] == ["success"]
        assert log.by_id["dup-1"][0]["text"] == first["text"]  # the first keeps its own stream

        # Finished ids are taken too; the client says so before it sends anything.
        with pytest.raises(TransportError, match="is taken"):
            stack.client.run("turn off the tv", instruction_id="dup-1", timeout_s=30)
    finally:
        log.close()


def test_the_client_hears_of_a_duplicate_it_sent_while_the_first_was_under_way(stack) -> None:
    session: zenoh.Session = stack.session
    put_reliably(session, KEYS.instruction, json.dumps({"id": "dup-2", "text": "go to the bathroom and then go to the hallway"}))
    try:
        final = stack.client.run("turn on the tv", instruction_id="dup-2", timeout_s=60)
    except TransportError as exc:  # the first was already known when the client looked
        assert "is taken" in str(exc)
    else:  # the first arrived first: the client's own instruction was the duplicate, and it heard so
        if final.get("duplicate_of") is not None:
            assert final["state"] == "rejected" and final["duplicate_of"] == "dup-2"
            assert final["id"].startswith("dup-2" + REJECTION_SUFFIX)
        else:  # or it followed the first one's stream to its end: never a false status
            assert final["id"] == "dup-2" and final["state"] == "success"
