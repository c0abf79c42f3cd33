"""The instruction service's wire messages besides the status: instructions, cancels, questions, answers.

A client puts an instruction on ``instruction`` as ``{"id": ID, "text":
TEXT}`` or a bare UTF-8 string (the service then makes up its id);
``{"cancel": ID}`` on the same key, or ``{"id": ID}`` on ``cancel``, stops
one. A question about instruction ID goes out on ``question/<ID>`` as
``{"id", "question": N, "kind", "task", "role", "text", "candidates"}`` and
its answer comes back on ``answer/<ID>`` as ``{"question": N, "answer":
TEXT}`` (or a bare string). Decoding never raises (JSON is read with
:func:`~decomplex_bt.contract.limits.load_json`: size and nesting are bad
input): a payload that cannot be an instruction becomes a :class:`BadRequest`,
answered with a ``rejected`` status naming the problem (docs/zenoh.md).
"""

from __future__ import annotations

import re
import uuid
from dataclasses import dataclass, field
from typing import Any

from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.limits import MAX_PAYLOAD_BYTES, load_json

_ID = re.compile(r"^[A-Za-z0-9_.\-]{1,128}$")

#: the largest answer payload read; the rest is ignored
MAX_ANSWER_BYTES = 4096


def new_id() -> str:
    """A fresh instruction id."""
    return uuid.uuid4().hex[:12]


def valid_id(value: object) -> bool:
    """True when ``value`` can be an instruction id (and so one chunk of a Zenoh key)."""
    return isinstance(value, str) and bool(_ID.match(value))


@dataclass(frozen=True)
class InstructionRequest:
    """A well-formed instruction from a client."""

    id: str
    text: str

    def to_dict(self) -> dict[str, str]:
        """The payload a client puts on ``instruction``."""
        return {"id": self.id, "text": self.text}


@dataclass(frozen=True)
class CancelRequest:
    """A request to stop a queued or running instruction."""

    id: str

    def to_dict(self) -> dict[str, str]:
        """The payload a client puts on ``instruction`` to cancel (ordered after the instruction itself)."""
        return {"cancel": self.id}


@dataclass(frozen=True)
class BadRequest:
    """A payload that is not a usable instruction, answered with one ``rejected`` status.

    ``id`` is the id the payload named when it is usable, else a fresh one;
    ``claimed_id`` is the id the payload tried to use (found even in JSON that
    cannot be read), so the service can put the rejection under a fresh id
    when the named one belongs to another instruction.
    """

    id: str
    error: str
    claimed_id: str | None = field(default=None, compare=False)


_CLAIMED_ID = re.compile(r'^\s*\{\s*"(?:id|cancel)"\s*:\s*"([A-Za-z0-9_.\-]{1,128})"')


def claimed_id(text: str) -> str | None:
    """The id a payload starting ``{"id": "..."`` names, even when the rest cannot be read."""
    found = _CLAIMED_ID.match(text)
    return found[1] if found else None


def rejection_id(instruction_id: str) -> str:
    """The fresh id a rejection goes out under when the id ``instruction_id`` cannot be used for it.

    ``<ID>.rejected-<8 hex digits>``: the sender of ``ID`` hears of it with a
    subscription on ``status/<ID>.rejected-$*`` (docs/zenoh.md).
    """
    return f"{instruction_id}{REJECTION_SUFFIX}{uuid.uuid4().hex[:8]}"


REJECTION_SUFFIX = ".rejected-"
"""What joins an id and the random part of :func:`rejection_id`."""


def _bad(error: str, tried: str | None) -> BadRequest:
    """A rejection that cannot go out under an id of its own: a fresh one, naming the id it tried."""
    return BadRequest(rejection_id(tried) if tried else new_id(), error, tried)


