"""Live to the Foxglove app: the official foxglove-sdk WebSocket server, fed as an event sink.

:class:`FoxgloveServer` starts the SDK's WebSocket server (loopback unless a
host is given) and puts every event a run records on a channel of the same
topic, schema and JSON as in the MCAP recording (:mod:`.schemas`): the 3D
scene (``scene/world``, ``scene/objects``, ``tf``, :mod:`.scene3d`), the
behaviour tree's snapshots, ``foxglove.Log`` lines, instruction statuses,
skill requests and replies, world states. Each instruction status is also
shown in Foxglove's problems list (``publish_status``). A viewer that
connects late gets the latest scene and transform at once. Nothing is
encoded for a channel nobody subscribes to, and nothing is encoded or sent
on the run's own thread: :meth:`FoxgloveServer.record` queues the message
for the server's sender thread, so a viewer never slows the robot down.
docs/foxglove.md.
"""

from __future__ import annotations

import collections
import threading
import time
from typing import Any

import foxglove
from foxglove.websocket import ServerListener

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.status import FAILURE, REJECTED, Status
from decomplex_bt.recording.progress import status_line
from decomplex_bt.recording.recorder import encode_message
from decomplex_bt.recording.schemas import schema_for

DEFAULT_PORT = 8765
"""The port Foxglove's app connects to by default (``ws://localhost:8765``)."""

DEFAULT_HOST = "127.0.0.1"
"""Loopback: only this machine can watch unless another host is given."""

#: topics whose latest message a viewer that subscribes late is sent at once (the scene, not a history)
_LATEST = ("/scene/world", "/scene/objects", "/tf", "/bt/snapshot", "/bt/tree")

#: instruction status channels kept open (one per instruction); older ones are closed
STATUS_CHANNELS_KEPT = 32

#: messages waiting to be sent at most; a sender that falls this far behind drops the oldest
PENDING_KEPT = 10_000


