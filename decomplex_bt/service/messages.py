"""The instruction service's wire messages: what a client may send and what it gets back.

An instruction is ``{"id": ID, "text": TEXT}`` or a bare UTF-8 string (its id
is then made up by the service); ``{"cancel": ID}`` on the instruction key and
``{"id": ID}`` on the cancel key cancel one. Whatever arrives ends in a
status: a payload that cannot be an instruction is answered with a
``rejected`` status naming the problem.
"""

from __future__ import annotations

import json
import re
import uuid
from dataclasses import dataclass
from datetime import UTC, datetime
from typing import Any

import zenoh

#: the largest instruction payload the service reads (bytes); larger ones are rejected unread
MAX_PAYLOAD_BYTES = 64 * 1024

TERMINAL_STATES: tuple[str, ...] = ("success", "failure", "rejected")
STATES: tuple[str, ...] = ("received", "planned", "running") + TERMINAL_STATES

_ID = re.compile(r"^[A-Za-z0-9_.\-]{1,128}$")


def new_id() -> str:
    """A fresh instruction id."""
    return uuid.uuid4().hex[:12]


def valid_id(value: object) -> bool:
    """True when ``value`` can be one chunk of a Zenoh key."""
    return isinstance(value, str) and bool(_ID.match(value))


def now_iso() -> str:
    return datetime.now(UTC).isoformat(timespec="milliseconds")


@dataclass(frozen=True)
class InstructionRequest:
    """A well-formed instruction from a client."""

    id: str
    text: str


@dataclass(frozen=True)
class CancelRequest:
    """A request to stop a queued or running instruction."""

    id: str


@dataclass(frozen=True)
class BadRequest:
    """A payload that is not a usable instruction; answered with a ``rejected`` status on ``id``."""

    id: str
    error: str


def parse_instruction_payload(payload: bytes) -> InstructionRequest | CancelRequest | BadRequest:
    """Decode one payload received on the instruction key; never raises."""
    if len(payload) > MAX_PAYLOAD_BYTES:
        return BadRequest(new_id(), f"payload of {len(payload)} bytes exceeds the limit of {MAX_PAYLOAD_BYTES} bytes")
    try:
        text = payload.decode("utf-8")
    except UnicodeDecodeError:
        return BadRequest(new_id(), "payload is not UTF-8 text")
    stripped = text.strip()
    if not stripped.startswith(("{", "[", '"')):
        return InstructionRequest(new_id(), text)  # a bare string is the instruction's text
    try:
        value: Any = json.loads(stripped)
    except ValueError as exc:
        if stripped.startswith("{"):
            return BadRequest(new_id(), f"payload is not valid JSON ({exc.msg} at position {exc.pos})")
        return InstructionRequest(new_id(), text)
    if isinstance(value, str):
        return InstructionRequest(new_id(), value)
    if not isinstance(value, dict):
        return BadRequest(new_id(), f"payload must be a JSON object or a string, not a JSON {type(value).__name__}")
    if "cancel" in value:
        if valid_id(value["cancel"]):
            return CancelRequest(value["cancel"])
        return BadRequest(new_id(), "'cancel' must name an instruction id")
    given = value.get("id")
    if given is None:
        given = new_id()
    elif not valid_id(given):
        return BadRequest(new_id(), f"'id' must be 1-128 letters, digits, '_', '-' or '.', got {str(given)[:40]!r}")
    if "text" not in value:
        return BadRequest(given, "payload has no 'text'")
    if not isinstance(value["text"], str):
        return BadRequest(given, f"'text' must be a string, not {type(value['text']).__name__}")
    return InstructionRequest(given, value["text"])


def parse_cancel_payload(payload: bytes) -> CancelRequest | None:
    """Decode a payload on the cancel key: ``{"id": ID}`` or a bare id; None if unusable."""
    try:
        text = payload[:1024].decode("utf-8").strip()
        value: Any = json.loads(text) if text.startswith("{") else text
    except (UnicodeDecodeError, ValueError):
        return None
    if isinstance(value, dict):
        value = value.get("id", value.get("cancel"))
    return CancelRequest(value) if valid_id(value) else None


def status_message(instruction_id: str, state: str, **fields: Any) -> dict[str, Any]:
    """The payload of ``status/<id>``: id, state and time, plus the state's details."""
    msg: dict[str, Any] = {"id": instruction_id, "state": state, "time": now_iso()}
    msg.update({k: v for k, v in fields.items() if v is not None})
    return msg


def put_reliably(session: zenoh.Session, key: str, payload: str | bytes) -> None:
    """Put one service message so that it is never dropped on the way.

    Zenoh's default congestion control drops a sample when the link's queue is
    full (a burst of large instructions loses some); instructions, cancels,
    questions, answers and statuses wait for room instead. Never call this from
    a Zenoh callback: it may block.
    """
    session.put(key, payload, congestion_control=zenoh.CongestionControl.BLOCK)
