"""Sessions as decomplex_bt opens them: peers on loopback that find each other through the one they connect to."""

from __future__ import annotations

import threading
from collections.abc import Callable
from contextlib import ExitStack

from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session

#: robots and viewers that come and go behind one service (the race they once lost shows up in a few)
ROUNDS = 20


def a_robot_and_a_viewer_connect(endpoint: str, wait_until: Callable[..., object]) -> None:
    """One robot and one viewer connect to ``endpoint`` only; the viewer must hear the robot's world state."""
    keys, heard = RobotKeys(), threading.Event()
    with ExitStack() as stack:
        robot = stack.enter_context(open_session(SessionOptions(connect=[endpoint])))
        publisher = robot.declare_publisher(keys.world_state)
        stack.callback(publisher.undeclare)
        viewer = stack.enter_context(open_session(SessionOptions(connect=[endpoint])))
        subscriber = viewer.declare_subscriber(keys.world_state, lambda sample: heard.set())
        stack.callback(subscriber.undeclare)

        def heard_the_robot() -> bool:
            publisher.put("{}")
            return heard.wait(0.1)

        wait_until(heard_the_robot, what="the viewer to hear the robot's world state", timeout_s=15.0)
        assert robot.info.zid() in list(viewer.info.peers_zid())

def test_a_viewer_hears_every_robot_that_connects_to_the_same_service(wait_until) -> None:
    # serve's session listens (with access control); robots and viewers connect to it only. Peers do
    # not forward each other's samples, so a viewer hears a robot on the direct link gossip makes them
    # open: it must be opened every time, even when both learn of each other at once.
    endpoint = free_endpoint()
    with open_session(SessionOptions(listen=[endpoint], owner=True)):
        for _ in range(ROUNDS):
            a_robot_and_a_viewer_connect(endpoint, wait_until)
