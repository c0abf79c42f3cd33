"""The service's queues have bounds: what finds one full is answered at once, nothing is dropped in silence."""

from __future__ import annotations

import json

import pytest

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.service import executor_service
from decomplex_bt.service.executor_service import ExecutorService

KEYS = RobotKeys()


def test_an_instruction_that_finds_the_queue_full_is_rejected_at_once(make_stack, status_log, put_reliably,
                                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(executor_service, "MAX_QUEUED_INSTRUCTIONS", 1)
    with make_stack() as stack:
        log = status_log(stack.session)
        try:
            ids = [f"full{i:02d}" for i in range(30)]
            for i in ids:  # a burst: far faster than the robot drives
                put_reliably(stack.session, KEYS.instruction, json.dumps({"id": i, "text": "go to the kitchen"}))
            log.expect_terminal(ids, timeout_s=300)
        finally:
            log.close()
    ends = {i: log.terminals(i) for i in ids}
    assert all(len(e) == 1 for e in ends.values()), ends  # exactly one terminal status each
    full = [i for i, e in ends.items() if e[0]["state"] == "rejected" and "queue is full" in e[0]["error"]]
    done = [i for i, e in ends.items() if e[0]["state"] == "success"]
    assert full and done and len(full) + len(done) == len(ids)
    assert ids[0] in done  # the first one ran


def test_an_interpret_query_that_finds_too_many_waiting_is_answered_busy(make_stack,
                                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(executor_service, "MAX_PENDING_QUERIES", 1)
    with make_stack() as stack:
        assert isinstance(stack.service, ExecutorService)
        text = " and ".join(["bring the mug to the kitchen"] * 60)[:2000]
        pending = [stack.session.get(KEYS.interpret, payload=text, timeout=120) for _ in range(20)]
        bodies = [json.loads(r.ok.payload.to_bytes()) for replies in pending for r in replies if r.ok is not None]
    assert len(bodies) == 20  # every query has its answer
    busy = [b for b in bodies if "busy" in b.get("error", "")]
    answered = [b for b in bodies if "tasks" in b]
    assert busy and answered and len(busy) + len(answered) == 20
