"""The typed world state: the world's message in and out unchanged, and the report's pose-less form."""

from __future__ import annotations

import json

import pytest

from decomplex_bt.contract.world_state import ObjectState, StateReader, WorldState

MESSAGE = {
    "sim_time": 12.5,
    "real_time_factor": 40.0,
    "robot": {"at": "kitchen_table", "holding": "mug", "pose": [1.0, 2.0, 0.5]},
    "objects": {"mug": {"holder": "robot", "pose": [1.0, 2.0, 0.9]},
                "tv": {"in": "living_room", "powered": True, "pose": [3.0, 1.0, 0.5]},
                "pen": {"on": "desk", "pose": [0.0, 0.0, 0.8]}},
    "places": {"fridge": {"open": False}},
}


def test_a_state_message_reads_back_as_it_came() -> None:
    state = WorldState.from_dict(json.loads(json.dumps(MESSAGE)))
    assert state.to_dict() == MESSAGE
    assert state.robot.at == "kitchen_table" and state.robot.pose == (1.0, 2.0, 0.5)
    assert state.objects["tv"] == ObjectState("in", "living_room", True, (3.0, 1.0, 0.5))
    assert state.places["fridge"].open is False and state.sim_time == 12.5


def test_the_final_state_has_no_poses_and_no_times() -> None:
    final = WorldState.from_dict(MESSAGE).final_state()
    assert final == {
        "robot": {"at": "kitchen_table", "holding": "mug"},
        "objects": {"mug": {"holder": "robot"}, "tv": {"in": "living_room", "powered": True}, "pen": {"on": "desk"}},
        "places": {"fridge": {"open": False}},
    }
    assert WorldState.from_dict(final).final_state() == final  # a final state is a state too


def test_keys_it_does_not_know_pass_through() -> None:
    newer = {**MESSAGE, "battery": 0.8, "objects": {"mug": {"on": "shelf", "wet": True}}}
    state = WorldState.from_dict(newer)
    assert state.to_dict()["battery"] == 0.8
    assert state.final_state()["objects"]["mug"] == {"on": "shelf", "wet": True}


@pytest.mark.parametrize("bad", [None, [], "state", {"robot": 3}, {"objects": {"mug": "on the shelf"}}])
def test_something_else_is_a_value_error(bad) -> None:
    with pytest.raises(ValueError):
        WorldState.from_dict(bad)


def test_a_state_reader_reads_a_stream_as_from_dict_does_and_reuses_what_did_not_change() -> None:
    first = {"sim_time": 1.0, "robot": {"at": "kitchen", "holding": None, "pose": [0.0, 1.0, 0.5]},
             "objects": {"cup": {"on": "table", "pose": [1.0, 2.0, 0.8]}, "lamp": {"in": "bedroom", "powered": True}},
             "places": {"fridge": {"open": False}}}
    second = {**first, "sim_time": 2.0,
              "objects": {"cup": {"holder": "robot", "pose": [1.1, 2.0, 0.9]}, "lamp": {"in": "bedroom", "powered": True}},
              "places": {"fridge": {"open": False}}}
    reader = StateReader()
    a, b = reader.read(first), reader.read(second)
    assert (a, b) == (WorldState.from_dict(first), WorldState.from_dict(second))
    assert b.objects["lamp"] is a.objects["lamp"] and b.places["fridge"] is a.places["fridge"]  # not read again
    assert b.objects["cup"] is not a.objects["cup"] and b.objects["cup"].relation == "holder"
    with pytest.raises(ValueError, match="object 'cup' must be a JSON object"):
        reader.read({**second, "objects": {"cup": [1, 2]}})
    assert reader.read(first) == a  # a bad message in between changes nothing
