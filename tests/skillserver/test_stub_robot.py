"""One instruction service, two robots: the PyBullet world and examples/stub_robot.py pass the same scenarios.

``decomplex-bt serve --no-world`` runs as a child process on a free loopback
port (one per world file); each test starts a fresh robot process connected
to it (``decomplex-bt world``, or the stub robot of plain dictionaries), sends
one instruction and checks the run's ``success`` against the world state the
robot publishes on ``world/state``. In ``apartment_missing`` the world file's
belief is wrong and only the robot knows (its ``actually:``).
"""

from __future__ import annotations

import json
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import pytest

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.transport.ports import free_port
from decomplex_bt.transport.session import SessionOptions, open_session

REPO = Path(__file__).resolve().parents[2]
#: how each backend is started: the program and its arguments (it connects to the service's endpoint)
BACKENDS: dict[str, tuple[list[str], list[str]]] = {
    "pybullet": ([sys.executable, "-m", "decomplex_bt"], ["world"]),
    "stub": ([sys.executable, str(REPO / "examples" / "stub_robot.py")], []),
}


@pytest.fixture(scope="module")
def service_for(processes) -> Iterator[Callable[[str], str]]:
    """``service_for(world)``: the endpoint of a ``decomplex-bt serve --no-world`` for that world (started once)."""
    start, stop = processes
    running: dict[str, tuple[str, Any]] = {}

    def endpoint(world: str) -> str:
        if world not in running:
            listen = f"tcp/127.0.0.1:{free_port()}"
            running[world] = (listen, start(["serve", "--world", world, "--no-world", "-l", listen, "--no-record"],
                                            "serving"))
        return running[world][0]

    yield endpoint
    codes = [stop(proc) for _, proc in running.values()]
    assert codes == [0] * len(codes)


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
def robot_in(request, service_for, processes) -> Iterator[Callable[[str], tuple[InstructionClient, PublishedState]]]:
    """``client, published = robot_in(world)``: a fresh robot of one backend in ``world`` behind its service."""
    start, stop = processes
    program, args = BACKENDS[request.param]
    with ExitStack() as stack:
        def connect(world: str) -> tuple[InstructionClient, PublishedState]:
            endpoint = service_for(world)
            proc = start([*args, "--world", world, "-e", endpoint], "ready", program=program)

            def stop_cleanly() -> None:
                assert stop(proc) == 0, f"the {request.param} robot did not stop cleanly"

            stack.callback(stop_cleanly)
            session = stack.enter_context(open_session(SessionOptions(connect=[endpoint])))
            published = PublishedState(session)
            stack.callback(published.close)
            client = InstructionClient(session)
            assert client.robot_present(30.0), "the service is not visible"
            return client, published

        yield connect


GLASSES = "Bring me my glasses if you can find them on the nightstand; if you cannot, search the desk. Then switch off the lamp."

SCENARIOS: dict[str, tuple[str, str, Callable[[dict[str, Any]], bool]]] = {
    "bring the glasses": ("apartment", "Bring me my glasses.", lambda s: s["objects"]["glasses"] == {"holder": "user"}),
    "switch off the lamp": ("apartment", "Switch off the lamp.", lambda s: s["objects"]["lamp"]["powered"] is False),
    "conditional search": ("apartment", GLASSES, lambda s: s["objects"]["glasses"] == {"holder": "user"}
                           and s["objects"]["lamp"]["powered"] is False),
    "condition checked": ("apartment", "If the coffee is hot, bring it to me.",
                          lambda s: s["objects"]["coffee"].get("holder") == "user"),
    "container closed again": ("apartment", "Take the milk from the fridge.",
                               lambda s: s["robot"]["holding"] == "milk" and s["places"]["fridge"] == {"open": False}),
    "else branch, the mug moved": ("apartment_moved", "If the mug is on the table bring it to me, otherwise look for it "
                                   "in the kitchen.", lambda s: s["objects"]["mug"] == {"holder": "user"}
                                   and s["places"]["cupboard"] == {"open": False}),
    "other branch, the glasses moved": ("apartment_moved", GLASSES, lambda s: s["objects"]["glasses"] == {"holder": "user"}
                                        and s["objects"]["lamp"]["powered"] is False),
    "wrong belief, not found": ("apartment_missing", GLASSES, lambda s: s["objects"]["glasses"] == {"in": "bedroom_drawer"}
                                and s["objects"]["lamp"]["powered"] is False),
}


def test_the_stub_robot_is_under_a_hundred_lines() -> None:
    assert len((REPO / "examples" / "stub_robot.py").read_text(encoding="utf-8").splitlines()) < 100


@pytest.mark.parametrize("scenario", sorted(SCENARIOS))
def test_the_same_instruction_succeeds_on_either_robot(robot_in, scenario, wait_until) -> None:
    world, text, done = SCENARIOS[scenario]
    client, published = robot_in(world)
    final = client.run(text, timeout_s=180.0)
    assert final["state"] == "success", final
    assert done(final["final_state"]), final["final_state"]
    wait_until(lambda: (last := published.last()) is not None and done(last),
               what=f"a published world state in which {scenario!r} is done")
