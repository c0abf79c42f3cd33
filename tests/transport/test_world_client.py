"""Asking a world for its state over real Zenoh on loopback, and the one wait loop for a world."""

from __future__ import annotations

import threading

import pytest

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.world_state import WorldState
from decomplex_bt.skillserver.world import WorldServer
from decomplex_bt.transport.ports import free_endpoint, free_port
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.world_client import fetch_world_state, wait_for_world


@pytest.fixture
def link():
    endpoint = free_endpoint()
    with open_session(SessionOptions(listen=[endpoint])) as server, \
            open_session(SessionOptions(connect=[endpoint])) as client:
        yield server, client


def test_the_wait_returns_the_state_once_a_world_answers(link, apartment) -> None:
    server, client = link
    keys = RobotKeys("waiter")
    world = WorldServer(server, apartment, robot="waiter")
    starter = threading.Timer(0.5, world.start)  # the world comes up while the caller already waits
    starter.start()
    try:
        state = wait_for_world(client, keys, timeout_s=60)
        assert isinstance(state, WorldState) and state.final_state() == apartment.initial_state()
        assert fetch_world_state(client, keys).robot.at == apartment.robot_at
    finally:
        starter.join()
        world.close()


def test_no_world_is_a_transport_error_naming_the_key(link) -> None:
    _, client = link
    keys = RobotKeys("nobody")
    with pytest.raises(TransportError, match="decomplex/nobody/world/state"):
        fetch_world_state(client, keys, timeout_s=0.2)
    with pytest.raises(TransportError, match="decomplex-bt world"):
        wait_for_world(client, keys, timeout_s=0.5)


def test_the_wait_ends_early_when_the_world_is_known_to_be_gone(link) -> None:
    _, client = link
    with pytest.raises(TransportError, match="stopped before it answered"):
        wait_for_world(client, RobotKeys("gone"), timeout_s=600, alive=lambda: False)


def test_free_ports_are_free() -> None:
    port = free_port()
    assert 0 < port < 65536 and free_endpoint().startswith("tcp/127.0.0.1:")
