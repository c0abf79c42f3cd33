"""McapRecorder: an EventSink that writes one MCAP file per run, off the run's thread.

Messages are JSON with a JSON Schema per channel (:mod:`.schemas`), one
channel per topic, created on first use. ``record()`` only queues a message
(the run's thread does not wait for JSON encoding or the disk); a background
writer thread, one per process, encodes and writes each recorder's queue in
order, one sequence for every thread that records, a batch every
:data:`BATCH_S`, flushed.
The file is written without chunks: a killed Python writer loses its whole
open chunk, so an unchunked file keeps every message written before a
SIGKILL (readable with the streaming reader, see :mod:`.reader`), at the
price of no compression. What a SIGKILL can lose is the short queue: the
last ``BATCH_S`` (25 ms) of messages, never more than :data:`PENDING_MAX`.
``flush()``, a message on one of the ``wait_on`` topics (a question the run
may wait on for long) and ``close()`` return only once everything recorded
before is on disk. ``close()`` (or leaving the ``with`` block, also through
SIGINT/SIGTERM turned into exceptions) writes the summary so seeking
readers and Foxglove open the file directly.
"""

from __future__ import annotations

import datetime as _dt
import functools
import importlib.metadata
import json
import os
import re
import struct
import threading
import time
from collections import deque
from collections.abc import Collection
from pathlib import Path
from typing import Any, BinaryIO

import orjson
from mcap.opcode import Opcode
from mcap.writer import Writer

from decomplex_bt.contract.errors import RecordingError
from decomplex_bt.contract.sink import EncodedMessage
from decomplex_bt.recording.schemas import schema_for

DEFAULT_DIRECTORY = Path("recordings")
"""The recordings folder's name in the current directory (a checkout of decomplex_bt has one)."""

_UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]+")

PENDING_MAX = 64
"""Messages queued for the writer thread at most: ``record()`` waits beyond this, so a SIGKILL loses at most these."""

BATCH_S = 0.025
"""How long the writer thread lets messages gather before it writes them (one wake-up per batch, not per message)."""


#: a Message record's opcode, record length, channel id, sequence, log time and publish time (MCAP spec)
_MESSAGE_RECORD = struct.Struct("<BQHIQQ")
_MESSAGE_FIELDS = 2 + 4 + 8 + 8  # the record's bytes before its data


#: orjson with json.dumps(default=str)'s results: datetimes and dataclasses still go through ``str``
_ORJSON_OPTIONS = orjson.OPT_NON_STR_KEYS | orjson.OPT_PASSTHROUGH_DATETIME | orjson.OPT_PASSTHROUGH_DATACLASS


def encode_message(message: dict[str, Any]) -> bytes:
    """A message's compact JSON as recorded: orjson (a behaviour-tree snapshot in 11 µs instead of 72 µs).

    What orjson cannot encode (an integer beyond 64 bits) is encoded by the standard library instead;
    an :class:`~decomplex_bt.contract.sink.EncodedMessage` is its own JSON.
    """
    if isinstance(message, EncodedMessage):
        return message.encoded
    try:
        return orjson.dumps(message, default=str, option=_ORJSON_OPTIONS)
    except TypeError:  # orjson.JSONEncodeError is a TypeError
        return json.dumps(message, default=str, separators=(",", ":")).encode("utf-8")


@functools.cache
def _package_version() -> str:
    """The installed decomplex_bt's version, written into each recording's header (looked up once: 0.5 ms)."""
    try:
        return importlib.metadata.version("decomplex_bt")
    except importlib.metadata.PackageNotFoundError:  # run from a checkout that is not installed
        return "unknown"


def default_recordings_dir() -> Path:
    """Where runs are recorded when no folder is given.

    ``./recordings`` when the current directory has such a folder (a checkout
    of decomplex_bt does), else the user's data folder:
    ``$XDG_DATA_HOME/decomplex_bt/recordings``, by default
    ``~/.local/share/decomplex_bt/recordings``. So a run started anywhere
    else does not leave a ``recordings`` folder behind it.
    """
    if (Path.cwd() / DEFAULT_DIRECTORY).is_dir():
        return DEFAULT_DIRECTORY
    data_home = os.environ.get("XDG_DATA_HOME", "")
    base = Path(data_home) if os.path.isabs(data_home) else Path.home() / ".local" / "share"
    return base / "decomplex_bt" / "recordings"