def parse_instruction_payload(payload: bytes) -> InstructionRequest | CancelRequest | BadRequest:
    """Decode one payload received on the instruction key; never raises."""
    if len(payload) > MAX_PAYLOAD_BYTES:
        tried = claimed_id(payload[:400].decode("utf-8", "replace"))
        return _bad(f"payload of {len(payload)} bytes exceeds the limit of {MAX_PAYLOAD_BYTES} bytes", tried)
    try:
        text = payload.decode("utf-8")
    except UnicodeDecodeError:
        return _bad("payload is not UTF-8 text", claimed_id(payload[:400].decode("utf-8", "replace")))
    stripped = text.strip()
    if not stripped.startswith(("{", "[", '"')):
        return InstructionRequest(new_id(), text)  # a bare string is the instruction's text
    try:
        value: Any = load_json(stripped)
    except InputError as exc:
        if stripped.startswith("{") or "nests" in str(exc):
            return _bad(str(exc), claimed_id(stripped))
        return InstructionRequest(new_id(), text)
    if isinstance(value, str):
        return InstructionRequest(new_id(), value)
    if not isinstance(value, dict):
        return _bad(f"payload must be a JSON object or a string, not a JSON {type(value).__name__}", None)
    if "cancel" in value:
        if valid_id(value["cancel"]):
            return CancelRequest(value["cancel"])
        return _bad("'cancel' must name an instruction id", None)
    given = value.get("id")
    if given is None:
        given = new_id()
    elif not valid_id(given):
        return _bad(f"'id' must be 1-128 letters, digits, '_', '-' or '.', got {str(given)[:40]!r}", None)
    if "text" not in value:
        return BadRequest(given, "payload has no 'text'", given)
    if not isinstance(value["text"], str):
        return BadRequest(given, f"'text' must be a string, not {type(value['text']).__name__}", given)
    return InstructionRequest(given, value["text"])


def parse_cancel_payload(payload: bytes) -> CancelRequest | None:
    """Decode a payload on the cancel key: ``{"id": ID}`` or a bare id; None if unusable."""
    try:
        text = payload[:1024].decode("utf-8").strip()
        value: Any = load_json(text, what="cancel") if text.startswith("{") else text
    except (UnicodeDecodeError, InputError):
        return None
    if isinstance(value, dict):
        value = value.get("id", value.get("cancel"))
    return CancelRequest(value) if valid_id(value) else None


@dataclass(frozen=True)
class Question:
    """One question about one task's argument: ``which`` of the candidates, ``what`` is meant, or ``confirm``."""

    task_id: str
    role: str
    kind: str  # "which" | "what" | "confirm"
    text: str
    candidates: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, object]:
        """The question's fields as they go on the wire (``task`` for the task id)."""
        return {"task": self.task_id, "role": self.role, "kind": self.kind, "text": self.text,
                "candidates": list(self.candidates)}


@dataclass(frozen=True)
class QuestionMessage:
    """The ``question/<id>`` payload: the ``number``-th question asked about instruction ``id``."""

    id: str
    number: int
    question: Question

    def to_dict(self) -> dict[str, object]:
        """``{"id", "question": N, "task", "role", "kind", "text", "candidates"}``."""
        return {"id": self.id, "question": self.number, **self.question.to_dict()}


@dataclass(frozen=True)
class AnswerMessage:
    """The answer to question ``number`` of instruction ``id`` (``""`` with ``timeout_s`` when none came)."""

    id: str
    number: int
    answer: str
    timeout_s: float | None = None
    declined: bool = False  # the client said no answer would come
    stopped: bool = False  # the service stopped while it waited

    def to_dict(self) -> dict[str, object]:
        """The answer as recorded: ``{"id", "question", "answer"}`` (and ``timeout_s``, ``declined`` or ``stopped``)."""
        d: dict[str, object] = {"id": self.id, "question": self.number, "answer": self.answer}
        if self.timeout_s is not None:
            d["timeout_s"] = self.timeout_s
        if self.declined:
            d["declined"] = True
        if self.stopped:
            d["stopped"] = True
        return d

    @staticmethod
    def client_payload(number: object, answer: str) -> dict[str, object]:
        """What a client puts on ``answer/<id>`` to answer question ``number``."""
        return {"question": number, "answer": answer}

    @staticmethod
    def decline_payload(number: object) -> dict[str, object]:
        """What a client puts on ``answer/<id>`` when it will not answer question ``number`` (the run goes on at once)."""
        return {"question": number, "answer": None, "declined": True}


def parse_answer_payload(payload: bytes, number: int) -> str | None:
    """The answer text in a payload on ``answer/<id>`` if it answers question ``number``; None otherwise.

    ``""`` (:data:`DECLINED`) when the payload says no answer will come
    (``{"question": N, "declined": true}``): the service stops waiting then.
    Unreadable payloads (not UTF-8, bad or too deeply nested JSON) are ignored.
    """
    try:
        text = payload[:MAX_ANSWER_BYTES].decode("utf-8").strip()
    except UnicodeDecodeError:
        return None
    if not text.startswith("{"):
        return text or None
    try:
        value: Any = load_json(text, what="answer")
    except InputError:
        return None
    if not isinstance(value, dict) or value.get("question", number) != number:
        return None  # an answer to another (earlier) question
    if value.get("declined") is True:
        return DECLINED
    answer = value.get("answer")
    return str(answer) if answer not in (None, "") else None


DECLINED = ""
"""What :func:`parse_answer_payload` returns for an explicit "no answer will come"."""
