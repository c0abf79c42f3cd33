"""The skill server SDK over real Zenoh peer sessions on loopback: what an integrator's handlers get and give."""

from __future__ import annotations

import json
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import pytest

from decomplex_bt.contract.errors import DecomplexError, TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.skills import SKILLS, Param, Skill, UnknownSkill
from decomplex_bt.skillserver import SHUTDOWN_MESSAGE, SkillFailed, SkillRun, SkillServer
from decomplex_bt.transport.loopback import loopback_pair
from decomplex_bt.transport.world_client import call_skill, cancel_skill, fetch_world_state, wait_for_world, world_alive

KEYS = RobotKeys("sdk")


class Toy:
    """A robot of one variable: where it is; a clock that moves only when it is told to."""

    def __init__(self) -> None:
        self.at = "kitchen"
        self.time = 0.0
        self.started = threading.Event()

    def state(self) -> dict[str, Any]:
        return {"robot": {"at": self.at, "holding": None}, "objects": {}, "places": {}}


@pytest.fixture
def sessions():
    with loopback_pair() as (server, client, _):
        yield server, client


@contextmanager
def serving(sessions, toy: Toy, **options: Any) -> Iterator[SkillServer]:
    """A SkillServer for ``toy`` with a navigate that moves it (10 s on its clock) and an instant check."""
    server_session, client = sessions
    server = SkillServer(server_session, robot=KEYS.robot, state=toy.state, clock=lambda: toy.time, **options)

    @server.skill("navigate")
    def navigate(run: SkillRun, place: str) -> None:
        if place == "nowhere":
            raise SkillFailed("there is no such place")
        if place == "far":  # a long drive: until cancelled or timed out
            toy.started.set()
            run.progress(0.5, "half way")
            run.wait(60)
            run.check_cancelled()
        if place == "bug":
            raise RuntimeError("boom")
        toy.time += 10.0
        toy.at = place

    @server.skill("check", instant=True)
    def check(run: SkillRun, subject: str, relation: str, value: str) -> bool:
        return (subject, relation, value) == ("robot", "at", toy.at)

    with server:
        wait_for_world(client, KEYS)
        yield server


def get_raw(client: Any, key: str, payload: str, timeout: float = 10.0) -> list[dict[str, Any]]:
    return [json.loads(r.ok.payload.to_bytes()) for r in client.get(key, payload=payload, timeout=timeout) if r.ok is not None]


def test_a_handler_moves_the_robot_and_the_reply_says_how_long_it_took(sessions) -> None:
    _, client = sessions
    toy = Toy()
    with serving(sessions, toy):
        reply = call_skill(client, KEYS, "navigate", ["bedroom"], request_id="n1", timeout_s=10)
        assert reply == {"request_id": "n1", "skill": "navigate", "args": ["bedroom"], "result": "success",
                         "outcome": None, "message": "", "sim_time": 10.0, "duration_sim": 10.0}
        assert fetch_world_state(client, KEYS).robot.at == "bedroom"
        asked = call_skill(client, KEYS, "check", ["robot", "at", "bedroom"], timeout_s=10)
        assert (asked["result"], asked["outcome"], asked["duration_sim"]) == ("success", True, 0.0)


def test_what_the_skill_table_does_not_allow_is_refused_with_a_reason(sessions) -> None:
    _, client = sessions
    with serving(sessions, Toy()):
        assert "unknown skill 'fly'" in call_skill(client, KEYS, "fly", ["moon"], timeout_s=10)["message"]
        not_served = call_skill(client, KEYS, "pick", ["mug", "table"], timeout_s=10)
        assert not_served["result"] == "failure"
        assert not_served["message"] == "robot 'sdk' does not serve the skill 'pick' (it serves: navigate, check)"
        assert call_skill(client, KEYS, "navigate", [], timeout_s=10)["message"] == \
            "navigate needs 1 argument(s) (place), got 0: []"
        (not_json,) = get_raw(client, KEYS.skill("navigate"), "{oops")
        assert not_json["result"] == "failure" and "not JSON" in not_json["message"]
        (bad_timeout,) = get_raw(client, KEYS.skill("navigate"), json.dumps({"request_id": "t", "args": ["x"], "timeout_s": -1}))
        assert bad_timeout["message"] == "timeout_s must be a positive number of seconds, got -1"


def test_a_failing_or_broken_handler_still_gets_one_failure_reply(sessions) -> None:
    _, client = sessions
    with serving(sessions, Toy()):
        failed = call_skill(client, KEYS, "navigate", ["nowhere"], timeout_s=10)
        assert (failed["result"], failed["message"]) == ("failure", "there is no such place")
        broken = call_skill(client, KEYS, "navigate", ["bug"], timeout_s=10)
        assert (broken["result"], broken["message"]) == ("failure", "navigate failed: boom")


