"""The service/state message: what a robot's service says about itself to the fleet."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.fleet import ServiceState
from decomplex_bt.contract.keys import RobotKeys


def test_a_service_state_round_trips_through_its_json() -> None:
    state = ServiceState.of("r2", running="job-1", queued=2, world="apartment")
    assert state.to_dict() == {"robot": "r2", "state": "running", "running": "job-1", "queued": 2, "world": "apartment"}
    assert ServiceState.from_dict(state.to_dict()) == state
    assert ServiceState.of("r1", running=None, queued=0, world=None).state == "idle"


def test_a_partial_or_odd_state_reads_with_neutral_values_and_a_nameless_one_is_refused() -> None:
    assert ServiceState.from_dict({"robot": "r3", "queued": True, "running": 7}) == ServiceState("r3", "unknown")
    with pytest.raises(ValueError, match="robot's name"):
        ServiceState.from_dict({"state": "idle"})


def test_describe_says_what_a_robot_does_in_a_phrase() -> None:
    assert ServiceState("r1").describe() == "idle"
    assert ServiceState("r2", "running", "a1", 0).describe() == "running a1"
    assert ServiceState("r2", "running", "a1", 3).describe() == "running a1, 3 queued"


def test_the_fleet_keys_sit_under_the_robots_prefix() -> None:
    keys = RobotKeys("r2")
    assert keys.service_state == "decomplex/r2/service/state"
    assert keys.skill_progress == "decomplex/r2/world/progress"
