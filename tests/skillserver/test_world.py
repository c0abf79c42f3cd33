"""WorldServer over real Zenoh peer sessions on loopback (a free port per test)."""

from __future__ import annotations

import json
import math
import threading
import time
from contextlib import contextmanager

import pytest

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.loopback import loopback_pair
from decomplex_bt.transport.world_client import call_skill, cancel_skill, fetch_world_state, wait_for_world, world_alive

KEYS = RobotKeys("robot")


@pytest.fixture
def sessions():
    with loopback_pair() as (server, client, _):
        yield server, client


@contextmanager
def served(sessions, apartment, **options):
    """A running WorldServer whose keys the client session already sees."""
    server_session, client = sessions
    with WorldServer(server_session, apartment, **options) as server:
        wait_for_world(client, RobotKeys(options.get("robot", "robot")))
        yield server


def get_raw(client, key, payload, timeout=5.0):
    return [json.loads(r.ok.payload.to_bytes()) for r in client.get(key, payload=payload, timeout=timeout) if r.ok is not None]


def test_skill_request_gets_one_reply_when_the_skill_ends(sessions, apartment):
    _, client = sessions
    with served(sessions, apartment):
        replies = get_raw(client, KEYS.skill("navigate"), json.dumps({"request_id": "n1", "args": ["kitchen_table"]}))
        assert len(replies) == 1
        reply = replies[0]
        assert set(reply) == {"request_id", "skill", "args", "result", "outcome", "message", "sim_time", "duration_sim"}
        assert (reply["request_id"], reply["skill"], reply["args"], reply["result"]) == ("n1", "navigate", ["kitchen_table"], "success")
        assert reply["duration_sim"] > 5 and reply["sim_time"] == pytest.approx(reply["duration_sim"])
        picked = call_skill(client, KEYS, "pick", ["mug", "kitchen_table"], timeout_s=5)
        assert picked["result"] == "success"
        assert fetch_world_state(client, KEYS).to_dict()["robot"] == {"at": "kitchen_table", "holding": "mug", "pose": fetch_world_state(client, KEYS).to_dict()["robot"]["pose"]}


def test_unknown_skill_bad_json_and_bad_args_get_failure_replies(sessions, apartment):
    _, client = sessions
    with served(sessions, apartment):
        unknown = call_skill(client, KEYS, "fly", ["moon"], timeout_s=5)
        assert unknown["result"] == "failure" and "unknown skill 'fly'" in unknown["message"]
        (bad_json,) = get_raw(client, KEYS.skill("navigate"), "{not json")
        assert bad_json["result"] == "failure" and "not JSON" in bad_json["message"]
        (no_list,) = get_raw(client, KEYS.skill("navigate"), json.dumps({"request_id": "x", "args": "kitchen"}))
        assert no_list["result"] == "failure" and "needs a list" in no_list["message"]
        assert call_skill(client, KEYS, "pick", ["mug"], timeout_s=5)["message"].startswith("pick needs 2 argument(s)")


def test_checks_sent_together_are_all_answered(sessions, apartment):
    _, client = sessions
    with served(sessions, apartment):
        payloads = [json.dumps({"request_id": f"c{i}", "args": ["mug", "on", "kitchen_table"]}) for i in range(5)]
        pending = [client.get(KEYS.skill("check"), payload=p, timeout=5) for p in payloads]  # all in flight at once
        replies = [json.loads(next(iter(handler)).ok.payload.to_bytes()) for handler in pending]
    assert [r["request_id"] for r in replies] == [f"c{i}" for i in range(5)]
    assert all(r["result"] == "success" and r["outcome"] is True for r in replies)


def test_cancel_stops_a_running_navigate_short_of_the_goal(sessions, apartment, wait_until, robot_at_rest):
    _, client = sessions
    goal = None
    with served(sessions, apartment, pace=1.0) as server:  # real time: the 7.5 s drive outlasts any delay here
        goal = server.sim.scene.plan.approach("bedroom") if server.sim else None
        start = fetch_world_state(client, KEYS).to_dict()["robot"]["pose"]
        replies = client.get(KEYS.skill("navigate"), payload=json.dumps({"request_id": "long", "args": ["bedroom"]}), timeout=30)
        wait_until(lambda: fetch_world_state(client, KEYS).to_dict()["robot"]["pose"] != start, what="the robot to start driving")
        busy = call_skill(client, KEYS, "check", ["mug", "on", "kitchen_table"], timeout_s=5)
        assert busy["result"] == "failure" and busy["message"].startswith("busy")
        cancel_skill(client, KEYS, "long")
        reply = json.loads(next(iter(replies)).ok.payload.to_bytes())
        assert reply["result"] == "failure" and reply["message"] == "cancelled"
        assert 0 < reply["duration_sim"] < 7.5  # part of a 7.5 s drive
        state = robot_at_rest(client)  # stopped for good: the world runs no skill any more
        x, y, _ = state["pose"]
        assert math.dist((x, y), (goal.x, goal.y)) > 1.0
        assert state["at"] != "bedroom"


