"""Issue 15, finding 10 (recordings): ``inspect`` on a folder says so; deep messages do not make a recording "cut short"."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from mcap.writer import Writer

from decomplex_bt.contract.errors import RecordingError
from decomplex_bt.recording.inspect import format_summary, summarize
from decomplex_bt.recording.reader import read_recording

REPO = Path(__file__).resolve().parents[2]
CLI = [sys.executable, "-m", "decomplex_bt"]


def write_recording(path: Path, messages: list[tuple[str, bytes]]) -> Path:
    """A complete (summarised) MCAP file with these raw JSON messages."""
    with path.open("wb") as fh:
        writer = Writer(fh)
        writer.start()
        schema = writer.register_schema("any", "jsonschema", b"{}")
        channels: dict[str, int] = {}
        for n, (topic, data) in enumerate(messages, 1):
            channel = channels.setdefault(topic, writer.register_channel(topic, "json", schema))
            writer.add_message(channel, log_time=n * 1000, data=data, publish_time=n * 1000)
        writer.finish()
    return path


def test_a_valid_recording_with_deeply_nested_messages_is_complete(tmp_path: Path) -> None:
    deep = b'{"a":' * 5000 + b"1" + b"}" * 5000
    path = write_recording(tmp_path / "deep.mcap", [
        ("decomplex/robot/instruction", b'{"id": "deep", "text": "turn on the tv"}'),
        ("decomplex/robot/bt/snapshot", deep),
        ("decomplex/robot/status/deep", b'{"id": "deep", "state": "success", "time": "t"}'),
    ])
    recording = read_recording(path)
    assert recording.complete
    assert len(recording.messages) == 3 and "nests" in recording.messages[1].data["_error"]
    summary = summarize(recording)
    assert summary.outcome == "success" and summary.instruction == "turn on the tv"
    assert "cut short" not in format_summary(summary)


def test_inspect_on_a_folder_says_it_is_a_folder_and_lists_its_recordings(tmp_path: Path) -> None:
    for name in ("a.mcap", "b.mcap"):
        write_recording(tmp_path / name, [("decomplex/robot/instruction", b'{"id": "x", "text": "go"}')])
    with pytest.raises(RecordingError) as caught:
        read_recording(tmp_path)
    assert "is a folder" in str(caught.value) and "2 recording(s)" in str(caught.value)
    proc = subprocess.run(CLI + ["inspect", str(tmp_path)], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "is a folder, not a recording" in proc.stderr and str(tmp_path / "b.mcap") in proc.stderr
    assert "does not exist" not in proc.stderr and "Traceback" not in proc.stderr
    empty = tmp_path / "empty"
    empty.mkdir()
    proc = subprocess.run(CLI + ["inspect", str(empty)], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "holds no .mcap files" in proc.stderr


def test_a_big_world_that_cannot_start_in_time_says_why(tmp_path: Path) -> None:
    """Finding 10: a big world whose scene takes longer than --world-timeout to build (2,000 objects
    here, as the message is the same for 10,000 and the world file loads in seconds, not a minute)."""
    lines = ["name: warehouse", "robot: {at: hall}", "places:", "  - {name: hall, type: room}",
             "  - {name: shelf, type: shelf, in: hall, surface: true}", "objects:"]
    lines += [f"  - {{name: box_{i}, type: box, on: shelf}}" for i in range(2_000)]
    world = tmp_path / "warehouse.yaml"
    world.write_text("\n".join(lines) + "\n")
    proc = subprocess.run(CLI + ["serve", "--world", str(world), "--no-record", "--world-timeout", "0.05",
                                 "-l", "tcp/127.0.0.1:0"],
                          cwd=REPO, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert "the world has 2,002 objects and places" in proc.stderr, proc.stderr[-2000:]
    assert "longer than 0.05 s to build" in proc.stderr and "--world-timeout" in proc.stderr
    assert "Traceback" not in proc.stderr