def default_recording_path(world: str, *, directory: str | Path | None = None,
                           when: _dt.datetime | None = None) -> Path:
    """``recordings/2026-12-13T10-00-00_apartment.mcap`` (made unique with a counter if taken).

    ``directory`` defaults to :func:`default_recordings_dir`.
    """
    when = when or _dt.datetime.now()
    stem = f"{when.strftime('%Y-%m-%dT%H-%M-%S')}_{_UNSAFE.sub('_', world) or 'world'}"
    directory = Path(directory) if directory is not None else default_recordings_dir()
    path = directory / f"{stem}.mcap"
    n = 1
    while path.exists():
        path = directory / f"{stem}-{n}.mcap"
        n += 1
    return path


def safe_recording_path(path: str | Path, *, root: str | Path | None = None) -> Path:
    """``path`` if it lies inside ``root`` and ends in ``.mcap``; RecordingError otherwise.

    ``root`` defaults to :func:`default_recordings_dir`.

    Recordings are the only files decomplex_bt writes on behalf of a request,
    so a path that escapes the recordings folder (``../``, absolute paths
    elsewhere, symlinks out) is refused rather than written.
    """
    root_resolved = Path(root if root is not None else default_recordings_dir()).resolve()

    def inside(p: Path) -> bool:
        return p == root_resolved or root_resolved in p.parents

    candidate = Path(path)
    if not candidate.is_absolute() and not inside(candidate.resolve()):
        candidate = root_resolved / candidate  # a bare name goes into the recordings folder
    resolved = candidate.resolve()
    if resolved.suffix != ".mcap":
        raise RecordingError(f"recording path {path} must end in .mcap")
    if not inside(resolved.parent):
        raise RecordingError(f"recording path {path} is outside the recordings folder {root_resolved}")
    return resolved