class FoxgloveServer:
    """The foxglove-sdk WebSocket server as an event sink (a context manager; thread-safe).

    ``port=0`` takes a free port (see :attr:`port`). Entering raises
    TransportError when the server cannot listen (the port is taken).
    """

    def __init__(self, *, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, name: str = "decomplex_bt",
                 keys: RobotKeys | None = None) -> None:
        self.host, self.requested_port, self.name = host, port, name
        self.keys = keys or RobotKeys()
        self._lock = threading.Lock()
        self._channels: dict[str, Any] = {}
        self._statuses: collections.OrderedDict[str, Any] = collections.OrderedDict()
        self._latest: dict[str, tuple[bytes, int]] = {}
        self._context: Any = None
        self._server: Any = None
        # what the run recorded, waiting for the sender thread (bounded: a stalled sender drops the oldest)
        self._pending: collections.deque[tuple[str, dict[str, Any], int]] = collections.deque(maxlen=PENDING_KEPT)
        self._wake = threading.Event()
        self._sender: threading.Thread | None = None

    def __enter__(self) -> FoxgloveServer:
        self._context = foxglove.Context()
        try:
            self._server = foxglove.start_server(name=self.name, host=self.host, port=self.requested_port,
                                                 context=self._context, server_listener=_LateViewers(self))
        except Exception as exc:  # the SDK raises its own error types for a taken or bad address
            raise TransportError(f"cannot start the Foxglove server on {self.host}:{self.requested_port}: {exc}; "
                                 "give another port with --foxglove PORT") from exc
        with self._lock:  # the robot's fixed topics, advertised to every viewer as it connects
            for topic in self.topics:
                self._channel(topic)
        self._sender = threading.Thread(target=self._send_loop, name="decomplex-foxglove-sender", daemon=True)
        self._sender.start()
        return self

    @property
    def topics(self) -> tuple[str, ...]:
        """The topics every run has, offered before the first run (the layout's panels show them at once)."""
        k = self.keys
        return (k.scene_world, k.scene_objects, k.tf, k.bt_snapshot, k.bt_tree, k.log, k.world_state,
                k.instruction, k.interpretation, k.plan)

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def port(self) -> int:
        """The port the server listens on."""
        return int(self._server.port) if self._server is not None else self.requested_port

    @property
    def url(self) -> str:
        """What to open in Foxglove (Open connection → Foxglove WebSocket)."""
        return f"ws://{'localhost' if self.host in ('127.0.0.1', '::1', 'localhost') else self.host}:{self.port}"

    def close(self) -> None:
        """Send what is still queued, then stop the server (idempotent)."""
        sender, self._sender = self._sender, None
        if sender is not None:
            self._wake.set()
            sender.join(timeout=30)
        with self._lock:
            server, self._server = self._server, None
            for channel in [*self._channels.values(), *self._statuses.values()]:
                channel.close()
            self._channels.clear()
            self._statuses.clear()
        if server is not None:
            server.stop()

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Queue ``message`` for every viewer subscribed to ``topic`` (sent on the server's own thread)."""
        if self._sender is None:
            return
        self._pending.append((topic, message, log_time_ns or time.time_ns()))
        self._wake.set()

    def _send_loop(self) -> None:
        while True:
            self._wake.wait(0.5)
            self._wake.clear()
            while self._pending:
                self._send(*self._pending.popleft())
            if self._sender is None:  # closing: everything queued before it went out
                return

    def _send(self, topic: str, message: dict[str, Any], now: int) -> None:
        with self._lock:
            if self._server is None:
                return
            channel = self._channel(topic)
            keep = topic.endswith(_LATEST)
            data = encode_message(message) if keep or channel.has_sinks() else b""  # the recording's JSON
            if keep:
                self._latest[topic] = (data, now)
            if data and channel.has_sinks():
                channel.log(data, log_time=now)
            if "/status/" in topic:
                self._problem(message)

    def _channel(self, topic: str) -> Any:
        channel = self._channels.get(topic) or self._statuses.get(topic)
        if channel is None:
            channel = foxglove.Channel(topic, schema=schema_for(topic), context=self._context)
            if "/status/" in topic:  # one per instruction: a long-running server keeps the latest few
                self._statuses[topic] = channel
                while len(self._statuses) > STATUS_CHANNELS_KEPT:
                    self._statuses.popitem(last=False)[1].close()
            else:
                self._channels[topic] = channel
        return channel

    def _problem(self, message: dict[str, Any]) -> None:
        """Show the instruction's status in Foxglove's problems list (a warning when it failed)."""
        try:
            status = Status.from_dict(message)
        except ValueError:
            return
        level = foxglove.StatusLevel.Warning if status.state in (FAILURE, REJECTED) else foxglove.StatusLevel.Info
        self._server.publish_status(status_line(status), level, id=f"instruction/{status.id}")

    def resend_latest(self, topic: str) -> None:
        """Send the latest scene message of ``topic`` again (a viewer just subscribed to it)."""
        with self._lock:
            latest = self._latest.get(topic)
            channel = self._channels.get(topic)
        if latest is None or channel is None:
            return
        end = time.monotonic() + 2.0
        while not channel.has_sinks() and time.monotonic() < end:  # the subscription may not be in effect yet
            time.sleep(0.01)
        channel.log(latest[0], log_time=time.time_ns())


class _LateViewers(ServerListener):
    """The server listener that hands a new subscriber the latest scene (called on the SDK's thread)."""

    def __init__(self, server: FoxgloveServer) -> None:
        self.server = server

    def on_subscribe(self, client: Any, channel: Any) -> None:
        """A viewer subscribed to ``channel``: send it the latest message of a scene topic at once."""
        threading.Thread(target=self.server.resend_latest, args=(channel.topic,), daemon=True,
                         name="decomplex-foxglove-late-viewer").start()
