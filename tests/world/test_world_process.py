"""``decomplex-bt world`` as a child process: ready line, a skill over Zenoh, clean SIGTERM, bounded timeouts."""

from __future__ import annotations

import os
import queue
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import pytest

from decomplex_bt.cli import main
from decomplex_bt.contract.errors import TransportError
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.transport.ports import free_endpoint
from decomplex_bt.transport.session import SessionOptions, open_session
from decomplex_bt.transport.world_client import call_skill, wait_for_world

READY_TIMEOUT_S = 60.0  # a deadline against a hang, not a measure


@contextmanager
def world_process(*flags: str) -> Iterator[tuple[subprocess.Popen, str]]:
    """Start ``python -m decomplex_bt world`` with ``flags``; yield it once its ready line is printed."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "decomplex_bt", "world", "--world", "apartment", *flags],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    lines: queue.Queue[str] = queue.Queue()
    reader = threading.Thread(target=lambda: [lines.put(line) for line in proc.stdout], daemon=True)  # type: ignore[union-attr]
    reader.start()
    try:
        deadline = time.monotonic() + READY_TIMEOUT_S
        ready = ""
        while not ready.startswith("world "):
            ready = lines.get(timeout=max(0.01, deadline - time.monotonic())).strip()
        yield proc, ready
    finally:
        if proc.poll() is None:
            proc.kill()
        proc.wait(timeout=10)
        for stream in (proc.stdout, proc.stderr):
            stream.close()  # type: ignore[union-attr]


@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGINT])
def test_world_process_serves_a_skill_and_exits_cleanly_on_a_signal(stop):
    endpoint = free_endpoint()
    with world_process("-l", endpoint, "--robot", "r7") as (proc, ready):
        assert ready == f"world apartment ready on decomplex/r7/world ({endpoint})"
        with open_session(SessionOptions(connect=[endpoint])) as client:
            wait_for_world(client, RobotKeys("r7"))
            reply = call_skill(client, RobotKeys("r7"), "navigate", ["kitchen"], timeout_s=10)
            assert reply["result"] == "success" and reply["duration_sim"] > 1
            assert call_skill(client, RobotKeys("r7"), "check", ["mug", "on", "kitchen_table"], timeout_s=10)["outcome"] is True
        proc.send_signal(stop)
        assert proc.wait(timeout=10) == 0
        assert "Traceback" not in proc.stderr.read()  # type: ignore[union-attr]


def test_killing_the_world_makes_a_call_time_out_instead_of_hanging():
    endpoint = free_endpoint()
    with world_process("-l", endpoint) as (proc, _):
        with open_session(SessionOptions(connect=[endpoint])) as client:
            wait_for_world(client, RobotKeys())
            assert call_skill(client, RobotKeys(), "check", ["mug", "on", "kitchen_table"], timeout_s=10)["result"] == "success"
            proc.kill()
            proc.wait(timeout=10)
            with pytest.raises(TransportError, match="no reply"):  # within the call's own timeout, not a hang
                call_skill(client, RobotKeys(), "check", ["mug", "on", "kitchen_table"], timeout_s=0.5)


def test_a_world_that_connects_to_a_listening_executor_takes_no_port_of_its_own():
    endpoint = free_endpoint()
    with open_session(SessionOptions(listen=[endpoint])) as executor:
        # two worlds at once: neither tries to listen on the default tcp/127.0.0.1:7448
        with world_process("-e", endpoint, "--robot", "a") as (first, ready), world_process("-e", endpoint, "--robot", "b") as (second, _):
            assert ready == f"world apartment ready on decomplex/a/world ({endpoint})"
            for robot in ("a", "b"):
                wait_for_world(executor, RobotKeys(robot))
                assert call_skill(executor, RobotKeys(robot), "navigate", ["kitchen"], timeout_s=10)["result"] == "success"
            for proc in (first, second):
                proc.send_signal(signal.SIGTERM)
                assert proc.wait(timeout=10) == 0


def test_bad_world_is_one_line_and_exit_code_2(capsys):
    assert main(["world", "--world", "no_such_world", "-l", free_endpoint()]) == 2
    err = capsys.readouterr().err
    assert err.startswith("decomplex-bt world: world 'no_such_world' not found") and err.count("\n") == 1


def test_bad_option_values_are_refused(capsys):
    assert main(["world", "--world", "apartment", "--speed", "0"]) == 2
    assert "--speed, --pace and --state-rate must be positive" in capsys.readouterr().err
    assert main(["world", "--world", "apartment", "--robot", "a/b"]) == 2
    assert "cannot be part of a Zenoh key" in capsys.readouterr().err
