"""The MCAP recorder: channels with schemas, metadata, and files that survive a kill."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

from decomplex_bt.contract.errors import RecordingError
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.recording.recorder import McapRecorder, default_recording_path, safe_recording_path
from decomplex_bt.recording.schemas import log_message


def test_every_topic_gets_a_json_channel_with_a_schema(tmp_path: Path) -> None:
    path = tmp_path / "run.mcap"
    with McapRecorder(path, metadata={"world": "apartment"}) as rec:
        rec.record("decomplex/robot/instruction", {"id": "a", "text": "open the fridge"})
        rec.record("decomplex/robot/world/skill/open/request", {"request_id": "r1", "args": ["fridge"]})
        rec.record("decomplex/robot/log", log_message("started", time_ns=time.time_ns()))
    with path.open("rb") as fh:
        reader = make_reader(fh)
        summary = reader.get_summary()
        assert summary is not None
        channels = {c.topic: c for c in summary.channels.values()}
        assert set(channels) == {
            "decomplex/robot/instruction",
            "decomplex/robot/world/skill/open/request",
            "decomplex/robot/log",
        }
        for channel in channels.values():
            schema = summary.schemas[channel.schema_id]
            assert channel.message_encoding == "json"
            assert schema.encoding == "jsonschema"
            assert json.loads(schema.data)["type"] == "object"
        # Foxglove only recognises its log schema by this exact name.
        assert summary.schemas[channels["decomplex/robot/log"].schema_id].name == "foxglove.Log"
    recording = read_recording(path)
    assert recording.complete
    assert recording.metadata["decomplex_bt"] == {"world": "apartment"}
    assert recording.on("instruction")[0].data == {"id": "a", "text": "open the fridge"}


def test_a_killed_writer_leaves_every_message_readable(tmp_path: Path) -> None:
    path = tmp_path / "killed.mcap"
    script = textwrap.dedent(
        f"""
        import os, signal
        from decomplex_bt.recording.recorder import McapRecorder
        rec = McapRecorder({str(path)!r})
        for i in range(2000):
            rec.record("decomplex/robot/world/state", {{"sim_time": i}})
        os.kill(os.getpid(), signal.SIGKILL)
        """
    )
    proc = subprocess.run([sys.executable, "-c", script], timeout=60)
    assert proc.returncode == -9
    recording = read_recording(path)
    assert not recording.complete
    assert [m.data["sim_time"] for m in recording.messages] == list(range(2000))


def test_recording_paths_stay_inside_the_recordings_folder(tmp_path: Path) -> None:
    root = tmp_path / "recordings"
    assert safe_recording_path("run.mcap", root=root) == (root / "run.mcap").resolve()
    assert safe_recording_path(root / "sub" / "run.mcap", root=root).parent == (root / "sub").resolve()
    with pytest.raises(RecordingError, match="outside the recordings folder"):
        safe_recording_path(tmp_path / "elsewhere.mcap", root=root)
    with pytest.raises(RecordingError, match="outside the recordings folder"):
        safe_recording_path("../../etc/evil.mcap", root=root)
    with pytest.raises(RecordingError, match=r"must end in \.mcap"):
        safe_recording_path("run.txt", root=root)


def test_default_paths_are_timestamped_and_unique(tmp_path: Path) -> None:
    first = default_recording_path("apartment", directory=tmp_path)
    first.write_bytes(b"")
    second = default_recording_path("apartment", directory=tmp_path)
    assert first.name.endswith("_apartment.mcap")
    assert second != first


def test_reading_something_that_is_not_mcap_is_a_clear_error(tmp_path: Path) -> None:
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"this is not an mcap file at all")
    with pytest.raises(RecordingError, match="not a readable MCAP file"):
        read_recording(junk)
    with pytest.raises(RecordingError, match="does not exist"):
        read_recording(tmp_path / "missing.mcap")
