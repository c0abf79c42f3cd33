"""Reading recordings back, complete or cut short.

A recording closed normally has a summary and is read with the seeking
reader. One whose writer was killed has no summary: it is read front to back
with the streaming reader, which yields every message that reached the disk.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Message, Metadata
from mcap.stream_reader import StreamReader

from decomplex_bt.contract.errors import InputError, RecordingError
from decomplex_bt.contract.limits import MAX_MESSAGE_DEPTH, load_json


@dataclass(frozen=True)
class RecordedMessage:
    """One message: its topic, log time (ns since the epoch) and decoded JSON."""

    topic: str
    log_time_ns: int
    data: dict[str, Any]


@dataclass
class Recording:
    """Everything in one MCAP file; ``complete`` is False when it has no summary (cut short)."""

    path: Path
    messages: list[RecordedMessage] = field(default_factory=list)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    complete: bool = True

    def on(self, topic_suffix: str) -> list[RecordedMessage]:
        """Messages whose topic ends with ``topic_suffix`` (e.g. ``"bt/snapshot"``), in order."""
        return [m for m in self.messages if m.topic.endswith(topic_suffix)]

    def counts(self) -> Counter[str]:
        """Message count per topic."""
        return Counter(m.topic for m in self.messages)

    @property
    def start_ns(self) -> int:
        return self.messages[0].log_time_ns if self.messages else 0

    @property
    def end_ns(self) -> int:
        return self.messages[-1].log_time_ns if self.messages else 0


def _decode(data: bytes) -> dict[str, Any]:
    """One message's JSON; a message that cannot be read (bad or too deeply nested JSON) is kept, marked."""
    try:
        value = load_json(data, what="message", max_bytes=None, max_depth=MAX_MESSAGE_DEPTH)
    except InputError as exc:
        return {"_undecodable": data[:200].decode("utf-8", "replace"), "_error": str(exc)}
    return value if isinstance(value, dict) else {"value": value}


def _read_summarised(path: Path, rec: Recording) -> None:
    with path.open("rb") as fh:
        reader = make_reader(fh)
        if reader.get_summary() is None:
            raise McapError("no summary")
        for _schema, channel, message in reader.iter_messages(log_time_order=True):
            rec.messages.append(RecordedMessage(channel.topic, message.log_time, _decode(message.data)))
        for meta in reader.iter_metadata():
            rec.metadata[meta.name] = dict(meta.metadata)


def _read_streaming(path: Path, rec: Recording) -> None:
    channels: dict[int, str] = {}
    with path.open("rb") as fh:
        try:
            for record in StreamReader(fh, skip_magic=False).records:
                if isinstance(record, Channel):
                    channels[record.id] = record.topic
                elif isinstance(record, Message):
                    rec.messages.append(
                        RecordedMessage(channels.get(record.channel_id, "?"), record.log_time, _decode(record.data))
                    )
                elif isinstance(record, Metadata):
                    rec.metadata[record.name] = dict(record.metadata)
        except (McapError, EOFError, ValueError, Exception) as exc:  # a torn last record ends the stream
            if not rec.messages and not channels:
                raise RecordingError(f"{path} is not a readable MCAP file ({exc})") from exc
    rec.messages.sort(key=lambda m: m.log_time_ns)


def read_recording(path: str | Path) -> Recording:
    """Read a recording; falls back to streaming when the file has no summary."""
    path = Path(path)
    if path.is_dir():
        raise RecordingError(folder_message(path))
    if not path.is_file():
        raise RecordingError(f"recording {path} does not exist")
    rec = Recording(path=path)
    try:
        _read_summarised(path, rec)
    except Exception:
        rec = Recording(path=path, complete=False)
        _read_streaming(path, rec)
    return rec


def folder_message(folder: Path, shown: int = 5) -> str:
    """What to say when a folder is given where a recording is expected: the recordings in it, newest first."""
    found = sorted(folder.glob("*.mcap"), key=lambda p: (p.stat().st_mtime, p.name), reverse=True)
    if not found:
        return f"{folder} is a folder, not a recording, and holds no .mcap files; give one recording (FILE.mcap)"
    listed = "\n".join(f"  {p}" for p in found[:shown])
    more = f"\n  ... and {len(found) - shown} more" if len(found) > shown else ""
    return (f"{folder} is a folder, not a recording; it holds {len(found)} recording(s), newest first:\n"
            f"{listed}{more}\ngive one of them, e.g. decomplex-bt inspect {found[0]}")
