"""The status message, the states and the exit codes: one definition for the runner, the service and the CLI."""

from __future__ import annotations

import json

import pytest

from decomplex_bt.contract.status import EXIT_CODES, STATES, TERMINAL_STATES, Status, exit_code, is_terminal


def test_states_terminal_states_and_exit_codes_agree() -> None:
    assert STATES == ("received", "planned", "running", "success", "failure", "rejected")
    assert set(TERMINAL_STATES) == set(EXIT_CODES) and set(TERMINAL_STATES) < set(STATES)
    assert [exit_code(s) for s in TERMINAL_STATES] == [0, 1, 2]
    assert exit_code("no such state") == 1  # anything unknown is a failure
    assert not any(is_terminal(s) for s in ("received", "planned", "running", None, 3))


def test_a_status_is_id_state_time_and_its_details_without_the_empty_ones() -> None:
    status = Status.received("abc", "turn on the tv", queue_position=2)
    d = status.to_dict()
    assert d["id"] == "abc" and d["state"] == "received" and d["text"] == "turn on the tv"
    assert d["queue_position"] == 2 and d["time"].endswith("+00:00")
    assert "queue_position" not in Status.received("abc", "x").to_dict()
    assert Status.from_dict(json.loads(json.dumps(d))) == status


def test_the_terminal_status_carries_the_outcome() -> None:
    ended = Status.ended("abc", "failure", error="navigate(bathroom) failed", actions=[], final_state=None,
                         recording="recordings/x.mcap", cancelled=True)
    assert ended.terminal and ended.exit_code == 1
    assert ended.to_dict() | {"time": ""} == {"id": "abc", "state": "failure", "time": "", "actions": [],
                                            "error": "navigate(bathroom) failed", "recording": "recordings/x.mcap",
                                            "cancelled": True}
    assert "cancelled" not in Status.ended("abc", "success").to_dict()
    with pytest.raises(ValueError, match="not a terminal state"):
        Status.ended("abc", "running")


def test_details_never_overwrite_the_id_state_or_time() -> None:
    status = Status("abc", "running", {"id": "other", "state": "x", "node": "Pick mug"})
    assert status.to_dict()["id"] == "abc" and status.to_dict()["state"] == "running"
    assert status.with_details(node="Place mug").get("node") == "Place mug"
    assert status.with_details(node="Place mug").time == status.time


@pytest.mark.parametrize("bad", [{}, {"id": "x"}, {"state": "running"}, None, "running"])
def test_a_message_without_id_or_state_is_no_status(bad) -> None:
    with pytest.raises(ValueError):
        Status.from_dict(bad)
