"""A fleet on one Zenoh router: three robots, each its own service and world, listed and addressed by name.

The router is a Python session opened in router mode on a free loopback
port; every robot (an ExecutorService with its WorldServer) and every
client is a client-mode session connected to it, as on a network with
zenohd as the router (docs/fleet.md).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import ExitStack
from typing import Any

import pytest

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.cli import main
from decomplex_bt.contract.fleet import ServiceState
from decomplex_bt.service.client import InstructionClient
from decomplex_bt.service.executor_service import ExecutorService, ServiceOptions
from decomplex_bt.service.fleet import list_robots
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.world_client import fetch_world_state

#: robot -> the pace of its world (r2 drives in real time, so an instruction of it stays running a while)
ROBOTS = {"r1": None, "r2": 1.0, "r3": None}


@pytest.fixture
def fleet(interpreter, apartment, wait_until) -> Iterator[dict[str, Any]]:
    endpoint = free_endpoint()
    with open_session(SessionOptions(mode="router", listen=[endpoint])), ExitStack() as stack:
        services = {}
        for name, pace in ROBOTS.items():
            session = stack.enter_context(open_session(SessionOptions(mode="client", connect=[endpoint])))
            stack.enter_context(WorldServer(session, apartment, robot=name, pace=pace))
            pipeline = Pipeline(PipelineConfig(robot=name, record=False), interpreter=interpreter)
            services[name] = stack.enter_context(ExecutorService(session, apartment, pipeline,
                                                                 options=ServiceOptions(world_wait_s=10.0)))
        client = stack.enter_context(open_session(SessionOptions(mode="client", connect=[endpoint])))
        wait_until(lambda: len(list_robots(client, timeout_s=1.0)) == len(ROBOTS), what="all three robots")
        yield {"endpoint": endpoint, "client": client, "services": services}


def robots_json(capsys, endpoint: str) -> dict[str, dict[str, Any]]:
    assert main(["robots", "--json", "-m", "client", "-e", endpoint]) == 0
    return {r["robot"]: r for r in json.loads(capsys.readouterr().out)["robots"]}


def test_robots_lists_every_robot_on_the_router_with_its_state(fleet, capsys) -> None:
    listed = robots_json(capsys, fleet["endpoint"])
    assert listed == {name: {"robot": name, "state": "idle", "running": None, "queued": 0, "world": "apartment"}
                      for name in ROBOTS}
    assert main(["robots", "-m", "client", "-e", fleet["endpoint"]]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == ["NAME", "STATE", "QUEUED", "WORLD", "RUNNING"]
    assert [line.split()[:3] for line in lines[1:]] == [[name, "idle", "0"] for name in ROBOTS]


def test_a_running_robot_says_so_while_send_robot_addresses_another(fleet, capsys, wait_until) -> None:
    client = fleet["client"]
    r2 = InstructionClient(client, "r2")
    long_id = r2.submit("go to the bedroom")  # a real-time drive
    queued_id = r2.submit("go to the kitchen")
    busy = wait_until(lambda: (s := {r.robot: r for r in list_robots(client)}).get("r2") is not None
                      and s["r2"].queued == 1 and s,
                      what="r2 to run one instruction with one queued")
    assert busy["r2"] == ServiceState("r2", "running", long_id, 1, "apartment")
    assert busy["r2"].describe() == f"running {long_id}, 1 queued"
    assert (busy["r1"].state, busy["r3"].state) == ("idle", "idle")

    assert main(["send", "--robot", "r3", "-m", "client", "-e", fleet["endpoint"], "--json", "switch on the tv"]) == 0
    final = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert final["state"] == "success"
    keys = {name: fleet["services"][name].keys for name in ROBOTS}
    assert fetch_world_state(client, keys["r3"]).objects["tv"].powered is True
    assert fetch_world_state(client, keys["r1"]).objects["tv"].powered is False  # only r3 was addressed

    for instruction in (queued_id, long_id):
        r2.cancel(instruction)
    wait_until(lambda: {r.robot: r.state for r in list_robots(client)}["r2"] == "idle", what="r2 to be idle again")


def test_robots_on_an_empty_network_says_so_in_one_line(capsys) -> None:
    endpoint = free_endpoint()
    with open_session(SessionOptions(mode="router", listen=[endpoint])):
        assert main(["robots", "-m", "client", "-e", endpoint, "--timeout", "0.5"]) == 0
        assert capsys.readouterr().out.startswith("no robot is serving instructions on this network")
        assert main(["robots", "--json", "-m", "client", "-e", endpoint, "--timeout", "0.5"]) == 0
        assert json.loads(capsys.readouterr().out) == {"robots": []}


def test_a_robot_that_does_not_say_what_it_does_is_listed_as_unknown(wait_until) -> None:
    endpoint = free_endpoint()
    with open_session(SessionOptions(mode="router", listen=[endpoint])) as router, \
            open_session(SessionOptions(mode="client", connect=[endpoint])) as client:
        token = router.liveliness().declare_token("decomplex/old/alive")  # a service without service/state
        try:
            listed = wait_until(lambda: list_robots(client, timeout_s=0.5), what="the old robot's token")
        finally:
            token.undeclare()
    assert listed == [ServiceState("old", "unknown")]


def test_three_serve_processes_on_one_router_are_listed_and_addressed(processes, capsys) -> None:
    """The recipe of docs/fleet.md: every ``serve --robot NAME -m client -e ROUTER`` only connects."""
    start, stop = processes
    endpoint = free_endpoint()
    with open_session(SessionOptions(mode="router", listen=[endpoint])):
        services = []
        try:
            for name in ROBOTS:
                services.append(start(["serve", "--robot", name, "--world", "apartment", "-m", "client", "-e", endpoint,
                                       "--no-record"], "serving"))
            listed = robots_json(capsys, endpoint)
            assert sorted(listed) == sorted(ROBOTS) and {r["state"] for r in listed.values()} == {"idle"}
            assert main(["send", "--robot", "r1", "-m", "client", "-e", endpoint, "--json", "open the fridge"]) == 0
            assert json.loads(capsys.readouterr().out.strip().splitlines()[-1])["state"] == "success"
        finally:
            codes = [stop(service) for service in services]
    assert codes == [0] * len(ROBOTS)
