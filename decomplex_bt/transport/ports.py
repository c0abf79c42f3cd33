"""Free loopback ports: where an embedded robot, a test or a benchmark can listen without colliding.

Other programs (and other people's tests) run on the same machine at the
same time, so nothing here uses a fixed port: each caller gets a port the
kernel just said was free.
"""

from __future__ import annotations

import socket


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def free_endpoint() -> str:
    """A Zenoh ``tcp/127.0.0.1:<port>`` endpoint on a port that is free right now."""
    return f"tcp/127.0.0.1:{free_port()}"
