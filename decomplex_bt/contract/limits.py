"""The one input check every entry point applies to an instruction, and its limits.

``parse``, ``plan``, ``tree``, ``run``, ``serve`` and the ``interpret``
queryable accept the same instructions: text (not bytes) of at most
:data:`MAX_INSTRUCTION_CHARS` characters without control characters (tab,
newline and carriage return aside). A payload on the wire is read only up to
:data:`MAX_PAYLOAD_BYTES`. Any other script or emoji is accepted; it just
evokes no task. Every JSON the project reads from outside (payloads,
answers, recorded messages) goes through :func:`load_json`, which treats
size, bad UTF-8, bad syntax and nesting deeper than :data:`MAX_JSON_DEPTH`
as bad input (InputError), never as a crash.
"""

from __future__ import annotations

import json
import re
from typing import Any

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


MAX_JSON_DEPTH = 64
"""Deepest nesting of JSON arrays and objects read from a client (instructions, cancels, answers nest two levels)."""

MAX_MESSAGE_DEPTH = 400
"""Deepest nesting read back in the project's own messages (statuses, recordings): a plan nests two levels
per conditional, and well below the interpreter's recursion limit."""

_JSON_STRING = re.compile(r'"(?:[^"\\]|\\.)*"')
_JSON_BRACKET = re.compile(r"[\[\]{}]")


def json_depth(text: str) -> int:
    """How deeply the arrays and objects of JSON ``text`` nest (brackets inside strings do not count)."""
    if text.count("[") + text.count("{") <= MAX_JSON_DEPTH:
        return text.count("[") + text.count("{")  # an upper bound, and cheap: most messages end here
    depth = deepest = 0
    for bracket in _JSON_BRACKET.findall(_JSON_STRING.sub('""', text)):
        depth += 1 if bracket in "[{" else -1
        deepest = max(deepest, depth)
    return deepest


def load_json(data: bytes | str, *, what: str = "payload", max_bytes: int | None = MAX_PAYLOAD_BYTES,
              max_depth: int = MAX_JSON_DEPTH) -> Any:
    """The JSON value of ``data``; InputError naming the problem when it is too large, not UTF-8,
    not valid JSON or nested deeper than ``max_depth``. Never raises anything else for any input."""
    size = len(data.encode("utf-8", "surrogatepass") if isinstance(data, str) else data)
    if max_bytes is not None and size > max_bytes:
        raise InputError(f"{what} of {size} bytes exceeds the limit of {max_bytes} bytes")
    if isinstance(data, (bytes, bytearray)):
        try:
            text = bytes(data).decode("utf-8")
        except UnicodeDecodeError:
            raise InputError(f"{what} is not UTF-8 text") from None
    else:
        text = data
    if json_depth(text) > max_depth:
        raise InputError(f"{what} nests JSON arrays or objects more than {max_depth} levels deep")
    try:
        return json.loads(text)
    except RecursionError:  # not reached after the depth check; kept so no input can crash a reader
        raise InputError(f"{what} nests JSON arrays or objects too deeply") from None
    except ValueError as exc:
        raise InputError(f"{what} is not valid JSON ({getattr(exc, 'msg', exc)} "
                         f"at position {getattr(exc, 'pos', '?')})") from None


WORLD_START_TIMEOUT_S = 30.0
"""Wall seconds a world's simulated scene may take to build before starting it fails (``--world-timeout``)."""