def test_a_request_timeout_cancels_the_skill(sessions, apartment):
    _, client = sessions
    with served(sessions, apartment, pace=5.0):
        reply = call_skill(client, KEYS, "navigate", ["bathroom"], timeout_s=0.3)
        assert reply["result"] == "failure" and reply["message"] == "timed out after 0.3 s"


def test_state_is_published_at_a_steady_rate_and_after_each_skill(sessions, apartment, wait_until):
    _, client = sessions
    received: list[dict] = []
    lock = threading.Lock()

    def on_sample(sample):
        with lock:
            received.append(json.loads(sample.payload.to_bytes()))

    def count() -> int:
        with lock:
            return len(received)

    subscriber = client.declare_subscriber(KEYS.world_state, on_sample)
    try:
        started = time.monotonic()  # before the world exists: every sample comes after this
        with served(sessions, apartment, state_rate_hz=20.0):
            wait_until(lambda: count() >= 6, what="six state samples from an idle world")
            idle = count()
            # Never more than the rate allows (one at start, then at most one per 50 ms): a bound
            # that load cannot break, since a slow machine only publishes fewer.
            assert idle <= 2 + 20 * (time.monotonic() - started), idle
            call_skill(client, KEYS, "navigate", ["kitchen"], timeout_s=5)
            wait_until(lambda: any(s["robot"]["at"] == "kitchen" for s in received[idle:count()]),
                       what="a state sample after the navigate")
            with lock:
                last = received[-1]
    finally:
        subscriber.undeclare()
    assert set(last) == {"sim_time", "real_time_factor", "robot", "objects", "places"}
    assert last["real_time_factor"] > 1


def test_state_queryable_serves_the_current_state(sessions, apartment):
    _, client = sessions
    with served(sessions, apartment):
        state = fetch_world_state(client, KEYS).to_dict()
        assert WorldState.from_dict(state).final_state() == apartment.initial_state()
        assert state["sim_time"] == 0.0


def test_liveliness_token_is_visible_while_the_world_runs(sessions, apartment, wait_until):
    _, client = sessions

    with served(sessions, apartment):
        tokens = [str(r.ok.key_expr) for r in client.liveliness().get(KEYS.world_alive, timeout=2) if r.ok is not None]
        assert tokens == [KEYS.world_alive]
    wait_until(lambda: not world_alive(client, KEYS, timeout_s=0.5), what="the token to go with the world")


def test_after_shutdown_a_skill_get_times_out_quickly(sessions, apartment):
    _, client = sessions
    with served(sessions, apartment):
        assert call_skill(client, KEYS, "check", ["mug", "on", "kitchen_table"], timeout_s=5)["outcome"] is True
    with pytest.raises(TransportError, match="no reply"):  # within the call's own timeout, not a hang
        call_skill(client, KEYS, "check", ["mug", "on", "kitchen_table"], timeout_s=0.5)


def test_shutdown_answers_the_running_skill(sessions, apartment, wait_until):
    _, client = sessions
    server = WorldServer(sessions[0], apartment, pace=1.0)
    server.start()
    try:
        wait_for_world(client, KEYS)
        replies = client.get(KEYS.skill("navigate"), payload=json.dumps({"request_id": "s", "args": ["bathroom"]}), timeout=30)
        wait_until(lambda: str(call_skill(client, KEYS, "check", ["mug", "on", "kitchen_table"], timeout_s=5)["message"]).startswith("busy"),
                   what="the navigate to be running")
    finally:
        server.close()
    reply = json.loads(next(iter(replies)).ok.payload.to_bytes())
    assert reply["result"] == "failure" and reply["message"] == "the world is shutting down"


def test_two_robots_share_a_session_without_crosstalk(sessions, apartment):
    server_session, client = sessions
    with WorldServer(server_session, apartment, robot="r1"), WorldServer(server_session, apartment, robot="r2"):
        wait_for_world(client, RobotKeys("r1"))
        wait_for_world(client, RobotKeys("r2"))
        call_skill(client, RobotKeys("r1"), "navigate", ["kitchen"], timeout_s=5)
        assert fetch_world_state(client, RobotKeys("r1")).to_dict()["robot"]["at"] == "kitchen"
        assert fetch_world_state(client, RobotKeys("r2")).to_dict()["robot"]["at"] == "living_room"


@pytest.mark.slow
def test_soak_many_requests_and_cancels_all_get_exactly_one_reply(sessions, apartment):
    _, client = sessions
    threads_before = threading.active_count()
    places = ["kitchen", "bedroom", "bathroom", "hallway", "desk", "fridge"]
    with served(sessions, apartment, pace=200.0):
        for i in range(300):
            request_id = f"soak{i}"
            handler = client.get(KEYS.skill("navigate"), payload=json.dumps({"request_id": request_id, "args": [places[i % len(places)]]}), timeout=10)
            if i % 3 == 0:
                cancel_skill(client, KEYS, request_id)
            replies = [json.loads(r.ok.payload.to_bytes()) for r in handler if r.ok is not None]
            assert len(replies) == 1 and replies[0]["request_id"] == request_id
            assert replies[0]["result"] == "success" or replies[0]["message"] == "cancelled"
        assert fetch_world_state(client, KEYS).to_dict()["real_time_factor"] > 10
    assert threading.active_count() <= threads_before + 1
