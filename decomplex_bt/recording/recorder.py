"""McapRecorder: an EventSink that writes one MCAP file per run.

Messages are JSON with a JSON Schema per channel (:mod:`.schemas`), one
channel per topic, created on first use. The file is written without chunks
and flushed after every message: a killed Python writer loses its whole
open chunk, so an unchunked file keeps every
message written before a SIGKILL (readable with the streaming reader, see
:mod:`.reader`), at the price of no compression. ``close()`` (or leaving the
``with`` block, also through SIGINT/SIGTERM turned into exceptions) writes the
summary so seeking readers and Foxglove open the file directly.
"""

from __future__ import annotations

import datetime as _dt
import functools
import importlib.metadata
import json
import os
import re
import threading
import time
from pathlib import Path
from typing import Any, BinaryIO

import orjson
from mcap.writer import Writer

from decomplex_bt.contract.errors import RecordingError
from decomplex_bt.recording.schemas import schema_for

DEFAULT_DIRECTORY = Path("recordings")
"""The recordings folder's name in the current directory (a checkout of decomplex_bt has one)."""

_UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]+")


#: orjson with json.dumps(default=str)'s results: datetimes and dataclasses still go through ``str``
_ORJSON_OPTIONS = orjson.OPT_NON_STR_KEYS | orjson.OPT_PASSTHROUGH_DATETIME | orjson.OPT_PASSTHROUGH_DATACLASS


def encode_message(message: dict[str, Any]) -> bytes:
    """A message's compact JSON as recorded: orjson (a behaviour-tree snapshot in 11 µs instead of 72 µs).

    What orjson cannot encode (an integer beyond 64 bits) is encoded by the standard library instead.
    """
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
    """

    def __init__(self, path: str | Path, *, metadata: dict[str, str] | None = None) -> None:
        self.path = Path(path)
        self.metadata: dict[str, str] = dict(metadata or {})
        self._lock = threading.Lock()
        self._channels: dict[str, int] = {}
        self._schemas: dict[str, int] = {}
        self._sequence = 0
        self._closed = False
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
        self._file.flush()

    def __enter__(self) -> McapRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _channel(self, topic: str) -> int:
        channel = self._channels.get(topic)
        if channel is None:
            schema = schema_for(topic)
            name = schema["title"]
            schema_id = self._schemas.get(name)
            if schema_id is None:
                schema_id = self._writer.register_schema(name, "jsonschema", json.dumps(schema).encode())
                self._schemas[name] = schema_id
            channel = self._writer.register_channel(topic, "json", schema_id)
            self._channels[topic] = channel
        return channel

    def record(self, topic: str, message: dict[str, Any], *, log_time_ns: int | None = None) -> None:
        """Append ``message`` on ``topic``; silently ignored once the recorder is closed."""
        data = encode_message(message)
        now = log_time_ns or time.time_ns()
        with self._lock:
            if self._closed:
                return
            channel = self._channel(topic)
            self._sequence += 1
            self._writer.add_message(channel, log_time=now, data=data, publish_time=now, sequence=self._sequence)
            self._file.flush()

    def close(self) -> None:
        """Write the summary and close the file (idempotent)."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            try:
                if self.metadata:
                    self._writer.add_metadata("decomplex_bt", {k: str(v) for k, v in self.metadata.items()})
                self._writer.finish()
            finally:
                self._file.close()
