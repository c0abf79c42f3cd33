"""Text from users and the network as the terminal shows it: no raw control characters, long text shortened.

Every command line that echoes something it did not write itself (an
instruction, an error naming a value, a robot's question) passes it through
:func:`printable` or :func:`quote`, so ANSI escape sequences, raw bytes and
other invisible characters are shown escaped (``\\x1b``) instead of acting on
the terminal (terminal injection).
"""

from __future__ import annotations

import unicodedata

#: characters of text echoed inside quotes before it is shortened with "…"
QUOTE_LIMIT = 80

# Control, format (bidirectional overrides, zero-width), surrogate, private-use and unassigned characters.
_HIDDEN = ("Cc", "Cf", "Cs", "Co", "Cn", "Zl", "Zp")


def _escape(ch: str) -> str:
    code = ord(ch)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def printable(text: object, *, keep_newlines: bool = False) -> str:
    """``text`` with every control or invisible character escaped (``\\x1b``, ``\\u202e``); tabs kept."""
    s = text if isinstance(text, str) else str(text)
    if s.isprintable():
        return s
    out = []
    for ch in s:
        if ch == "\t" or (keep_newlines and ch == "\n") or (unicodedata.category(ch) not in _HIDDEN and ch.isprintable()):
            out.append(ch)
        elif ch == " " or unicodedata.category(ch) == "Zs":
            out.append(" ")
        else:
            out.append(_escape(ch))
    return "".join(out)


def shorten(text: object, limit: int = QUOTE_LIMIT) -> str:
    """``text`` made printable and cut to about ``limit`` characters, ending in "…" when cut."""
    s = printable(text)
    return s if len(s) <= limit else s[: limit - 1].rstrip() + "…"


def quote(text: object, limit: int = QUOTE_LIMIT) -> str:
    """``text`` in double quotes, printable and shortened: how a command echoes what it was given."""
    return f'"{shorten(text, limit)}"'
