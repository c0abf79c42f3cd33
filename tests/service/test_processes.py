"""World, service and client as three processes on loopback, as on a real deployment."""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from decomplex_bt.recording.reader import read_recording
from decomplex_bt.transport.ports import free_port

REPO = Path(__file__).resolve().parents[2]
CLI = [sys.executable, "-m", "decomplex_bt"]


@pytest.fixture
def deployment(tmp_path: Path, processes) -> Iterator[dict]:
    start, stop = processes
    world_port, service_port = free_port(), free_port()
    world = start(["world", "--world", "worlds/apartment.yaml", "-l", f"tcp/127.0.0.1:{world_port}"], "ready")
    service = start(["serve", "--world", "worlds/apartment.yaml", "--no-world",
                     "-e", f"tcp/127.0.0.1:{world_port}", "-l", f"tcp/127.0.0.1:{service_port}",
                     "--recordings", str(tmp_path)], "serving")
    try:
        yield {"endpoint": f"tcp/127.0.0.1:{service_port}", "world": world, "service": service,
               "recordings": tmp_path}
    finally:
        codes = [stop(service), stop(world)]
        assert codes == [0, 0], codes  # both shut down cleanly on SIGTERM


def test_a_client_process_gets_an_instruction_carried_out_by_two_other_processes(deployment: dict) -> None:
    proc = subprocess.run(CLI + ["send", "-e", deployment["endpoint"], "--json",
                                 "Open the fridge and then close it again."],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    statuses = [json.loads(line) for line in proc.stdout.splitlines() if line.startswith("{")]
    assert [s["state"] for s in statuses][0] == "received"
    final = statuses[-1]
    assert final["state"] == "success"
    assert final["final_state"]["places"]["fridge"] == {"open": False}
    recording = read_recording(final["recording"])
    assert [m.topic.split("/")[-2] for m in recording.messages if m.topic.endswith("/request")] == \
        ["navigate", "open", "close"]


def test_send_reports_a_missing_robot_in_one_line(tmp_path: Path) -> None:
    proc = subprocess.run(CLI + ["send", "-e", f"tcp/127.0.0.1:{free_port()}", "--presence-timeout", "1",
                                 "open the fridge"], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "no robot named 'robot' is answering" in proc.stderr
    assert "Traceback" not in proc.stderr
