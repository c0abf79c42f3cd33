"""EventSink: where every stage reports what happened during a run.

The executor, the runner and the service do not know about MCAP: they call
``sink.record(topic, message)`` with a topic named like the Zenoh key the
message belongs to (``decomplex/robot/bt/snapshot``, ...) and a JSON-able
dict. The MCAP recorder is one sink; :class:`MemorySink` keeps messages for
tests and :class:`NullSink` drops them.
"""

from __future__ import annotations

import threading
import time
from typing import Any, Protocol


class EventSink(Protocol):
    """Anything that accepts recorded events."""

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Store ``message`` (JSON-able) on ``topic``; ``log_time_ns`` defaults to now."""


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
