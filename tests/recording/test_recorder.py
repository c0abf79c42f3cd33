"""The MCAP recorder: channels with schemas, metadata, and files that survive a kill."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

from decomplex_bt.contract.errors import RecordingError
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.recording.recorder import (
    PENDING_MAX,
    McapRecorder,
    default_recording_path,
    safe_recording_path,
)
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


def test_the_summary_counts_every_message_by_channel_with_its_first_and_last_log_time(tmp_path: Path) -> None:
    path = tmp_path / "run.mcap"
    with McapRecorder(path) as rec:
        for i in range(30):
            topic = "decomplex/robot/world/state" if i % 3 else "decomplex/robot/log"
            rec.record(topic, {"i": i}, log_time_ns=5_000 + i)
        rec.flush()  # a first batch on disk, then more channels' messages after it
        rec.record("decomplex/robot/instruction", {"id": "a", "text": "go"}, log_time_ns=4_000)
    with path.open("rb") as fh:
        summary = make_reader(fh).get_summary()
    assert summary is not None and summary.statistics is not None
    stats = summary.statistics
    by_topic = {summary.channels[c].topic: n for c, n in stats.channel_message_counts.items()}
    assert stats.message_count == 31 and stats.channel_count == 3
    assert by_topic == {"decomplex/robot/world/state": 20, "decomplex/robot/log": 10, "decomplex/robot/instruction": 1}
    assert (stats.message_start_time, stats.message_end_time) == (4_000, 5_029)
    with path.open("rb") as fh:  # the streaming reader (a file without its summary is read so) finds each channel first
        topics = [channel.topic for _, channel, _ in make_reader(fh).iter_messages(log_time_order=False)]
    assert len(topics) == 31 and topics[-1] == "decomplex/robot/instruction"


def _killed_writer(path: Path, then: str) -> None:
    """Record sim_time 0..1999 in a child process, run ``then``, and SIGKILL it."""
    script = textwrap.dedent(
        f"""
        import os, signal
        from decomplex_bt.recording.recorder import McapRecorder
        rec = McapRecorder({str(path)!r}, wait_on=("decomplex/robot/question/q",))
        for i in range(2000):
            rec.record("decomplex/robot/world/state", {{"sim_time": i}})
        {then}
        os.kill(os.getpid(), signal.SIGKILL)
        """
    )
    proc = subprocess.run([sys.executable, "-c", script], timeout=60)
    assert proc.returncode == -9


@pytest.mark.parametrize("then", ["rec.flush()", "rec.record('decomplex/robot/question/q', {'text': 'which one?'})"])
def test_a_killed_writer_leaves_every_message_readable_once_flushed(tmp_path: Path, then: str) -> None:
    path = tmp_path / "killed.mcap"
    _killed_writer(path, then)
    recording = read_recording(path)
    assert not recording.complete
    assert [m.data["sim_time"] for m in recording.on("world/state")] == list(range(2000))
    assert len(recording.on("question/q")) == ("question" in then)


def test_a_writer_killed_at_once_loses_at_most_the_short_queue_and_reads_back_in_order(tmp_path: Path) -> None:
    path = tmp_path / "killed.mcap"
    _killed_writer(path, "pass")
    recording = read_recording(path)
    assert not recording.complete
    times = [m.data["sim_time"] for m in recording.messages]
    assert times == list(range(len(times))) and len(times) >= 2000 - PENDING_MAX


def test_what_threads_record_is_all_in_the_closed_file_each_in_its_order(tmp_path: Path) -> None:
    path = tmp_path / "threads.mcap"
    with McapRecorder(path) as rec:
        def record(who: int) -> None:
            for i in range(500):
                rec.record(f"decomplex/robot/t{who}", {"who": who, "i": i})

        threads = [threading.Thread(target=record, args=(who,)) for who in range(4)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
    recording = read_recording(path)
    assert recording.complete
    for who in range(4):
        assert [m.data["i"] for m in recording.on(f"t{who}")] == list(range(500))
    with path.open("rb") as fh:
        sequences = [message.sequence for _, _, message in make_reader(fh).iter_messages(log_time_order=False)]
    assert sequences == list(range(1, 2001))


def test_a_recording_that_can_no_longer_be_written_fails_the_next_record_by_name(tmp_path: Path) -> None:
    path = tmp_path / "full.mcap"
    script = textwrap.dedent(
        f"""
        import resource, signal, sys
        from decomplex_bt.contract.errors import RecordingError
        from decomplex_bt.recording.recorder import McapRecorder
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails with EFBIG instead
        rec = McapRecorder({str(path)!r})
        resource.setrlimit(resource.RLIMIT_FSIZE, (64 * 1024, 64 * 1024))  # the disk is full at 64 KiB
        try:
            for i in range(100_000):
                rec.record("decomplex/robot/world/state", {{"sim_time": i, "pad": "x" * 100}})
                rec.flush()
        except RecordingError as exc:
            print("record:", exc)
        try:
            rec.close()
        except RecordingError as exc:
            print("close:", exc)
        """
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert f"record: cannot write recording {path}" in proc.stdout and "close: cannot write" in proc.stdout
    times = [m.data["sim_time"] for m in read_recording(path).messages]
    assert times and times == list(range(len(times)))  # what it wrote before the disk filled still reads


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