def test_a_second_request_finds_the_robot_busy_and_a_cancel_stops_the_first(sessions, wait_until) -> None:
    _, client = sessions
    toy = Toy()
    progress: list[dict[str, Any]] = []
    sub = client.declare_subscriber(KEYS.skill_progress, lambda s: progress.append(json.loads(s.payload.to_bytes())))
    try:
        with serving(sessions, toy) as server:
            pending = client.get(KEYS.skill("navigate"), payload=json.dumps({"request_id": "long", "args": ["far"]}), timeout=60)
            assert toy.started.wait(30)
            busy = call_skill(client, KEYS, "check", ["robot", "at", "kitchen"], timeout_s=10)
            assert busy["message"] == "busy: the robot is still running request long"
            assert server.running == "long"
            cancel_skill(client, KEYS, "long")
            reply = json.loads(next(iter(pending)).ok.payload.to_bytes())
            assert (reply["result"], reply["message"]) == ("failure", "cancelled")
            assert toy.at == "kitchen" and server.running is None
        wait_until(lambda: progress, what="the progress the handler reported")
    finally:
        sub.undeclare()
    assert progress[0]["request_id"] == "long" and progress[0]["fraction"] == 0.5
    assert progress[0]["message"] == "half way"


def test_the_requests_timeout_stops_the_skill(sessions) -> None:
    _, client = sessions
    with serving(sessions, Toy()):
        reply = call_skill(client, KEYS, "navigate", ["far"], timeout_s=0.2)
        assert (reply["result"], reply["message"]) == ("failure", "timed out after 0.2 s")


def test_instant_checks_sent_together_are_all_answered(sessions) -> None:
    _, client = sessions
    with serving(sessions, Toy()):
        payloads = [json.dumps({"request_id": f"c{i}", "args": ["robot", "at", "kitchen"]}) for i in range(5)]
        pending = [client.get(KEYS.skill("check"), payload=p, timeout=10) for p in payloads]
        replies = [json.loads(next(iter(handler)).ok.payload.to_bytes()) for handler in pending]
    assert [(r["request_id"], r["outcome"]) for r in replies] == [(f"c{i}", True) for i in range(5)]


def test_closing_answers_the_running_skill_and_withdraws_the_token(sessions, wait_until) -> None:
    _, client = sessions
    toy = Toy()
    with serving(sessions, toy):
        assert world_alive(client, KEYS)
        pending = client.get(KEYS.skill("navigate"), payload=json.dumps({"request_id": "s", "args": ["far"]}), timeout=60)
        assert toy.started.wait(30)
    reply = json.loads(next(iter(pending)).ok.payload.to_bytes())
    assert (reply["result"], reply["message"]) == ("failure", SHUTDOWN_MESSAGE)
    wait_until(lambda: not world_alive(client, KEYS, timeout_s=0.5), what="the token to go with the server")
    with pytest.raises(TransportError):
        fetch_world_state(client, KEYS, timeout_s=0.5)


def test_a_condition_handler_must_say_yes_or_no(sessions) -> None:
    server_session, client = sessions
    server = SkillServer(server_session, robot=KEYS.robot, state=Toy().state)
    server.add_skill("search", lambda run, obj, place: None)
    with server:
        wait_for_world(client, KEYS)
        reply = call_skill(client, KEYS, "search", ["mug", "desk"], timeout_s=10)
    assert reply["result"] == "failure"
    assert reply["message"] == "search is a condition skill: its handler must return True or False, it returned None"


def test_only_skills_of_the_table_can_be_served_and_each_once(sessions) -> None:
    server = SkillServer(sessions[0], state=Toy().state)
    with pytest.raises(UnknownSkill, match="no skill 'fly'"):
        server.add_skill("fly", lambda run, place: None)
    server.add_skill("navigate", lambda run, place: None)
    with pytest.raises(DecomplexError, match="already has a handler"):
        server.add_skill("navigate", lambda run, place: None)
    assert server.served == ("navigate",)


def test_a_skill_added_to_the_table_is_served_without_changes_to_the_server(sessions) -> None:
    _, client = sessions
    wave = Skill("wave", (Param("person", "person"),), "wave at a person", pddl_args=None, label="Wave at {person}")
    with SKILLS.extend(wave):
        server = SkillServer(sessions[0], robot=KEYS.robot, state=Toy().state)
        server.add_skill("wave", lambda run, person: None)
        with server:
            wait_for_world(client, KEYS)
            assert call_skill(client, KEYS, "wave", ["user"], timeout_s=10)["result"] == "success"
            assert call_skill(client, KEYS, "wave", [], timeout_s=10)["message"].startswith("wave needs 1 argument(s)")


def test_a_broken_state_function_does_not_stop_the_skills(sessions, wait_until) -> None:
    _, client = sessions

    def no_state() -> dict[str, Any]:
        raise RuntimeError("the map is not loaded")

    server = SkillServer(sessions[0], robot=KEYS.robot, state=no_state, state_rate_hz=50.0)
    server.add_skill("navigate", lambda run, place: None)
    with server:
        wait_until(lambda: world_alive(client, KEYS, timeout_s=0.5), what="the server's token")
        assert call_skill(client, KEYS, "navigate", ["kitchen"], timeout_s=10)["result"] == "success"
        with pytest.raises(TransportError, match="no world answered"):
            fetch_world_state(client, KEYS, timeout_s=0.5)
        assert call_skill(client, KEYS, "navigate", ["hall"], timeout_s=10)["result"] == "success"
