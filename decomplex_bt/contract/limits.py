"""The one input check every entry point applies to an instruction, and its limits.

``parse``, ``plan``, ``tree``, ``run``, ``serve`` and the ``interpret``
queryable accept the same instructions: text (not bytes) of at most
:data:`MAX_INSTRUCTION_CHARS` characters without control characters (tab,
newline and carriage return aside). A payload on the wire is read only up to
:data:`MAX_PAYLOAD_BYTES`. Any other script or emoji is accepted; it just
evokes no task.
"""

from __future__ import annotations

import re

from decomplex_bt.contract.errors import InputError

MAX_INSTRUCTION_CHARS = 2000
"""Longest instruction accepted, in characters; longer text is an InputError."""

MAX_PAYLOAD_BYTES = 64 * 1024
"""Largest payload the instruction service reads (bytes); larger ones are rejected unread."""

REFUSED_CATEGORIES: tuple[str, ...] = ("Cc", "Cs", "Co")
"""Unicode categories an instruction may not contain (tab, newline and carriage return aside)."""

REFUSED_CHARACTERS = re.compile(
    "[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f"  # Cc: the C0 and C1 controls
    "\ud800-\udfff"  # Cs: surrogates
    "\ue000-\uf8ff\U000f0000-\U000ffffd\U00100000-\U0010fffd]"  # Co: the private use areas
)
"""The characters of :data:`REFUSED_CATEGORIES` but tab, newline and carriage return (the
Unicode stability policy fixes these ranges)."""


def check_instruction_text(text: object) -> str:
    """``text`` if it is an instruction the pipeline can read, else InputError saying what to change."""
    if isinstance(text, (bytes, bytearray)):
        raise InputError("the instruction must be text, not bytes; decode it first (UTF-8)")
    if not isinstance(text, str):
        raise InputError(f"the instruction must be text, not {type(text).__name__}")
    if len(text) > MAX_INSTRUCTION_CHARS:
        raise InputError(
            f"the instruction is {len(text)} characters long; the limit is {MAX_INSTRUCTION_CHARS}: split it up")
    found = REFUSED_CHARACTERS.search(text)
    if found:
        raise InputError(f"the instruction contains the control character U+{ord(found[0]):04X}; send plain text")
    return text


def check_payload_size(payload: bytes, what: str = "payload") -> bytes:
    """``payload`` if it is at most :data:`MAX_PAYLOAD_BYTES` long, else InputError naming both sizes."""
    if len(payload) > MAX_PAYLOAD_BYTES:
        raise InputError(f"{what} of {len(payload)} bytes exceeds the limit of {MAX_PAYLOAD_BYTES} bytes")
    return payload
