"""The service's way to the first skill request: what is put off until the request is out is still all there, in order.

The service writes a run's recording, draws its 3D scene and publishes the
planned and running statuses only once the tree's first request has gone out,
and plans from the state the world last published when that is recent. These
tests check that nothing is lost or reordered by that, with a real world,
real recordings and real Zenoh sessions.
"""

from __future__ import annotations

from pathlib import Path

import decomplex_bt.service.executor_service as executor_service
from decomplex_bt.app.pipeline import PipelineConfig
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.status import TERMINAL_STATES
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.world_client import LatestWorldState, call_skill, fetch_world_state

KEYS = RobotKeys("robot")

#: the order the statuses of one successful instruction come in
ORDER = {"received": 0, "planned": 1, "running": 2, "success": 3}


def _in_order(states: list[str]) -> bool:
    ranks = [ORDER[s] for s in states]
    return ranks == sorted(ranks)


def test_a_recorded_run_holds_every_stage_in_order_with_the_scene_of_the_state_it_planned_from(make_stack) -> None:
    seen: list[dict] = []
    with make_stack() as stack:
        final = stack.client.run("turn on the tv", on_status=seen.append, timeout_s=120)
    assert final["state"] == "success", final
    recording = read_recording(final["recording"])
    assert recording.complete
    topics = [m.topic.removeprefix("decomplex/robot/") for m in recording.messages]
    status = f"status/{final['id']}"
    first_state = topics.index("world/state")
    # the state planned from, then its scene (same log time), then the plan and the tree, then the first request
    assert topics[first_state + 1:first_state + 4] == ["scene/world", "scene/objects", "tf"], topics
    state_time = recording.messages[first_state].log_time_ns
    assert all(m.log_time_ns == state_time for m in recording.messages[first_state + 1:first_state + 4])
    order = ["instruction", status, "interpretation", "graph", "world/state", "plan", "bt/tree",
             "world/skill/switch_on/request", "world/skill/switch_on/reply"]
    assert [topics.index(t) for t in order] == sorted(topics.index(t) for t in order), topics
    # the first tick's snapshot follows its request (the reply of an instant skill may come before it)
    assert topics.index("bt/snapshot") > topics.index("world/skill/switch_on/request"), topics
    log_times = [m.log_time_ns for m in recording.messages]
    assert log_times == sorted(log_times)
    # every status the client heard is recorded, in the order it was heard
    recorded = [m.data for m in recording.on(status)]
    assert [m for m in recorded if m in seen] == seen
    assert _in_order([m["state"] for m in seen]) and [m["state"] for m in seen][:3] == ["received", "planned",
                                                                                      "running"]


def test_without_recording_the_statuses_still_all_go_out_in_order(make_stack, tmp_path: Path) -> None:
    config = PipelineConfig(recordings_dir=tmp_path / "recordings", record=False)
    with make_stack(config=config) as stack:
        for text in ("go to the kitchen", "go to the bedroom"):
            seen: list[dict] = []
            final = stack.client.run(text, on_status=seen.append, timeout_s=120)
            assert final["state"] == "success", final
            states = [m["state"] for m in seen]
            assert _in_order(states), states
            assert states.count("planned") == 1 and states[-1] == "success"
            running = [m for m in seen if m["state"] == "running"]
            assert "plan" in running[0] and any("action" in m for m in running[1:]), running
    assert not list((tmp_path / "recordings").glob("*.mcap"))


def test_a_run_that_ends_before_its_first_request_still_says_everything_in_order(make_stack) -> None:
    with make_stack() as stack:
        seen: list[dict] = []
        final = stack.client.run("bring me the unicorn", on_status=seen.append, timeout_s=120)
    assert final["state"] == "rejected", final
    assert [m["state"] for m in seen] == ["received", "rejected"]
    recording = read_recording(final["recording"])
    assert recording.complete
    assert [m.data["state"] for m in recording.on(f"status/{final['id']}")] == ["received", "rejected"]


def test_the_latest_published_state_follows_the_world_and_is_forgotten_with_it(apartment, wait_until) -> None:
    with open_session(SessionOptions()) as session, WorldServer(session, apartment):
        latest = LatestWorldState(session, KEYS)
        try:
            state = wait_until(lambda: latest.fresh(60.0), what="a state the world published (5 times a second)")
            assert state.to_dict() == fetch_world_state(session, KEYS).to_dict()
            assert latest.fresh(0.0) is None  # older than asked for

            reply = call_skill(session, KEYS, "navigate", ["bedroom"])
            assert reply["result"] == "success", reply
            moved = wait_until(lambda: (s := latest.fresh(60.0)) is not None and s.robot.at == "bedroom" and s,
                               what="the state the world published after the navigate")
            assert moved.to_dict() == fetch_world_state(session, KEYS).to_dict()

            latest.forget()
            assert latest.fresh(60.0) is None
        finally:
            latest.close()
        # a sample that is no state is not planned from (a robot no world serves: nothing overwrites them)
        odd_keys = RobotKeys("odd")
        odd_state = LatestWorldState(session, odd_keys)
        try:
            for odd in (b"not a state", b"[" * 10000 + b"]" * 10000, b'{"robot": 3}'):
                session.put(odd_keys.world_state, odd)
                wait_until(lambda odd=odd: odd_state._payload == odd, what="the odd sample")
                assert odd_state.fresh(60.0) is None
        finally:
            odd_state.close()


def test_the_service_forgets_the_state_of_a_world_that_went_away(make_stack, apartment, wait_until,
                                                                 monkeypatch) -> None:
    monkeypatch.setattr(executor_service, "FRESH_STATE_S", 3600.0)  # only the world's going may drop it
    with make_stack(with_world=False) as stack, \
            open_session(SessionOptions(connect=[stack.endpoint])) as world_session:
        world = WorldServer(world_session, apartment)
        world.start()
        try:
            wait_until(lambda: stack.service._fresh_state(), what="the service to hear the world's state")
        finally:
            world.close()
        wait_until(lambda: stack.service._fresh_state() is None, what="the service to forget the state of a gone world")


def test_statuses_of_queued_instructions_each_come_in_order(make_stack, status_log) -> None:
    texts = ["go to the kitchen", "go to the bedroom", "turn on the tv", "go to the kitchen"]
    with make_stack() as stack:
        log = status_log(stack.session)
        try:
            ids = [stack.client.submit(text) for text in texts]  # queued behind each other
            log.expect_terminal(ids, timeout_s=240)
            for instruction_id in ids:
                states = [m["state"] for m in log.by_id[instruction_id]]
                assert states[-1] in TERMINAL_STATES and _in_order(states), (instruction_id, states)
                assert states[:2] == ["received", "planned"], states
        finally:
            log.close()
        assert stack.service.wait_idle(60)
