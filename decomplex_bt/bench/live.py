"""Live progress and Foxglove benchmark: what watching a run costs the run.

A paced 5-task run in-process (as ``decomplex-bt run --pace 20`` makes it,
recorded to MCAP), with the live terminal view (drawn into memory) and the
Foxglove WebSocket server streaming to a connected viewer subscribed to
every channel, against the same run with neither; turn about, each in a
fresh world (aim: under 5 % more). The viewer is a plain WebSocket client
speaking the Foxglove protocol (the ``websockets`` package of the
``[test]`` extra).
"""

from __future__ import annotations

import io
import json
import statistics
import tempfile
import threading
import time
from contextlib import ExitStack
from pathlib import Path
from typing import Any

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.bench import BenchRow
from decomplex_bt.bench.bt import recorded_run_s
from decomplex_bt.contract.messages import new_id
from decomplex_bt.contract.world import load_world, resolve_world_path
from decomplex_bt.recording.foxglove import FoxgloveServer
from decomplex_bt.recording.progress import LiveView, RunProgress

#: simulated seconds per wall second: a brisk robot, as in the recording benchmark
PACE = 20.0


class _Viewer:
    """A Foxglove app stand-in: subscribes to every channel advertised and reads everything sent."""

    def __init__(self, url: str) -> None:
        self.url, self.messages = url, 0
        self.ready, self.stop = threading.Event(), threading.Event()
        self.thread = threading.Thread(target=self._watch, daemon=True, name="bench-foxglove-viewer")

    def _watch(self) -> None:
        from websockets.sync.client import connect
        from websockets.typing import Subprotocol

        with connect(self.url, subprotocols=[Subprotocol("foxglove.sdk.v1")]) as ws:
            while not self.stop.is_set():
                try:
                    frame = ws.recv(timeout=0.1)
                except TimeoutError:
                    continue
                if isinstance(frame, bytes):
                    self.messages += 1
                    continue
                message = json.loads(frame)
                if message["op"] == "advertise":
                    ws.send(json.dumps({"op": "subscribe", "subscriptions": [
                        {"id": c["id"], "channelId": c["id"]} for c in message["channels"]]}))
                    self.ready.set()

    def __enter__(self) -> _Viewer:
        self.thread.start()
        if not self.ready.wait(30):
            raise RuntimeError("the benchmark's Foxglove viewer did not connect")
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop.set()
        self.thread.join(timeout=30)


def _one_run(pipeline: Pipeline, world: Any, watched: bool) -> tuple[float, int]:
    """Wall seconds of one recorded run (interpret → terminal status) and how many messages a viewer got."""
    with ExitStack() as stack:
        robot = stack.enter_context(EmbeddedRobot(world, server_options={"pace": PACE}))
        viewer = None
        pipeline.observers.clear()
        if watched:
            server = stack.enter_context(FoxgloveServer(port=0, keys=pipeline.keys))
            viewer = stack.enter_context(_Viewer(server.url))
            progress = RunProgress()
            stack.enter_context(LiveView(progress, stream=io.StringIO()))
            pipeline.observers.extend([progress, server])
        wall = recorded_run_s(pipeline, world, robot.session, new_id())
        time.sleep(0.2)  # let the viewer read what is on its way
        return wall, viewer.messages if viewer is not None else 0


def measure(quick: bool = False) -> list[BenchRow]:
    """The live-progress-and-Foxglove benchmark row."""
    world = load_world(resolve_world_path("apartment"))
    pairs = 2 if quick else 6
    walls: dict[bool, list[float]] = {True: [], False: []}
    received: list[int] = []
    with tempfile.TemporaryDirectory(prefix="decomplex-bench-live-") as tmp:
        pipeline = Pipeline(PipelineConfig(recordings_dir=Path(tmp)))
        _ = pipeline.interpreter
        for i in range(2 * (pairs + 1)):
            watched = i % 2 == 0  # turn about, so both see the same machine load
            wall, messages = _one_run(pipeline, world, watched)
            if i < 2:
                continue  # one warm-up pair
            walls[watched].append(wall)
            if watched:
                received.append(messages)
    on, off = statistics.median(walls[True]), statistics.median(walls[False])
    return [BenchRow("live", f"whole 5-task run, recorded, world paced at {PACE:g}x real time, "
                     "with the live terminal view and Foxglove streaming to a subscribed viewer", on, "s",
                     "same run, neither", off,
                     f"{len(walls[True])} runs each, turn about; {(on / off - 1) * 100:+.1f} %; aim < 5 %; "
                     f"the viewer received {statistics.median(received):.0f} messages per run")]


if __name__ == "__main__":  # pragma: no cover
    for row in measure(quick=True):
        print(row)
