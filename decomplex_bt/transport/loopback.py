"""Loopback Zenoh session pairs on a free port: how tests and benchmarks run a world and its caller."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import zenoh

from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session


@contextmanager
def loopback_pair(endpoint: str | None = None) -> Iterator[tuple[zenoh.Session, zenoh.Session, str]]:
    """Two peer sessions, one listening on ``endpoint`` (a free one by default) and one connected to it."""
    endpoint = endpoint or free_endpoint()
    with open_session(SessionOptions(listen=[endpoint])) as server, open_session(SessionOptions(connect=[endpoint])) as client:
        yield server, client, endpoint
