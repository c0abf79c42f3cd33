"""Issue 15, finding 8: what a command echoes never carries raw control characters, and long input is shortened.

Also: ``parse ""`` is an error, and ``run --record`` with ``..`` is refused
instead of being quietly moved into the recordings folder.
"""

from __future__ import annotations

from pathlib import Path

from decomplex_bt.cli import main
from decomplex_bt.cli.terminal import QUOTE_LIMIT, printable, quote

ANSI = "\x1b[2J\x1b[31m"
INJECTION = (ANSI + "bring me the mug \x07") * 200  # over 5,000 characters, full of escape sequences


def test_quote_escapes_control_characters_and_shortens() -> None:
    assert quote("go to the kitchen") == '"go to the kitchen"'
    shown = quote(INJECTION)
    assert "\x1b" not in shown and "\x07" not in shown and "\\x1b[2J" in shown
    assert shown.endswith('…"') and len(shown) <= QUOTE_LIMIT + 2
    assert printable("bidi \u202e override, zero width \u200b, NUL \x00") == \
        "bidi \\u202e override, zero width \\u200b, NUL \\x00"
    assert printable("tabs\tstay") == "tabs\tstay" and printable("多语言 🤖") == "多语言 🤖"


def test_run_echoes_a_long_instruction_full_of_escape_sequences_quoted_and_short(capfd) -> None:
    code = main(["run", "--world", "apartment", "--no-record", INJECTION])
    out, err = capfd.readouterr()
    assert code == 2
    assert "\x1b" not in out + err and "\x07" not in out + err
    assert all(len(line) < 300 for line in (out + err).splitlines()), (out + err)[:2000]
    assert "REJECTED: \\x1b[2J" in out


def test_parse_of_an_empty_instruction_is_an_error(capfd) -> None:
    for empty in ("", "   "):
        code = main(["parse", empty])
        err = capfd.readouterr().err
        assert code == 2 and "the instruction is empty" in err


def test_a_record_path_with_dot_dot_is_refused_not_moved(tmp_path: Path, capfd, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "recordings").mkdir()
    code = main(["run", "--world", "apartment", "--recordings", "recordings", "--record", "recordings/../x.mcap",
                 "turn on the tv"])
    err = capfd.readouterr().err
    assert code == 2
    assert "'..'" in err and "--record" in err and "Traceback" not in err
    assert not list(tmp_path.rglob("*.mcap"))  # nothing was recorded anywhere
