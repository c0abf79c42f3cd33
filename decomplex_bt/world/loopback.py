"""Loopback Zenoh sessions on a free port: how tests and benchmarks run a world and its caller.

Other people's tests run at the same time on the same machine, so nothing
uses a fixed port: each pair gets a port the kernel just said was free.
"""

from __future__ import annotations

import socket
from collections.abc import Iterator
from contextlib import contextmanager

import zenoh

from decomplex_bt.transport.session import SessionOptions, open_session


def free_endpoint() -> str:
    """A ``tcp/127.0.0.1:<port>`` endpoint on a port that is free right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{sock.getsockname()[1]}"


@contextmanager
def loopback_pair(endpoint: str | None = None) -> Iterator[tuple[zenoh.Session, zenoh.Session, str]]:
    """Two peer sessions, one listening on ``endpoint`` (a free one by default) and one connected to it."""
    endpoint = endpoint or free_endpoint()
    with open_session(SessionOptions(listen=[endpoint])) as server, open_session(SessionOptions(connect=[endpoint])) as client:
        yield server, client, endpoint
