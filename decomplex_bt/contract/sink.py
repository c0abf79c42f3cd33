"""EventSink: where every stage reports what happened during a run.

The executor, the runner and the service do not know about MCAP: they call
``sink.record(topic, message)`` with a topic named like the Zenoh key the
message belongs to (``decomplex/robot/bt/snapshot``, ...) and a JSON-able
dict. The MCAP recorder is one sink; :class:`MemorySink` keeps messages for
tests, :class:`NullSink` drops them, and :class:`FanoutSink` hands every
message to several (a recording and the live viewers of a run).

A message is never changed once recorded: sinks may keep it and encode it
later, on a thread of their own. One whose JSON was made with it (a 3D scene
assembled from pieces encoded once) is an :class:`EncodedMessage`.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterable
from typing import Any, Protocol


class EventSink(Protocol):
    """Anything that accepts recorded events."""

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Store ``message`` (JSON-able) on ``topic``; ``log_time_ns`` defaults to now."""


class EncodedMessage(dict[str, Any]):
    """A message that comes with its compact JSON (``encoded``), made with it: sinks that write JSON use it as is."""

    __slots__ = ("encoded",)

    def __init__(self, message: dict[str, Any], encoded: bytes) -> None:
        super().__init__(message)
        self.encoded = encoded

    def __reduce__(self) -> Any:  # copied or pickled with its JSON
        return (EncodedMessage, (dict(self), self.encoded))


class NullSink:
    """A sink that drops everything (recording switched off)."""

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        return None


class MemorySink:
    """A thread-safe sink that keeps ``(time_ns, topic, message)`` in memory."""

    def __init__(self) -> None:
        self.events: list[tuple[int, str, dict[str, Any]]] = []
        self._lock = threading.Lock()

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        with self._lock:
            self.events.append((log_time_ns or time.time_ns(), topic, message))

    def on(self, topic: str) -> list[dict[str, Any]]:
        """Messages recorded on ``topic``, in order."""
        with self._lock:
            return [m for _, t, m in self.events if t == topic]


class FanoutSink:
    """A sink that hands every message to each of ``sinks``, in order (a recording and live viewers)."""

    def __init__(self, sinks: Iterable[EventSink]) -> None:
        self.sinks: tuple[EventSink, ...] = tuple(s for s in sinks if not isinstance(s, NullSink))

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        now = log_time_ns or time.time_ns()  # one log time for every sink
        for sink in self.sinks:
            sink.record(topic, message, log_time_ns=now)


def fan_out(*sinks: EventSink) -> EventSink:
    """One sink for all of ``sinks``: a NullSink when none records, the sink itself when one does."""
    live = [s for s in sinks if not isinstance(s, NullSink)]
    if not live:
        return NullSink()
    return live[0] if len(live) == 1 else FanoutSink(live)
