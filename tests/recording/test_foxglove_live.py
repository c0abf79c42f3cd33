"""Live to Foxglove: a real WebSocket client speaking the Foxglove protocol watches a run through the SDK's server."""

from __future__ import annotations

import json
import struct
import threading
from typing import Any

import pytest
from websockets.exceptions import ConnectionClosed
from websockets.sync.client import connect

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.recording.foxglove import FoxgloveServer

KEYS = RobotKeys()
SUBPROTOCOL = "foxglove.sdk.v1"  # the Foxglove WebSocket protocol as the SDK's server speaks it
MESSAGE_DATA = 0x01  # server → client binary opcode: subscription id (u32), log time (u64), payload


class Viewer:
    """What the Foxglove app does: connect, subscribe to the channels of some topics as they are advertised,
    and collect what arrives on them."""

    def __init__(self, url: str, topics: set[str]) -> None:
        self.url, self.topics = url, topics
        self.received: list[tuple[str, dict[str, Any]]] = []
        self.advertised: dict[str, dict[str, Any]] = {}
        self.connected = threading.Event()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._watch, daemon=True)

    def __enter__(self) -> Viewer:
        self._thread.start()
        assert self.connected.wait(30), "the viewer could not connect"
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=30)

    def on(self, topic: str) -> list[dict[str, Any]]:
        return [m for t, m in list(self.received) if t == topic]

    def _watch(self) -> None:
        subscriptions: dict[int, str] = {}
        with connect(self.url, subprotocols=[SUBPROTOCOL]) as ws:
            while not self._stop.is_set():
                try:
                    frame = ws.recv(timeout=0.1)
                except TimeoutError:
                    continue
                except ConnectionClosed:
                    return
                if isinstance(frame, bytes):
                    opcode, subscription, _log_time = struct.unpack_from("<BIQ", frame)
                    if opcode == MESSAGE_DATA and subscription in subscriptions:
                        self.received.append((subscriptions[subscription], json.loads(frame[13:])))
                    continue
                message = json.loads(frame)
                if message["op"] == "serverInfo":
                    self.connected.set()
                elif message["op"] == "advertise":
                    wanted = []
                    for channel in message["channels"]:
                        self.advertised[channel["topic"]] = channel
                        if channel["topic"] in self.topics:
                            subscriptions[channel["id"]] = channel["topic"]
                            wanted.append({"id": channel["id"], "channelId": channel["id"]})
                    if wanted:
                        ws.send(json.dumps({"op": "subscribe", "subscriptions": wanted}))


def test_a_viewer_receives_the_scene_while_a_run_moves_the_robot(interpreter, apartment, wait_until) -> None:
    with FoxgloveServer(port=0, keys=KEYS) as server:
        pipeline = Pipeline(PipelineConfig(record=False), interpreter=interpreter, observers=[server])
        with EmbeddedRobot(apartment, server_options={"pace": 20.0}) as robot, \
                Viewer(server.url, {KEYS.scene_objects, KEYS.scene_world, KEYS.tf, KEYS.bt_snapshot}) as viewer, \
                pipeline.recording(apartment.name, "live") as events:  # not recorded: only the viewers see it
            report = pipeline.run("Go to the bathroom and then come back to the living room", world=apartment,
                                  session=robot.session, sink=events.sink)
            assert report.status == "success", report.error
            wait_until(lambda: viewer.on(KEYS.bt_snapshot) and viewer.on(KEYS.bt_snapshot)[-1]["status"] == "success",
                       what="the tree's last snapshot at the viewer")
    channel = viewer.advertised[KEYS.scene_objects]
    assert (channel["schemaName"], channel["schemaEncoding"], channel["encoding"]) == \
        ("foxglove.SceneUpdate", "jsonschema", "json")
    assert viewer.advertised[KEYS.tf]["schemaName"] == "foxglove.FrameTransform"
    scenes = viewer.on(KEYS.scene_objects)
    assert scenes and all("robot" in {e["id"] for e in s["entities"]} for s in scenes)
    assert viewer.on(KEYS.scene_world)  # the rooms and furniture, sent to the viewer that subscribed late
    where = {(round(t["translation"]["x"], 1), round(t["translation"]["y"], 1)) for t in viewer.on(KEYS.tf)}
    assert len(where) >= 3, where  # the viewer saw the robot at several places along its way


def test_a_taken_port_is_one_clear_error() -> None:
    with FoxgloveServer(port=0) as first, pytest.raises(TransportError, match="--foxglove PORT"), \
            FoxgloveServer(port=first.port):
        pass
