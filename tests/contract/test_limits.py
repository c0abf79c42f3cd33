"""The one input check: the same text is accepted or refused by every entry point."""

from __future__ import annotations

import re

import pytest

from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.limits import (
    MAX_INSTRUCTION_CHARS,
    MAX_PAYLOAD_BYTES,
    check_instruction_text,
    check_payload_size,
)


def test_text_up_to_the_limit_is_accepted_and_longer_text_names_both_lengths() -> None:
    assert check_instruction_text("x" * MAX_INSTRUCTION_CHARS) == "x" * MAX_INSTRUCTION_CHARS
    with pytest.raises(InputError, match=rf"{MAX_INSTRUCTION_CHARS + 1} characters.*limit is {MAX_INSTRUCTION_CHARS}"):
        check_instruction_text("x" * (MAX_INSTRUCTION_CHARS + 1))


@pytest.mark.parametrize("bad, why", [(b"go home", "not bytes"), (None, "not NoneType"), (42, "not int"),
                                      ("go\x00 home", "U+0000"), ("open\x1b[31m the door", "U+001B")])
def test_unusable_input_says_why(bad, why) -> None:
    with pytest.raises(InputError, match=re.escape(why)):
        check_instruction_text(bad)


@pytest.mark.parametrize("text", ["", "   ", "tab\tnew\nline\r ok", "é 日本 🙂"])
def test_any_script_and_plain_whitespace_pass(text: str) -> None:
    assert check_instruction_text(text) == text


def test_payloads_are_capped_in_bytes() -> None:
    assert check_payload_size(b"a" * MAX_PAYLOAD_BYTES) == b"a" * MAX_PAYLOAD_BYTES
    with pytest.raises(InputError, match=f"{MAX_PAYLOAD_BYTES + 1} bytes exceeds the limit of {MAX_PAYLOAD_BYTES}"):
        check_payload_size(b"a" * (MAX_PAYLOAD_BYTES + 1))


def test_the_interpreter_checks_its_input_with_the_same_check(interpreter) -> None:
    too_long = "turn on the tv " * (MAX_INSTRUCTION_CHARS // 15 + 1)
    with pytest.raises(InputError) as by_contract:
        check_instruction_text(too_long)
    with pytest.raises(InputError) as by_interpreter:
        interpreter.interpret(too_long)
    assert str(by_interpreter.value) == str(by_contract.value)
    assert interpreter.interpret("turn on the tv" + " " * (MAX_INSTRUCTION_CHARS - 14)).tasks