class McapRecorder:
    """Records events to an MCAP file; thread-safe; a context manager.

    ``metadata`` (instruction, world, robot, ...) is written as an MCAP
    metadata record named ``decomplex_bt`` when the file is closed.
    ``wait_on`` names topics after which the recording thread may wait long
    (a question to the person): recording one returns only once it, and
    everything before it, is on disk. A message must not be changed once
    recorded (it is encoded later, by the writer).

    The queue is written by the process's one background writer
    (:class:`_BackgroundWriter`) every :data:`BATCH_S`, or by the recording
    thread itself when it must not go on before it is on disk (``flush()``,
    a ``wait_on`` topic, a queue of :data:`PENDING_MAX`, ``close()``): one
    writer at a time, each taking the queue in order.
    """

    def __init__(self, path: str | Path, *, metadata: dict[str, str] | None = None,
                 wait_on: Collection[str] = ()) -> None:
        self.path = Path(path)
        self.metadata: dict[str, str] = dict(metadata or {})
        self.wait_on = frozenset(wait_on)
        self._channels: dict[str, int] = {}
        self._schemas: dict[str, int] = {}
        self._sequence = 0
        self._queued = threading.Lock()  # guards the queue and _closed
        self._pending: deque[tuple[str, dict[str, Any], int]] = deque()
        self._closed = False
        self._writing = threading.Lock()  # one writer at a time; guards the file and _finished
        self._finished = False
        self._failure: RecordingError | None = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise RecordingError(f"cannot write recording {self.path}: the recordings folder {self.path.parent} "
                                 f"cannot be created ({exc.strerror}); fix it or run without recording") from exc
        try:
            self._file: BinaryIO = self.path.open("wb")
        except OSError as exc:
            raise RecordingError(f"cannot write recording {self.path}: {exc.strerror}") from exc
        self._writer = Writer(self._file, use_chunking=False)
        self._writer.start(profile="", library=f"decomplex_bt/{_package_version()}")
        # The summary's statistics, which _write keeps itself (mcap is pinned: see _write).
        self._statistics = self._writer._Writer__statistics  # type: ignore[attr-defined]
        self._file.flush()
        _BACKGROUND.add(self)

    def __enter__(self) -> McapRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Queue ``message`` on ``topic`` for the writer; silently ignored once the recorder is closed.

        RecordingError once the writer has failed (a full disk): nothing runs unrecorded.
        """
        now = log_time_ns or time.time_ns()
        with self._queued:
            if self._failure is not None:
                raise self._failure
            if self._closed:
                return
            self._pending.append((topic, message, now))
            waiting = len(self._pending)
        if topic in self.wait_on or waiting > PENDING_MAX:
            self.flush()

    def flush(self) -> None:
        """Write everything recorded so far, on this thread, and return once it is on disk (readable after a SIGKILL).

        RecordingError when it cannot be written.
        """
        self.write_queued()
        if self._failure is not None:
            raise self._failure

    def close(self) -> None:
        """Write what is queued, then the summary, and close the file (idempotent).

        RecordingError when the writer failed on the way (the file holds what came before).
        """
        with self._queued:
            if self._closed:
                return
            self._closed = True
        _BACKGROUND.discard(self)
        self.write_queued()
        with self._writing:
            self._finished = True
            try:
                if self._failure is None:  # a file the writer could not finish gets no summary: it reads as cut short
                    if self.metadata:
                        self._writer.add_metadata("decomplex_bt", {k: str(v) for k, v in self.metadata.items()})
                    self._writer.finish()
            except OSError as exc:
                self._failure = self._failed(exc)
            finally:
                try:
                    self._file.close()
                except OSError as exc:  # what was still buffered could not be written
                    self._failure = self._failure or self._failed(exc)
        if self._failure is not None:
            raise self._failure

    def write_queued(self) -> None:
        """Write the queue, in order, and flush (whoever calls: the background writer or a recording thread)."""
        with self._writing:
            with self._queued:
                batch = list(self._pending)
                self._pending.clear()
            if not batch or self._finished or self._failure is not None:
                return
            try:
                for topic, message, at in batch:
                    self._write(topic, message, at)
                self._file.flush()
            except Exception as exc:  # a full disk, a file gone: the run is told at its next record()
                self._failure = self._failed(exc)

    def _failed(self, exc: Exception) -> RecordingError:
        return RecordingError(f"cannot write recording {self.path}: {exc}")

    def _write(self, topic: str, message: dict[str, Any], at: int) -> None:
        """One Message record, packed here and counted in the summary's statistics as ``Writer.add_message`` does.

        ``Writer.add_message`` costs 18 µs a message in Python (a record object
        and a builder per message); an unchunked file without data CRCs needs
        only the record's bytes, written in order after the schema and channel
        records the Writer wrote (:meth:`_channel` has it write them out at
        once), and the same statistics (message count, per channel, first and
        last log time) for the summary it writes at ``finish()``. Both private
        parts of the Writer are those of the pinned mcap version (1.6.0);
        tests/recording/test_recorder.py reads the files back with mcap's own
        readers, streaming (as after a SIGKILL) and through the summary.
        """
        channel = self._channel(topic)
        self._sequence += 1
        data = encode_message(message)
        self._file.write(_MESSAGE_RECORD.pack(Opcode.MESSAGE, _MESSAGE_FIELDS + len(data), channel,
                                              self._sequence & 0xFFFFFFFF, at, at))
        self._file.write(data)
        stats = self._statistics
        stats.message_start_time = at if stats.message_count == 0 else min(at, stats.message_start_time)
        stats.message_end_time = max(at, stats.message_end_time)
        stats.channel_message_counts[channel] += 1
        stats.message_count += 1

    def _channel(self, topic: str) -> int:
        channel = self._channels.get(topic)
        if channel is None:
            schema = schema_for(topic)
            name = schema["title"]
            schema_id = self._schemas.get(name)
            if schema_id is None:
                schema_id = self._writer.register_schema(name, "jsonschema", _schema_json(name, schema))
                self._schemas[name] = schema_id
            channel = self._writer.register_channel(topic, "json", schema_id)
            self._writer._Writer__flush()  # type: ignore[attr-defined]  # the records go out before the messages
            self._channels[topic] = channel
        return channel


_SCHEMA_JSON: dict[str, bytes] = {}


def _schema_json(name: str, schema: dict[str, Any]) -> bytes:
    """A channel schema's JSON as written into a recording (made once per schema)."""
    data = _SCHEMA_JSON.get(name)
    if data is None:
        data = _SCHEMA_JSON[name] = json.dumps(schema).encode()
    return data


class _BackgroundWriter:
    """The process's one thread that writes every open recorder's queue, a batch every :data:`BATCH_S`.

    Started with the first recorder and kept while recorders come and go (a
    service opens one per instruction: starting a thread each time costs the
    run milliseconds on a busy machine); it ends after :data:`IDLE_S` without any.
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._recorders: set[McapRecorder] = set()
        self._thread: threading.Thread | None = None

    def add(self, recorder: McapRecorder) -> None:
        with self._lock:
            self._recorders.add(recorder)
            if self._thread is None or not self._thread.is_alive():
                self._thread = threading.Thread(target=self._run, name="decomplex-recorder", daemon=True)
                self._thread.start()

    def discard(self, recorder: McapRecorder) -> None:
        with self._lock:
            self._recorders.discard(recorder)

    def _run(self) -> None:
        idle_since = time.monotonic()
        while True:
            time.sleep(BATCH_S)
            with self._lock:
                recorders = list(self._recorders)
                if not recorders and time.monotonic() - idle_since > IDLE_S:
                    self._thread = None
                    return
            if recorders:
                idle_since = time.monotonic()
            for recorder in recorders:
                recorder.write_queued()


IDLE_S = 5.0
"""How long the background writer waits for a next recorder before its thread ends."""

_BACKGROUND = _BackgroundWriter()
