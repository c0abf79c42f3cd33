"""One instruction service, two robots: the PyBullet world and examples/stub_robot.py pass the same scenarios.

``decomplex-bt serve --no-world`` runs as a child process on a free loopback
port; each test starts a fresh robot process connected to it (``decomplex-bt
world``, or the stub robot of plain dictionaries), sends one instruction and
checks the run's ``success`` against the world state the robot publishes on
``world/state``.
"""

from __future__ import annotations

import json
import sys
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.transport.ports import free_port
from decomplex_bt.transport.session import SessionOptions, open_session

REPO = Path(__file__).resolve().parents[2]
WORLD = "worlds/apartment.yaml"
#: how each backend is started (the arguments after the program; both connect to the service's endpoint)
BACKENDS: dict[str, tuple[list[str], list[str]]] = {
    "pybullet": ([sys.executable, "-m", "decomplex_bt"], ["world", "--world", WORLD]),
    "stub": ([sys.executable, str(REPO / "examples" / "stub_robot.py")], ["--world", WORLD]),
}


@pytest.fixture(scope="module")
def service(processes) -> Iterator[str]:
    """``decomplex-bt serve --no-world`` on a free port; its endpoint."""
    start, stop = processes
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    proc = start(["serve", "--world", WORLD, "--no-world", "-l", endpoint, "--no-record"], "serving")
    yield endpoint
    assert stop(proc) == 0


class PublishedState:
    """The last world state the robot published on ``world/state`` (in the run report's ``final_state`` form)."""

    def __init__(self, session: Any) -> None:
        self._lock = threading.Lock()
        self._last: dict[str, Any] | None = None
        self._sub = session.declare_subscriber(RobotKeys().world_state, self._on_sample)

    def _on_sample(self, sample: Any) -> None:
        state = WorldState.from_dict(json.loads(sample.payload.to_bytes())).final_state()
        with self._lock:
            self._last = state

    def last(self) -> dict[str, Any] | None:
        with self._lock:
            return self._last

    def close(self) -> None:
        self._sub.undeclare()


@pytest.fixture(params=sorted(BACKENDS))
def robot(request, service, processes) -> Iterator[tuple[InstructionClient, PublishedState]]:
    """A fresh robot of one backend behind the service, and a client with the robot's published state."""
    start, stop = processes
    program, args = BACKENDS[request.param]
    proc = start([*args, "-e", service], "ready", program=program)
    try:
        with open_session(SessionOptions(connect=[service])) as session:
            published = PublishedState(session)
            try:
                client = InstructionClient(session)
                assert client.robot_present(30.0), "the service is not visible"
                yield client, published
            finally:
                published.close()
    finally:
        assert stop(proc) == 0


GLASSES = "Bring me my glasses if you can find them on the nightstand; if you cannot, search the desk. Then switch off the lamp."

SCENARIOS: dict[str, tuple[str, Callable[[dict[str, Any]], bool]]] = {
    "bring the glasses": ("Bring me my glasses.", lambda s: s["objects"]["glasses"] == {"holder": "user"}),
    "switch off the lamp": ("Switch off the lamp.", lambda s: s["objects"]["lamp"]["powered"] is False),
    "conditional search": (GLASSES, lambda s: s["objects"]["glasses"] == {"holder": "user"}
                           and s["objects"]["lamp"]["powered"] is False),
    "condition checked": ("If the coffee is hot, bring it to me.", lambda s: s["objects"]["coffee"] == {"holder": "user"}),
    "else branch": ("If the mug is on the table bring it to me, otherwise look for it in the kitchen.",
                    lambda s: s["objects"]["mug"] == {"holder": "user"}),
    "container closed again": ("Take the milk from the fridge.",
                               lambda s: s["robot"]["holding"] == "milk" and s["places"]["fridge"] == {"open": False}),
}


def test_the_stub_robot_is_under_a_hundred_lines() -> None:
    assert len((REPO / "examples" / "stub_robot.py").read_text(encoding="utf-8").splitlines()) < 100


@pytest.mark.parametrize("scenario", sorted(SCENARIOS))
def test_the_same_instruction_succeeds_on_either_robot(robot, scenario, wait_until) -> None:
    client, published = robot
    text, done = SCENARIOS[scenario]
    final = client.run(text, timeout_s=180.0)
    assert final["state"] == "success", final
    assert done(final["final_state"]), final["final_state"]
    wait_until(lambda: (last := published.last()) is not None and done(last),
               what=f"a published world state in which {scenario!r} is done")
